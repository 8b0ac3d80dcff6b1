#pragma once
// Sliding friction at the contact point (SPEC 2.3), regularised at low speed:
//   f_t = -min(eta_t |v_t|, f_slide) v_t / |v_t|   [N, on i]
//   f_slide = 1/2 G pi a^2,   eta_t = c * m_pair / dt
// G the shear modulus [Pa], a the contact radius [m], m_pair twice the reduced mass.
#include <numbers>

#include "contact/capped_resistance.hpp"
#include "contact/geometry.hpp"

namespace dustsim::sliding {

struct Params {
  double shear_modulus;       // G [Pa]
  double regularization_rate; // c / dt [1/s]; eta_t = this * m_pair [kg/s]
};

inline double force_cap(const ContactGeometry& g, const Params& p) {
  return 0.5 * p.shear_modulus * std::numbers::pi * g.contact_radius * g.contact_radius;
}

inline Vec3 force(const ContactGeometry& g, const PairInertia& pair, const Params& p) {
  return capped_linear_resistance(g.tangential_velocity, p.regularization_rate * pair.mass, force_cap(g, p));
}

}  // namespace dustsim::sliding
