// `dustsim pair`: one binary collision of two grains.
#include <fmt/format.h>

#include "common.hpp"
#include "core/interrupt.hpp"
#include "experiments/two_grain.hpp"
#include "io/config_keys.hpp"
#include "experiments/two_grain_json.hpp"
#include "io/json_report.hpp"

namespace dustsim::cli {

void register_pair(CLI::App& app) {
  struct Options {
    CommonOptions common;
    PairCollisionSpec spec;
    bool no_adhesion = false;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("pair", "Collide two grains and report restitution and contact time");
  add_common_options(*cmd, opts->common);
  cmd->add_option("--v", opts->spec.speed, "Relative approach speed [m/s]")->required();
  cmd->add_option("--b", opts->spec.offset, "Offset between the lines of motion [m], in [0, 2 R_g)")
      ->capture_default_str();
  cmd->add_option("--t-max", opts->spec.max_time, "Longest contact before the pair counts as stuck [s]")
      ->capture_default_str();
  cmd->add_flag("--no-adhesion", opts->no_adhesion, "Switch the adhesion force off");
  cmd->callback([opts] {
    install_interrupt_handlers();  // the two-grain loops poll it
    std::vector<std::string> extra;
    if (opts->no_adhesion) extra.push_back("model.adhesion=false");
    const Config c = load(opts->common, extra);
    // The contact at --v must be resolved, as a collision's at collision.speed;
    // the pair's grains are both R_g, whatever the spread of a cluster's.
    Material pair_grains = c.material;
    pair_grains.grain_radius_spread = 0.0;
    check_time_step(pair_grains, c.model, opts->spec.speed);
    PairCollisionSpec spec = opts->spec;
    spec.allow_long_run = c.run.allow_long_run;
    const PairCollisionResult r = run_pair_collision(c.material, c.model, spec);
    if (opts->common.json) {
      nlohmann::json j = to_json(r);
      j["speed"] = opts->spec.speed;
      j["offset"] = opts->spec.offset;
      if (c.model.contact == kJkrSpringsLaw) j["jkr"] = jkr_constants_json(c.material, c.model);
      j["material"] = section_json(c, "material");
      j["model"] = section_json(c, "model");
      j["code"] = version_json();
      print_json(j);
      return;
    }
    fmt::print("two {} grains at {:g} m/s, offset {:g} m, adhesion {}\n", c.material.name, opts->spec.speed,
               opts->spec.offset, c.model.adhesion ? "on" : "off");
    if (!r.touched) {
      fmt::print("the grains never touched\n");
      return;
    }
    if (r.stuck)
      fmt::print("stuck: still in contact after {:.3g} s\n", r.contact_time);
    else
      fmt::print("restitution {:.4f} (normal speed in {:.4g} m/s, out {:.4g} m/s)\n", r.restitution,
                 r.normal_speed_in, r.normal_speed_out);
    fmt::print("contact time {:.4g} s ({:.1f} steps), max overlap {:.4g} m\n", r.contact_time,
               r.contact_time / r.time_step, r.max_overlap);
    fmt::print("kinetic energy in {:.4g} J, out {:.4g} J\n", r.kinetic_energy_in, r.kinetic_energy_out);
    if (r.dissipated)
      fmt::print("dissipated {:.4g} J: damping {:.4g}, sliding {:.4g}, rolling {:.4g}, twisting {:.4g}, forming "
                 "{:.4g}, breaking {:.4g}\n",
                 r.dissipated->total(), r.dissipated->damping, r.dissipated->sliding, r.dissipated->rolling,
                 r.dissipated->twisting, r.dissipated->forming, r.dissipated->breaking);
  });
}

}  // namespace dustsim::cli
