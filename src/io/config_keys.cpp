#include "io/config_keys.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/validate.hpp"
#include "contact/contact_laws.hpp"
#include "core/cluster_kind.hpp"
#include "io/strict_table.hpp"

namespace dustsim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

KeyLimits above(double lo) { return {lo, kInf, true, false, {}}; }
KeyLimits at_least(double lo) { return {lo, kInf, false, false, {}}; }
KeyLimits between(double lo, double hi, bool lo_open, bool hi_open) { return {lo, hi, lo_open, hi_open, {}}; }
KeyLimits one_of(std::vector<std::string> choices) { return {-kInf, kInf, false, false, std::move(choices)}; }

// Table entries over a reference to the Config field (read through a const
// Config by the getter only).
template <class Ref>
ConfigKey real(std::string key, std::string alias, std::string unit, KeyLimits limits, std::string help, Ref ref) {
  return {std::move(key), std::move(alias), KeyKind::real, std::move(unit), std::move(help), std::move(limits),
          [ref](const Config& c) { return KeyValue(ref(const_cast<Config&>(c))); },
          [ref](Config& c, const KeyValue& v) { ref(c) = std::get<double>(v); }};
}

template <class Ref>
ConfigKey integer(std::string key, std::string alias, std::string unit, KeyLimits limits, std::string help, Ref ref) {
  using Field = std::remove_reference_t<decltype(ref(std::declval<Config&>()))>;
  return {std::move(key), std::move(alias), KeyKind::integer, std::move(unit), std::move(help), std::move(limits),
          [ref](const Config& c) { return KeyValue(static_cast<long long>(ref(const_cast<Config&>(c)))); },
          [ref](Config& c, const KeyValue& v) { ref(c) = static_cast<Field>(std::get<long long>(v)); }};
}

template <class Ref>
ConfigKey boolean(std::string key, std::string help, Ref ref) {
  return {std::move(key), "", KeyKind::boolean, "", std::move(help), {},
          [ref](const Config& c) { return KeyValue(ref(const_cast<Config&>(c))); },
          [ref](Config& c, const KeyValue& v) { ref(c) = std::get<bool>(v); }};
}

template <class Ref>
ConfigKey text(std::string key, std::string alias, KeyLimits limits, std::string help, Ref ref) {
  return {std::move(key), std::move(alias), KeyKind::text, "", std::move(help), std::move(limits),
          [ref](const Config& c) { return KeyValue(ref(const_cast<Config&>(c))); },
          [ref](Config& c, const KeyValue& v) { ref(c) = std::get<std::string>(v); }};
}

template <class Ref>
ConfigKey real_list(std::string key, std::string unit, KeyLimits limits, std::string help, Ref ref) {
  return {std::move(key), "", KeyKind::real_list, std::move(unit), std::move(help), std::move(limits),
          [ref](const Config& c) { return KeyValue(ref(const_cast<Config&>(c))); },
          [ref](Config& c, const KeyValue& v) { ref(c) = std::get<std::vector<double>>(v); }};
}

std::vector<std::string> cluster_kind_names() {
  return {kClusterKindNames.begin(), kClusterKindNames.end()};
}

// material.preset: the preset's material and its time step (docs/model.md,
// "Materials"): the keys set_by_preset names.
void apply_preset(Config& c, const std::string& name) {
  c.material = material_preset(name);
  c.model.time_step = preset_time_step(name);
}

// Cluster b's kinds: "" (as cluster a) or a kind.
std::vector<std::string> partner_kind_names() {
  std::vector<std::string> names{""};
  for (const std::string& n : cluster_kind_names()) names.push_back(n);
  return names;
}

