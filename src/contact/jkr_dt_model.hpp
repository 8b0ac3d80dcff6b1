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

// The law's per-pair state for a block of B contacts, one array per
// quantity (structure of arrays), so that JkrSpringsModel::evaluate_lane
// vectorizes across the lanes: the engine loads each contact's state into a
// lane, evaluates every lane, and stores the lanes back
// (engine/contact_kernel.hpp, evaluate_with_state).
template <int B>
struct JkrSpringsLanes {
  alignas(64) double formed[B];  // 1: a formed contact, 0: none
  alignas(64) double pix[B], piy[B], piz[B], pjx[B], pjy[B], pjz[B], twist[B];  // the springs (dominik_tielens::State)
  alignas(64) double stored_sliding[B], stored_rolling[B], stored_twisting[B];  // their energies [J]
  // The evaluation's other results (JkrSpringsContact::damping_force, lost).
  alignas(64) double damping_force[B];
  alignas(64) double lost_sliding[B], lost_rolling[B], lost_twisting[B], lost_forming[B], lost_breaking[B];

  // Lane k takes contact c; a slot without a formed contact gets unit
  // pointers along x (not read, but finite in the lane's arithmetic).
  void load(int k, const JkrSpringsContact& c, bool is_formed) {
    formed[k] = is_formed ? 1.0 : 0.0;
    const dominik_tielens::State st = is_formed ? c.springs : dominik_tielens::State::formed({1.0, 0.0, 0.0});
    set_springs(k, st);
    const dominik_tielens::SpringEnergies e = is_formed ? c.stored : dominik_tielens::SpringEnergies{};
    stored_sliding[k] = e.sliding;
    stored_rolling[k] = e.rolling;
    stored_twisting[k] = e.twisting;
    damping_force[k] = is_formed ? c.damping_force : 0.0;
  }
  // Lane k back into contact c (its springs only while formed; their stored
  // energies, the damping force and the losses only for a step that books
  // them, `with_losses`: nothing but the booking reads them); whether it is
  // formed.
  bool store(int k, JkrSpringsContact& c, bool with_losses = true) const {
    const bool is_formed = formed[k] != 0.0;
    if (is_formed) c.springs = springs(k);
    if (!with_losses) return is_formed;
    if (is_formed) c.stored = stored(k);
    c.damping_force = damping_force[k];
    c.lost = {};
    c.lost.sliding = lost_sliding[k];
    c.lost.rolling = lost_rolling[k];
    c.lost.twisting = lost_twisting[k];
    c.lost.forming = lost_forming[k];
    c.lost.breaking = lost_breaking[k];
    return is_formed;
  }
  // Lane `to` repeats lane `from`'s state (the padding of a block).
  void copy(int from, int to) {
    for (double* a :
         {formed, pix, piy, piz, pjx, pjy, pjz, twist, stored_sliding, stored_rolling, stored_twisting, damping_force})
      a[to] = a[from];
  }

  dominik_tielens::State springs(int k) const {
    return {{pix[k], piy[k], piz[k]}, {pjx[k], pjy[k], pjz[k]}, twist[k]};
  }
  void set_springs(int k, const dominik_tielens::State& st) {
    pix[k] = st.pointer_i.x;
    piy[k] = st.pointer_i.y;
    piz[k] = st.pointer_i.z;
    pjx[k] = st.pointer_j.x;
    pjy[k] = st.pointer_j.y;
    pjz[k] = st.pointer_j.z;
    twist[k] = st.twist;
  }
  dominik_tielens::SpringEnergies stored(int k) const { return {stored_sliding[k], stored_rolling[k], stored_twisting[k]}; }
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
  template <int B>
  using Lanes = JkrSpringsLanes<B>;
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
  // The one-contact form of evaluate_lane (a block of one).
  ContactForces evaluate(const ContactGeometry& g, const PairInertia& pair, double dt, bool& formed,
                         JkrSpringsContact& contact) const;

  // What a pair of reduced radius R_red [m] evaluates with: its JKR scales
  // and spring constants (those of like grains computed once).
  struct PairConstants {
    jkr::Scales scales;
    dominik_tielens::Params springs;
  };
  PairConstants pair_constants(double reduced_radius) const {
    const jkr::Scales s = scales(reduced_radius);
    return {s, springs(s, reduced_radius)};
  }

  // The same for lane k of a block (JkrSpringsLanes), with the pair's
  // constants c (pair_constants(R_red)): no branches, so that a loop over the
  // lanes vectorizes. Every case (a contact forming, formed, breaking, or
  // none) is computed and the lane keeps its own.
  template <class Block>
  ContactForces evaluate_lane(const ContactGeometry& g, const PairConstants& c, double dt, Block& lanes, int k) const;

