#pragma once
// Snapshots that visualisers read directly, written atomically; the numbers
// are SI (m, m/s, kg), as in the grain file (docs/collision.md, "Snapshots"):
//  - LAMMPS text dump (OVITO, VMD, ASE's lammps-dump-text): the columns
//    kLammpsDumpColumns, named as LAMMPS's granular `dump custom` names them;
//    type = original cluster + 1; unwrapped coordinates; boundary flags pp
//    (periodic) or ff (open).
//  - Extended XYZ (OVITO, ASE's extxyz): the element symbol as species, the
//    per-grain columns but the spin, plus the momentum (momenta: ASE's
//    get_velocities() is momenta / masses), the box as the Lattice, pbc by
//    the boundary and the time in the comment line.
#include <cstdint>
#include <string>
#include <vector>

#include "state/box.hpp"
#include "state/particles.hpp"

namespace dustsim {

// The dump's per-grain columns: omegax/y/z the spin [rad/s], mass [kg].
inline constexpr const char* kLammpsDumpColumns =
    "id type xu yu zu vx vy vz omegax omegay omegaz radius mass cluster fragment phi";

struct SnapshotFields {
  std::vector<std::uint32_t> fragment;  // per grain fragment index (0 = largest)
  std::vector<double> filling_factor;   // per grain local filling factor
};

void write_lammps_dump(const std::string& path, const Particles& p, const Box& box, std::uint64_t step,
                       const SnapshotFields& fields);
// `species`: the chemical symbol every grain gets (element_symbol of the material).
void write_extended_xyz(const std::string& path, const Particles& p, const Box& box, double time,
                        const std::string& species, const SnapshotFields& fields);

}  // namespace dustsim