// [material]: the grains (docs/model.md). The preset sets every value and
// model.time_step; keys given beside it override.
void add_material_keys(std::vector<ConfigKey>& t) {
  t.push_back({"material.preset", "", KeyKind::text, "",
               "base values of every material key and of model.time_step (docs/model.md, \"Materials\")",
               one_of(material_preset_names()), [](const Config& c) { return KeyValue(c.material.name); },
               [](Config& c, const KeyValue& v) { apply_preset(c, std::get<std::string>(v)); }});
  t.push_back(real("material.grain_radius", "", "m", above(0), "grain radius R_g",
                   [](Config& c) -> double& { return c.material.grain_radius; }));
  t.push_back(real("material.grain_radius_spread", "", "", between(0, kMaxRadiusSpread, false, false),
                   "grains of several radii: the width sigma of ln(R / R_g), lognormal about R_g cut at +-2.5 sigma "
                   "(grown by collision.cluster_kind = \"random\"); 0: every grain R_g",
                   [](Config& c) -> double& { return c.material.grain_radius_spread; }));
  t.push_back(real("material.density", "", "kg/m^3", above(0), "grain material density rho",
                   [](Config& c) -> double& { return c.material.density; }));
  t.push_back(real("material.youngs_modulus", "", "Pa", above(0), "Young's modulus Y",
                   [](Config& c) -> double& { return c.material.youngs_modulus; }));
  t.push_back(real("material.poisson_ratio", "", "", between(0, 0.5, false, true), "Poisson's ratio nu",
                   [](Config& c) -> double& { return c.material.poisson_ratio; }));
  t.push_back(real("material.surface_energy", "", "J/m^2", at_least(0),
                   "surface energy parameter gamma (silica: SiO2's 0.025, as the reference ran; silica-printed: 0.05): f_adh = 4 pi R_red gamma",
                   [](Config& c) -> double& { return c.material.surface_energy; }));
  t.push_back(real("material.damping_time", "", "s", at_least(0), "viscoelastic normal damping time A",
                   [](Config& c) -> double& { return c.material.damping_time; }));
  t.push_back(real("material.rolling_yield_distance", "", "m", at_least(0),
                   "rolling yield distance xi: rolling torque cap D_r = 2 f_adh xi",
                   [](Config& c) -> double& { return c.material.rolling_yield_distance; }));
}

// "time step dt, set by material.preset: silica 5e-11, ice 5e-12", from the preset table.
std::string time_step_help() {
  std::string each;
  for (const std::string& name : material_preset_names())
    each += (each.empty() ? "" : ", ") + name + " " + format_value(preset_time_step(name));
  return "time step dt, set by material.preset: " + each;
}

// [model]: the contact law's numerical settings.
void add_model_keys(std::vector<ConfigKey>& t) {
  t.push_back(text("model.contact", "", one_of(contact_law_names()),
                   "contact law: \"ringl2012\", the reference study's; \"jkr-dt\", JKR adhesion with Dominik & "
                   "Tielens / Wada et al. sliding, rolling and twisting springs (docs/model.md, \"The jkr-dt law\"; "
                   "not yet for compact clusters)",
                   [](Config& c) -> std::string& { return c.model.contact; }));
  t.push_back(real("model.time_step", "dt", "s", above(0), time_step_help(),
                   [](Config& c) -> double& { return c.model.time_step; }));
  t.push_back(real("model.friction_regularization", "", "", between(0, 1, true, true),
                   "c: eta_t = c m / dt, eta_r = eta_tw = c I / dt",
                   [](Config& c) -> double& { return c.model.friction_regularization; }));
  t.push_back(boolean("model.clip_repulsion", "clip Hertz + damping at zero: e = 0.691 at 1 m/s (false: 0.680)",
                      [](Config& c) -> bool& { return c.model.clip_repulsion; }));
  t.push_back(boolean("model.adhesion", "constant adhesion force while in contact",
                      [](Config& c) -> bool& { return c.model.adhesion; }));
  t.push_back(boolean("model.friction", "sliding, rolling and twisting friction",
                      [](Config& c) -> bool& { return c.model.friction; }));
  t.push_back(boolean("model.damping", "viscoelastic normal damping",
                      [](Config& c) -> bool& { return c.model.damping; }));
  t.push_back(boolean("model.allow_large_time_step",
                      "accept dt above a twentieth of the Hertz contact time at collision.speed",
                      [](Config& c) -> bool& { return c.model.allow_large_time_step; }));
}

