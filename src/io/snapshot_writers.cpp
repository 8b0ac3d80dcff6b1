#include "io/snapshot_writers.hpp"

#include <fmt/format.h>

#include <iterator>

#include "io/atomic_file.hpp"

namespace dustsim {

namespace {

// LAMMPS boundary flags of one axis: p periodic, f fixed non-periodic.
const char* lammps_boundary(const Box& box) { return box.periodic ? "pp" : "ff"; }

// Extended XYZ pbc flag of one axis.
const char* xyz_pbc(const Box& box) { return box.periodic ? "T" : "F"; }

// The per-grain columns of the extended XYZ, in the order of each row. Names
// that OVITO maps to its standard properties: species, pos, velo, radius, id,
// cluster; that ASE maps: species (symbols), pos (positions), masses, momenta.
constexpr const char* kXyzProperties =
    "species:S:1:pos:R:3:velo:R:3:masses:R:1:momenta:R:3:radius:R:1:id:I:1:cluster:I:1:fragment:I:1:phi:R:1";

// A vector's components with 9 significant digits.
std::string components(const Vec3& v) { return fmt::format("{:.9g} {:.9g} {:.9g}", v.x, v.y, v.z); }

// Row i of the extended XYZ, in kXyzProperties' order.
void append_xyz_row(std::string& s, const Particles& p, std::size_t i, const std::string& species,
                    const SnapshotFields& fields) {
  const Vec3 momentum = p.mass[i] * p.velocity[i];  // m v [kg m/s]
  fmt::format_to(std::back_inserter(s), "{} {} {} {:.9g} {} {:.9g} {} {} {} {:.4f}\n", species,
                 components(p.position[i]), components(p.velocity[i]), p.mass[i], components(momentum), p.radius[i],
                 p.id[i] + 1, static_cast<int>(p.origin[i]), fields.fragment[i], fields.filling_factor[i]);
}

}  // namespace

void write_lammps_dump(const std::string& path, const Particles& p, const Box& box, std::uint64_t step,
                       const SnapshotFields& fields) {
  write_file_atomically(path, [&](std::ostream& out) {
    std::string s;
    auto it = std::back_inserter(s);
    fmt::format_to(it, "ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}\nITEM: BOX BOUNDS {b} {b} {b}\n", step, p.size(),
                   fmt::arg("b", lammps_boundary(box)));
    for (int k = 0; k < 3; ++k) fmt::format_to(it, "0 {:.9g}\n", box.side);
    // LAMMPS's granular `dump custom` names: omegax/y/z the spin [rad/s], mass [kg].
    fmt::format_to(it, "ITEM: ATOMS {}\n", kLammpsDumpColumns);
    out << s;
    for (std::size_t i = 0; i < p.size(); ++i) {
      s.clear();
      fmt::format_to(it, "{} {} {:.9g} {:.9g} {:.9g} {:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {:.9g} {} {} {:.4f}\n",
                     p.id[i] + 1, p.origin[i] + 1, p.position[i].x, p.position[i].y, p.position[i].z, p.velocity[i].x,
                     p.velocity[i].y, p.velocity[i].z, p.spin[i].x, p.spin[i].y, p.spin[i].z, p.radius[i], p.mass[i],
                     static_cast<int>(p.origin[i]), fields.fragment[i], fields.filling_factor[i]);
      out << s;
    }
  });
}

void write_extended_xyz(const std::string& path, const Particles& p, const Box& box, double time,
                        const std::string& species, const SnapshotFields& fields) {
  write_file_atomically(path, [&](std::ostream& out) {
    std::string s;
    // The Lattice's rows are the cell vectors [m]; Time [s].
    fmt::format_to(std::back_inserter(s),
                   "{}\nLattice=\"{L:.9g} 0 0 0 {L:.9g} 0 0 0 {L:.9g}\" pbc=\"{b} {b} {b}\" "
                   "Properties={P} Time={t:.9g}\n",
                   p.size(), fmt::arg("L", box.side), fmt::arg("b", xyz_pbc(box)), fmt::arg("P", kXyzProperties),
                   fmt::arg("t", time));
    out << s;
    for (std::size_t i = 0; i < p.size(); ++i) {
      s.clear();
      append_xyz_row(s, p, i, species, fields);
      out << s;
    }
  });
}

}  // namespace dustsim