  // The rest of a step's losses of a formed contact: minus the work over dt of
  // the damping force and of each spring's loads (from its state after
  // evaluate), at geometry `full_step` (the step's positions, the grains'
  // full-step velocities). Velocity Verlet's two half kicks with a force F
  // evaluated at x(t + dt) (this step's second, the next step's first)
  // change the kinetic energy by exactly F . v(t + dt) dt in all; the booked
  // sum differs from the kinetic energy's change by the half kicks at a
  // run's two ends, bounded (about F v dt / 2 a contact). The one-contact
  // form of work_lost_lane.
  Dissipation work_lost(const ContactGeometry& full_step, const JkrSpringsContact& contact, double dt) const;

  // The same for the formed contact in lane k of a block (its springs and
  // damping force as JkrSpringsLanes::load gives them), with the pair's
  // constants c; no branches.
  template <class Block>
  Dissipation work_lost_lane(const ContactGeometry& full_step, const PairConstants& c, double dt, const Block& lanes,
                             int k) const;

  // The losses of a contact that breaks at geometry g: JKR's U at the break
  // (0.0889 F_c delta_c) and its springs' energy now, as breaking, and each
  // spring's fall of energy since its last evaluation [J].
  Dissipation break_up(const ContactGeometry& g, const JkrSpringsContact& contact) const;

  // A checkpoint's record of a contact (contact/contact_law.hpp): its
  // springs, n_i (3), n_j (3) and phi, as kStateValues numbers, and the
  // contact they give back (its energies left for `restored`).
  static constexpr std::size_t kStateValues = 7;
  static void write_state(const JkrSpringsContact& contact, double* values) {
    const dominik_tielens::State& s = contact.springs;
    const double v[kStateValues] = {s.pointer_i.x, s.pointer_i.y, s.pointer_i.z, s.pointer_j.x,
                                    s.pointer_j.y, s.pointer_j.z, s.twist};
    for (std::size_t k = 0; k < kStateValues; ++k) values[k] = v[k];
  }
  static JkrSpringsContact read_state(const double* v) {
    return {dominik_tielens::State{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}, v[6]}, {}};
  }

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
  // Each spring's fall of stored energy from `before` to `now` [J]: what its
  // yields took out in between.
  static Dissipation falls(const dominik_tielens::SpringEnergies& before, const dominik_tielens::SpringEnergies& now) {
    Dissipation lost;
    lost.sliding = before.sliding - now.sliding;
    lost.rolling = before.rolling - now.rolling;
    lost.twisting = before.twisting - now.twisting;
    return lost;
  }
  // A contact that breaks holding spring energies `held` (stored `before` at
  // its last evaluation): the springs' fall up to now, and as breaking JKR's
  // U at the break (0.0889 F_c delta_c) and the springs' energy [J].
  static Dissipation break_losses(const jkr::Scales& s, const dominik_tielens::SpringEnergies& before,
                                  const dominik_tielens::SpringEnergies& held) {
    Dissipation lost = falls(before, held);
    lost.breaking = jkr::energy(jkr::breaking_radius(s), s) + held.total();
    return lost;
  }

  // The scales and springs of a pair of reduced radius R_red, computed.
  jkr::Scales scales_of(double reduced_radius) const;
  dominik_tielens::Params springs_of(const jkr::Scales& s, double reduced_radius) const;

  double reduced_modulus_;     // E* [Pa]
  double shear_modulus_;       // G [Pa]
  double poisson_ratio_;       // nu [-]
  double surface_energy_;      // gamma [J/m^2]
  double rolling_critical_;    // xi_crit [m]
  // model.friction as 1.0 or 0.0: the lanes compare it (a bool member kept
  // their loop from vectorizing).
  double springs_;
  bool springs_on() const { return springs_ != 0.0; }
  normal_hertz::Params damping_;  // 4/3 E* and A (damping only)
  double time_step_;
  // Like grains of the material: R_red as PairRadii gives it, and its scales
  // and springs (the cube root of a0 once, not per contact and step).
  double like_reduced_radius_;
  jkr::Scales like_scales_;
  dominik_tielens::Params like_springs_;
};