// [engine]
void add_engine_keys(std::vector<ConfigKey>& t) {
  t.push_back(real("engine.skin", "skin", "m", above(0), "Verlet-list skin",
                   [](Config& c) -> double& { return c.engine.skin; }));
  t.push_back(integer("engine.threads", "threads", "", between(0, 1024, false, false),
                      "OpenMP threads, 0: all cores; results are bit-identical for the same thread count",
                      [](Config& c) -> int& { return c.engine.threads; }));
}

// [collision]: `dustsim collide` (docs/collision.md); the defaults are the main job.
void add_collision_keys(std::vector<ConfigKey>& t) {
  t.push_back(integer("collision.grains", "n", "", between(1, 1 << 30, false, false),
                      "N, grains per cluster: cluster a's, and b's unless collision.grains_b is set",
                      [](Config& c) -> std::size_t& { return c.collision.grains; }));
  t.push_back(integer("collision.grains_b", "n_b", "", between(0, 1 << 30, false, false),
                      "cluster b's grains for unequal partners (docs/collision.md, \"Unequal partners\"); "
                      "0: collision.grains",
                      [](Config& c) -> std::size_t& { return c.collision.grains_b; }));
  t.push_back(text("collision.cluster_kind", "kind", one_of(cluster_kind_names()),
                   "how clusters are grown (docs/collision.md): \"random\" inside collision.cluster_radius to a mean "
                   "local filling factor; ballistic \"bpca\", \"bcca\" (N = 2^k), \"bam1\", \"bam2\"; "
                   "\"compact\": a BPCA shrunk to collision.filling_factor and brought to rest under the law",
                   [](Config& c) -> std::string& { return c.collision.cluster_kind; }));
  t.push_back(text("collision.cluster_kind_b", "kind_b", one_of(partner_kind_names()),
                   "how cluster b is grown, for unequal partners; \"\": collision.cluster_kind",
                   [](Config& c) -> std::string& { return c.collision.cluster_kind_b; }));
  t.push_back(real("collision.filling_factor", "phi", "", between(0, 0.74, true, true),
                   "target filling factor of each cluster: \"random\" the mean local one, \"compact\" "
                   "N (R_g/R_c)^3 with R_c = sqrt(5/3) R_gyr; unused by the ballistic kinds",
                   [](Config& c) -> double& { return c.collision.filling_factor; }));
  t.push_back(real("collision.cluster_radius", "radius", "m", at_least(0),
                   "R: \"random\" clusters grow with every grain inside it; 0: the reference's volume fraction, "
                   "28e-6 (N/7200)^(1/3) (R_g/0.76e-6) for each partner; must be 0 for the other kinds and "
                   "for unequal grains",
                   [](Config& c) -> double& { return c.collision.cluster_radius; }));
  t.push_back(real("collision.speed", "v", "m/s", above(0),
                   "relative speed v, in the centre-of-mass frame: a at +v M_b/(M_a + M_b), b at -v M_a/(M_a + M_b)",
                   [](Config& c) -> double& { return c.collision.speed; }));
  t.push_back(real("collision.impact_parameter", "b", "", between(0, 2, false, true),
                   "b/R: b = (b/R) (R_a + R_b)/2, R the clusters' fixed radii (2: grazing)",
                   [](Config& c) -> double& { return c.collision.impact_parameter; }));
  t.push_back(real("collision.duration", "t_end", "s", above(0), "simulated time (the reference study: 1e-4)",
                   [](Config& c) -> double& { return c.collision.duration; }));
  t.push_back(integer("collision.seed", "seed", "", at_least(0), "master seed: cluster and rotation seeds derive from it",
                      [](Config& c) -> std::uint64_t& { return c.collision.seed; }));
  t.push_back(integer("collision.rotation_seed", "rotation_seed", "", at_least(0),
                      "the rotations' own seed (varies them alone); 0: from collision.seed",
                      [](Config& c) -> std::uint64_t& { return c.collision.rotation_seed; }));
  t.push_back(real("collision.box", "box", "m", above(0),
                   "cubic box side; periodic: must exceed the partners' room to collide, 2 (r_a + r_b) + s "
                   "(bounding radii r, centres s apart); open: enlarged to it when smaller (docs/collision.md, "
                   "\"Room to collide\")",
                   [](Config& c) -> double& { return c.collision.box; }));
  t.push_back(text("collision.boundary", "boundary", one_of({"periodic", "open"}),
                   "periodic (the reference's) or open: a fragment whose centre of mass leaves the box is taken "
                   "out of the run and kept in the census",
                   [](Config& c) -> std::string& { return c.collision.boundary; }));
  t.push_back(text("collision.cluster_a", "", {}, "grain file (dustsim grow --out) to use instead of growing; with cluster_b",
                   [](Config& c) -> std::string& { return c.collision.cluster_a; }));
  t.push_back(text("collision.cluster_b", "", {}, "the second cluster's grain file; give both or neither",
                   [](Config& c) -> std::string& { return c.collision.cluster_b; }));
}

