// dustsim-lammps: LAMMPS (the system's liblammps) with dustsim's pair style
// dustsim/ringl2012 registered, running any LAMMPS input script as lmp does:
//
//   mpirun -np P dustsim-lammps -in in.collision
//
// Debian's LAMMPS has no PLUGIN package; its Force::pair_map is public, and
// the style is entered there before the input is read (docs/lammps.md).
#include <mpi.h>

#include <cstdio>
#include <exception>

#include "force.h"
#include "input.h"
#include "lammps.h"
#include "pair_dustsim_ringl2012.h"

namespace {

LAMMPS_NS::Pair* make_pair_dustsim_ringl2012(LAMMPS_NS::LAMMPS* lmp) {
  return new LAMMPS_NS::PairDustsimRingl2012(lmp);
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  try {
    LAMMPS_NS::LAMMPS lmp(argc, argv, MPI_COMM_WORLD);
    (*lmp.force->pair_map)["dustsim/ringl2012"] = &make_pair_dustsim_ringl2012;
    lmp.input->file();
  } catch (const std::exception& e) {
    // Debian's liblammps reports its own errors without exceptions
    // (error->all ends every rank, error->one aborts them all). What arrives
    // here is anything else (out of memory, a dustsim error the style does not
    // turn into a LAMMPS error), perhaps on one rank only: its partners would
    // wait in their next collective, so it aborts them all.
    std::fprintf(stderr, "dustsim-lammps: error: %s\n", e.what());
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  MPI_Finalize();
  return 0;
}
