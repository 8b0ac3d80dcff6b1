#pragma once
// The immutable description of one contact that every force term reads (SPEC 2).
#include <algorithm>
#include <cmath>

#include "core/vec3.hpp"

namespace dustsim {

struct ContactGeometry {
  Vec3 normal;              // n: unit vector from grain j to grain i
  double overlap;           // delta = R_i + R_j - d > 0 [m]
  double overlap_rate;      // d(delta)/dt = -(v_i - v_j) . n [m/s]
  double reduced_radius;    // R_red = R_i R_j / (R_i + R_j) [m]
  double contact_radius;    // a = sqrt(delta R_red) [m]
  double lever_i, lever_j;  // distances from the centres to the contact point [m]
  Vec3 tangential_velocity; // v_t: tangential part of the contact-point velocity of i relative to j [m/s]
  Vec3 relative_spin;       // w_i - w_j [rad/s]
};

// Inertial properties of the pair that set the regularisation constants.
struct PairInertia {
  double mass;     // 2 m_i m_j / (m_i + m_j): twice the reduced mass (= m for like grains) [kg]
  double inertia;  // 2 I_i I_j / (I_i + I_j) (= I for like grains) [kg m^2]
};

// Builds the geometry of grains i and j whose centre separation is
// `separation` = x_i - x_j (minimum image), when they overlap.
//
// The contact point sits on the line of centres at lever_i = R_i - delta/2 from i
// and lever_j = R_j - delta/2 from j (the middle of the overlap lens), so that
// lever_i + lever_j = d: torques about the contact point then conserve angular
// momentum exactly. The contact-point velocity uses the same levers:
// v_c = (v_i - v_j) - (lever_i w_i + lever_j w_j) x n (SPEC 2 writes R_i, R_j,
// which differ from the levers by delta/2 ~ 3e-4 R).
inline ContactGeometry make_contact_geometry(const Vec3& separation, double distance, double radius_i,
                                             double radius_j, const Vec3& vel_i, const Vec3& vel_j,
                                             const Vec3& spin_i, const Vec3& spin_j) {
  ContactGeometry g;
  g.normal = separation / distance;
  g.overlap = radius_i + radius_j - distance;  // negative for grains apart (callers may ask)
  const Vec3 dv = vel_i - vel_j;
  const double vn = dot(dv, g.normal);
  g.overlap_rate = -vn;
  g.reduced_radius = radius_i * radius_j / (radius_i + radius_j);
  // Floored at 0: a caller's d^2 < (R_i + R_j)^2 test can pass while sqrt rounds
  // d up to R_i + R_j plus an ulp, and a = sqrt(-x) would poison the forces.
  g.contact_radius = std::sqrt(std::max(g.overlap, 0.0) * g.reduced_radius);
  g.lever_i = radius_i - 0.5 * g.overlap;
  g.lever_j = radius_j - 0.5 * g.overlap;
  const Vec3 vc = dv - cross(g.lever_i * spin_i + g.lever_j * spin_j, g.normal);
  g.tangential_velocity = vc - dot(vc, g.normal) * g.normal;
  g.relative_spin = spin_i - spin_j;
  return g;
}

}  // namespace dustsim
