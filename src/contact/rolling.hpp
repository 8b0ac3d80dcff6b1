#pragma once
// Rolling friction (SPEC 2.4): a torque resisting the relative spin about axes
// perpendicular to the normal,
//   w_r = (w_i - w_j) - ((w_i - w_j) . n) n
//   tau_i = -min(eta_r |w_r|, D_r) w_r / |w_r|,   tau_j = -tau_i   [N m]
//   D_r = 2 f_adh xi,   eta_r = c * I_pair / dt
// xi the rolling yield distance [m].
#include "contact/capped_resistance.hpp"
#include "contact/geometry.hpp"

namespace dustsim::rolling {

struct Params {
  double yield_distance;       // xi [m]
  double regularization_rate;  // c / dt [1/s]; eta_r = this * I_pair [kg m^2 / s]
};

// cap = 2 f_adh xi, with f_adh the pair's adhesion force [N].
inline Vec3 torque(const ContactGeometry& g, const PairInertia& pair, double adhesion_force, const Params& p) {
  const Vec3 w_r = g.relative_spin - dot(g.relative_spin, g.normal) * g.normal;
  return capped_linear_resistance(w_r, p.regularization_rate * pair.inertia, 2.0 * adhesion_force * p.yield_distance);
}

}  // namespace dustsim::rolling
