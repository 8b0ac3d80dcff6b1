#pragma once
// The engine: neighbour list + contact forces + velocity Verlet
// (velocity_verlet.hpp), step after step, for any contact law of the registry
// (contact/contact_laws.hpp), chosen once per run. The forces are evaluated
// part by part of the grains (part_forces.hpp); on several threads each sweeps
// its own run of parts (thread_schedule.hpp), with the same bits for any
// thread count. A law with per-pair state keeps it in the engine's store
// (pair_history.hpp), carried by grain ids across rebuilds and checkpoints.
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "contact/contact_laws.hpp"
#include "state/box.hpp"
#include "engine/drift_bound.hpp"
#include "engine/pair_history.hpp"
#include "engine/part_forces.hpp"
#include "engine/simulation_settings.hpp"
#include "state/particles.hpp"
#include "engine/thread_schedule.hpp"
#include "engine/thread_team.hpp"
#include "engine/velocity_verlet.hpp"
#include "neighbor/verlet_list.hpp"

namespace dustsim {

struct Energies {
  double translational = 0.0;  // sum 1/2 m v^2 [J]
  double rotational = 0.0;     // sum 1/2 I w^2 [J]
  double contact = 0.0;        // elastic + adhesive energy of all contacts [J]
  double total() const { return translational + rotational + contact; }
};


// A formed contact as a checkpoint keeps it, under any law with per-pair
// state: its grains' ids, lower first, and the law's kStateValues numbers of
// its state as that pair (lower id as i) sees it (Law::write_state).
struct HistoryEntry {
  std::uint32_t id_lo, id_hi;
  std::vector<double> values;
};

class Simulation {
 public:
  // A run of `particles` in `box` under `law`, integrated with the law's time
  // step (model.time_step). Throws InputError (engine.skin) unless the skin
  // exceeds how far beyond touching the law holds a contact of the largest
  // grains (JkrSpringsModel: the JKR critical separation).
  Simulation(Particles particles, Box box, ContactLaw law, SimulationSettings settings);

  // A run continued from a checkpoint: the particles carry the forces and
  // torques of the step they were saved at, and the neighbour list is rebuilt
  // from the positions of its last build, so the run goes on bit for bit as if
  // it had never stopped.
  struct Restart {
    std::uint64_t steps;
    std::vector<Vec3> reference_positions;
    // The formed contacts of a law with per-pair state (history_entries()).
    std::vector<HistoryEntry> history = {};
    Dissipation dissipated = {};
    // Neighbour-list builds up to the checkpoint, its own list's included
    // (0: not recorded; the count then starts again at the restart's build).
    std::uint64_t neighbor_builds = 0;
  };
  Simulation(Particles particles, Box box, ContactLaw law, SimulationSettings settings, const Restart& restart);

  // Advances by `steps` time steps.
  void run(std::uint64_t steps);
  void step();

  const Particles& particles() const { return particles_; }
  // Mutable access for set-up; call refresh() after changing positions or velocities.
  Particles& particles() { return particles_; }
  // Rebuilds the neighbour list and recomputes forces for the current state.
  void refresh();
  // Takes the grains flagged in `remove` (one flag per grain, by index) out of
  // the run, between runs. They must touch none of the grains kept (whole
  // fragments: an open boundary's escapes): the kept grains keep their forces,
  // so the run goes on as it would have without the others.
  void remove_grains(const std::vector<unsigned char>& remove);

  const Box& box() const { return box_; }
  // The law's registry name (model.contact).
  std::string law_name() const;
  // Whether the law keeps state per pair (its contacts may hold apart).
  bool keeps_pair_state() const;
  const VerletList& neighbors() const { return neighbors_; }
  double time_step() const { return time_step_; }
  int threads() const { return settings_.threads; }
  double time() const { return static_cast<double>(steps_) * time_step(); }
  // Energy taken out of the grains' motion since the start, by mechanism [J]
  // (docs/model.md, "Energy by mechanism"): booked step by step when
  // energy_by_mechanism is set, for every law (else zero; the reference
  // law's: each step's loss rates at x(t + dt) and the full-step velocities,
  // times dt). Kept by checkpoints (Restart::dissipated).
  const Dissipation& dissipated() const { return dissipated_; }
  bool books_losses() const { return books_losses_; }
  std::uint64_t steps() const { return steps_; }
  // Contacts found by the last force evaluation: overlapping pairs, or the
  // formed contacts of a law with per-pair state (which may hold apart).
  std::size_t contact_count() const { return contacts_; }
  // The formed contacts by grain id, as a checkpoint keeps them (a law with
  // per-pair state of type JkrSpringsContact; empty otherwise).
  std::vector<HistoryEntry> history_entries() const;
  // The state of the formed contact of the grains with ids a and b under a
  // law whose PairState is State, or null.
  template <class State>
  const State* pair_state(std::uint32_t id_a, std::uint32_t id_b) const;

