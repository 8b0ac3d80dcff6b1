#include "io/grain_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include <zlib.h>

#include "core/error.hpp"
#include "io/atomic_file.hpp"

namespace dustsim {

namespace {

constexpr const char* kMagic = "# dustsim-grains ";
constexpr const char* kColumns = "# columns: id origin radius x y z vx vy vz wx wy wz";
constexpr int kColumnCount = 12;

[[noreturn]] void fail(const std::string& path, std::size_t line, const std::string& what) {
  throw InputError("grain file " + path, fmt::format("line {}", line), what);
}

}  // namespace

void write_grain_file(const std::string& path, nlohmann::json metadata, const Particles& p) {
  metadata["n"] = p.size();
  metadata["version"] = kGrainFileVersion;
  if (!metadata.contains("density")) throw std::logic_error("grain file metadata needs a density");
  // Rows in id order, whatever order the engine keeps the grains in (it sorts
  // them spatially): the same grain is on the same line of every file of a run.
  std::vector<std::uint32_t> rows(p.size());
  std::iota(rows.begin(), rows.end(), 0u);
  std::sort(rows.begin(), rows.end(), [&](std::uint32_t a, std::uint32_t b) { return p.id[a] < p.id[b]; });
  write_file_atomically(path, [&](std::ostream& out) {
    out << kMagic << kGrainFileVersion << "\n# " << metadata.dump() << "\n" << kColumns << "\n";
    std::string row;
    for (const std::uint32_t i : rows) {
      row.clear();
      fmt::format_to(std::back_inserter(row), "{} {} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n",
                     p.id[i], static_cast<int>(p.origin[i]), p.radius[i], p.position[i].x, p.position[i].y,
                     p.position[i].z, p.velocity[i].x, p.velocity[i].y, p.velocity[i].z, p.spin[i].x, p.spin[i].y,
                     p.spin[i].z);
      out << row;
    }
  });
}

Box state_box(const GrainFile& file, const std::string& path) {
  const auto& box = file.metadata.contains("box") ? file.metadata["box"] : nlohmann::json();
  if (!box.is_number() || !(box.get<double>() > 0))
    throw InputError("grain file " + path, "box", "a state file needs a positive \"box\" in its metadata");
  const auto& periodic = file.metadata.contains("periodic") ? file.metadata["periodic"] : nlohmann::json(true);
  if (!periodic.is_boolean())
    throw InputError("grain file " + path, "periodic", "must be true or false in the metadata");
  return Box{box.get<double>(), periodic.get<bool>()};
}

namespace {

bool gzipped(const std::string& path) { return path.size() > 3 && path.compare(path.size() - 3, 3, ".gz") == 0; }

// The whole of a gzip file, decompressed.
std::string gunzip(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (f == nullptr) throw InputError("grain file", path, "cannot be opened");
  std::string text;
  char buffer[1 << 16];
  int n = 0;
  while ((n = gzread(f, buffer, sizeof buffer)) > 0) text.append(buffer, static_cast<std::size_t>(n));
  int code = Z_OK;
  const std::string why = n < 0 ? gzerror(f, &code) : "";
  gzclose(f);
  if (n < 0) throw InputError("grain file", path, "is not a readable gzip file (" + why + ")");
  return text;
}

}  // namespace

GrainFile read_grain_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError("grain file " + path, "a folder", "a grain file is expected here, not a folder");
  if (gzipped(path)) {
    std::istringstream in(gunzip(path));
    return read_grain_stream(in, path);
  }
  std::ifstream in(path);
  if (!in) throw InputError("grain file", path, "cannot be opened");
  return read_grain_stream(in, path);
}

