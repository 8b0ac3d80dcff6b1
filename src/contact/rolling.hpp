#pragma once
// Rolling friction (docs/model.md, "Terms"): a torque resisting the relative
// spin about axes perpendicular to the normal,
//   w_r = (w_i - w_j) - ((w_i - w_j) . n) n
//   tau_i = -min(eta_r |w_r|, D_r) w_r / |w_r|,   tau_j = -tau_i   [N m]
//   D_r = 2 f_adh xi,   eta_r = c I_pair / dt
// xi the rolling yield distance [m].
#include <numbers>

#include "contact/capped_resistance.hpp"
#include "contact/geometry.hpp"
#include "core/material.hpp"

namespace dustsim::rolling {

struct Params {
  double cap_per_adhesion;  // D_r / f_adh = 2 xi [m]
  double rate;              // eta_r / I_pair = c / dt [1/s]
};

// D_r / f_adh = 2 xi [m]
inline double cap_per_adhesion(const Material& m) { return 2.0 * m.rolling_yield_distance; }

// model.friction = false: no cap and no rate, so the torque vanishes.
inline Params params(const Material& m, const ModelSettings& s) {
  if (!s.friction) return {0.0, 0.0};
  return {cap_per_adhesion(m), regularization_rate(s)};
}

// D_r = 2 xi f_adh [N m], f_adh the pair's adhesion force [N] (also when the
// adhesion force itself is switched off: docs/model.md, "Terms").
inline double cap(double adhesion_force, double cap_per_adhesion) { return cap_per_adhesion * adhesion_force; }

inline Vec3 torque(const ContactGeometry& g, const PairInertia& pair, double adhesion_force, const Params& p) {
  const Vec3 w_r = g.relative_spin - dot(g.relative_spin, g.normal) * g.normal;
  return capped_linear_resistance(w_r, p.rate * pair.inertia, cap(adhesion_force, p.cap_per_adhesion));
}

// The energy to roll a contact a quarter turn (relative rotation pi/2) at the
// yield limit (Dominik & Tielens 1997; Wada et al. 2007):
//   E_roll = 6 pi^2 gamma R_red xi   [J]
// gamma the surface energy [J/m^2], R_red the reduced radius [m], xi the
// rolling yield distance [m]; under the jkr-dt law's springs the same
// k_r xi (pi/2) R_red with k_r = 12 pi gamma (contact/dt_springs.hpp).
inline double rolling_energy(double surface_energy, double reduced_radius, double yield_distance) {
  return 6.0 * std::numbers::pi * std::numbers::pi * yield_distance * surface_energy * reduced_radius;
}

}  // namespace dustsim::rolling
