#include "io/snapshot_writers.hpp"

#include <fmt/format.h>

#include <iterator>

#include "io/atomic_file.hpp"

namespace dustsim {

void write_lammps_dump(const std::string& path, const Particles& p, const Box& box, std::uint64_t step,
                       const SnapshotFields& fields) {
  write_file_atomically(path, [&](std::ostream& out) {
    std::string s;
    auto it = std::back_inserter(s);
    fmt::format_to(it, "ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}\nITEM: BOX BOUNDS pp pp pp\n", step, p.size());
    for (int k = 0; k < 3; ++k) fmt::format_to(it, "0 {:.9g}\n", box.side);
    fmt::format_to(it, "ITEM: ATOMS id type xu yu zu vx vy vz radius cluster fragment phi\n");
    out << s;
    for (std::size_t i = 0; i < p.size(); ++i) {
      s.clear();
      fmt::format_to(it, "{} {} {:.9g} {:.9g} {:.9g} {:.6g} {:.6g} {:.6g} {:.6g} {} {} {:.4f}\n", p.id[i] + 1,
                     p.origin[i] + 1, p.position[i].x, p.position[i].y, p.position[i].z, p.velocity[i].x,
                     p.velocity[i].y, p.velocity[i].z, p.radius[i], static_cast<int>(p.origin[i]), fields.fragment[i],
                     fields.filling_factor[i]);
      out << s;
    }
  });
}

void write_extended_xyz(const std::string& path, const Particles& p, const Box& box, double time,
                        const SnapshotFields& fields) {
  write_file_atomically(path, [&](std::ostream& out) {
    std::string s;
    auto it = std::back_inserter(s);
    fmt::format_to(it,
                   "{}\nLattice=\"{L:.9g} 0 0 0 {L:.9g} 0 0 0 {L:.9g}\" pbc=\"T T T\" "
                   "Properties=species:S:1:pos:R:3:velo:R:3:radius:R:1:cluster:I:1:fragment:I:1:phi:R:1 "
                   "Time={t:.9g}\n",
                   p.size(), fmt::arg("L", box.side), fmt::arg("t", time));
    out << s;
    for (std::size_t i = 0; i < p.size(); ++i) {
      s.clear();
      fmt::format_to(it, "{} {:.9g} {:.9g} {:.9g} {:.6g} {:.6g} {:.6g} {:.6g} {} {} {:.4f}\n",
                     p.origin[i] == 0 ? "A" : "B", p.position[i].x, p.position[i].y, p.position[i].z,
                     p.velocity[i].x, p.velocity[i].y, p.velocity[i].z, p.radius[i], static_cast<int>(p.origin[i]),
                     fields.fragment[i], fields.filling_factor[i]);
      out << s;
    }
  });
}

}  // namespace dustsim
