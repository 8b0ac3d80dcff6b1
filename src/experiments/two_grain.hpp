#pragma once
// Two-grain experiments that validate the contact law (docs/model.md): a binary
// collision (restitution, contact time, sticking) and the break-up of a bound
// dimer (fragmentation velocity v_frag).
#include <optional>

#include "contact/jkr_dt_model.hpp"
#include "core/material.hpp"

namespace dustsim {

struct PairCollisionSpec {
  double speed = 1.0;          // relative approach speed v [m/s]
  double offset = 0.0;         // impact parameter: distance between the lines of motion [m], < 2R
  double max_time = 1e-6;      // give up (and call the pair stuck) after this long in contact [s]
  bool allow_long_run = false; // run above kMaxRunSteps steps (io/config.hpp; run.allow_long_run)
};

struct PairCollisionResult {
  bool touched = false;          // the grains met
  bool stuck = false;            // still in contact after max_time
  double restitution = 0.0;      // v_n(out) / v_n(in); 0 when stuck
  double normal_speed_in = 0.0;  // approach speed along the contact normal at first touch [m/s]
  double normal_speed_out = 0.0; // separation speed along the normal at release [m/s]
  double tangential_speed_out = 0.0;  // tangential contact-point speed at release [m/s]
  double contact_time = 0.0;     // from first touch to release, zero crossings of delta interpolated [s]
  double max_overlap = 0.0;      // [m]
  double kinetic_energy_in = 0.0;   // [J]
  double kinetic_energy_out = 0.0;  // translational + rotational, at the end [J]
  double spin_out = 0.0;         // |w| of grain 0 at the end [rad/s]
  double time_step = 0.0;        // dt used [s]
  // The energy lost by mechanism [J] (docs/model.md, "Energy by mechanism").
  std::optional<Dissipation> dissipated;
};

// Two like grains approach head-on (offset 0) or off-centre at relative speed v,
// each at +-v/2 along x, starting 1e-3 R apart, in a box far larger than the pair.
PairCollisionResult run_pair_collision(const Material& material, const ModelSettings& settings,
                                       const PairCollisionSpec& spec);

// The v_frag search's run time per trial [s].
inline constexpr double kDimerRunTime = 1e-6;

// True if a resting dimer at the equilibrium overlap delta_equ, whose grains are
// given speeds +-v/2 apart along their axis, opens (delta < 0) within max_time.
bool dimer_splits(const Material& material, const ModelSettings& settings, double relative_speed,
                  double max_time = kDimerRunTime);

struct FragmentationVelocity {
  double relative = 0.0;   // v_frag: midpoint of the final bracket [m/s]
  double low = 0.0;        // largest tested relative speed that did not split [m/s]
  double high = 0.0;       // smallest tested relative speed that split [m/s]
  double per_grain = 0.0;  // v_frag / 2: each grain's speed in the centre-of-mass frame [m/s]
  double break_energy = 0.0;  // E_break = m/4 v_frag^2 [J]
  int runs = 0;            // two-grain runs used
};

inline constexpr const char* kFragmentationVelocityDefinition =
    "v_frag is the smallest relative speed that splits a resting bound dimer: two grains at "
    "the equilibrium overlap delta_equ, at rest, are given velocities +v/2 and -v/2 along the "
    "line of centres, away from each other; the dimer splits if the overlap becomes negative "
    "within the run time. Found by bisection over such two-grain runs with the full contact "
    "law (adhesion, damping, friction). E_break = (m/4) v_frag^2 is the kinetic energy of the "
    "relative motion (reduced mass m/2).";

// Bisection to relative precision rel_tol on the bracket. Refused (InputError
// naming model.time_step) where the search could take more than kMaxRunSteps
// steps (io/config.hpp), unless allow_long_run.
FragmentationVelocity find_fragmentation_velocity(const Material& material, const ModelSettings& settings,
                                                  double rel_tol = 1e-4, bool allow_long_run = false);

}  // namespace dustsim
