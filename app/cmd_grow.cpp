// `dustsim grow`: grow a porous cluster (or measure one read from a file).
#include <fmt/format.h>

#include "common.hpp"
#include "core/interrupt.hpp"
#include "experiments/cluster_report.hpp"
#include "io/grain_file.hpp"

namespace dustsim::cli {

namespace {

void print_cluster(const DescribedCluster& cl, const std::string& out) {
  const nlohmann::json& j = cl.json;
  fmt::print("cluster of {} grains: radius {:.4g} m (bounding sphere), radius of gyration {:.4g} m\n",
             j["n"].get<std::size_t>(), j["radius"].get<double>(), j["radius_of_gyration"].get<double>());
  if (cl.cluster_radius > 0.0 && cl.kind == ClusterKind::random)
    fmt::print("fixed radius R = {:.4g} m, volume fraction inside it {:.4f}\n", cl.cluster_radius,
               j["volume_fraction"].get<double>());
  fmt::print("filling factor {:.4f} (mean local, 5 R_g probes), global {:.4f}, {} contacts ({:.3f} per grain)\n",
             j["filling_factor"].get<double>(), j["filling_factor_global"].get<double>(),
             j["contacts"].get<std::size_t>(),
             2.0 * j["contacts"].get<double>() / j["n"].get<double>());
  if (cl.cap) fmt::print("growth cap: {} grain centres per probe (local filling factor {:.3f})\n", cl.cap, cl.cap / 125.0);
  if (j.contains("characteristic_radius"))
    fmt::print("{}: characteristic radius sqrt(5/3) R_gyr = {:.4g} m, filling factor N (R_g/R_c)^3 = {:.4f}{}\n",
               j["cluster_kind"].get<std::string>(), j["characteristic_radius"].get<double>(),
               j["filling_factor_characteristic"].get<double>(),
               j.contains("fractal_dimension") ? fmt::format(", fractal dimension {:.3f}", j["fractal_dimension"].get<double>())
                                               : std::string());
  if (!out.empty()) fmt::print("written to {}\n", out);
}

}  // namespace

void register_grow(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::optional<long long> grains;
    std::optional<double> phi;
    std::optional<long long> seed;
    std::optional<double> radius;
    std::optional<std::string> kind;
    std::string out, in;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("grow", "Grow a porous cluster or aggregate, or measure a cluster file");
  add_common_options(*cmd, opts->common);
  cmd->add_option("--kind", opts->kind,
                  "random, bpca, bcca (N = 2^k), bam1, bam2 or compact (default: collision.cluster_kind)");
  cmd->add_option("--n", opts->grains, "Number of grains (default: collision.grains)");
  cmd->add_option("--phi", opts->phi,
                  "Target filling factor: random the mean local, compact N (R_g/R_c)^3 (default: collision.filling_factor)");
  cmd->add_option("--seed", opts->seed, "Random seed (default: collision.seed)");
  cmd->add_option("--radius", opts->radius,
                  "Fixed cluster radius R [m] (default: collision.cluster_radius; 0: the reference's volume fraction)");
  cmd->add_option("--out", opts->out, "Write the cluster to this grain file");
  cmd->add_option("--in", opts->in, "Read a cluster file and measure it instead of growing one");
  cmd->callback([opts] {
    install_interrupt_handlers();  // growth polls it
    std::vector<std::string> extra;
    if (opts->kind) extra.push_back(fmt::format("collision.cluster_kind=\"{}\"", *opts->kind));
    if (opts->grains) extra.push_back(fmt::format("collision.grains={}", *opts->grains));
    if (opts->phi) extra.push_back(fmt::format("collision.filling_factor={}", *opts->phi));
    if (opts->seed) extra.push_back(fmt::format("collision.seed={}", *opts->seed));
    if (opts->radius) extra.push_back(fmt::format("collision.cluster_radius={}", *opts->radius));
    const Config c = load(opts->common, extra);
    const DescribedCluster cl = opts->in.empty() ? grow_described_cluster(c) : read_described_cluster(opts->in, c);
    if (!opts->out.empty()) write_grain_file(opts->out, cluster_file_metadata(cl, c), cl.particles);
    const nlohmann::json& j = cl.json;
    if (opts->common.json) print_json(j);
    else print_cluster(cl, opts->out);
  });
}

}  // namespace dustsim::cli
