#pragma once
// Twisting friction (SPEC 2.5): a torque resisting the relative spin about the normal,
//   w_tw = ((w_i - w_j) . n) n
//   tau_i = -min(eta_tw |w_tw|, D_t) w_tw / |w_tw|,   tau_j = -tau_i   [N m]
//   D_t = G a^3 / (3 pi),   eta_tw = c * I_pair / dt
#include <numbers>

#include "contact/capped_resistance.hpp"
#include "contact/geometry.hpp"

namespace dustsim::twisting {

struct Params {
  double shear_modulus;        // G [Pa]
  double regularization_rate;  // c / dt [1/s]
};

inline double torque_cap(const ContactGeometry& g, const Params& p) {
  const double a = g.contact_radius;
  return p.shear_modulus * a * a * a / (3.0 * std::numbers::pi);
}

inline Vec3 torque(const ContactGeometry& g, const PairInertia& pair, const Params& p) {
  const Vec3 w_tw = dot(g.relative_spin, g.normal) * g.normal;
  return capped_linear_resistance(w_tw, p.regularization_rate * pair.inertia, torque_cap(g, p));
}

}  // namespace dustsim::twisting
