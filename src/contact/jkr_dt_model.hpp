#pragma once
// The jkr-dt contact law (docs/model.md, "The jkr-dt law"): for a contact with
// history, the JKR normal force with hysteresis (contact/jkr.hpp), the
// viscoelastic normal damping of the reference law with the JKR contact
// radius (normal_hertz::damping_force), and Wada et al. (2007)'s sliding,
// rolling and twisting springs with yield (contact/dt_springs.hpp).
//
// A contact forms when two grains touch (delta > 0) and breaks when pulled
// past delta = -delta_c; while formed it holds at negative overlap. Every
// energy the motion loses is booked by mechanism (Dissipation): for the
// damping and each spring, minus the work its force does on the grains in a
// step (at the full-step velocities: the exact work of velocity Verlet's
// kicks, work_lost) less the rise of its stored energy, which takes in each
// spring's yield; and the energy a contact releases when it forms at touching
// (JKR's jump to a finite contact radius) and what it still holds when it
// breaks.
#include "contact/contact_model.hpp"
#include "contact/dissipation.hpp"
#include "contact/dt_springs.hpp"
#include "contact/geometry.hpp"
#include "contact/jkr.hpp"
#include "contact/normal_hertz.hpp"
#include "core/material.hpp"

namespace dustsim {

// A formed contact's history, and its springs' energies at its last
// evaluation (after their yield; not a checkpoint's: JkrSpringsModel::restored
// computes them from the state). The law's PairState: the engine keeps one
// per listed pair (engine/pair_history.hpp).
struct JkrSpringsContact {
  dominik_tielens::State springs;
  dominik_tielens::SpringEnergies stored;
  // The last evaluation's, for the step's booking (not kept by checkpoints):
  // the damping force along n [N] and the energy the evaluation lost.
  double damping_force = 0.0;
  Dissipation lost = {};

  // The same contact with i and j exchanged: the pointers swap; the twist
  // angle, integral of (w_i - w_j) . n with n from j to i, keeps its sign.
  JkrSpringsContact swapped() const {
    JkrSpringsContact out = *this;
    out.springs.pointer_i = springs.pointer_j;
    out.springs.pointer_j = springs.pointer_i;
    return out;
  }
};

class JkrSpringsModel {
 public:
  // Throws InputError naming the key for settings the law cannot run with
  // (model.adhesion off, a surface energy of 0, a critical rolling
  // displacement beyond the contact radius of like grains, a time step above
  // a twentieth of the JKR contact time unless model.allow_large_time_step).
  JkrSpringsModel(const Material& material, const ModelSettings& settings);

  // The pair's JKR scales and spring constants for reduced radius R_red [m]
  // (those of like grains of the material computed once: the same values).
  jkr::Scales scales(double reduced_radius) const;
  dominik_tielens::Params springs(const jkr::Scales& s, double reduced_radius) const;

  // What the engine asks of a law (contact/contact_law.hpp).
  static constexpr const char* kName = kJkrSpringsLaw;
  using PairState = JkrSpringsContact;
  static constexpr bool kAlwaysBooksLosses = true;
  // A formed contact holds to delta = -delta_c [m].
  double holding_range(double reduced_radius) const { return scales(reduced_radius).critical_separation; }

  // One evaluation of the pair with geometry g (normal from j to i, overlap
  // R_i + R_j - d, the spins w_i, w_j): `formed` and `contact` are the pair's
  // history, updated here. A formed contact's pointers turn with the spins
  // over `dt` (the time since its last evaluation; 0 at a set-up's first
  // evaluation), then it breaks if pulled past -delta_c, and its springs
  // yield. contact.lost: the energy the contact releases when it forms, what
  // it holds when it breaks, and each spring's fall of stored energy since
  // the last evaluation; contact.damping_force: the damping force along n
  // [N], for work_lost. `pair` is not read (the law has no regularisation).
  ContactForces evaluate(const ContactGeometry& g, const PairInertia& pair, double dt, bool& formed,
                         JkrSpringsContact& contact) const;

  // The rest of a step's losses of a formed contact: minus the work over dt of
  // the damping force and of each spring's loads (from its state after
  // evaluate), at geometry `full_step` (the step's positions, the grains'
  // full-step velocities). Velocity Verlet's two half kicks with a force F
  // evaluated at x(t + dt) (this step's second, the next step's first)
  // change the kinetic energy by exactly F . v(t + dt) dt in all; the booked
  // sum differs from the kinetic energy's change by the half kicks at a
  // run's two ends, bounded (about F v dt / 2 a contact).
  Dissipation work_lost(const ContactGeometry& full_step, const JkrSpringsContact& contact, double dt) const;

  // The losses of a contact that breaks at geometry g: JKR's U at the break
  // (0.0889 F_c delta_c) and its springs' energy now, as breaking, and each
  // spring's fall of energy since its last evaluation [J].
  Dissipation break_up(const ContactGeometry& g, const JkrSpringsContact& contact) const;

  // A contact read back from a checkpoint (its springs' state only) at
  // geometry g: its springs' energies computed from that state.
  JkrSpringsContact restored(const ContactGeometry& g, const JkrSpringsContact& contact) const;

  // The elastic and surface energy of a formed contact (JKR U plus the
  // springs') [J], relative to separated grains.
  double contact_energy(const ContactGeometry& g, const JkrSpringsContact& contact) const;

  // The springs' energies of a formed contact at geometry g [J].
  dominik_tielens::SpringEnergies spring_energies(const ContactGeometry& g, const JkrSpringsContact& contact) const;

  double time_step() const { return time_step_; }
  double reduced_modulus() const { return reduced_modulus_; }
  double surface_energy() const { return surface_energy_; }

 private:
  // The scales and springs of a pair of reduced radius R_red, computed.
  jkr::Scales scales_of(double reduced_radius) const;
  dominik_tielens::Params springs_of(const jkr::Scales& s, double reduced_radius) const;

  double reduced_modulus_;     // E* [Pa]
  double shear_modulus_;       // G [Pa]
  double poisson_ratio_;       // nu [-]
  double surface_energy_;      // gamma [J/m^2]
  double rolling_critical_;    // xi_crit [m]
  bool springs_on_;            // model.friction
  normal_hertz::Params damping_;  // 4/3 E* and A (damping only)
  double time_step_;
  // Like grains of the material: R_red as PairRadii gives it, and its scales
  // and springs (the cube root of a0 once, not per contact and step).
  double like_reduced_radius_;
  jkr::Scales like_scales_;
  dominik_tielens::Params like_springs_;
};

// The JKR equilibrium scales of two like grains of the material (R_red = R_g / 2).
jkr::Scales like_grain_scales(const Material& material);

// The overlap of two like grains at rest in contact under the settings'
// law: the reference law's delta_equ, or JKR's delta_0 = a0^2 / (3 R_red)
// (jkr-dt) [m]. Either scales as R_red^(1/3) for other radii.
double resting_overlap(const Material& material, const ModelSettings& settings);

// Wada et al. (2007)'s time scale of a JKR contact of two like grains,
// t_c = sqrt(m_red delta_c / F_c) with m_red = m / 2 [s]; the law needs
// dt <= t_c / 20.
double jkr_contact_time(const Material& material);

// The speed below which two like grains that meet head-on stick without
// damping: the relative speed whose kinetic energy (m/4) v^2 is the energy
// the contact loses between forming at touching and breaking at -delta_c,
// U(break) - U(form) = 0.9355 F_c delta_c [m/s].
double jkr_sticking_speed(const Material& material);

}  // namespace dustsim