// [output]
void add_output_keys(std::vector<ConfigKey>& t) {
  t.push_back(integer("output.thermo_every", "", "steps", at_least(1), "steps between rows of timeseries.csv",
                      [](Config& c) -> long long& { return c.output.thermo_every; }));
  t.push_back(real_list("output.snapshot_times", "s", at_least(0),
                        "extra snapshots (dump, xyz and PNG); the final state always",
                        [](Config& c) -> std::vector<double>& { return c.output.snapshot_times; }));
  t.push_back(integer("output.image_size", "", "pixels", between(16, 8192, false, false), "PNG width and height",
                      [](Config& c) -> long long& { return c.output.image_size; }));
  t.push_back(boolean("output.pictures", "PNG pictures", [](Config& c) -> bool& { return c.output.pictures; }));
  t.push_back(text("output.picture_frame", "", one_of({"fragments", "all"}),
                   "pictures fitted to the largest fragments (those of at least a tenth the largest's size) or all grains",
                   [](Config& c) -> std::string& { return c.output.picture_frame; }));
  t.push_back(boolean("output.dumps", "LAMMPS dump and extended XYZ files",
                      [](Config& c) -> bool& { return c.output.dumps; }));
  t.push_back(boolean("output.energy_by_mechanism",
                      "energy lost by mechanism (damping, sliding, rolling, twisting; jkr-dt also forming, "
                      "breaking) in timeseries.csv and results.json, at 2.4 times the time per step (the "
                      "reference law) or 1.5 times (jkr-dt)",
                      [](Config& c) -> bool& { return c.engine.energy_by_mechanism; }));
  t.push_back(integer("output.checkpoint_every", "checkpoint_every", "steps", at_least(0),
                      "steps between checkpoints, 0: off",
                      [](Config& c) -> long long& { return c.output.checkpoint_every; }));
  t.push_back(real("output.checkpoint_minutes", "checkpoint_minutes", "minutes", at_least(0),
                   "wall-clock minutes between checkpoints, 0: off",
                   [](Config& c) -> double& { return c.output.checkpoint_minutes; }));
}

// [run]: when a collision ends (docs/collision.md, "Settled outcomes").
void add_run_keys(std::vector<ConfigKey>& t) {
  t.push_back(boolean("run.stop_when_settled",
                      "end a collision as soon as its outcome can no longer change (false: run to t_end and "
                      "record when it settled)",
                      [](Config& c) -> bool& { return c.run.stop_when_settled; }));
  t.push_back(real("run.settle_window", "", "s", at_least(0),
                   "the fragment census and the contact count must hold this long; 0: 1e-5 s, and a run shorter "
                   "than that runs to its end, marked unsettled (a window given must fit in the run)",
                   [](Config& c) -> double& { return c.run.settle_window; }));
  t.push_back(real("run.settle_contact_change", "", "", at_least(0),
                   "largest relative change of the contact count over the window",
                   [](Config& c) -> double& { return c.run.settle_contact_change; }));
  t.push_back(real("run.settle_internal_energy", "", "", at_least(0),
                   "largest internal kinetic energy per grain of any fragment, as a fraction of min(E_roll, E_break)",
                   [](Config& c) -> double& { return c.run.settle_internal_energy; }));
  t.push_back(boolean("run.allow_long_run",
                      "run a collision of more than 1e9 steps or 1e13 grain-steps (refused without it: such costs "
                      "are almost always a typo)",
                      [](Config& c) -> bool& { return c.run.allow_long_run; }));
}

