#pragma once
// The full contact law of SPEC 2: composes the force terms, each a pure
// function of the contact geometry and its own parameters, in a fixed order:
// normal repulsion, adhesion, sliding, rolling, twisting.
#include "contact/adhesion.hpp"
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
  ContactModel(const Material& material, const ModelSettings& settings);

  ContactForces evaluate(const ContactGeometry& g, const PairInertia& pair) const {
    double fn = normal_hertz::force(g, normal_);
    const double f_adh = adhesion::force(g.reduced_radius, adhesion_);
    if (adhesion_on_) fn -= f_adh;
    ContactForces out{fn * g.normal, {}, {}};
    if (!friction_on_) return out;

    const Vec3 f_t = sliding::force(g, pair, sliding_);
    out.force_i += f_t;
    // Torque of f_t about each centre, applied at the contact point:
    // on i, (-lever_i n) x f_t; on j, (lever_j n) x (-f_t).
    const Vec3 n_cross_ft = cross(g.normal, f_t);
    out.torque_i = -g.lever_i * n_cross_ft;
    out.torque_j = -g.lever_j * n_cross_ft;

    const Vec3 couple = rolling::torque(g, pair, f_adh, rolling_) + twisting::torque(g, pair, twisting_);
    out.torque_i += couple;
    out.torque_j -= couple;
    return out;
  }

  // Potential energy of a contact (elastic + adhesive) [J]; zero at touching.
  double contact_energy(double overlap, double reduced_radius) const {
    double u = normal_hertz::elastic_energy(overlap, reduced_radius, normal_);
    if (adhesion_on_) u += adhesion::energy(overlap, reduced_radius, adhesion_);
    return u;
  }

  const normal_hertz::Params& normal_params() const { return normal_; }
  const adhesion::Params& adhesion_params() const { return adhesion_; }
  const sliding::Params& sliding_params() const { return sliding_; }
  const rolling::Params& rolling_params() const { return rolling_; }
  const twisting::Params& twisting_params() const { return twisting_; }
  bool adhesion_on() const { return adhesion_on_; }
  bool friction_on() const { return friction_on_; }

 private:
  normal_hertz::Params normal_;
  adhesion::Params adhesion_;
  sliding::Params sliding_;
  rolling::Params rolling_;
  twisting::Params twisting_;
  bool adhesion_on_;
  bool friction_on_;
};

}  // namespace dustsim