template <class Block>
ContactForces JkrSpringsModel::evaluate_lane(const ContactGeometry& g, const PairConstants& c, double dt, Block& l,
                                             int k) const {
  namespace dtl = dominik_tielens;
  const jkr::Scales& s = c.scales;
  const dtl::Params& sp = c.springs;
  const bool was_formed = l.formed[k] != 0.0;
  // Touching: the contact forms at once with a finite radius. Pulled past
  // -delta_c: it breaks with what it still holds.
  // (& and | rather than && and ||: no short-circuit branches in the lanes.)
  const bool forming = !was_formed & (g.overlap > 0.0);
  const bool breaking = was_formed & !jkr::holds(g.overlap, s);
  const bool formed = forming | (was_formed & !breaking);
  // A formed contact's pointers turn with its grains; a new one starts unstretched.
  dtl::State springs = l.springs(k);
  dtl::advance(springs, g.spin_i, g.spin_j, g.normal, dt);
  // (dtl::State::formed, written out: n_i = -n, n_j = +n, no twist.)
  springs = {select(forming, -g.normal, springs.pointer_i), select(forming, g.normal, springs.pointer_j),
             forming ? 0.0 : springs.twist};
  const dtl::SpringEnergies before = forming ? dtl::SpringEnergies{} : l.stored(k);

  const double a = jkr::contact_radius(g.overlap, s);
  const double damping = normal_hertz::damping_force(a, g.overlap_rate, damping_);
  ContactForces f{(jkr::force(a, s) + damping) * g.normal, {}, {}};
  // What the springs hold as the contact breaks (before any yield), and after
  // their yield. Computed whether model.friction is on or not, and kept only
  // where it is (a branch here would keep the loop from vectorizing).
  const bool on = springs_on();
  const dtl::SpringEnergies pulled = dtl::energies(springs, sp, g.normal, g.radius_i, g.radius_j, g.reduced_radius);
  dtl::State yielded = springs;
  dtl::yield(yielded, sp, g.normal, g.radius_i, g.radius_j, g.reduced_radius);
  const dtl::SpringEnergies after = dtl::energies(yielded, sp, g.normal, g.radius_i, g.radius_j, g.reduced_radius);
  const dtl::Loads loads = dtl::loads(yielded, sp, g.normal, g.distance, g.radius_i, g.radius_j, g.reduced_radius);
  const dtl::SpringEnergies held = on ? pulled : dtl::SpringEnergies{};
  const dtl::SpringEnergies now = on ? after : dtl::SpringEnergies{};
  springs = {select(on, yielded.pointer_i, springs.pointer_i), select(on, yielded.pointer_j, springs.pointer_j),
             on ? yielded.twist : springs.twist};
  f.force_i = select(on, f.force_i + loads.force_i, f.force_i);
  f.torque_i = select(on, loads.torque_i, Vec3{});
  f.torque_j = select(on, loads.torque_j, Vec3{});
  // Each spring's fall of energy since the last evaluation (its yields), and
  // for a contact that breaks what it still held; forming releases -U (U < 0
  // at touching), except at a set-up's evaluation (dt = 0: the contact is
  // part of the initial state).
  const Dissipation fell = falls(before, now);
  const Dissipation broke = break_losses(s, before, held);
  l.lost_sliding[k] = breaking ? broke.sliding : formed ? fell.sliding : 0.0;
  l.lost_rolling[k] = breaking ? broke.rolling : formed ? fell.rolling : 0.0;
  l.lost_twisting[k] = breaking ? broke.twisting : formed ? fell.twisting : 0.0;
  l.lost_breaking[k] = breaking ? broke.breaking : 0.0;
  l.lost_forming[k] = (forming & (dt > 0.0)) ? -jkr::energy(a, s) : 0.0;
  l.damping_force[k] = formed ? damping : 0.0;
  l.formed[k] = formed ? 1.0 : 0.0;
  l.set_springs(k, springs);
  l.stored_sliding[k] = now.sliding;
  l.stored_rolling[k] = now.rolling;
  l.stored_twisting[k] = now.twisting;
  const Vec3 none{};
  return {select(formed, f.force_i, none), select(formed, f.torque_i, none), select(formed, f.torque_j, none)};
}

template <class Block>
Dissipation JkrSpringsModel::work_lost_lane(const ContactGeometry& g, const PairConstants& c, double dt,
                                            const Block& l, int k) const {
  namespace dtl = dominik_tielens;
  Dissipation lost;
  // The damping force f n on i does work f n . (v_i - v_j) = -f d(delta)/dt.
  lost.damping = l.damping_force[k] * g.overlap_rate * dt;
  const dtl::State springs = l.springs(k);
  const dtl::Displacements d = dtl::displacements(springs, g.normal, g.radius_i, g.radius_j, g.reduced_radius);
  const dtl::Loads sliding = dtl::sliding_loads(springs, c.springs, d, g.distance, g.radius_i, g.radius_j);
  const dtl::Loads rolling = dtl::rolling_loads(springs, c.springs, d, g.reduced_radius);
  const dtl::Loads twisting = dtl::twisting_loads(c.springs, d, g.normal);
  const bool on = springs_on();
  lost.sliding = on ? -sliding.power(g.relative_velocity, g.spin_i, g.spin_j) * dt : 0.0;
  lost.rolling = on ? -rolling.power(g.relative_velocity, g.spin_i, g.spin_j) * dt : 0.0;
  lost.twisting = on ? -twisting.power(g.relative_velocity, g.spin_i, g.spin_j) * dt : 0.0;
  return lost;
}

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
