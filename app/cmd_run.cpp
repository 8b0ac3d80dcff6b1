// `dustsim run`: advance a saved state by a number of steps (benchmarks,
// continuing a run with other settings).
#include <fmt/format.h>

#include <chrono>

#include "common.hpp"
#include "core/error.hpp"
#include "engine/simulation.hpp"
#include "io/grain_file.hpp"
#include "io/json_report.hpp"

namespace dustsim::cli {

void register_run(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::string state, out;
    long long steps = 1000;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("run", "Advance a saved state by some steps and report the speed");
  add_common_options(*cmd, opts->common);
  cmd->add_option("STATE", opts->state, "A state grain file (e.g. runs/<run>/initial.grains)")->required();
  cmd->add_option("--steps", opts->steps, "Number of time steps")->capture_default_str();
  cmd->add_option("--out", opts->out, "Write the state after the run to this grain file");
  cmd->callback([opts] {
    if (opts->steps < 0) throw InputError("--steps", std::to_string(opts->steps), "must be >= 0");
    const Config c = load(opts->common);
    GrainFile f = read_grain_file(opts->state);
    const Box box = state_box(f, opts->state);
    SimulationSettings engine = c.engine;
    const std::size_t grains = f.particles.size();
    // The state's law (files from before contact_law existed: the reference
    // law's) must be the configuration's: a run goes on under its own law.
    const nlohmann::json law = f.metadata.value("contact_law", nlohmann::json(kRingl2012Law));
    if (!law.is_string() || law != c.model.contact)
      throw InputError("STATE", opts->state,
                       "is a state of contact_law " + law.dump() + " but model.contact is \"" + c.model.contact +
                           "\": pass --set model.contact=" + law.dump());
    // A grain file keeps no contact history: under a law with one, the
    // contacts form where the grains overlap, their springs unstretched (a
    // collision's initial.grains: the clusters' bonds at their resting overlap).
    Simulation sim(std::move(f.particles), box, make_contact_law(c.material, c.model), engine);
    const std::size_t contacts_before = sim.contact_count();
    const auto start = std::chrono::steady_clock::now();
    sim.run(static_cast<std::uint64_t>(opts->steps));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double rate = seconds > 0 ? static_cast<double>(grains) * static_cast<double>(opts->steps) / seconds : 0.0;
    if (!opts->out.empty()) {
      nlohmann::json meta = f.metadata;
      meta["step"] = f.metadata.value("step", std::uint64_t{0}) + static_cast<std::uint64_t>(opts->steps);
      meta["time"] = f.metadata.value("time", 0.0) + static_cast<double>(opts->steps) * sim.time_step();
      write_grain_file(opts->out, meta, sim.particles());
    }
    const nlohmann::json j = {{"grains", grains},
                              {"steps", opts->steps},
                              {"threads", sim.threads()},
                              {"contact_law", sim.law_name()},
                              {"seconds", seconds},
                              {"grain_steps_per_second", rate},
                              {"contacts_before", contacts_before},
                              {"contacts_after", sim.contact_count()},
                              {"neighbor_builds", sim.neighbors().builds()},
                              {"listed_pairs", sim.neighbors().pair_count()},
                              {"code", version_json()}};
    if (opts->common.json) {
      print_json(j);
      return;
    }
    fmt::print("{} grains, {} steps, {} threads: {:.3f} s, {:.3g} grain-steps per second, contacts {} -> {}\n", grains,
               opts->steps, sim.threads(), seconds, rate, contacts_before, sim.contact_count());
  });
}

}  // namespace dustsim::cli