// [report]: `dustsim report` (docs/sweeps.md).
void add_report_keys(std::vector<ConfigKey>& t) {
  t.push_back(real("report.v_frag", "", "m/s", at_least(0),
                   "velocity unit of every v / v_frag; 0: the dimer break-up speed measured for the material "
                   "(0.1717 m/s for silica; the reference's 0.17 m/s is printed beside it)",
                   [](Config& c) -> double& { return c.report.v_frag; }));
}

std::vector<ConfigKey> make_table() {
  std::vector<ConfigKey> t;
  add_material_keys(t);
  add_model_keys(t);
  add_engine_keys(t);
  add_collision_keys(t);
  add_output_keys(t);
  add_run_keys(t);
  add_report_keys(t);
  return t;
}

}  // namespace

std::string key_value_text(const KeyValue& v) {
  return std::visit(
      [](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, double>) return format_value(x);
        else if constexpr (std::is_same_v<T, long long>) return std::to_string(x);
        else if constexpr (std::is_same_v<T, bool>) return x ? "true" : "false";
        else if constexpr (std::is_same_v<T, std::string>) return "\"" + x + "\"";
        else {
          std::string s = "[";
          for (std::size_t k = 0; k < x.size(); ++k) s += (k ? ", " : "") + format_value(x[k]);
          return s + "]";
        }
      },
      v);
}

namespace {

// The value of a TOML node for a key of this kind, or an InputError.
KeyValue convert(const ConfigKey& k, const toml::node& n) {
  switch (k.kind) {
    case KeyKind::real:
      if (n.is_floating_point() || n.is_integer()) return *n.value<double>();
      throw InputError(k.key, describe_node(n), "must be a number");
    case KeyKind::integer:
      return integer_value(k.key, n);
    case KeyKind::boolean:
      if (n.is_boolean()) return *n.value<bool>();
      throw InputError(k.key, describe_node(n), "must be true or false");
    case KeyKind::text:
      if (n.is_string()) return *n.value<std::string>();
      throw InputError(k.key, describe_node(n), "must be a string (in quotes)");
    case KeyKind::real_list: {
      const toml::array* a = n.as_array();
      if (!a) throw InputError(k.key, describe_node(n), "must be an array of numbers, e.g. [1e-6, 2e-6]");
      std::vector<double> values;
      for (const toml::node& item : *a) {
        if (!item.is_number()) throw InputError(k.key, describe_node(item), "array elements must be numbers");
        values.push_back(*item.value<double>());
      }
      return values;
    }
  }
  throw InputError(k.key, describe_node(n), "unreadable");
}

bool within(const KeyLimits& l, double v) {
  if (!std::isfinite(v)) return false;
  const bool low_ok = l.lo_open ? v > l.lo : v >= l.lo;
  const bool high_ok = l.hi_open ? v < l.hi : v <= l.hi;
  return low_ok && high_ok;
}

// Throws if the value lies outside the key's limits.
void check(const ConfigKey& k, const KeyValue& v) {
  if (const double* d = std::get_if<double>(&v)) {
    if (!std::isfinite(*d)) throw InputError(k.key, key_value_text(v), "must be a finite number");
    if (!within(k.limits, *d)) throw InputError(k.key, key_value_text(v), k.allowed());
  } else if (const long long* i = std::get_if<long long>(&v)) {
    if (!within(k.limits, static_cast<double>(*i))) throw InputError(k.key, key_value_text(v), k.allowed());
  } else if (const std::string* s = std::get_if<std::string>(&v)) {
    if (k.limits.choices.empty()) return;
    for (const std::string& c : k.limits.choices)
      if (*s == c) return;
    throw InputError(k.key, key_value_text(v), k.allowed());
  } else if (const auto* list = std::get_if<std::vector<double>>(&v)) {
    for (const double element : *list)
      if (!within(k.limits, element)) throw InputError(k.key, format_value(element), "each element " + k.allowed());
  }
}

std::string unknown(const std::string& key, const std::string& prefix, const std::vector<std::string>& valid) {
  std::string allowed = "unknown key";
  const std::string near = nearest_key(key, valid);
  if (!near.empty()) allowed += "; did you mean " + (prefix.empty() ? near : prefix + "." + near) + "?";
  std::string list;
  for (const auto& v : valid) list += (list.empty() ? "" : ", ") + v;
  return allowed + " (valid keys" + (prefix.empty() ? "" : " in [" + prefix + "]") + ": " + list + ")";
}

toml::node_view<const toml::node> lookup(const toml::table& t, const ConfigKey& k) {
  return t[k.section()][k.name()];
}

}  // namespace

