// `dustsim collide`: one collision of two porous clusters, with every output.
#include <fmt/format.h>

#include <ctime>
#include <filesystem>

#include "common.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "experiments/collision_job.hpp"
#include "progress.hpp"

namespace dustsim::cli {

namespace {

// runs/collide-YYYYmmdd-HHMMSS[-k], a folder that does not exist yet.
std::string new_run_folder() {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  std::string dir = fmt::format("runs/collide-{}", stamp);
  for (int k = 2; std::filesystem::exists(dir); ++k) dir = fmt::format("runs/collide-{}-{}", stamp, k);
  return dir;
}

void print_summary(const nlohmann::json& r, const std::string& dir) {
  fmt::print("outcome {}: N1 = {}, N2 = {}, N_s = {:.3f}, X = {:.3f}, {} fragments\n", r["outcome"].get<std::string>(),
             r["n1"].get<std::size_t>(), r["n2"].get<std::size_t>(), r["n_s"].get<double>(), r["x"].get<double>(),
             r["fragment_count"].get<std::size_t>());
  fmt::print("filling factor of the largest fragment {:.4f} (clusters grown at {:.4f}, {:.4f})\n",
             r["filling_factor"].get<double>(), r["clusters"][0]["filling_factor"].get<double>(),
             r["clusters"][1]["filling_factor"].get<double>());
  print_partners(r);
  fmt::print("{} steps in {:.1f} s: {:.3g} grain-steps per second\n", r["steps"].get<std::uint64_t>(),
             r["wall_seconds"].get<double>(), r["grain_steps_per_second"].get<double>());
  fmt::print("results in {}/\n", dir);
}

// A verdict that may still change says so, on stderr, with --json too.
void warn_if_unsettled(const nlohmann::json& r) {
  if (const auto w = r.find("verdict_warning"); w != r.end() && w->is_string())
    fmt::print(stderr, "dustsim: warning: {}\n", w->get<std::string>());
}

}  // namespace

void register_collide(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::string out, resume;
    bool quiet = false, overwrite = false;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("collide", "Collide two porous clusters and analyse the outcome");
  add_common_options(*cmd, opts->common);
  cmd->add_option("--out", opts->out, "Run folder (default: a new folder under runs/)");
  cmd->add_flag("--quiet", opts->quiet, "No progress line");
  cmd->add_option("--resume", opts->resume,
                  "Continue the run in this folder from its checkpoint (its config.toml; --set may change only "
                  "collision.duration, engine.threads and output.* keys)");
  cmd->add_flag("--overwrite", opts->overwrite,
                "Remove the files of an earlier run in --out first (without it such a folder is refused)");
  cmd->footer(
      "Short names for --set: n (grains per cluster), n_b and kind_b (cluster b's grains and kind, for unequal "
      "partners), phi (filling factor), v (m/s), b (impact parameter, fraction of R), t_end (s), dt (s), seed, "
      "threads, box (m). See examples/config.toml for every key.");
  cmd->callback([opts] {
    const bool resume = !opts->resume.empty();
    if (resume && (opts->common.config_file || opts->common.preset || !opts->out.empty() || opts->overwrite))
      throw InputError("--resume", opts->resume,
                       "continues with the folder's own config.toml: --config, --preset, --out and --overwrite do "
                       "not apply");
    const Config c = resume ? load_run_config(opts->resume, opts->common.overrides) : load(opts->common);
    const std::string dir = resume ? opts->resume : (opts->out.empty() ? new_run_folder() : opts->out);
    install_interrupt_handlers();
    ProgressLine progress(opts->quiet || opts->common.json);
    JobOptions job{dir, resume, [&](const ThermoRow& row, std::uint64_t total) { progress.update(row, total); }};
    job.overwrite = opts->overwrite;
    job.warn = [](const std::string& w) { fmt::print(stderr, "dustsim: warning: {}\n", w); };
    const nlohmann::json result = run_collision_job(c, job);
    warn_if_unsettled(result);
    if (opts->common.json)
      print_json(result);
    else
      print_summary(result, dir);
  });
}

}  // namespace dustsim::cli
