#pragma once
// Sliding, rolling and twisting springs with contact history and yield, after
// Dominik & Tielens (1995, 1996, 1997) in the formulation of Wada et al. (2007,
// ApJ 661, 320, section 2.2 and appendix) with contact pointers, for the jkr-dt
// contact law (docs/model.md, "The jkr-dt law").
//
// Each contact carries two unit contact pointers, n_i on grain i and n_j on
// grain j, set when the contact forms to n_i = -n, n_j = +n (n the unit vector
// from j to i: each pointer points from its grain's centre to the contact) and
// turned with their grains (dn/dt = w x n), and a twist angle phi. From them
// (R_red the pair's reduced radius, P = 1 - n n^T the projection on the
// tangent plane, w = R_i n_i - R_j n_j):
//   sliding   zeta = P w                       [m]
//   rolling   xi   = R_red (n_i + n_j)         [m]
//   twisting  phi  = integral of (w_i - w_j) . n dt   [rad]
// all zero when the contact forms. The springs' energy,
//   U = 1/2 k_s |zeta|^2 + 1/2 k_r |xi|^2 + 1/2 k_t phi^2   [J],
// gives the force and torques as its gradients (so energy and angular momentum
// are conserved while no spring yields; d = |x_i - x_j|):
//   F_i   = k_s (w . n / d) zeta           (F_j = -F_i)             [N]
//   tau_i = -k_s R_i n_i x zeta - k_r R_red n_i x xi - k_t phi n     [N m]
//   tau_j = +k_s R_j n_j x zeta - k_r R_red n_j x xi + k_t phi n     [N m]
// (w . n = -(R_i + R_j) + O(|zeta|^2 / R): F_i ~ -k_s zeta (R_i + R_j) / d).
// Spring constants and critical displacements (Wada et al. 2007):
//   k_s = 8 G* a0,  G* = G / (2 (2 - nu))  (Mindlin: 1/G* = (2 - nu_i)/G_i + (2 - nu_j)/G_j)
//   k_r = 4 F_c / R_red = 12 pi gamma
//   k_t = 16/3 G_red a0^3,  G_red = G / 2  (G_i G_j / (G_i + G_j))
//   zeta_crit = (2 - nu) a0 / (16 pi),  xi_crit (a material value: 8 A for
//   Wada et al.'s ice and silicate),  phi_crit = 1 / (16 pi)
// A spring stretched past its critical displacement yields: the excess is
// taken out by moving the pointers (sliding, rolling) or clipping the angle
// (twisting), so that the displacement sits at its critical value; the
// spring energy removed is the energy dissipated by that mechanism. For
// rolling at the yield limit that is k_r xi_crit per unit path of xi, which
// makes E_roll = 6 pi^2 gamma R_red xi_crit the energy to roll a quarter turn
// (relative rotation pi / 2): rolling::rolling_energy.
#include <cmath>
#include <numbers>

#include "core/vec3.hpp"

namespace dustsim::dominik_tielens {

// The springs' constants of one pair.
struct Params {
  double sliding_stiffness;        // k_s [N/m]
  double rolling_stiffness;        // k_r [N/m]
  double twisting_stiffness;       // k_t [N m / rad]
  double sliding_critical;         // zeta_crit [m]
  double rolling_critical;         // xi_crit [m]
  double twisting_critical;        // phi_crit [rad]

  // Like grains of shear modulus G [Pa] and Poisson ratio nu, for a pair of
  // JKR equilibrium contact radius a0 [m] and pull-off force F_c [N], reduced
  // radius R_red [m], critical rolling displacement xi_crit [m].
  static Params of(double shear_modulus, double poisson_ratio, double equilibrium_radius, double pull_off_force,
                   double reduced_radius, double rolling_critical) {
    const double pi = std::numbers::pi;
    const double g_star = shear_modulus / (2.0 * (2.0 - poisson_ratio));
    const double g_red = shear_modulus / 2.0;
    const double a0 = equilibrium_radius;
    return {8.0 * g_star * a0,
            4.0 * pull_off_force / reduced_radius,
            16.0 / 3.0 * g_red * a0 * a0 * a0,
            (2.0 - poisson_ratio) * a0 / (16.0 * pi),
            rolling_critical,
            1.0 / (16.0 * pi)};
  }
};

// A contact's history: its two pointers and twist angle.
struct State {
  Vec3 pointer_i;  // n_i, unit [-]
  Vec3 pointer_j;  // n_j, unit [-]
  double twist;    // phi [rad]

