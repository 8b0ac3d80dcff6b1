#pragma once
// JKR normal force (Johnson, Kendall & Roberts 1971) in the normalisation of
// Wada et al. (2007, ApJ 661, 320, section 2.1) for the jkr-dt contact law
// (docs/model.md, "The jkr-dt law"). For a pair of reduced radius R_red and
// reduced modulus E* (1/E* = (1 - nu_i^2)/Y_i + (1 - nu_j^2)/Y_j, the same M as
// the ringl2012 law's), surface energy gamma (work of adhesion 2 gamma):
//   a0    = (9 pi gamma R_red^2 / E*)^(1/3)      equilibrium contact radius [m]
//   F_c   = 3 pi gamma R_red                      pull-off force [N]
//   delta_c = a0^2 / (2 6^(1/3) R_red)           critical separation [m]
// With x = a / a0 the contact radius in units of a0, overlap and force are
//   delta = (a0^2 / R_red) (x^2 - 2/3 x^(1/2))                          [m]
//   F     = 4 F_c (x^3 - x^(3/2))   (repulsive positive, along +n on i)  [N]
// and the energy relative to separated grains, the integral of F d(delta)
// along that curve from x = 0 (touching, no contact area),
//   U     = 4 F_c (a0^2 / R_red) (2/5 x^5 - 2/3 x^(7/2) + 1/6 x^2)      [J].
// Equilibrium (F = 0): x = 1, delta = a0^2 / (3 R_red). A contact forms at
// touching (delta = 0, x = (2/3)^(2/3), F = -8/9 F_c) and breaks when pulled to
// delta = -delta_c (x = 6^(-2/3), F = -5/9 F_c); between the two it holds at
// negative overlap. The work to pull a contact from equilibrium to its break,
//   U(6^(-2/3)) - U(1) = 1.5426 F_c delta_c,
// is Wada et al.'s E_break ~ 1.54 F_c delta_c.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/cube_root.hpp"

namespace dustsim::jkr {

// The JKR scales of one pair.
struct Scales {
  double equilibrium_radius;   // a0 [m]
  double pull_off_force;       // F_c [N]
  double critical_separation;  // delta_c > 0: the contact breaks at delta = -delta_c [m]
  double overlap_scale;        // a0^2 / R_red [m]

  // R_red [m], E* [Pa], gamma [J/m^2].
  static Scales of(double reduced_radius, double reduced_modulus, double surface_energy) {
    const double pi = std::numbers::pi;
    const double a0 = std::cbrt(9.0 * pi * surface_energy * reduced_radius * reduced_radius / reduced_modulus);
    const double overlap_scale = a0 * a0 / reduced_radius;
    return {a0, 3.0 * pi * surface_energy * reduced_radius, overlap_scale / (2.0 * std::cbrt(6.0)), overlap_scale};
  }

  // delta_eq = a0^2 / (3 R_red) [m]
  double equilibrium_overlap() const { return overlap_scale / 3.0; }
};

// delta(a) [m]: the overlap at which the contact has radius a [m].
inline double overlap(double contact_radius, const Scales& s) {
  const double x = contact_radius * (1.0 / s.equilibrium_radius);
  return s.overlap_scale * (x * x - 2.0 / 3.0 * std::sqrt(x));
}

// a(delta) [m] on the stable branch (da/d(delta) > 0), for a formed contact at
// delta >= -delta_c. With y = x^(1/2) and d = delta / (a0^2 / R_red),
// delta(a) is the quartic y^4 - 2/3 y - d = 0, solved in closed form
// (Ferrari): m the real root of the resolvent cubic m^3 + d m - 1/18 = 0,
//   m = A - d / (3 A),   A = cbrt(1/36 + sqrt(1/36^2 + d^3/27)),
//   s = sqrt(2 m),   y = (s + sqrt(4 / (3 s) - s^2)) / 2,
// then one Newton step on the quartic (the closed form loses digits to
// cancellation for d >> 1). The root's discriminant 1/36^2 + d^3/27 vanishes
// exactly at d = -1/48^(1/3), the break (delta = -delta_c), where the branch
// turns (q'(y) = 0): the discriminant is floored at 0 and q' at 0.05 (near the
// break the closed form needs no correction and the step stays ~1e-16).
// Branch-free and without library calls (cube_root), for the kernel's vector
// lanes; divisions by a pair's scales are written as products with their
// inverses, which the compiler takes out of a loop over like pairs (here and
// in force and energy: on vector lanes a division costs several products).
inline double contact_radius(double overlap, const Scales& s) {
  const double d = overlap * (1.0 / s.overlap_scale);
  const double root = std::sqrt(std::max(1.0 / 1296.0 + d * d * d * (1.0 / 27.0), 0.0));
  const double a = cube_root(1.0 / 36.0 + root);  // >= 1/36: a normal double
  const double m = a - d / (3.0 * a);
  const double sm = std::sqrt(2.0 * m);
  double y = 0.5 * (sm + std::sqrt(std::max(4.0 / (3.0 * sm) - sm * sm, 0.0)));
  // Newton on q(y) = y^4 - 2/3 y - d, q'(y) = 4 y^3 - 2/3 (>= 0 on the stable branch).
  y -= (y * y * y * y - 2.0 / 3.0 * y - d) / std::max(4.0 * y * y * y - 2.0 / 3.0, 0.05);
  return s.equilibrium_radius * y * y;
}

// F(a) = 4 F_c ((a/a0)^3 - (a/a0)^(3/2)) [N], repulsive positive.
inline double force(double contact_radius, const Scales& s) {
  const double x = contact_radius * (1.0 / s.equilibrium_radius);
  return 4.0 * s.pull_off_force * (x * x * x - x * std::sqrt(x));
}

// U(a) [J] relative to separated grains (the integral of F d(delta), above).
inline double energy(double contact_radius, const Scales& s) {
  const double x = contact_radius * (1.0 / s.equilibrium_radius);
  const double x2 = x * x;
  return 4.0 * s.pull_off_force * s.overlap_scale *
         (0.4 * x2 * x2 * x - 2.0 / 3.0 * x2 * x * std::sqrt(x) + x2 * (1.0 / 6.0));
}

// The contact radius at which a contact forms (touching, delta = 0):
// x = (2/3)^(2/3) [m].
inline double forming_radius(const Scales& s) { return s.equilibrium_radius * std::cbrt(4.0 / 9.0); }

// The contact radius at which a contact breaks (delta = -delta_c): x = 6^(-2/3) [m].
inline double breaking_radius(const Scales& s) { return s.equilibrium_radius / std::cbrt(36.0); }

// A contact formed at touching holds while delta >= -delta_c.
inline bool holds(double overlap, const Scales& s) { return overlap >= -s.critical_separation; }

}  // namespace dustsim::jkr
