#include "experiments/run_folder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "core/error.hpp"

namespace dustsim {

namespace fs = std::filesystem;

bool is_run_file(const std::string& name) {
  static constexpr std::array<std::string_view, 14> kNames = {
      "results.json", "config.toml",    "checkpoint.bin", "timeseries.csv", "settle.csv",
      "initial.grains", "final.grains", "escaped.grains", "initial.png",    "final.png",
      "final-filling.png", "filling.png", "error.txt",    "trajectory.dump"};
  const std::string_view n(name);
  if (std::find(kNames.begin(), kNames.end(), n) != kNames.end()) return true;
  // snapshot-<step>.dump / .xyz / .png
  if (n.starts_with("snapshot-") && (n.ends_with(".dump") || n.ends_with(".xyz") || n.ends_with(".png"))) return true;
  // An atomic write's temporary, <file>.tmp.<pid> (io/atomic_file.cpp), of one of the above.
  const auto tmp = n.find(".tmp.");
  return tmp != std::string_view::npos && tmp > 0 && is_run_file(std::string(n.substr(0, tmp)));
}

std::vector<std::string> run_files_in(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (!e.is_directory(ec) && is_run_file(name)) out.push_back(name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

void prepare_new_run_folder(const std::string& dir, bool overwrite, const std::string& key) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError(key, dir, "is a file, not a folder: choose a folder for the run's files");
  const std::vector<std::string> found = run_files_in(dir);
  if (!found.empty() && !overwrite) {
    std::string names;
    for (std::size_t k = 0; k < std::min<std::size_t>(found.size(), 4); ++k) names += (k ? ", " : "") + found[k];
    if (found.size() > 4) names += fmt::format(" and {} more", found.size() - 4);
    throw InputError(key, dir,
                     fmt::format("holds another run's files ({}): continue that run with --resume, remove its "
                                 "files first with --overwrite, or choose another folder",
                                 names));
  }
  for (const std::string& name : found) fs::remove(fs::path(dir) / name);
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(fmt::format("cannot create the run folder {}: {}", dir, ec.message()));
}

}  // namespace dustsim
