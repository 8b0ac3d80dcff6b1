#pragma once
// Health checks of a running simulation, run every few thousand steps: a state
// that no physical run can reach stops the run with a diagnostic instead of
// producing NaN results.
#include "engine/simulation.hpp"

namespace dustsim {

struct GuardLimits {
  // An overlap beyond this fraction of the smaller radius means the contact
  // law has been overrun (at 85 m/s silica grains overlap by ~0.06 R).
  double max_overlap_fraction = 0.25;
  // Total energy may not rise above its initial value by more than this
  // fraction of the initial kinetic energy (integration error is ~1e-5 of it).
  double energy_growth_fraction = 0.01;
};

// Throws SimulationError naming the step, the grain(s) and the values.
void check_health(const Simulation& sim, double initial_total_energy, double initial_kinetic_energy,
                  const GuardLimits& limits = {});

}  // namespace dustsim
