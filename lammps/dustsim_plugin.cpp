// The pair style dustsim/ringl2012 as a LAMMPS plugin, for a LAMMPS built
// with its PLUGIN package (`plugin load dustsimplugin.so`; docs/lammps.md,
// "Other LAMMPS builds", gives the build command). Not built here: Debian's
// LAMMPS has no PLUGIN package, and dustsim-lammps registers the style
// itself (lammps/dustsim_lammps.cpp).
#include "lammpsplugin.h"
#include "pair_dustsim_ringl2012.h"
#include "version.h"

namespace {

LAMMPS_NS::Pair* make_pair_dustsim_ringl2012(LAMMPS_NS::LAMMPS* lmp) {
  return new LAMMPS_NS::PairDustsimRingl2012(lmp);
}

}  // namespace

// LAMMPS's plugin entry point: it hands in the LAMMPS instance, the shared
// object's handle and the function that registers a style.
extern "C" void lammpsplugin_init(void* lmp, void* handle, void* regfunc) {
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.style = "pair";
  plugin.name = "dustsim/ringl2012";
  plugin.info = "dustsim's reference contact law (Ringl et al. 2012): Hertz, damping, adhesion, friction";
  plugin.author = "dustsim";
  plugin.creator.v1 = reinterpret_cast<lammpsplugin_factory1*>(&make_pair_dustsim_ringl2012);
  plugin.handle = handle;
  (*reinterpret_cast<lammpsplugin_regfunc>(regfunc))(&plugin, lmp);
}
