#pragma once
// The engine's settings (the [engine] section of docs/config.md), apart from
// the engine, so that reading a configuration does not pull it in.

namespace dustsim {

// The engine's own settings; the time step is the contact model's
// (ContactModel::time_step: its friction regularisation is derived for it).
struct SimulationSettings {
  double skin = 0.2e-6;       // Verlet skin [m]
  int threads = 1;            // OpenMP threads for forces and integration; 0: all available cores
  // Reorder the grains along a space-filling curve at every neighbour-list
  // build (spatial_order.hpp): much faster for clusters stored in growth order.
  // Grain indices then change (at construction, refresh() and rebuilds, never
  // within a step); Particles::id stays with the grain.
  bool sort_grains = true;
  // Book the losses by mechanism (Simulation::dissipated;
  // output.energy_by_mechanism), for either law: the motion's bits stay the
  // same, a step costs more (the reference law 2.4 times, jkr-dt 1.5 times).
  bool energy_by_mechanism = false;
};

}  // namespace dustsim
