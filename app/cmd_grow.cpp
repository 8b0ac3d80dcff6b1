// `dustsim grow`: grow a porous cluster (or measure one read from a file).
#include <fmt/format.h>

#include "common.hpp"
#include "generate/collision_setup.hpp"
#include "io/grain_file.hpp"
#include "io/json_report.hpp"

namespace dustsim::cli {

void register_grow(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::optional<long long> grains;
    std::optional<double> phi;
    std::optional<long long> seed;
    std::string out, in;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("grow", "Grow a porous cluster by random aggregation, or measure a cluster file");
  add_common_options(*cmd, opts->common);
  cmd->add_option("--n", opts->grains, "Number of grains (default: collision.grains)");
  cmd->add_option("--phi", opts->phi, "Target mean local filling factor (default: collision.filling_factor)");
  cmd->add_option("--seed", opts->seed, "Random seed (default: collision.seed)");
  cmd->add_option("--out", opts->out, "Write the cluster to this grain file");
  cmd->add_option("--in", opts->in, "Read a cluster file and measure it instead of growing one");
  cmd->callback([opts] {
    std::vector<std::string> extra;
    if (opts->grains) extra.push_back(fmt::format("collision.grains={}", *opts->grains));
    if (opts->phi) extra.push_back(fmt::format("collision.filling_factor={}", *opts->phi));
    if (opts->seed) extra.push_back(fmt::format("collision.seed={}", *opts->seed));
    const Config c = load(opts->common, extra);
    Particles p;
    nlohmann::json j;
    int cap = 0;
    if (!opts->in.empty()) {
      p = read_grain_file(opts->in).particles;
      j["source"] = opts->in;
    } else {
      p = grow_cluster_particles(c.material, c.collision.grains, c.collision.filling_factor, c.collision.seed, &cap);
      j["seed"] = c.collision.seed;
      j["target_filling_factor"] = c.collision.filling_factor;
      j["max_probe_count"] = cap;
    }
    const ClusterStructure s = measure_structure(p.position, p.radius, Box{1.0});
    j.update(to_json(s));
    j["material"] = to_json(c.material);
    j["code"] = version_json();
    if (!opts->out.empty()) {
      nlohmann::json meta = j;
      meta["kind"] = "cluster";
      meta["density"] = c.material.density;
      write_grain_file(opts->out, meta, p);
    }
    if (opts->common.json) {
      print_json(j);
      return;
    }
    fmt::print("cluster of {} grains: radius {:.4g} m (bounding sphere), radius of gyration {:.4g} m\n", s.grains,
               s.radius, s.radius_of_gyration);
    fmt::print("filling factor {:.4f} (mean local, 5 R_g probes), global {:.4f}, {} contacts ({:.3f} per grain)\n",
               s.filling_factor, s.filling_factor_global, s.contacts, 2.0 * static_cast<double>(s.contacts) / static_cast<double>(s.grains));
    if (cap) fmt::print("growth cap: {} grain centres per probe (local filling factor {:.3f})\n", cap, cap / 125.0);
    if (!opts->out.empty()) fmt::print("written to {}\n", opts->out);
  });
}

}  // namespace dustsim::cli
