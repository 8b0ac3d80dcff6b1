#pragma once
// The full contact law (docs/model.md, "Terms"; Ringl et al. 2012, ApJ 752:151,
// section 2): the force terms, each a pure function of the contact geometry and
// its own parameters, composed in a fixed order: normal repulsion, adhesion,
// sliding, rolling, twisting.
//
// Production evaluates ContactModel::evaluate for every listed pair lane by
// lane in the blocked kernel (src/engine/contact_kernel.cpp, evaluate_contacts),
// and directly for pairs across the periodic boundary (src/engine/part_forces.cpp,
// PartForces::evaluate_periodic).
#include "contact/adhesion.hpp"
#include "contact/contact_law.hpp"
#include "contact/geometry.hpp"
#include "contact/normal_hertz.hpp"
#include "contact/rolling.hpp"
#include "contact/sliding.hpp"
#include "contact/twisting.hpp"
#include "core/material.hpp"

namespace dustsim {

// What a contact does to its two grains. The force on j is -force_i (Newton's
// third law holds by construction); torque_i + torque_j + (x_i - x_j) x force_i = 0,
// so total angular momentum is conserved.
struct ContactForces {
  Vec3 force_i;
  Vec3 torque_i;
  Vec3 torque_j;
};

class ContactModel {
 public:
  // The terms' parameters, derived once; the switches of `settings` zero
  // their terms' constants (damping, friction) or the adhesion force.
  ContactModel(const Material& material, const ModelSettings& settings);

  // What the engine asks of a law (contact/contact_law.hpp): no state per
  // pair, contacts only while the grains overlap.
  static constexpr const char* kName = kRingl2012Law;
  using PairState = NoPairState;
  double holding_range(double) const { return 0.0; }

  // Branch-free, so that the kernel's vector lanes can run it.
  ContactForces evaluate(const ContactGeometry& g, const PairInertia& pair) const {
    const double f_adh = adhesion::force(g.reduced_radius, adhesion_);
    const double fn = normal_hertz::force(g, normal_) - adhesion_weight_ * f_adh;
    const Vec3 f_t = sliding::force(g, pair, sliding_);
    const Vec3 couple = rolling::torque(g, pair, f_adh, rolling_) + twisting::torque(g, pair, twisting_);
    // f_t acts at the contact point: its torque about the centre of i is
    // (-lever_i n) x f_t, about that of j (lever_j n) x (-f_t).
    const Vec3 n_cross_ft = cross(g.normal, f_t);
    return {fn * g.normal + f_t, couple - g.lever_i * n_cross_ft, -couple - g.lever_j * n_cross_ft};
  }

  // The rates at which a contact's dissipative terms take energy out of the
  // grains' motion [W] (docs/model.md, "Energy by mechanism"): each term's
  // force and torques as evaluate() computes them at geometry g (the step's
  // positions and half-step velocities), times the velocities of `full`, the
  // same positions with the full-step velocities (after the step's second
  // half kick). Velocity Verlet's kicks give a force F at step n + 1 the
  // work F . v(n + 1) dt exactly, so the rates times dt split the kinetic
  // energy the step's forces take into the terms' shares:
  //   damping   (f_rep - 4/3 M a delta) d(delta)/dt   (with the clip, what it leaves)
  //   sliding   -f_t . v_t      (f_t at the contact point: its torques included)
  //   rolling   -tau_r . w_rel
  //   twisting  -tau_tw . w_rel
  // The adhesion force depends on the overlap alone and takes nothing.
  struct LossRates {
    double damping = 0.0, sliding = 0.0, rolling = 0.0, twisting = 0.0;
  };
  // Branch-free, for the loss kernel's vector lanes.
  LossRates loss_rates(const ContactGeometry& g, const PairInertia& pair, const ContactGeometry& full) const {
    const double f_adh = adhesion::force(g.reduced_radius, adhesion_);
    const double f_damp = normal_hertz::force(g, normal_) - normal_hertz::elastic_force(g, normal_);
    return {f_damp * full.overlap_rate, -dot(sliding::force(g, pair, sliding_), full.tangential_velocity),
            -dot(rolling::torque(g, pair, f_adh, rolling_), full.relative_spin),
            -dot(twisting::torque(g, pair, twisting_), full.relative_spin)};
  }

  // Potential energy of a contact (elastic + adhesive) [J]; zero at touching.
  double contact_energy(double overlap, double reduced_radius) const {
    double u = normal_hertz::elastic_energy(overlap, reduced_radius, normal_);
    if (adhesion_on()) u += adhesion::energy(overlap, reduced_radius, adhesion_);
    return u;
  }

  const normal_hertz::Params& normal_params() const { return normal_; }
  const adhesion::Params& adhesion_params() const { return adhesion_; }
  const sliding::Params& sliding_params() const { return sliding_; }
  const rolling::Params& rolling_params() const { return rolling_; }
  const twisting::Params& twisting_params() const { return twisting_; }
  bool adhesion_on() const { return adhesion_weight_ != 0.0; }
  // dt [s]: the friction regularisation eta = c m / dt is derived for it, so the
  // engine integrates with this one (model.time_step).
  double time_step() const { return time_step_; }

 private:
  normal_hertz::Params normal_;
  // The surface energy also sets the rolling cap D_r = 2 f_adh xi, which stays
  // on when the adhesion force itself is switched off.
  adhesion::Params adhesion_;
  sliding::Params sliding_;
  rolling::Params rolling_;
  twisting::Params twisting_;
  // 1, or 0 when model.adhesion = false takes f_adh out of the normal force (a
  // factor rather than a branch: the kernel's vector lanes run evaluate()).
  double adhesion_weight_;
  double time_step_;
};

}  // namespace dustsim