std::string ConfigKey::allowed() const {
  // Integer keys' bounds in full (1073741824, not 1.07374e+09).
  const auto bound = [this](double v) {
    return kind == KeyKind::integer ? fmt::format("{}", static_cast<long long>(v)) : format_value(v);
  };
  switch (kind) {
    case KeyKind::boolean:
      return "must be true or false";
    case KeyKind::text: {
      if (limits.choices.empty()) return "any text";
      return "must be " + quoted_choices(limits.choices);
    }
    default:
      break;
  }
  const bool has_lo = std::isfinite(limits.lo), has_hi = std::isfinite(limits.hi);
  const std::string in_unit = unit.empty() ? "" : " (" + unit + ")";
  if (has_lo && has_hi)
    return fmt::format("must be in {}{}, {}{}", limits.lo_open ? "(" : "[", bound(limits.lo), bound(limits.hi),
                       limits.hi_open ? ")" : "]");
  if (has_lo) return fmt::format("must be {} {}{}", limits.lo_open ? ">" : ">=", bound(limits.lo), in_unit);
  if (has_hi) return fmt::format("must be {} {}{}", limits.hi_open ? "<" : "<=", bound(limits.hi), in_unit);
  return "must be a finite number";
}

bool set_by_preset(std::string_view key) { return key.starts_with("material.") || key == "model.time_step"; }

const std::vector<ConfigKey>& config_keys() {
  static const std::vector<ConfigKey> table = make_table();
  return table;
}

const ConfigKey* find_config_key(std::string_view key) {
  for (const ConfigKey& k : config_keys())
    if (k.key == key) return &k;
  return nullptr;
}

std::string full_key_of(std::string_view key) {
  for (const ConfigKey& k : config_keys())
    if (k.key == key || k.alias == key) return k.key;
  return std::string(key);
}

std::vector<std::string> config_sections() {
  std::vector<std::string> out;
  for (const ConfigKey& k : config_keys())
    if (out.empty() || out.back() != k.section()) out.push_back(k.section());
  return out;
}

void check_key_limits(const Config& c, const std::vector<std::string>& sections) {
  for (const ConfigKey& k : config_keys()) {
    if (!sections.empty() && std::find(sections.begin(), sections.end(), k.section()) == sections.end()) continue;
    check(k, k.get(c));
  }
}

void check_key_limits(const Material& m, const ModelSettings& s) {
  Config c;
  c.material = m;
  c.model = s;
  check_key_limits(c, {"material", "model"});
}

void check_key_limits(const CollisionSpec& spec) {
  Config c;
  c.collision = spec;
  check_key_limits(c, {"collision"});
}

void read_keys(const toml::table& table, Config& c) {
  const std::vector<std::string> sections = config_sections();
  for (const auto& [s, node] : table) {
    const std::string section(s.str());
    if (std::find(sections.begin(), sections.end(), section) == sections.end())
      throw InputError(section, describe_node(node), unknown(section, "", sections));
    const toml::table* keys = node.as_table();
    if (!keys) throw InputError(section, describe_node(node), "must be a table ([" + section + "])");
    std::vector<std::string> valid;
    for (const ConfigKey& k : config_keys())
      if (k.section() == section) valid.push_back(k.name());
    for (const auto& [name, value] : *keys)
      if (!find_config_key(section + "." + std::string(name.str())))
        throw InputError(section + "." + std::string(name.str()), describe_node(value),
                         unknown(std::string(name.str()), section, valid));
  }
  // The preset first: the other material keys override its values.
  const ConfigKey& preset = *find_config_key("material.preset");
  if (const toml::node* n = lookup(table, preset).node()) {
    const KeyValue v = convert(preset, *n);
    check(preset, v);
    preset.set(c, v);
  }
  for (const ConfigKey& k : config_keys()) {
    if (&k == &preset) continue;
    if (const toml::node* n = lookup(table, k).node()) {
      const KeyValue v = convert(k, *n);
      check(k, v);
      k.set(c, v);
    }
  }
}