GrainFile read_grain_stream(std::istream& in, const std::string& path) {
  std::string line;
  if (!std::getline(in, line) || line.rfind(kMagic, 0) != 0)
    fail(path, 1, "not a dustsim grain file (expected '# dustsim-grains 1')");
  const std::string version = line.substr(std::string(kMagic).size());
  if (version != std::to_string(kGrainFileVersion))
    fail(path, 1, "version " + version + " is not supported (this dustsim reads version 1)");

  GrainFile file;
  if (!std::getline(in, line) || line.rfind("# ", 0) != 0) fail(path, 2, "missing the metadata line");
  try {
    file.metadata = nlohmann::json::parse(line.substr(2));
  } catch (const nlohmann::json::exception& e) {
    fail(path, 2, std::string("metadata is not valid JSON: ") + e.what());
  }
  if (!file.metadata.is_object()) fail(path, 2, "metadata must be a JSON object");
  for (const char* key : {"n", "density", "kind"})
    if (!file.metadata.contains(key)) fail(path, 2, std::string("metadata lacks \"") + key + "\"");
  if (!file.metadata["n"].is_number_unsigned()) fail(path, 2, "\"n\" must be a non-negative integer");
  if (!file.metadata["density"].is_number() || !(file.metadata["density"].get<double>() > 0))
    fail(path, 2, "\"density\" must be a positive number");
  const auto n = file.metadata["n"].get<std::size_t>();
  const double density = file.metadata["density"].get<double>();
  if (!std::getline(in, line) || line != kColumns) fail(path, 3, std::string("expected '") + kColumns + "'");
  if (n > (std::size_t{1} << 31)) fail(path, 2, "\"n\" is implausibly large");

  // Memory follows the rows actually present, never the header's claim (a
  // corrupt "n" must not allocate gigabytes).
  file.particles.reserve(std::min<std::size_t>(n, 1u << 16));
  std::vector<std::pair<std::uint32_t, std::size_t>> ids;  // (id, line) to find duplicates at the end
  std::size_t line_no = 3;
  double v[kColumnCount];
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    if (file.particles.size() == n) fail(path, line_no, fmt::format("more rows than n = {}", n));
    const char* s = line.c_str();
    for (int c = 0; c < kColumnCount; ++c) {
      char* end = nullptr;
      v[c] = std::strtod(s, &end);
      if (end == s) fail(path, line_no, fmt::format("expected {} numbers, found {}", kColumnCount, c));
      if (!std::isfinite(v[c])) fail(path, line_no, fmt::format("column {} is not finite", c + 1));
      s = end;
    }
    while (*s == ' ' || *s == '\t' || *s == '\r') ++s;
    if (*s != '\0') fail(path, line_no, "unexpected text after the 12 columns");
    // Ids are the grains' stable names, not indices: a state after an open
    // boundary took fragments out keeps the ids of the grains left.
    if (v[0] < 0 || v[0] >= 4294967295.0 || v[0] != std::floor(v[0]))
      fail(path, line_no, fmt::format("id {} must be a whole number in [0, 4294967295)", v[0]));
    const auto id = static_cast<std::uint32_t>(v[0]);
    ids.emplace_back(id, line_no);
    if (v[1] < 0 || v[1] > 255 || v[1] != std::floor(v[1]))
      fail(path, line_no, "origin must be an integer in [0, 255]");
    if (!(v[2] > 0)) fail(path, line_no, "radius must be positive");
    const std::size_t i = file.particles.add({v[3], v[4], v[5]}, {v[6], v[7], v[8]}, v[2], density,
                                             static_cast<std::uint8_t>(v[1]), {v[9], v[10], v[11]});
    file.particles.id[i] = static_cast<std::uint32_t>(id);
  }
  if (file.particles.size() != n)
    fail(path, line_no, fmt::format("the file ends after {} of n = {} grains (truncated?)", file.particles.size(), n));
  std::sort(ids.begin(), ids.end());
  for (std::size_t k = 1; k < ids.size(); ++k)
    if (ids[k].first == ids[k - 1].first) fail(path, ids[k].second, fmt::format("duplicate id {}", ids[k].first));
  return file;
}

}  // namespace dustsim
