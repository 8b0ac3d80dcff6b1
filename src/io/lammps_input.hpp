#pragma once
// A collision as LAMMPS input (docs/lammps.md): the state as a data file of
// atom_style sphere, and an input script that runs it with the pair style
// dustsim/ringl2012 (lammps/pair_dustsim_ringl2012.h) and fix nve/sphere,
// velocity Verlet with spins as dustsim integrates, and writes dumps with the
// columns `dustsim analyze` reads (io/lammps_dump.hpp).
#include <cstdint>
#include <string>

#include "state/box.hpp"
#include "state/particles.hpp"

namespace dustsim {

// The data file: every grain's id, type (its origin cluster + 1), diameter,
// density and position folded into the box with image flags (the unwrapped
// position is x + i L); velocities and spins; and the origin cluster as the
// per-atom integer property i_cluster (section Clusters, read by `fix
// property/atom i_cluster` through read_data's fix keyword). Densities are
// given, not masses: LAMMPS derives m = 4/3 pi r^3 rho as dustsim does (to
// an ulp: its factors are multiplied in another order).
std::string lammps_data_text(const Particles& particles, const Box& box, double density, const std::string& title);

struct LammpsRun {
  std::string data_file = "initial.data";
  std::string config_file = "config.toml";  // read by pair_coeff * * config.toml
  std::string dump_file = "trajectory.dump";
  bool periodic = true;       // boundary p p p, else s s s (the box follows the grains; none is removed)
  double time_step = 0.0;     // dt [s]
  double skin = 0.0;          // the neighbour skin [m]
  double bin_size = 0.0;      // LAMMPS's neighbour bins [m] (lammps_bin_size)
  double speed = 0.0;         // the relative speed the law checks dt at [m/s]
  std::uint64_t steps = 0;    // the run's steps
  std::uint64_t thermo_every = 0;
  std::uint64_t dump_every = 0;  // a frame every this many steps (and at step 0)
  std::string header;         // comment lines at the top (each begins with #)
};

// LAMMPS bins its whole (sub)domain densely: at its default size, half the
// cutoff 2 R_max + skin, a 5e-4 m box of 0.76 um grains has 2e8 bins (800 MB
// per rank for 2000 grains). Bins of at least a 128th of the box side keep
// that to 2e6 (17 MB), a few grains per bin in a cluster.
double lammps_bin_size(double box_side, double max_radius, double skin);

// The input script; run it in the folder that holds the data and config files.
std::string lammps_input_text(const LammpsRun& run);

}  // namespace dustsim
