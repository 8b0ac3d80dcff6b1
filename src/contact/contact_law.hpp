#pragma once
// What the engine asks of a contact law (docs/architecture.md, "A contact
// law"). The engine's pair path (the blocked gather, the evaluation, the
// scatter into parts, the threads, the drift bounds, the face and periodic
// pairs, the per-pair history store) is written once and instantiated per law
// (engine/part_forces.cpp): the law is a template argument chosen once per run,
// never a virtual call per pair.
//
// A law declares
//   - its parameters and derived constants: built once from Material and
//     ModelSettings, validated there (InputError naming the key);
//   - `PairState`: what it keeps per pair between steps, or NoPairState. A law
//     with state gets one engine-owned slot per listed pair (PairHistory),
//     carried by the grains' ids across list rebuilds, re-sorts, removals and
//     checkpoints; a law without state pays nothing for it;
//   - `holding_range(R_red)`: how far beyond touching (negative overlap) a
//     contact may hold [m] (0: only overlapping pairs interact); the engine
//     requires a skin beyond it for the pairs' largest R_red;
//   - `time_step()`: the time step dt its rates are derived for
//     (model.time_step), which the engine integrates with;
//   - a law with state also: what a checkpoint keeps of a contact,
//     `kStateValues` numbers (`write_state`, `read_state`), and `restored(g,
//     state)`, the state read back completed at the checkpoint's geometry g
//     (the engine's history record, engine/simulation.hpp HistoryEntry, holds
//     the numbers, whatever the law);
//   - a law with state also: `Lanes<B>`, its state for a block of B contacts
//     as a structure of arrays (load, store, copy a lane), `pair_constants(R_red)`,
//     and `evaluate_lane` / `work_lost_lane` on lane k without branches, so
//     that the engine's loop over a block's lanes vectorizes
//     (engine/contact_kernel.hpp, evaluate_with_state, work_lost_with_state);
// and gives for a pair, from its ContactGeometry (contact/geometry.hpp):
//   - the force on i and the torques on i and j (ContactForces; on j the force
//     is minus that on i);
//   - the contact's energy relative to separated grains;
//   - its losses by mechanism (Dissipation), either as rates at the full-step
//     velocities (a law without state: `loss_rates`) or, for a law with state,
//     what its evaluation lost plus the work of its dissipative loads over the
//     step (`work_lost`).
#include <type_traits>

namespace dustsim {

// The per-pair state of a law that keeps none.
struct NoPairState {};

// Whether a law keeps state per pair (and so gets a history slot per listed pair).
template <class Law>
inline constexpr bool keeps_pair_state = !std::is_same_v<typename Law::PairState, NoPairState>;

}  // namespace dustsim
