#pragma once
// Options every subcommand shares: configuration sources and output form.
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "io/config.hpp"

namespace dustsim::cli {

struct CommonOptions {
  std::optional<std::string> config_file;
  std::vector<std::string> overrides;
  std::optional<std::string> preset;
  bool json = false;
};

void add_common_options(CLI::App& cmd, CommonOptions& opts);
// Loads the configuration the options describe (defaults <- file <- --preset <- --set).
Config load(const CommonOptions& opts, std::vector<std::string> extra_overrides = {});
// Prints `result` as indented JSON on stdout.
void print_json(const nlohmann::json& result);
// Prints an outcome's `partners` line (docs/collision.md, "Unequal partners")
// when the partners' grains differ; nothing for equal partners.
void print_partners(const nlohmann::json& outcome);

void register_material(CLI::App& app);
void register_pair(CLI::App& app);
void register_vfrag(CLI::App& app);
void register_grow(CLI::App& app);
void register_collide(CLI::App& app);
void register_analyze(CLI::App& app);
void register_run(CLI::App& app);
void register_sweep(CLI::App& app);
void register_report(CLI::App& app);
void register_table(CLI::App& app);
void register_keys(CLI::App& app);
void register_export_lammps(CLI::App& app);

}  // namespace dustsim::cli
