// `dustsim analyze`: the outcome analysis of a saved state.
#include <fmt/format.h>

#include <filesystem>

#include "common.hpp"
#include "core/interrupt.hpp"
#include "experiments/collision_job.hpp"
#include "experiments/run_files.hpp"
#include "io/atomic_file.hpp"
#include "io/grain_file.hpp"
#include "io/json_report.hpp"

namespace dustsim::cli {

void register_analyze(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::string state, out;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("analyze", "Analyse a saved state: fragments, N_s, X, filling factors, mixing");
  add_common_options(*cmd, opts->common);
  cmd->add_option("STATE", opts->state, "A grain file (e.g. runs/<run>/final.grains)")->required();
  cmd->add_option("--out", opts->out, "Also write analysis.json, a dump, and pictures into this folder");
  cmd->callback([opts] {
    install_interrupt_handlers();  // the analysis polls it
    const Config c = load(opts->common);
    const GrainFile f = read_grain_file(opts->state);
    const Box box = state_box(f, opts->state);
    const auto step = f.metadata.value("step", std::uint64_t{0});
    const double time = f.metadata.value("time", 0.0);
    if (!opts->out.empty()) std::filesystem::create_directories(opts->out);
    const ContactList contacts = state_contacts(f, box, opts->state);
    nlohmann::json j = analyze_state(f.particles, box, contacts, step, time, opts->out, c.output, c.material);
    if (f.metadata.contains("contact_law")) j["contact_law"] = f.metadata["contact_law"];
    j["state"] = opts->state;
    j["time"] = time;
    j["step"] = step;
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
