// `dustsim table`: a study's outcome table for dust-coagulation codes (docs/tables.md).
#include <fmt/format.h>

#include <filesystem>
#include <map>

#include "common.hpp"
#include "core/error.hpp"
#include "experiments/two_grain.hpp"
#include "io/config.hpp"
#include "sweep/outcome_table.hpp"
#include "sweep/outcome_table_writer.hpp"
#include "sweep/study_results.hpp"

namespace dustsim::cli {

namespace {

namespace fs = std::filesystem;

// Where the table goes: --out, else STUDY_DIR/report/outcome_table.<format>
// (the folder made if need be). A given --out's folder must exist.
std::string table_path(const std::string& out, const std::string& study_dir, TableFormat format) {
  if (out.empty()) {
    const fs::path dir = fs::path(study_dir) / "report";
    fs::create_directories(dir);
    return (dir / fmt::format("outcome_table.{}", table_extension(format))).string();
  }
  const fs::path parent = fs::path(out).parent_path();
  if (!parent.empty() && !fs::is_directory(parent)) throw InputError("--out", out, "its folder does not exist");
  return out;
}

// E_break of each run's material and law: the dimer's (m/4) v_frag^2
// (experiments/two_grain.hpp), measured with two-grain runs from its job's
// config.toml once per distinct material and model settings.
BreakEnergyOf measured_break_energy(const std::string& study_dir) {
  auto cache = std::make_shared<std::map<std::string, double>>();
  return [cache, study_dir](const StudyRun& run) {
    const auto& config = run.result.at("config");
    const std::string key = config.at("material").dump() + config.at("model").dump();
    if (const auto it = cache->find(key); it != cache->end()) return it->second;
    const fs::path file = fs::path(study_dir) / "jobs" / run.job / "config.toml";
    if (!fs::is_regular_file(file))
      throw InputError("study folder", study_dir,
                       "jobs/" + run.job + "/config.toml is missing (the table measures E_break from it)");
    const Config c = load_config(file.string(), {});
    const double e = find_fragmentation_velocity(c.material, c.model, 1e-4, c.run.allow_long_run).break_energy;
    cache->emplace(key, e);
    return e;
  };
}

}  // namespace

void register_table(CLI::App& app) {
  struct Options {
    std::string dir, out, format = "csv", units = "si";
    bool skip_damaged = false;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "table", "Outcome table of a study folder for coagulation codes: per partners, v and b (docs/tables.md)");
  cmd->add_option("STUDY_DIR", opts->dir, "The study folder a sweep wrote")->required();
  cmd->add_option("--out", opts->out, "Table file (default STUDY_DIR/report/outcome_table.csv or .json)");
  cmd->add_option("--format", opts->format, "csv or json")->capture_default_str();
  cmd->add_option("--units", opts->units, "si or cgs: the units of the dimensional columns (docs/tables.md)")
      ->capture_default_str();
  cmd->add_flag("--skip-damaged", opts->skip_damaged,
                "Leave out jobs whose results.json is damaged (else they are an error naming each)");
  cmd->callback([opts] {
    // Every check before anything is written.
    const TableFormat format = parse_table_format(opts->format);
    const TableUnits units = parse_table_units(opts->units);
    const StudyResults study = load_study_results(opts->dir);
    check_damaged(study, opts->dir, opts->skip_damaged);
    const OutcomeTable table = outcome_table(study, opts->dir, measured_break_energy(opts->dir));
    const std::string path = table_path(opts->out, opts->dir, format);
    write_outcome_table(table, format, path, units);
    fmt::print("outcome table of {} finished jobs (of {}): {} rows in {}\n", table.runs, table.jobs,
               table.rows.size(), path);
  });
}

}  // namespace dustsim::cli
