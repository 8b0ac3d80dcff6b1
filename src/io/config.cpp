#include "io/config.hpp"

#include <fmt/format.h>

#include <map>

#include "core/error.hpp"
#include "core/validate.hpp"
#include "io/strict_table.hpp"

namespace dustsim {

namespace {

// Short names accepted by --set, with the full key each stands for.
const std::map<std::string, std::string>& aliases() {
  static const std::map<std::string, std::string> a = {
      {"dt", "model.time_step"},
      {"skin", "engine.skin"},
  };
  return a;
}

void read_material(StrictTable t, Material& m) {
  std::string preset = m.name;
  t.read("preset", preset);
  m = material_preset(preset);
  t.read("grain_radius", m.grain_radius);
  t.read("density", m.density);
  t.read("youngs_modulus", m.youngs_modulus);
  t.read("poisson_ratio", m.poisson_ratio);
  t.read("surface_energy", m.surface_energy);
  t.read("damping_time", m.damping_time);
  t.read("rolling_yield_distance", m.rolling_yield_distance);
  t.finish();
}

void read_model(StrictTable t, ModelSettings& s) {
  t.read("time_step", s.time_step);
  t.read("friction_regularization", s.friction_regularization);
  t.read("clip_repulsion", s.clip_repulsion);
  t.read("adhesion", s.adhesion);
  t.read("friction", s.friction);
  t.read("damping", s.damping);
  t.finish();
}

void read_engine(StrictTable t, SimulationSettings& s) {
  t.read("skin", s.skin);
  t.finish();
}

}  // namespace

toml::table parse_overrides(const std::vector<std::string>& overrides) {
  toml::table out;
  for (const std::string& item : overrides) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--set", "\"" + item + "\"", "expected key=value, e.g. --set material.density=2100");
    std::string key = item.substr(0, eq);
    const std::string value = item.substr(eq + 1);
    if (auto a = aliases().find(key); a != aliases().end()) key = a->second;
    toml::table parsed;
    try {
      parsed = toml::parse(key + " = " + value);
    } catch (const toml::parse_error& e) {
      // A bare word (preset=silica) is taken as a string; anything else is malformed.
      const bool bare_word = !value.empty() && value.find_first_of("\"'\\[]{}=,#\n") == std::string::npos;
      if (!bare_word)
        throw InputError("--set " + key, "\"" + value + "\"",
                         std::string("not a valid TOML value: ") + std::string(e.description()));
      try {
        parsed = toml::parse(key + " = \"" + value + "\"");
      } catch (const toml::parse_error& e2) {
        throw InputError("--set", "\"" + item + "\"", std::string("not a valid key: ") + std::string(e2.description()));
      }
    }
    merge_into(out, parsed);
  }
  return out;
}

void merge_into(toml::table& base, const toml::table& top) {
  for (const auto& [k, node] : top) {
    if (const toml::table* sub = node.as_table()) {
      toml::node* existing = base.get(k);
      if (existing && existing->is_table()) {
        merge_into(*existing->as_table(), *sub);
        continue;
      }
    }
    base.insert_or_assign(k, node);
  }
}

Config read_config(const toml::table& table) {
  Config c;
  StrictTable root(&table, "");
  read_material(root.sub("material"), c.material);
  read_model(root.sub("model"), c.model);
  read_engine(root.sub("engine"), c.engine);
  root.finish();
  c.material.validate();
  c.model.validate();
  c.engine.time_step = c.model.time_step;
  require_positive("engine.skin", c.engine.skin, "m");
  return c;
}

toml::table read_toml_file(const std::string& path) {
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    throw InputError("config file " + path, fmt::format("line {}, column {}", where.line, where.column),
                     std::string(e.description()));
  }
}

Config load_config(const std::optional<std::string>& file, const std::vector<std::string>& overrides) {
  toml::table table;
  if (file) table = read_toml_file(*file);
  merge_into(table, parse_overrides(overrides));
  return read_config(table);
}

}  // namespace dustsim
