// `dustsim vfrag`: the fragmentation velocity of a bound dimer, by bisection.
#include <fmt/format.h>

#include "common.hpp"
#include "core/interrupt.hpp"
#include "experiments/two_grain.hpp"
#include "io/config_keys.hpp"
#include "experiments/two_grain_json.hpp"
#include "io/json_report.hpp"

namespace dustsim::cli {

void register_vfrag(CLI::App& app) {
  struct Options {
    CommonOptions common;
    double tolerance = 1e-4;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("vfrag", "Find the smallest relative speed that splits a resting dimer");
  add_common_options(*cmd, opts->common);
  cmd->add_option("--tolerance", opts->tolerance, "Relative width of the final bracket")
      ->check(CLI::Range(1e-9, 0.5))
      ->capture_default_str();
  cmd->callback([opts] {
    install_interrupt_handlers();  // the two-grain loops poll it
    const Config c = load(opts->common);
    const FragmentationVelocity v =
        find_fragmentation_velocity(c.material, c.model, opts->tolerance, c.run.allow_long_run);
    if (opts->common.json) {
      nlohmann::json j = to_json(v);
      j["material"] = section_json(c, "material");
      j["model"] = section_json(c, "model");
      j["code"] = version_json();
      print_json(j);
      return;
    }
    fmt::print("v_frag = {:.5g} m/s relative ({:.5g} m/s per grain), bracket [{:.6g}, {:.6g}] m/s, {} runs\n",
               v.relative, v.per_grain, v.low, v.high, v.runs);
    fmt::print("E_break = m/4 v_frag^2 = {:.4g} J\n", v.break_energy);
    fmt::print("definition: {}\n", kFragmentationVelocityDefinition);
  });
}

}  // namespace dustsim::cli
