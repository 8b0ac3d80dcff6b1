#include "experiments/run_identity.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <fstream>
#include <iterator>

#include "io/config_keys.hpp"

namespace dustsim {

namespace {

std::uint64_t fnv1a(const std::string& bytes, std::uint64_t h = 0xcbf29ce484222325ull) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

std::string hex(std::uint64_t v) { return fmt::format("{:016x}", v); }

// A value as text that tells every two doubles apart (the shortest text that
// reads back to the same bits; key_value_text keeps six digits).
std::string exact_text(const KeyValue& v) {
  if (const double* d = std::get_if<double>(&v)) return fmt::format("{}", *d);
  if (const auto* list = std::get_if<std::vector<double>>(&v)) return fmt::format("[{}]", fmt::join(*list, ", "));
  return key_value_text(v);
}

// A key's value as the record keeps it: the value the run uses, so that
// run.settle_window = 0 (the default, 1e-5 s) and an explicit 1e-5 (what
// records written before the default was 0 hold) are the same run.
std::string recorded_text(const ConfigKey& k, const Config& c) {
  if (k.key == "run.settle_window") return exact_text(KeyValue(settle_window(c.run)));
  return exact_text(k.get(c));
}

}  // namespace

bool determines_trajectory(const std::string& key) {
  if (key == "output.energy_by_mechanism") return true;
  return !key.starts_with("output.") && !key.starts_with("report.") && key != "engine.threads" &&
         key != "collision.duration" && key != "run.allow_long_run";
}

std::map<std::string, std::string> trajectory_keys(const Config& c) {
  std::map<std::string, std::string> out;
  for (const ConfigKey& k : config_keys())
    if (determines_trajectory(k.key)) out[k.key] = recorded_text(k, c);
  return out;
}

nlohmann::json trajectory_record(const Config& c, const std::string& initial_grains_digest) {
  const std::map<std::string, std::string> keys = trajectory_keys(c);
  std::string text = fmt::format("version {}\n", kTrajectoryVersion);
  for (const auto& [k, v] : keys) text += k + " = " + v + "\n";
  return {{"version", kTrajectoryVersion},
          {"keys", keys},
          {"digest", hex(fnv1a(text))},
          {"initial_grains", initial_grains_digest}};
}

std::string file_digest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::uint64_t h = 0xcbf29ce484222325ull;
  std::string chunk(1 << 20, '\0');
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    h = fnv1a(chunk.substr(0, static_cast<std::size_t>(in.gcount())), h);
  }
  return hex(h);
}

std::vector<std::string> trajectory_differences(const nlohmann::json& record, const Config& config,
                                                const std::string& config_source, const std::string& record_source) {
  const nlohmann::json recorded = record.value("keys", nlohmann::json::object());
  const Config defaults;
  std::vector<std::string> out;
  for (const auto& [key, value] : trajectory_keys(config)) {
    std::string theirs;
    if (recorded.contains(key) && recorded[key].is_string()) {
      theirs = recorded[key].get<std::string>();
    } else {
      const ConfigKey* k = find_config_key(key);
      theirs = recorded_text(*k, defaults);
      if (theirs == value) continue;
      theirs = "not recorded, the default " + theirs;
    }
    if (theirs != value) out.push_back(fmt::format("{} = {} ({}), {} ({})", key, value, config_source, theirs, record_source));
  }
  return out;
}

std::vector<std::string> trajectory_differences(const Config& a, const Config& b, const std::string& a_source,
                                                const std::string& b_source) {
  return trajectory_differences(trajectory_record(b, ""), a, a_source, b_source);
}

}  // namespace dustsim
