// `dustsim analyze`: the outcome analysis of a saved state.
#include <fmt/format.h>

#include <filesystem>

#include "common.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "experiments/collision_job.hpp"
#include "experiments/run_files.hpp"
#include "io/atomic_file.hpp"
#include "io/grain_file.hpp"
#include "io/json_report.hpp"
#include "io/lammps_dump.hpp"

namespace dustsim::cli {

void register_analyze(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::string state, out;
    long frame = -1;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("analyze", "Analyse a saved state: fragments, N_s, X, filling factors, mixing");
  add_common_options(*cmd, opts->common);
  cmd->add_option("STATE", opts->state,
                  "A grain file (e.g. runs/<run>/final.grains), or a LAMMPS text dump (*.dump, *.lammpstrj: "
                  "dustsim's snapshots and trajectory.dump, or LAMMPS's own `dump custom` with id, positions "
                  "and radius)")
      ->required();
  cmd->add_option("--frame", opts->frame, "The frame of a dump to analyse, 0-based; -1, the default: the last");
  cmd->add_option("--out", opts->out, "Also write analysis.json, a dump, and pictures into this folder");
  cmd->callback([opts] {
    install_interrupt_handlers();  // the analysis polls it
    const Config c = load(opts->common);
    const bool dump = is_lammps_dump_path(opts->state);
    if (!dump && opts->frame != -1) throw InputError("--frame", std::to_string(opts->frame), "applies to dumps only");
    // A dump's grains without a mass column take the material's density; its
    // time is its step times model.time_step (a dump records only the step).
    const GrainFile f =
        dump ? read_lammps_dump(opts->state, opts->frame, c.material.density) : read_grain_file(opts->state);
    const Box box = state_box(f, opts->state);
    const auto step = f.metadata.value("step", std::uint64_t{0});
    const double time = dump ? static_cast<double>(step) * c.model.time_step : f.metadata.value("time", 0.0);
    if (!opts->out.empty()) std::filesystem::create_directories(opts->out);
    const ContactList contacts = state_contacts(f, box, opts->state);
    nlohmann::json j = analyze_state(f.particles, box, contacts, step, time, opts->out, c.output, c.material);
    if (f.metadata.contains("contact_law")) j["contact_law"] = f.metadata["contact_law"];
    j["state"] = opts->state;
    j["time"] = time;
    j["step"] = step;
    if (dump) j["frame"] = {{"index", f.metadata["frame"]}, {"of", f.metadata["frames"]}};
    j["code"] = version_json();
    if (!opts->out.empty())
      write_text_atomically((std::filesystem::path(opts->out) / "analysis.json").string(), j.dump(2) + "\n");
    if (opts->common.json) {
      print_json(j);
      return;
    }
    fmt::print("{} grains at t = {:.4g} s: outcome {}, N1 = {}, N2 = {}, N_s = {:.3f}, X = {:.3f}, {} fragments\n",
               j["grains"].get<std::size_t>(), time, j["outcome"].get<std::string>(), j["n1"].get<std::size_t>(),
               j["n2"].get<std::size_t>(), j["n_s"].get<double>(), j["x"].get<double>(),
               j["fragment_count"].get<std::size_t>());
    fmt::print("filling factor of the largest fragment {:.4f}, {} contacts\n", j["filling_factor"].get<double>(),
               j["contacts"].get<std::size_t>());
    print_partners(j);
  });
}

}  // namespace dustsim::cli