  // The state of a contact that forms now, with n the unit vector from j to i.
  static State formed(const Vec3& normal) { return {-normal, normal, 0.0}; }
};

// The spring displacements of a state at the current normal n.
struct Displacements {
  Vec3 sliding;  // zeta [m]
  Vec3 rolling;  // xi [m]
  double twist;  // phi [rad]
  double lever;  // w . n [m] (about -(R_i + R_j))
};

inline Displacements displacements(const State& s, const Vec3& normal, double radius_i, double radius_j,
                                   double reduced_radius) {
  const Vec3 w = radius_i * s.pointer_i - radius_j * s.pointer_j;
  const double wn = dot(w, normal);
  return {w - wn * normal, reduced_radius * (s.pointer_i + s.pointer_j), s.twist, wn};
}

// Turns a pointer with its grain's spin w [rad/s] over dt [s]: second order
// in w dt, then normalised. For a unit pointer n the turned one, n' = n +
// dt w x n + (dt^2 / 2) w x (w x n), has |n'|^2 = 1 + O((|w| dt)^4) (the
// second-order terms cancel), so one Newton step of 1/sqrt(x) about x = 1,
// n' (3 - |n'|^2) / 2, normalises it to round-off without a square root or
// a division: its relative error (3/8) (|n'|^2 - 1)^2 is 1e-18 at |w| dt =
// 0.01 (1e8 rad/s at dt = 5e-11 s), and a pointer a step leaves off unit
// length is brought back the next step (the error squares).
inline Vec3 turned(const Vec3& pointer, const Vec3& spin, double dt) {
  const Vec3 wn = cross(spin, pointer);
  const Vec3 n = pointer + dt * wn + (0.5 * dt * dt) * cross(spin, wn);
  return (0.5 * (3.0 - norm2(n))) * n;
}

// Advances the history over dt [s]: pointers turned with the grains, the twist
// angle by the relative spin about n (the normal at the step's end).
inline void advance(State& s, const Vec3& spin_i, const Vec3& spin_j, const Vec3& normal, double dt) {
  s.pointer_i = turned(s.pointer_i, spin_i, dt);
  s.pointer_j = turned(s.pointer_j, spin_j, dt);
  s.twist += dt * dot(spin_i - spin_j, normal);
}

// The energy each mechanism dissipated in one yield() [J].
struct Dissipated {
  double sliding = 0.0, rolling = 0.0, twisting = 0.0;
};

// Moves pointer n by -alpha c / r and renormalises; alpha = 1 / (1 - (n . c)^2 / |c|^2)
// compensates for the part of the move that the renormalisation takes back
// (Wada et al. 2007, appendix). alpha / r is taken as |c|^2 / (r (|c|^2 - (n . c)^2)):
// one division, not three.
inline Vec3 moved(const Vec3& n, const Vec3& c, double r) {
  const double cc = norm2(c);
  const double nc = dot(n, c);
  return unit(n - (cc / (r * (cc - nc * nc))) * c);
}

// Yields the springs stretched past their critical displacements (sliding
// first, then rolling with the moved pointers, then twisting); returns the
// spring energy each took out. Without branches (every move is computed and
// kept only where its spring yields), for the kernel's vector lanes; a spring
// that does not yield leaves the state's bits as they were.
inline Dissipated yield(State& s, const Params& p, const Vec3& normal, double radius_i, double radius_j,
                        double reduced_radius) {
  Dissipated out;
  Displacements d = displacements(s, normal, radius_i, radius_j, reduced_radius);
  const double zeta = norm(d.sliding);
  const bool slides = zeta > p.sliding_critical;
  {
    const double before = 0.5 * p.sliding_stiffness * zeta * zeta;
    const Vec3 excess = (1.0 - p.sliding_critical / zeta) * d.sliding;
    // dn_i = -excess / (R_i + R_j), dn_j = +excess / (R_i + R_j): then
    // R_i dn_i - R_j dn_j = -excess, and dn_i + dn_j = 0 leaves xi as it was
    // (for like grains each pointer takes half the excess).
    s.pointer_i = select(slides, moved(s.pointer_i, excess, radius_i + radius_j), s.pointer_i);
    s.pointer_j = select(slides, moved(s.pointer_j, -excess, radius_i + radius_j), s.pointer_j);
    d = displacements(s, normal, radius_i, radius_j, reduced_radius);
    out.sliding = slides ? before - 0.5 * p.sliding_stiffness * norm2(d.sliding) : 0.0;
  }
  const double xi = norm(d.rolling);
  const bool rolls = xi > p.rolling_critical;
  {
    const double before = 0.5 * p.rolling_stiffness * xi * xi;
    const Vec3 excess = (1.0 - p.rolling_critical / xi) * d.rolling;
    // R_red (dn_i + dn_j) = -excess, since R_red (1/R_i + 1/R_j) = 1.
    s.pointer_i = select(rolls, moved(s.pointer_i, excess, radius_i), s.pointer_i);
    s.pointer_j = select(rolls, moved(s.pointer_j, excess, radius_j), s.pointer_j);
    d = displacements(s, normal, radius_i, radius_j, reduced_radius);
    out.rolling = rolls ? before - 0.5 * p.rolling_stiffness * norm2(d.rolling) : 0.0;
  }
  const bool twists = std::abs(s.twist) > p.twisting_critical;
  out.twisting =
      twists ? 0.5 * p.twisting_stiffness * (s.twist * s.twist - p.twisting_critical * p.twisting_critical) : 0.0;
  s.twist = twists ? std::copysign(p.twisting_critical, s.twist) : s.twist;
  return out;
}

// What the springs do to the two grains (F_j = -force_i).
struct Loads {
  Vec3 force_i;
  Vec3 torque_i;
  Vec3 torque_j;

