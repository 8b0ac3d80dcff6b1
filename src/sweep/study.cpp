#include "sweep/study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "core/validate.hpp"
#include "io/config.hpp"
#include "io/strict_table.hpp"

namespace dustsim {

namespace {

struct Axis {
  std::string key;                  // as written in [vary]
  std::vector<std::string> values;  // TOML text of each value
  std::vector<nlohmann::json> json; // the same values for the manifest and reports
};

nlohmann::json json_value(const toml::node& n) {
  if (n.is_integer()) return *n.value<long long>();
  if (n.is_floating_point()) return *n.value<double>();
  if (n.is_boolean()) return *n.value<bool>();
  if (n.is_string()) return *n.value<std::string>();
  return nullptr;
}

std::string toml_text(const toml::node& n) {
  std::ostringstream s;
  if (n.is_string()) {
    s << toml::value<std::string>(*n.value<std::string>());
  } else {
    n.visit([&](auto&& v) { s << v; });
  }
  return s.str();
}

// The short label of a value in a job id: numbers as %g, other text sanitised.
std::string label(const std::string& key, const std::string& text) {
  std::string name = key.substr(key.rfind('.') + 1);
  std::string value = text;
  if (value.size() >= 2 && (value.front() == '"' || value.front() == '\'') && value.back() == value.front())
    value = value.substr(1, value.size() - 2);  // a string's quotes
  if (const std::optional<double> d = parse_number(text)) value = fmt::format("{:g}", *d);
  std::string out = name + value;
  for (char& c : out)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+')) c = '-';
  return out;
}

// [[points]]: one table of key = value per point (config keys or short names),
// with `seeds` for a count of its own. A scalar is the point's value of that
// key; an array is an axis of the point's own, crossed with the study's
// [vary]; either replaces a [vary] axis of the same key for this point.
struct Point {
  std::vector<Axis> values;  // one value each
  std::vector<Axis> axes;    // the point's own axes
  long long seeds = 0;       // 0: the study's count
};

// One value of a [vary] array or a point: a scalar, or InputError naming `where`.
void check_scalar(const toml::node& v, const std::string& where) {
  if (v.is_table() || v.is_array()) throw InputError(where, toml_text(v), "values must be scalars");
}

Axis read_axis(const std::string& key, const toml::node& node, const std::string& where) {
  const toml::array* a = node.as_array();
  if (!a || a->empty())
    throw InputError(where, toml_text(node), "must be a non-empty array of values, e.g. [1, 2, 5]");
  Axis axis{key, {}, {}};
  for (const toml::node& v : *a) {
    check_scalar(v, where);
    axis.values.push_back(toml_text(v));
    axis.json.push_back(json_value(v));
  }
  return axis;
}

std::vector<Axis> read_vary(const toml::table* vary, const std::string& where) {
  std::vector<Axis> axes;
  if (!vary) return axes;
  for (const auto& [k, node] : *vary) {
    const std::string key(k.str());
    axes.push_back(read_axis(key, node, where + "." + key));
  }
  return axes;
}

std::vector<Point> read_points(const toml::node_view<const toml::node>& node, const std::string& where) {
  std::vector<Point> out;
  if (!node) return out;
  const toml::array* list = node.as_array();
  if (!list || !list->is_array_of_tables())
    throw InputError(where, describe_node(*node.node()), "must be an array of tables, [[" + where + "]]");
  for (std::size_t k = 0; k < list->size(); ++k) {
    const toml::table& t = *list->get(k)->as_table();
    const std::string here = fmt::format("{}[{}]", where, k);
    Point point;
    for (const auto& [key, value] : t) {
      const std::string name(key.str());
      if (name == "seeds") {
        const auto n = value.value<long long>();
        if (!value.is_integer() || !n || *n < 1) throw InputError(here + ".seeds", describe_node(value), "must be >= 1");
        point.seeds = *n;
        continue;
      }
      if (value.is_array()) {
        point.axes.push_back(read_axis(name, value, here + "." + name));
        continue;
      }
      check_scalar(value, here + "." + name);
      point.values.push_back({name, {toml_text(value)}, {json_value(value)}});
    }
    out.push_back(std::move(point));
  }
  return out;
}

// [study.seeds_for.KEY]: VALUE = seeds, another seed count where axis KEY takes VALUE.
struct SeedsFor {
  std::string key;                                         // the [vary] key
  std::vector<std::pair<std::string, long long>> seeds;    // value text, seed count
};

// Two values' texts are the same value: equal as numbers if both are, else as text.
bool same_value(const std::string& a, const std::string& b) {
  const std::optional<double> x = parse_number(a), y = parse_number(b);
  if (x && y) return *x == *y;
  return a == b;
}

std::vector<SeedsFor> read_seeds_for(const toml::table* table, const std::vector<Axis>& axes) {
  std::vector<SeedsFor> out;
  if (!table) return out;
  for (const auto& [k, node] : *table) {
    const std::string key(k.str()), where = "study.seeds_for." + key;
    const bool varied = std::any_of(axes.begin(), axes.end(), [&](const Axis& a) { return a.key == key; });
    if (!varied) throw InputError(where, toml_text(node), "names no key of [vary]");
    const toml::table* values = node.as_table();
    if (!values) throw InputError(where, toml_text(node), "must be a table of value = seeds, e.g. 250000 = 5");
    SeedsFor rule{key, {}};
    for (const auto& [v, count] : *values) {
      const auto n = count.value<long long>();
      if (!count.is_integer() || !n || *n < 1)
        throw InputError(where + "." + std::string(v.str()), toml_text(count), "must be a whole number of seeds >= 1");
      rule.seeds.emplace_back(std::string(v.str()), *n);
    }
    out.push_back(std::move(rule));
  }
  return out;
}

void merge_axes(std::vector<Axis>& axes, const std::vector<Axis>& replacements) {
  for (const Axis& r : replacements) {
    bool found = false;
    for (Axis& a : axes)
      if (a.key == r.key) {
        a.values = r.values;
        a.json = r.json;
        found = true;
      }
    if (!found) axes.push_back(r);
  }
}

// The axes of one point: the study's, less those the point sets (a value or
// an axis of its own), after the point's own axes.
std::vector<Axis> axes_of(const Point& point, const std::vector<Axis>& study_axes) {
  const auto set_by_point = [&](const std::string& key) {
    const auto named = [&](const Axis& a) { return a.key == key; };
    return std::any_of(point.values.begin(), point.values.end(), named) ||
           std::any_of(point.axes.begin(), point.axes.end(), named);
  };
  std::vector<Axis> axes = point.axes;
  for (const Axis& a : study_axes)
    if (!set_by_point(a.key)) axes.push_back(a);
  return axes;
}

// The listed points (one empty point if none), each with the cartesian
// product of its axes (last axis fastest), seeds innermost: seeds, or
// seeds_for's count, or the point's own.
std::vector<StudyJob> expand_jobs(std::vector<Point> points, const std::vector<Axis>& study_axes, long long seeds,
                                  const std::vector<SeedsFor>& seeds_for, bool rotations_only) {
  std::vector<StudyJob> jobs;
  if (points.empty()) points.emplace_back();
  std::set<std::string> ids;
  for (const Point& listed : points) {
    const std::vector<Axis> axes = axes_of(listed, study_axes);
    std::size_t combinations = 1;
    for (const Axis& a : axes) combinations *= a.values.size();
    for (std::size_t p = 0; p < combinations; ++p) {
      std::vector<std::size_t> index(axes.size());
      for (std::size_t a = axes.size(), rest = p; a-- > 0;) {
        index[a] = rest % axes[a].values.size();
        rest /= axes[a].values.size();
      }
      long long seeds_here = seeds;
      for (const SeedsFor& rule : seeds_for)
        for (std::size_t a = 0; a < axes.size(); ++a)
          if (axes[a].key == rule.key)
            for (const auto& [value, count] : rule.seeds)
              if (same_value(value, axes[a].values[index[a]])) seeds_here = count;
      if (listed.seeds > 0) seeds_here = listed.seeds;
      for (long long seed = 1; seed <= seeds_here; ++seed) {
        StudyJob job;
        const auto add = [&](const Axis& axis, std::size_t k) {
          job.overrides.push_back(axis.key + "=" + axis.values[k]);
          job.point[axis.key] = axis.json[k];
          job.id += label(axis.key, axis.values[k]) + "_";
        };
        for (const Axis& value : listed.values) add(value, 0);
        for (std::size_t a = 0; a < axes.size(); ++a) add(axes[a], index[a]);
        if (rotations_only) {
          job.overrides.push_back(fmt::format("collision.rotation_seed={}", seed));
          job.point["rotation_seed"] = seed;
          job.id += fmt::format("r{}", seed);
        } else {
          job.overrides.push_back(fmt::format("seed={}", seed));
          job.point["seed"] = seed;
          job.id += fmt::format("s{}", seed);
        }
        if (!ids.insert(job.id).second) job.id += fmt::format("-{}", jobs.size());
        jobs.push_back(std::move(job));
      }
    }
  }

  return jobs;
}

}  // namespace

nlohmann::json Study::manifest() const {
  nlohmann::json jobs_json = nlohmann::json::array();
  for (const StudyJob& j : jobs) jobs_json.push_back({{"id", j.id}, {"overrides", j.overrides}, {"point", j.point}});
  std::ostringstream as_json, as_toml;
  as_json << toml::json_formatter{config};
  as_toml << config;
  return {{"name", name},
          {"description", description},
          {"seeds_vary", seeds_vary},
          {"quick", quick},
          {"config", nlohmann::json::parse(as_json.str())},
          {"config_toml", as_toml.str()},
          {"jobs", jobs_json}};
}

Config Study::job_config(const StudyJob& job) const {
  toml::table t = config;
  merge_layer(t, parse_overrides(job.overrides));
  return read_config(t);
}

Study load_study(const std::string& path, bool quick) {
  const toml::table file = read_toml_file(path);
  Study s;
  s.quick = quick;
  StrictTable root(&file, "");
  StrictTable head = root.sub("study");
  s.name = "study";
  head.read("name", s.name);
  head.read("description", s.description);
  long long seeds = 1;
  head.read("seeds", seeds);
  if (seeds < 1) throw InputError("study.seeds", std::to_string(seeds), "must be >= 1");
  std::string seeds_vary = "both";
  head.read("seeds_vary", seeds_vary);
  if (seeds_vary != "both" && seeds_vary != "rotation")
    throw InputError("study.seeds_vary", "\"" + seeds_vary + "\"",
                     "must be \"both\" (new clusters and rotations per seed) or \"rotation\" (rotations alone)");
  const bool rotations_only = seeds_vary == "rotation";
  s.seeds_vary = seeds_vary;
  head.sub("seeds_for");
  head.finish();
  root.sub("vary");
  root.sub("config");
  root.sub("quick");
  root.lookup_any("points");
  root.finish();

  std::vector<Axis> axes = read_vary(file["vary"].as_table(), "vary");
  std::vector<SeedsFor> seeds_for = read_seeds_for(file["study"]["seeds_for"].as_table(), axes);
  std::vector<Point> points = read_points(file["points"], "points");
  if (const toml::table* c = file["config"].as_table()) s.config = *c;
  if (quick) {
    const toml::table* q = file["quick"].as_table();
    if (!q) throw InputError("--quick", path, "the study file has no [quick] section");
    StrictTable qt(q, "quick");
    qt.sub("vary");
    qt.sub("config");
    qt.lookup_any("points");
    qt.read("seeds", seeds);
    if (seeds < 1) throw InputError("quick.seeds", std::to_string(seeds), "must be >= 1");
    qt.finish();
    seeds_for.clear();  // quick.seeds applies to every point
    merge_axes(axes, read_vary((*q)["vary"].as_table(), "quick.vary"));
    if ((*q)["points"]) points = read_points((*q)["points"], "quick.points");
    if (const toml::table* c = (*q)["config"].as_table()) merge_layer(s.config, *c);
  }

  s.jobs = expand_jobs(std::move(points), axes, seeds, seeds_for, rotations_only);

  // Every job's configuration must be valid before any work starts.
  for (const StudyJob& job : s.jobs) {
    try {
      s.job_config(job);
    } catch (const InputError& e) {
      throw InputError(e.key(), e.value(), e.allowed() + " (in study job " + job.id + " of " + path + ")");
    }
  }
  return s;
}

}  // namespace dustsim