toml::table keys_to_toml(const Config& c) {
  toml::table out;
  for (const ConfigKey& k : config_keys()) {
    if (!out.contains(k.section())) out.insert(k.section(), toml::table{});
    toml::table& section = *out[k.section()].as_table();
    std::visit(
        [&](const auto& x) {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, std::vector<double>>) {
            toml::array a;
            for (const double d : x) a.push_back(d);
            section.insert(k.name(), std::move(a));
          } else if constexpr (std::is_same_v<T, long long>) {
            section.insert(k.name(), static_cast<std::int64_t>(x));
          } else {
            section.insert(k.name(), x);
          }
        },
        k.get(c));
  }
  return out;
}

nlohmann::json section_json(const Config& c, const std::string& section) {
  nlohmann::json j = nlohmann::json::object();
  for (const ConfigKey& k : config_keys())
    if (k.section() == section) std::visit([&](const auto& x) { j[k.name()] = x; }, k.get(c));
  return j;
}

nlohmann::json keys_to_json(const Config& c) {
  nlohmann::json j = nlohmann::json::object();
  for (const std::string& s : config_sections()) j[s] = section_json(c, s);
  return j;
}

std::string keys_markdown() {
  const Config defaults;
  std::string md =
      "# Configuration keys\n\n"
      "Every key dustsim reads, generated by `dustsim keys --format markdown` from the table in\n"
      "src/io/config_keys.cpp (a test checks that this file matches it). Give keys in a TOML file\n"
      "(`--config F.toml`, laid out by section as in examples/config.toml) or as `--set key=value`,\n"
      "with the full key or its short name. Unknown keys, values of the wrong type and values out of\n"
      "range are errors naming the key, the value and what is allowed. `material.preset` (`--preset`)\n"
      "sets every [material] key and model.time_step; keys given beside it override its values, and\n"
      "a preset given by `--preset` or `--set` replaces those the file gives (docs/model.md, \"Materials\").\n";
  std::string section;
  for (const ConfigKey& k : config_keys()) {
    if (k.section() != section) {
      section = k.section();
      md += "\n## [" + section + "]\n\n| key | short | default | unit | allowed | meaning |\n|---|---|---|---|---|---|\n";
    }
    std::string allowed = k.allowed();
    if (allowed.rfind("must be ", 0) == 0) allowed = allowed.substr(8);
    md += fmt::format("| `{}` | {} | `{}` | {} | {} | {} |\n", k.name(), k.alias.empty() ? "" : "`" + k.alias + "`",
                      key_value_text(k.get(defaults)), k.unit, allowed, k.help);
  }
  return md;
}

std::string keys_example_toml() {
  const Config defaults;
  std::string out =
      "# Every configuration key dustsim reads, with its default (the silica preset).\n"
      "# Generated by `dustsim keys --format toml` (docs/config.md explains each key).\n"
      "# Use with --config examples/config.toml; override any key with --set key=value.\n"
      "# --preset NAME (or --set material.preset=NAME) replaces the [material] values and time_step below.\n";
  std::string section;
  for (const ConfigKey& k : config_keys()) {
    if (k.section() != section) {
      section = k.section();
      out += "\n[" + section + "]\n";
    }
    std::string comment = k.help;
    if (!k.unit.empty()) comment += " [" + k.unit + "]";
    if (!k.alias.empty()) comment += " (--set " + k.alias + ")";
    const std::string line = k.name() + " = " + key_value_text(k.get(defaults));
    out += fmt::format("{:<34} # {}\n", line, comment);
  }
  return out;
}

}  // namespace dustsim
