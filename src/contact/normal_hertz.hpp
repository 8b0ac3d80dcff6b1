#pragma once
// Normal repulsion: Hertz with viscoelastic damping (Brilliantov et al. 1996;
// SPEC 2.1):
//   f_rep = 4/3 M sqrt(R_red) sqrt(delta) (delta + A d(delta)/dt)   [N, along +n on i]
// M the reduced modulus [Pa], A the damping time [s].
#include <algorithm>
#include <cmath>

#include "contact/geometry.hpp"

namespace dustsim::normal_hertz {

struct Params {
  double reduced_modulus;  // M [Pa]
  double damping_time;     // A [s]; 0 switches damping off
  bool clip_at_zero;       // never let the damping term make the repulsion attractive
};

inline double force(const ContactGeometry& g, const Params& p) {
  // sqrt(R_red delta), floored at 0 for an overlap of -1 ulp (see make_contact_geometry).
  const double f = 4.0 / 3.0 * p.reduced_modulus * std::sqrt(g.reduced_radius * std::max(g.overlap, 0.0)) *
                   (g.overlap + p.damping_time * g.overlap_rate);
  return p.clip_at_zero ? std::max(f, 0.0) : f;
}

// Elastic energy stored in the contact, the integral of the undamped force:
//   U = 8/15 M sqrt(R_red) delta^(5/2)   [J]
inline double elastic_energy(double overlap, double reduced_radius, const Params& p) {
  return 8.0 / 15.0 * p.reduced_modulus * std::sqrt(reduced_radius) * std::pow(overlap, 2.5);
}

}  // namespace dustsim::normal_hertz
