#include "io/lammps_dump.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <vector>

#include "core/error.hpp"
#include "core/validate.hpp"

namespace dustsim {

namespace {

[[noreturn]] void fail(const std::string& path, std::size_t line, const std::string& what) {
  throw InputError("dump file " + path, fmt::format("line {}", line), what);
}

std::ifstream open(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("dump file", path, "cannot be opened");
  return in;
}

// Reads the next line into `line` (counting in `no`), or fails with `what`.
void next(std::istream& in, std::string& line, std::size_t& no, const std::string& path, const char* what) {
  if (!std::getline(in, line)) fail(path, no + 1, std::string("the file ends before ") + what);
  ++no;
}

double number(const std::string& text, const std::string& path, std::size_t no, const char* what) {
  const std::optional<double> v = parse_number(text);
  if (!v || !std::isfinite(*v)) fail(path, no, fmt::format("{} '{}' is not a finite number", what, text));
  return *v;
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream s(line);
  std::vector<std::string> out;
  for (std::string w; s >> w;) out.push_back(w);
  return out;
}

}  // namespace

bool is_lammps_dump_path(const std::string& path) {
  const auto ends = [&](const std::string& e) {
    return path.size() > e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
  };
  return ends(".dump") || ends(".lammpstrj");
}

namespace {

std::size_t frames_in(std::istream& in) {
  std::size_t count = 0;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("ITEM: TIMESTEP", 0) == 0) ++count;
  return count;
}

}  // namespace

DumpFrames count_dump_frames(const std::string& path) {
  std::ifstream in = open(path);
  return {frames_in(in)};
}

GrainFile read_lammps_dump(const std::string& path, long frame, double density) {
  std::ifstream file = open(path);
  std::ostringstream text;
  text << file.rdbuf();
  return parse_lammps_dump(text.str(), path, frame, density);
}

