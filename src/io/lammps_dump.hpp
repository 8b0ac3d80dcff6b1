#pragma once
// Reading LAMMPS text dumps (`dump custom`, one frame or many in one file),
// such as dustsim's own snapshot-<step>.dump and trajectory.dump
// (io/snapshot_writers.hpp), into a state that the analysis takes.
//
// Columns by name, in any order: id; xu yu zu, or x y z; radius (required);
// vx vy vz, omegax omegay omegaz (zero where absent); mass (else the
// density given); cluster or i_cluster (the grain's original cluster, a
// LAMMPS per-atom integer property), else type - 1.
// The box must be cubic (dustsim's boxes are); its lower corner becomes the
// origin. Boundary flags pp give a periodic box, anything else an open one.
#include <cstddef>
#include <string>

#include "io/grain_file.hpp"

namespace dustsim {

struct DumpFrames {
  std::size_t count = 0;  // frames in the file
};

// The frames in a dump file (a quick scan of its ITEM: TIMESTEP lines).
DumpFrames count_dump_frames(const std::string& path);

// Frame `frame` (0-based; -1: the last) of a dump as a state: metadata
// "kind" = "state", "n", "density" (the given one, a nominal value where
// every grain has its own mass), "box", "periodic", "step", "frame" and
// "frames". Throws InputError naming the file, the line and the problem.
GrainFile read_lammps_dump(const std::string& path, long frame, double density);
// The same from a dump's text; `path` names it in errors.
GrainFile parse_lammps_dump(const std::string& text, const std::string& path, long frame, double density);

// True for a path that names a LAMMPS dump (*.dump, *.lammpstrj).
bool is_lammps_dump_path(const std::string& path);

}  // namespace dustsim
