#pragma once
// The immutable description of one contact that every force term reads
// (docs/model.md, "Pair quantities").
#include <algorithm>
#include <cmath>

#include "core/vec3.hpp"

namespace dustsim {

// A pair's radii and what the law derives from them alone.
struct PairRadii {
  double radius_i, radius_j;  // R_i, R_j [m]
  double reach;               // R_i + R_j: the grains touch while d < reach [m]
  double reduced_radius;      // R_red = R_i R_j / (R_i + R_j) [m]

  static PairRadii of(double radius_i, double radius_j) {
    const double reach = radius_i + radius_j;
    return {radius_i, radius_j, reach, radius_i * radius_j / reach};
  }
};

// Inertial properties of the pair that set the friction regularisation
// (docs/model.md, "Terms": eta_t = c m_pair / dt, eta_r = eta_tw = c I_pair / dt).
struct PairInertia {
  double mass;     // m_pair = 2 m_i m_j / (m_i + m_j): twice the reduced mass (= m for like grains) [kg]
  double inertia;  // I_pair = 2 I_i I_j / (I_i + I_j) (= I for like grains) [kg m^2]

  // From the inverses the engine stores: 2 m_i m_j / (m_i + m_j) = 2 / (1/m_i + 1/m_j).
  static PairInertia of(double inv_mass_i, double inv_mass_j, double inv_inertia_i, double inv_inertia_j) {
    return {2.0 / (inv_mass_i + inv_mass_j), 2.0 / (inv_inertia_i + inv_inertia_j)};
  }
};

// a = sqrt(delta R_red) [m], for an overlap delta >= 0.
inline double contact_radius(double overlap, double reduced_radius) { return std::sqrt(overlap * reduced_radius); }

struct ContactGeometry {
  Vec3 normal;              // n: unit vector from grain j to grain i
  double overlap;           // delta = R_i + R_j - d [m] (> 0 in contact)
  double overlap_rate;      // d(delta)/dt = -(v_i - v_j) . n [m/s]
  double reduced_radius;    // R_red = R_i R_j / (R_i + R_j) [m]
  double contact_radius;    // a = sqrt(delta R_red) [m]
  double lever_i, lever_j;  // distances from the centres to the contact point [m]
  Vec3 tangential_velocity; // v_t: tangential part of the contact-point velocity of i relative to j [m/s]
  Vec3 relative_spin;       // w_i - w_j [rad/s]
  // What a law with contact history reads besides (contact/jkr_dt_model.hpp):
  double distance;          // d = |x_i - x_j| [m]
  double radius_i, radius_j;  // R_i, R_j [m]
  Vec3 relative_velocity;   // v_i - v_j [m/s]
  Vec3 spin_i, spin_j;      // w_i, w_j [rad/s]
};

// The geometry of grains i and j whose centre separation is `separation` =
// x_i - x_j (minimum image), `distance` = |separation| [m], with relative
// velocity v_i - v_j and spins w_i, w_j.
//
// The contact point sits on the line of centres at lever_i = R_i - delta/2 from i
// and lever_j = R_j - delta/2 from j (the middle of the overlap lens), so that
// lever_i + lever_j = d: torques about the contact point then conserve angular
// momentum exactly. The contact-point velocity uses the same levers:
// v_c = (v_i - v_j) - (lever_i w_i + lever_j w_j) x n (Ringl et al. 2012 write
// R_i, R_j, which differ from the levers by delta/2 ~ 3e-4 R; docs/model.md, "Levers").
inline ContactGeometry make_contact_geometry(const Vec3& separation, double distance, const PairRadii& radii,
                                             const Vec3& relative_velocity, const Vec3& spin_i, const Vec3& spin_j) {
  ContactGeometry g;
  g.normal = separation * (1.0 / distance);
  g.overlap = radii.reach - distance;  // negative for grains apart (callers may ask)
  g.overlap_rate = -dot(relative_velocity, g.normal);
  g.reduced_radius = radii.reduced_radius;
  // Floored at 0: a caller's d^2 < (R_i + R_j)^2 test can pass while sqrt rounds
  // d up to R_i + R_j plus an ulp, and a = sqrt(-x) would poison the forces.
  g.contact_radius = contact_radius(std::max(g.overlap, 0.0), g.reduced_radius);
  g.lever_i = radii.radius_i - 0.5 * g.overlap;
  g.lever_j = radii.radius_j - 0.5 * g.overlap;
  const Vec3 vc = relative_velocity - cross(g.lever_i * spin_i + g.lever_j * spin_j, g.normal);
  g.tangential_velocity = vc - dot(vc, g.normal) * g.normal;
  g.relative_spin = spin_i - spin_j;
  g.distance = distance;
  g.radius_i = radii.radius_i;
  g.radius_j = radii.radius_j;
  g.relative_velocity = relative_velocity;
  g.spin_i = spin_i;
  g.spin_j = spin_j;
  return g;
}

// The same from the grains' radii and velocities.
inline ContactGeometry make_contact_geometry(const Vec3& separation, double distance, double radius_i,
                                             double radius_j, const Vec3& vel_i, const Vec3& vel_j,
                                             const Vec3& spin_i, const Vec3& spin_j) {
  return make_contact_geometry(separation, distance, PairRadii::of(radius_i, radius_j), vel_i - vel_j, spin_i, spin_j);
}

}  // namespace dustsim