GrainFile parse_lammps_dump(const std::string& text, const std::string& path, long frame, double density) {
  std::size_t frames = 0;
  {
    std::istringstream scan(text);
    frames = frames_in(scan);
  }
  if (frames == 0) fail(path, 1, "no 'ITEM: TIMESTEP' line: not a LAMMPS text dump");
  const long wanted = frame < 0 ? static_cast<long>(frames) + frame : frame;
  if (wanted < 0 || wanted >= static_cast<long>(frames))
    throw InputError("--frame", std::to_string(frame),
                     fmt::format("must be in [0, {}) or [-{}, -1]: {} holds {} frames", frames, frames, path, frames));
  std::istringstream in(text);
  std::string line;
  std::size_t no = 0;
  for (long seen = -1; seen < wanted;) {  // to the wanted frame's TIMESTEP line
    next(in, line, no, path, "the frame");
    if (line.rfind("ITEM: TIMESTEP", 0) == 0) ++seen;
  }
  next(in, line, no, path, "the time step");
  const double step = number(line, path, no, "the time step");
  if (step < 0 || step != std::floor(step) || step > 1e18) fail(path, no, "the time step must be a whole number >= 0");
  next(in, line, no, path, "ITEM: NUMBER OF ATOMS");
  if (line.rfind("ITEM: NUMBER OF ATOMS", 0) != 0) fail(path, no, "expected 'ITEM: NUMBER OF ATOMS'");
  next(in, line, no, path, "the number of atoms");
  const double n_read = number(line, path, no, "the number of atoms");
  if (n_read < 0 || n_read != std::floor(n_read) || n_read > std::pow(2.0, 31))
    fail(path, no, "the number of atoms must be a whole number below 2^31");
  const auto n = static_cast<std::size_t>(n_read);
  next(in, line, no, path, "ITEM: BOX BOUNDS");
  if (line.rfind("ITEM: BOX BOUNDS", 0) != 0) fail(path, no, "expected 'ITEM: BOX BOUNDS'");
  const std::vector<std::string> flags = words(line.substr(16));
  const bool periodic = flags.size() == 3 && flags[0] == "pp" && flags[1] == "pp" && flags[2] == "pp";
  std::array<double, 3> lo{}, side{};
  for (int k = 0; k < 3; ++k) {
    next(in, line, no, path, "the box bounds");
    const std::vector<std::string> b = words(line);
    if (b.size() != 2) fail(path, no, "a box bound line holds 'lo hi' (tilted boxes are not read)");
    lo[k] = number(b[0], path, no, "a box bound");
    side[k] = number(b[1], path, no, "a box bound") - lo[k];
    if (!(side[k] > 0)) fail(path, no, "the box's hi bound must exceed its lo bound");
  }
  if (std::abs(side[1] - side[0]) > 1e-9 * side[0] || std::abs(side[2] - side[0]) > 1e-9 * side[0])
    fail(path, no, fmt::format("the box is {} x {} x {} m: dustsim's boxes are cubic", side[0], side[1], side[2]));
  next(in, line, no, path, "ITEM: ATOMS");
  if (line.rfind("ITEM: ATOMS", 0) != 0) fail(path, no, "expected 'ITEM: ATOMS' and the column names");
  std::map<std::string, std::size_t> column;
  const std::vector<std::string> names = words(line.substr(11));
  for (std::size_t c = 0; c < names.size(); ++c) column[names[c]] = c;
  const auto find = [&](const std::string& a) -> std::optional<std::size_t> {
    const auto it = column.find(a);
    return it == column.end() ? std::nullopt : std::optional<std::size_t>(it->second);
  };
  const bool unwrapped = find("xu") && find("yu") && find("zu");
  const char* xyz[3][2] = {{"xu", "x"}, {"yu", "y"}, {"zu", "z"}};
  std::array<std::size_t, 3> pos{};
  for (int k = 0; k < 3; ++k) {
    const auto c = find(xyz[k][unwrapped ? 0 : 1]);
    if (!c) fail(path, no, "the columns lack positions (xu yu zu, or x y z)");
    pos[k] = *c;
  }
  // The original cluster: dustsim's column, or LAMMPS's per-atom integer property i_cluster.
  const auto id = find("id"), radius = find("radius"), mass = find("mass"),
             cluster = find("cluster") ? find("cluster") : find("i_cluster"), type = find("type");
  if (!id) fail(path, no, "the columns lack 'id'");
  if (!radius) fail(path, no, "the columns lack 'radius'");
  const std::array<std::optional<std::size_t>, 3> vel{find("vx"), find("vy"), find("vz")},
      spin{find("omegax"), find("omegay"), find("omegaz")};

  GrainFile out;
  out.particles.reserve(std::min<std::size_t>(n, 1u << 16));
  std::vector<double> v(names.size());
  for (std::size_t i = 0; i < n; ++i) {
    next(in, line, no, path, fmt::format("atom {} of {}", i + 1, n).c_str());
    const std::vector<std::string> cells = words(line);
    if (cells.size() != names.size())
      fail(path, no, fmt::format("{} values for {} columns", cells.size(), names.size()));
    for (std::size_t c = 0; c < cells.size(); ++c) v[c] = number(cells[c], path, no, names[c].c_str());
    const auto get = [&](const std::optional<std::size_t>& c) { return c ? v[*c] : 0.0; };
    const double r = v[*radius];
    if (!(r > 0)) fail(path, no, "radius must be > 0");
    const double rho = mass ? v[*mass] / (4.0 / 3.0 * std::numbers::pi * r * r * r) : density;
    if (!(rho > 0)) fail(path, no, "mass must be > 0");
    const double origin = cluster ? v[*cluster] : (type ? v[*type] - 1.0 : 0.0);
    if (origin < 0 || origin > 255 || origin != std::floor(origin))
      fail(path, no, "the original cluster (cluster, or type - 1) must be a whole number in [0, 255]");
    const double grain_id = v[*id];
    // LAMMPS's ids start at 1; dustsim's dumps write id + 1.
    if (grain_id < 1 || grain_id > std::pow(2.0, 32) || grain_id != std::floor(grain_id))
      fail(path, no, "id must be a whole number in [1, 2^32]");
    out.particles.add({v[pos[0]] - lo[0], v[pos[1]] - lo[1], v[pos[2]] - lo[2]},
                      {get(vel[0]), get(vel[1]), get(vel[2])}, r, rho, static_cast<std::uint8_t>(origin),
                      {get(spin[0]), get(spin[1]), get(spin[2])});
    out.particles.id.back() = static_cast<std::uint32_t>(grain_id - 1);
  }
  std::vector<std::uint32_t> ids = out.particles.id;
  std::sort(ids.begin(), ids.end());
  if (const auto twice = std::adjacent_find(ids.begin(), ids.end()); twice != ids.end())
    fail(path, no, fmt::format("id {} appears twice in the frame", *twice + 1));
  out.metadata = {{"kind", "state"},       {"n", n},           {"density", density}, {"box", side[0]},
                  {"periodic", periodic}, {"step", static_cast<std::uint64_t>(step)},
                  {"frame", wanted},       {"frames", frames}};
  return out;
}

}  // namespace dustsim
