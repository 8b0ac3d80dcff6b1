#include "contact/jkr_dt_model.hpp"

#include <cmath>
#include <limits>

#include "contact/derived_constants.hpp"
#include "core/error.hpp"
#include "core/validate.hpp"

namespace dustsim {

jkr::Scales like_grain_scales(const Material& m) {
  return jkr::Scales::of(0.5 * m.grain_radius, m.reduced_modulus(), m.surface_energy);
}

JkrSpringsModel::JkrSpringsModel(const Material& m, const ModelSettings& s)
    : reduced_modulus_(m.reduced_modulus()),
      shear_modulus_(m.shear_modulus()),
      poisson_ratio_(m.poisson_ratio),
      surface_energy_(m.surface_energy),
      rolling_critical_(m.rolling_yield_distance),
      springs_(s.friction ? 1.0 : 0.0),
      damping_{normal_hertz::stiffness(m), s.damping ? m.damping_time : 0.0,
               -std::numeric_limits<double>::infinity()},
      time_step_(s.time_step),
      like_reduced_radius_(PairRadii::of(m.grain_radius, m.grain_radius).reduced_radius),
      like_scales_(scales_of(like_reduced_radius_)),
      like_springs_(springs_of(like_scales_, like_reduced_radius_)) {
  if (!s.adhesion)
    throw InputError("model.adhesion", "false",
                     "the jkr-dt law is adhesion itself (JKR); without it use model.contact = \"ringl2012\"");
  if (!(m.surface_energy > 0.0))
    throw InputError("material.surface_energy", format_value(m.surface_energy),
                     "must be > 0 for the jkr-dt law (JKR contacts need a surface energy)");
  const jkr::Scales like = like_grain_scales(m);
  const double t_c = jkr_contact_time(m);
  if (s.time_step > t_c / 20.0 && !s.allow_large_time_step)
    throw InputError("model.time_step", format_value(s.time_step),
                     "must be <= " + format_value(t_c / 20.0) +
                         " s, a twentieth of the JKR contact time sqrt(m_red delta_c / F_c) = " + format_value(t_c) +
                         " s (set model.allow_large_time_step = true to force)");
  if (!(m.rolling_yield_distance < like.equilibrium_radius))
    throw InputError("material.rolling_yield_distance", format_value(m.rolling_yield_distance),
                     "the jkr-dt law's critical rolling displacement must be below the equilibrium contact radius "
                     "a0 = " + format_value(like.equilibrium_radius) + " m of two grains");
}

jkr::Scales JkrSpringsModel::scales_of(double reduced_radius) const {
  return jkr::Scales::of(reduced_radius, reduced_modulus_, surface_energy_);
}

dominik_tielens::Params JkrSpringsModel::springs_of(const jkr::Scales& s, double reduced_radius) const {
  return dominik_tielens::Params::of(shear_modulus_, poisson_ratio_, s.equilibrium_radius, s.pull_off_force,
                                reduced_radius, rolling_critical_);
}

jkr::Scales JkrSpringsModel::scales(double reduced_radius) const {
  return reduced_radius == like_reduced_radius_ ? like_scales_ : scales_of(reduced_radius);
}

dominik_tielens::Params JkrSpringsModel::springs(const jkr::Scales& s, double reduced_radius) const {
  return reduced_radius == like_reduced_radius_ ? like_springs_ : springs_of(s, reduced_radius);
}

ContactForces JkrSpringsModel::evaluate(const ContactGeometry& g, const PairInertia&, double dt, bool& formed,
                                        JkrSpringsContact& c) const {
  JkrSpringsLanes<1> lane;
  lane.load(0, c, formed);
  const ContactForces f = evaluate_lane(g, pair_constants(g.reduced_radius), dt, lane, 0);
  formed = lane.store(0, c);
  return f;
}

Dissipation JkrSpringsModel::work_lost(const ContactGeometry& g, const JkrSpringsContact& c, double dt) const {
  JkrSpringsLanes<1> lane;
  lane.load(0, c, true);
  return work_lost_lane(g, pair_constants(g.reduced_radius), dt, lane, 0);
}

dominik_tielens::SpringEnergies JkrSpringsModel::spring_energies(const ContactGeometry& g, const JkrSpringsContact& c) const {
  if (!springs_on()) return {};
  return dominik_tielens::energies(c.springs, springs(scales(g.reduced_radius), g.reduced_radius), g.normal, g.radius_i,
                              g.radius_j, g.reduced_radius);
}

JkrSpringsContact JkrSpringsModel::restored(const ContactGeometry& g, const JkrSpringsContact& c) const {
  JkrSpringsContact out = c;
  out.stored = spring_energies(g, c);
  return out;
}

Dissipation JkrSpringsModel::break_up(const ContactGeometry& g, const JkrSpringsContact& c) const {
  return break_losses(scales(g.reduced_radius), c.stored, spring_energies(g, c));
}

double JkrSpringsModel::contact_energy(const ContactGeometry& g, const JkrSpringsContact& c) const {
  const jkr::Scales s = scales(g.reduced_radius);
  return jkr::energy(jkr::contact_radius(g.overlap, s), s) + spring_energies(g, c).total();
}

double resting_overlap(const Material& m, const ModelSettings& s) {
  return s.contact == kJkrSpringsLaw ? like_grain_scales(m).equilibrium_overlap() : derive(m).equilibrium_overlap;
}

double jkr_contact_time(const Material& m) {
  const jkr::Scales s = like_grain_scales(m);
  return std::sqrt(0.5 * derive(m).grain_mass * s.critical_separation / s.pull_off_force);
}

double jkr_sticking_speed(const Material& m) {
  const jkr::Scales s = like_grain_scales(m);
  const double lost = jkr::energy(jkr::breaking_radius(s), s) - jkr::energy(jkr::forming_radius(s), s);
  return std::sqrt(4.0 * lost / derive(m).grain_mass);
}

}  // namespace dustsim