  // The power of these loads on grains moving with relative velocity
  // v_i - v_j and spins w_i, w_j: F_i . (v_i - v_j) + tau_i . w_i + tau_j . w_j [W].
  double power(const Vec3& relative_velocity, const Vec3& spin_i, const Vec3& spin_j) const {
    return dot(force_i, relative_velocity) + dot(torque_i, spin_i) + dot(torque_j, spin_j);
  }
};

// Each spring's loads, the gradient of its own energy above (d: the state's
// displacements at normal n, `distance` = |x_i - x_j| [m]); only the sliding
// spring exerts a force.
inline Loads sliding_loads(const State& s, const Params& p, const Displacements& d, double distance, double radius_i,
                           double radius_j) {
  const Vec3 ks_zeta = p.sliding_stiffness * d.sliding;
  return {(d.lever / distance) * ks_zeta, -radius_i * cross(s.pointer_i, ks_zeta),
          radius_j * cross(s.pointer_j, ks_zeta)};
}
inline Loads rolling_loads(const State& s, const Params& p, const Displacements& d, double reduced_radius) {
  const Vec3 kr_xi = (p.rolling_stiffness * reduced_radius) * d.rolling;
  return {Vec3{}, -cross(s.pointer_i, kr_xi), -cross(s.pointer_j, kr_xi)};
}
inline Loads twisting_loads(const Params& p, const Displacements& d, const Vec3& normal) {
  const double kt_phi = p.twisting_stiffness * d.twist;
  return {Vec3{}, (-kt_phi) * normal, kt_phi * normal};
}

struct SpringLoads {
  Loads sliding, rolling, twisting;
};

inline SpringLoads loads_by_spring(const State& s, const Params& p, const Vec3& normal, double distance,
                                   double radius_i, double radius_j, double reduced_radius) {
  const Displacements d = displacements(s, normal, radius_i, radius_j, reduced_radius);
  return {sliding_loads(s, p, d, distance, radius_i, radius_j), rolling_loads(s, p, d, reduced_radius),
          twisting_loads(p, d, normal)};
}

// The springs' force and torques together: the sum of the three springs'
// loads, in the order sliding, rolling, twisting; `distance` = |x_i - x_j| [m].
inline Loads loads(const State& s, const Params& p, const Vec3& normal, double distance, double radius_i,
                   double radius_j, double reduced_radius) {
  const Displacements d = displacements(s, normal, radius_i, radius_j, reduced_radius);
  Loads out = sliding_loads(s, p, d, distance, radius_i, radius_j);
  const Loads rolling = rolling_loads(s, p, d, reduced_radius);
  const Loads twisting = twisting_loads(p, d, normal);
  out.torque_i = out.torque_i + rolling.torque_i + twisting.torque_i;
  out.torque_j = out.torque_j + rolling.torque_j + twisting.torque_j;
  return out;
}

// Each spring's elastic energy [J].
struct SpringEnergies {
  double sliding = 0.0, rolling = 0.0, twisting = 0.0;

  double total() const { return sliding + rolling + twisting; }
};

inline SpringEnergies energies(const State& s, const Params& p, const Vec3& normal, double radius_i,
                               double radius_j, double reduced_radius) {
  const Displacements d = displacements(s, normal, radius_i, radius_j, reduced_radius);
  return {0.5 * p.sliding_stiffness * norm2(d.sliding), 0.5 * p.rolling_stiffness * norm2(d.rolling),
          0.5 * p.twisting_stiffness * d.twist * d.twist};
}

// The springs' elastic energy U [J].
inline double energy(const State& s, const Params& p, const Vec3& normal, double radius_i, double radius_j,
                     double reduced_radius) {
  return energies(s, p, normal, radius_i, radius_j, reduced_radius).total();
}

}  // namespace dustsim::dominik_tielens
