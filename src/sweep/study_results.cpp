#include "sweep/study_results.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

#include "core/error.hpp"
#include "io/config_keys.hpp"

namespace dustsim {

namespace fs = std::filesystem;

namespace {

// Keys of a study's grid that a point varies within one variant: speed,
// impact parameter, size and the seeds (full keys or their --set names).
bool is_grid_key(const std::string& key) {
  static const std::set<std::string> grid = {"collision.speed", "collision.impact_parameter", "collision.grains",
                                             "collision.seed", "collision.rotation_seed"};
  return grid.count(full_key_of(key)) > 0;
}

std::string value_text(const nlohmann::json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

// "contact-jkr-dt" from model.contact = "jkr-dt": the key's name and the
// value, each character outside [A-Za-z0-9.] as '-'.
std::string slug_part(const std::string& key, const nlohmann::json& value) {
  std::string s = key.substr(key.rfind('.') + 1) + "-" + value_text(value);
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.') c = '-';
  return s;
}

}  // namespace

std::string run_results_problem(const std::string& path, nlohmann::json* out) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return "absent";
  if (fs::is_directory(path, ec)) return "is a folder, not a file";
  std::ifstream in(path);
  if (!in) return "cannot be read";
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) return "is empty";
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) return "is not valid JSON";
  if (!j.is_object()) return "is not a JSON object";
  const auto lacks = [](const nlohmann::json& o, const char* key, auto is) {
    return !o.is_object() || !o.contains(key) || !is(o[key]);
  };
  const auto is_count = [](const nlohmann::json& v) { return v.is_number_unsigned(); };
  const auto is_number = [](const nlohmann::json& v) { return v.is_number(); };
  const auto is_array = [](const nlohmann::json& v) { return v.is_array(); };
  const auto is_text = [](const nlohmann::json& v) { return v.is_string(); };
  // What load_study_results and the report read (the outcome table checks its own keys, naming the file).
  for (const char* key : {"n1", "n2"})
    if (lacks(j, key, is_count)) return fmt::format("\"{}\" is not a count of grains", key);
  for (const char* key : {"n_s", "x", "filling_factor"})
    if (lacks(j, key, is_number)) return fmt::format("\"{}\" is not a number", key);
  if (lacks(j, "outcome", is_text)) return "\"outcome\" is not text";
  if (lacks(j, "fragment_sizes", is_array)) return "\"fragment_sizes\" is not an array";
  if (lacks(j, "clusters", is_array) || j["clusters"].size() != 2) return "\"clusters\" is not the two clusters";
  if (!j.contains("config") || lacks(j["config"], "collision", [](const nlohmann::json& v) { return v.is_object(); }))
    return "has no \"config\" with its [collision] settings";
  const nlohmann::json& c = j["config"]["collision"];
  for (const char* key : {"grains", "seed"})
    if (lacks(c, key, is_count)) return fmt::format("config.collision.{} is not a count", key);
  for (const char* key : {"speed", "impact_parameter"})
    if (lacks(c, key, is_number)) return fmt::format("config.collision.{} is not a number", key);
  if (out) *out = std::move(j);
  return "";
}

void check_damaged(const StudyResults& study, const std::string& study_dir, bool skip) {
  if (study.damaged.empty() || skip) return;
  std::string list;
  for (const DamagedRun& d : study.damaged) list += (list.empty() ? "" : "; ") + d.path + " " + d.why;
  throw InputError("study folder", study_dir,
                   fmt::format("{} of {} jobs have damaged results ({}): run `dustsim sweep` on the folder again to "
                               "redo them, or pass --skip-damaged to leave them out",
                               study.damaged.size(), study.jobs, list));
}

StudyResults load_study_results(const std::string& study_dir) {
  std::ifstream in(fs::path(study_dir) / "manifest.json");
  if (!in) throw InputError("study folder", study_dir, "has no manifest.json (run `dustsim sweep` into it first)");
  StudyResults s;
  s.manifest = nlohmann::json::parse(in, nullptr, false);
  if (s.manifest.is_discarded() || !s.manifest.contains("jobs"))
    throw InputError("study folder", study_dir, "manifest.json is not a dustsim study manifest");
  s.jobs = s.manifest["jobs"].size();
  toml::table shared;
  try {
    // The shared settings alone: each job's overrides complete them.
    shared = toml::parse(s.manifest.value("config_toml", std::string()));
  } catch (const toml::parse_error& e) {
    throw InputError("study folder", study_dir, std::string("manifest.json config_toml: ") + std::string(e.description()));
  }
  s.base = read_config_keys(shared);
  for (const auto& job : s.manifest["jobs"]) {
    // The variant: the point's keys besides the grid's, and their overrides.
    std::string label, slug;
    std::vector<std::string> overrides;
    if (job.contains("point") && job["point"].is_object())
      for (const auto& [key, value] : job["point"].items()) {
        if (is_grid_key(key)) continue;
        label += (label.empty() ? "" : ", ") + key + "=" + value_text(value);
        slug += (slug.empty() ? "" : "_") + slug_part(key, value);
      }
    if (job.contains("overrides"))
      for (const auto& o : job["overrides"]) {
        const std::string text = o.get<std::string>();
        if (!is_grid_key(text.substr(0, text.find('=')))) overrides.push_back(text);
      }
    auto variant = std::find_if(s.variants.begin(), s.variants.end(), [&](const StudyVariant& v) { return v.label == label; });
    if (variant == s.variants.end()) {
      toml::table t = shared;
      merge_layer(t, parse_overrides(overrides));
      if (slug.empty()) slug = "all";
      // Two labels can make one slug (1e-10 and 1e+10): the later ones get a number.
      const std::string stem = slug;
      for (int k = 2; std::any_of(s.variants.begin(), s.variants.end(), [&](const StudyVariant& v) { return v.slug == slug; }); ++k)
        slug = stem + "-" + std::to_string(k);
      s.variants.push_back({label, slug, read_config_keys(t), 0});
      variant = s.variants.end() - 1;
    }
    ++variant->jobs;

    const std::string id = job["id"].get<std::string>();
    nlohmann::json j;
    const std::string problem = run_results_problem((fs::path(study_dir) / "jobs" / id / "results.json").string(), &j);
    if (problem == "absent") continue;
    if (!problem.empty()) {
      s.damaged.push_back({id, "jobs/" + id + "/results.json", problem});
      continue;
    }
    const auto& c = j["config"]["collision"];
    s.runs.push_back({job["id"].get<std::string>(), label, c["grains"].get<std::size_t>(), c["speed"].get<double>(),
                      c["impact_parameter"].get<double>(), c["seed"].get<std::uint64_t>(),
                      c.value("rotation_seed", std::uint64_t{0}), std::move(j)});
  }
  if (s.variants.empty()) s.variants.push_back({"", "all", s.base, 0});
  return s;
}

}  // namespace dustsim
