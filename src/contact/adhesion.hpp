#pragma once
// Adhesion: a constant attraction while the grains overlap (SPEC 2.2):
//   f_adh = 4 pi R_red gamma   [N, along -n on i]
// gamma the surface energy parameter [J/m^2].
#include <numbers>

#include "contact/geometry.hpp"

namespace dustsim::adhesion {

struct Params {
  double surface_energy;  // gamma [J/m^2]; 0 switches adhesion off
};

inline double force(double reduced_radius, const Params& p) {
  return 4.0 * std::numbers::pi * reduced_radius * p.surface_energy;
}

// Energy of the adhesive bond relative to separated grains: U = -f_adh delta [J].
inline double energy(double overlap, double reduced_radius, const Params& p) {
  return -force(reduced_radius, p) * overlap;
}

}  // namespace dustsim::adhesion
