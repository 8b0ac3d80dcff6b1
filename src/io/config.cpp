#include "io/config.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <system_error>

#include "contact/derived_constants.hpp"
#include "core/error.hpp"
#include "core/validate.hpp"
#include "io/config_keys.hpp"

namespace dustsim {

toml::table parse_overrides(const std::vector<std::string>& overrides) {
  toml::table out;
  for (const std::string& item : overrides) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--set", "\"" + item + "\"", "expected key=value, e.g. --set material.density=2100");
    std::string key = item.substr(0, eq);
    const std::string value = item.substr(eq + 1);
    // A short name (e.g. dt) stands for its full key (model.time_step).
    for (const ConfigKey& k : config_keys())
      if (!k.alias.empty() && k.alias == key) key = k.key;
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

void merge_layer(toml::table& base, const toml::table& top) {
  if (top["material"]["preset"])
    for (const ConfigKey& k : config_keys())
      if (toml::table* section = base[k.section()].as_table(); section && set_by_preset(k.key))
        section->erase(k.name());
  merge_into(base, top);
}

void check_config(const Config& c) {
  check_key_limits(c);
  check_partner_keys(c.collision);
  check_time_step(c.material, c.model, c.collision.speed);
  check_run_length(c);
  check_settle_window(c);
  check_box_resolution(c);
  check_snapshot_times(c);
}

void check_snapshot_times(const Config& c) {
  for (double t : c.output.snapshot_times)
    if (t > c.collision.duration)
      throw InputError("output.snapshot_times", format_value(t),
                       fmt::format("must not exceed collision.duration = {} s: the run ends before it, and the "
                                   "snapshot would never be written",
                                   format_value(c.collision.duration)));
}

namespace {

// The overlap the box must resolve: delta_equ, or without adhesion
// (gamma = 0: no resting overlap) a thousandth of the grain radius.
double overlap_scale(const Material& material) {
  const double delta_equ = derive(material).equilibrium_overlap;
  return delta_equ > 0 ? delta_equ : 1e-3 * material.grain_radius;
}

}  // namespace

double max_resolved_box(const Material& material) {
  return kOverlapResolution * overlap_scale(material) / kPositionEpsilon;
}

void check_box_resolution(const Config& c) {
  const double largest = max_resolved_box(c.material);
  if (c.collision.box <= largest) return;
  const double delta_equ = overlap_scale(c.material);
  throw InputError("collision.box", format_value(c.collision.box),
                   fmt::format("must be <= {:.3g} m: positions near the box's far side resolve only {:.3g} m "
                               "(box x 2^-52), {:.2g} of the equilibrium overlap {:.3g} m, and the contact forces "
                               "change with the rounding; the limit keeps it below {:g} of that overlap",
                               largest, c.collision.box * kPositionEpsilon,
                               c.collision.box * kPositionEpsilon / delta_equ, delta_equ, kOverlapResolution));
}

void check_run_length(const Config& c) {
  // The steps a collision takes: duration / dt, rounded (make_schedule).
  const double steps = std::round(c.collision.duration / c.model.time_step);
  if (steps == 0)
    throw InputError("collision.duration", format_value(c.collision.duration),
                     fmt::format("is less than half a time step (model.time_step = {} s): the run would take no "
                                 "step, and a collision that never happened has no outcome",
                                 format_value(c.model.time_step)));
  const bool from_files = !c.collision.cluster_a.empty();
  check_run_cost(c, from_files ? 0.0
                               : static_cast<double>(partner_grains(c.collision, 0) + partner_grains(c.collision, 1)));
}

void check_run_cost(const Config& c, double grains) {
  if (c.run.allow_long_run) return;
  const double steps = std::round(c.collision.duration / c.model.time_step);
  const double grain_steps = grains * steps;
  if (steps <= kMaxRunSteps && grain_steps <= kMaxRunGrainSteps) return;
  // Hours at 4e7 grain-steps/s, the whole-run speed expected of 2 x 250,000 grains on two cores.
  const double hours = grain_steps / 4e7 / 3600.0;
  const std::string estimate =
      fmt::format("{:.3g} steps (collision.duration {} s / model.time_step {} s) of {:g} grains, {:.3g} grain-steps, "
                  "about {:.3g} hours at 4e7 grain-steps/s",
                  steps, format_value(c.collision.duration), format_value(c.model.time_step), grains, grain_steps,
                  hours);
  const bool too_many_steps = steps > kMaxRunSteps;
  throw InputError(too_many_steps ? "model.time_step" : "collision.grains",
                   too_many_steps ? format_value(c.model.time_step) : std::to_string(c.collision.grains),
                   fmt::format("gives a collision of {}: one above {:g} steps or {:g} grain-steps needs "
                               "run.allow_long_run = true",
                               estimate, kMaxRunSteps, kMaxRunGrainSteps));
}

double settle_window(const RunSpec& run) { return run.settle_window > 0 ? run.settle_window : kDefaultSettleWindow; }

void check_settle_window(const Config& c) {
  // The census must hold over many contacts' durations to mean anything: ten
  // Hertz contact times at the collision speed (at least 1 m/s).
  const double contact = hertz_contact_time(c.material, std::max(c.collision.speed, 1.0));
  if (settle_window(c.run) < 10.0 * contact)
    throw InputError("run.settle_window", format_value(c.run.settle_window),
                     fmt::format("{}must be at least ten contact times, {:.3g} s at {:g} m/s",
                                 c.run.settle_window > 0 ? ""
                                                         : fmt::format("(the default, {} s) ", kDefaultSettleWindow),
                                 10.0 * contact, std::max(c.collision.speed, 1.0)));
  if (c.run.stop_when_settled && c.run.settle_window > 0 && c.run.settle_window > c.collision.duration)
    throw InputError("run.settle_window", format_value(c.run.settle_window),
                     fmt::format("must not exceed collision.duration = {:g} s when run.stop_when_settled = true (the "
                                 "run could never settle): shorten the window or set run.stop_when_settled = false",
                                 c.collision.duration));
}

namespace {

// "; the \"ice\" preset's own is 5e-12 s ...": the material's preset time step
// when it would pass (a time step given beside the preset, or after it, replaces
// the preset's).
std::string preset_time_step_hint(const Material& material, double dt_max) {
  const MaterialPreset* p = find_material_preset(material.name);
  if (!p || p->time_step > dt_max) return "";
  return fmt::format("; the \"{}\" preset's own is {} s (a model.time_step given beside the preset or after "
                     "it replaces it)",
                     p->name, format_value(p->time_step));
}

}  // namespace

void check_time_step(const Material& material, const ModelSettings& model, double speed) {
  const double dt_max = max_safe_time_step(material, speed);
  if (model.time_step > dt_max && !model.allow_large_time_step && material.grain_radius_spread > 0.0) {
    Material like = material;
    like.grain_radius_spread = 0.0;
    if (model.time_step <= max_safe_time_step(like, speed))
      throw InputError("material.grain_radius_spread", format_value(material.grain_radius_spread),
                       fmt::format("makes the smallest grains {:.3g} m, whose contacts at {:g} m/s last {:.3g} s: "
                                   "model.time_step = {} s is above a twentieth of that; narrow the spread or "
                                   "shorten the time step to {:.3g} s",
                                   material.smallest_grain_radius(), std::max(speed, 1.0), 20.0 * dt_max,
                                   format_value(model.time_step), dt_max));
  }
  if (model.time_step > dt_max && !model.allow_large_time_step)
    throw InputError("model.time_step", format_value(model.time_step),
                     fmt::format("must be <= {:.3g} s, a twentieth of the Hertz contact time at {:g} m/s, or the "
                                 "contacts are not resolved (set model.allow_large_time_step = true to force){}",
                                 dt_max, std::max(speed, 1.0), preset_time_step_hint(material, dt_max)));
}

Config read_config_keys(const toml::table& table) {
  Config c;
  read_keys(table, c);
  return c;
}

Config read_config(const toml::table& table) {
  Config c;
  read_keys(table, c);
  check_config(c);
  return c;
}

double max_safe_time_step(const Material& material, double speed) {
  // The shortest contacts are those of the two smallest grains (t_c ~ R at a
  // given speed): R_g itself when all grains are alike.
  Material smallest = material;
  smallest.grain_radius = material.smallest_grain_radius();
  return hertz_contact_time(smallest, std::max(speed, 1.0)) / 20.0;
}

std::string to_toml_text(const Config& c) {
  std::ostringstream s;
  s << keys_to_toml(c) << "\n";
  return s.str();
}

nlohmann::json to_json(const Config& c) { return keys_to_json(c); }

toml::table read_toml_file(const std::string& path) {
  // A folder opens and reads as nothing, and an empty file parses as an empty
  // table: either would run on the defaults without a word.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError("config file " + path, "a folder", "a TOML file is expected here, not a folder");
  if (!std::filesystem::exists(path, ec)) throw InputError("config file", path, "does not exist");
  if (std::filesystem::is_regular_file(path, ec) && std::filesystem::file_size(path, ec) == 0 && !ec)
    throw InputError("config file " + path, "an empty file",
                     "a TOML file with at least one key is expected (with none, every key would take its default)");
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
  merge_layer(table, parse_overrides(overrides));
  return read_config(table);
}

}  // namespace dustsim
