#pragma once
// The run configuration: embedded defaults, then a TOML file, then --set
// overrides, read strictly (unknown keys and wrong types are errors) and
// validated once. See examples/config.toml for every key.
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "core/material.hpp"
#include "engine/simulation.hpp"

namespace dustsim {

struct Config {
  Material material;
  ModelSettings model;
  SimulationSettings engine;
};

// Parses `key=value` overrides into a TOML table (values in TOML syntax; a bare
// word is taken as a string). Short aliases (e.g. `dt`) map to their full keys.
toml::table parse_overrides(const std::vector<std::string>& overrides);

// Merges `top` into `base`, recursively; values in `top` win.
void merge_into(toml::table& base, const toml::table& top);

// Reads a configuration table strictly and validates it. Throws InputError.
Config read_config(const toml::table& table);

// defaults <- file (if given) <- overrides; throws InputError on any problem,
// including a file that cannot be read or parsed.
Config load_config(const std::optional<std::string>& file, const std::vector<std::string>& overrides);

// Reads a TOML file; throws InputError naming the file and the parse error.
toml::table read_toml_file(const std::string& path);

}  // namespace dustsim