  Energies energies() const;
  // Pairs (i < j) in contact now: overlapping, or formed (a law with state).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> contact_pairs() const;

 private:
  // What the threads of a run share beyond the engine's state: per part,
  // whether its grains moved beyond skin/2 (step s writes moved[s % 2], step
  // s + 1 reads it: two sets, so that a thread starting step s + 1 cannot
  // overwrite a flag another is still reading) and its contacts.
  struct RunFlags {
    void fit(int parts) {
      for (std::vector<unsigned char>& m : moved) m.resize(parts, 0);
      contacts.resize(parts, 0);
      lost.assign(parts, Dissipation{});
    }
    std::vector<unsigned char> moved[2];
    std::vector<std::size_t> contacts;
    // Per part, the losses of its contacts in this run (one writer each,
    // summed in part order at the run's end: the same bits for any thread count).
    std::vector<Dissipation> lost;
  };

  // A law and its pairs' store (empty for a law without state), one per law
  // of the registry: the run's is chosen once, by the law it was given.
  template <class Law>
  struct LawRun {
    Law law;
    PairHistory<typename Law::PairState> history;
  };
  template <class Laws>
  struct RunsOf;
  template <class... Laws>
  struct RunsOf<std::variant<Laws...>> {
    using type = std::variant<LawRun<Laws>...>;
  };
  using AnyRun = typename RunsOf<ContactLaw>::type;
  static AnyRun run_of(const ContactLaw& law);

  // What both constructors check and set: the thread count, a skin beyond
  // the law's holding range (InputError engine.skin), the time step.
  void start();
  // Rebuilds the neighbour list from the current positions, and the schedule.
  void rebuild();
  // The force schedule and the drift bounds for the current neighbour list,
  // the pairs' store carried to it.
  void reschedule();
  // A law with state: the formed contacts the new schedule lacks broke in the
  // drift (their losses booked), unless their grains left the run.
  template <class Law>
  void carry_history(LawRun<Law>& run);
  // Every grain's complete forces and torques (set-up and refresh).
  template <class Law>
  void compute_forces(LawRun<Law>& run);
  template <class Law>
  void run_law(LawRun<Law>& run, std::uint64_t steps);
  // The steps of a run, by every thread of the team.
  template <class Law>
  void run_steps(const LawStep<Law>& law, std::uint64_t steps, ThreadTeam& team, RunFlags& flags);
  // The pairs evaluated before a sweep: face pairs and (a law with state)
  // periodic pairs; every thread is done with them before any grain moves.
  template <class Law>
  void evaluate_ahead(const LawStep<Law>& law, ThreadTeam& team);
  // One step's forces and moves on this thread's parts.
  template <class Law>
  void sweep(const LawStep<Law>& law, bool last, ThreadTeam& team, std::vector<unsigned char>& moved,
             std::vector<std::size_t>& contacts);
  // sweep() when the losses are booked by mechanism.
  template <class Law>
  void sweep_booking_losses(const LawStep<Law>& law, bool last, ThreadTeam& team, std::vector<unsigned char>& moved,
                            std::vector<std::size_t>& contacts, std::vector<Dissipation>& lost);
  // Part t's kicks and drift: with `finish_step`, the cross shares complete its
  // forces (unless `completed`: they are in) and the half kick that ends a
  // step comes before the one that starts the next; then x += dt v. True if
  // a grain of the part moved beyond skin/2 since the last build.
  bool kick_and_drift(int t, ForceSlice forces, bool finish_step, bool completed = false);
  // The half kick that ends the last step of a run (`completed`: the cross
  // shares are in already).
  void final_kick(int t, ForceSlice forces, bool completed);
  // A restart's neighbour list: rebuilt from the checkpoint's reference
  // positions (the same list), its build count continued.
  void restore_neighbors(const Restart& restart);
  // The sum of the contacts' energies (the law's contact_energy) [J].
  template <class Law>
  double contact_energy(const LawRun<Law>& run) const;
  // A restart's formed contacts into the store (std::invalid_argument if
  // one's pair is not listed).
  void restore_history(const std::vector<HistoryEntry>& entries);

  Particles particles_;
  Box box_;
  AnyRun run_;
  SimulationSettings settings_;
  VerletList neighbors_;
  double time_step_ = 0.0;
  bool books_losses_ = false;
  std::uint64_t steps_ = 0;
  std::size_t contacts_ = 0;
  Dissipation dissipated_;
  PartForces forces_;
  DriftBounds drift_;
  ThreadSchedule threads_;
  RunFlags flags_;  // kept from run to run (no allocation per run)
};

template <class State>
const State* Simulation::pair_state(std::uint32_t id_a, std::uint32_t id_b) const {
  return std::visit(
      [&](const auto& run) -> const State* {
        using Law = std::decay_t<decltype(run.law)>;
        if constexpr (std::is_same_v<typename Law::PairState, State>) return run.history.find(id_a, id_b);
        else return nullptr;
      },
      run_);
}

}  // namespace dustsim
