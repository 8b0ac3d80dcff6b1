#include "experiments/collision_run.hpp"

#include <algorithm>

#include "analysis/fragments.hpp"

namespace dustsim {

ThermoRow thermo_row(const Simulation& sim, double initial_energy) {
  ThermoRow r;
  r.step = sim.steps();
  r.time = sim.time();
  const Energies e = sim.energies();
  r.kinetic_translational = e.translational;
  r.kinetic_rotational = e.rotational;
  r.contact_energy = e.contact;
  r.dissipated = initial_energy - e.total();
  const ContactList contacts = sim.contact_pairs();
  r.contacts = contacts.size();
  const Fragments f = find_fragments(sim.particles().size(), contacts);
  r.fragments = f.sizes.size();
  r.largest_fragment = f.sizes.empty() ? 0 : f.sizes[0];
  return r;
}

void run_collision(Simulation& sim, const RunSchedule& schedule, CollisionObserver& observer) {
  auto at_event = [&](std::uint64_t step) {
    if (step % schedule.thermo_every == 0 || step == schedule.total_steps)
      observer.on_thermo(sim, thermo_row(sim, schedule.initial_energy));
    if (std::binary_search(schedule.snapshot_steps.begin(), schedule.snapshot_steps.end(), step))
      observer.on_snapshot(sim, sim.time());
  };
  if (sim.steps() == 0) at_event(0);
  while (sim.steps() < schedule.total_steps) {
    // Run to the next thermo step, snapshot or poll, whichever comes first.
    std::uint64_t next = std::min(schedule.total_steps, (sim.steps() / schedule.thermo_every + 1) * schedule.thermo_every);
    next = std::min(next, (sim.steps() / kPollSteps + 1) * kPollSteps);
    const auto snap = std::upper_bound(schedule.snapshot_steps.begin(), schedule.snapshot_steps.end(), sim.steps());
    if (snap != schedule.snapshot_steps.end()) next = std::min(next, *snap);
    sim.run(next - sim.steps());
    at_event(sim.steps());
    observer.on_poll(sim);
  }
}

}  // namespace dustsim
