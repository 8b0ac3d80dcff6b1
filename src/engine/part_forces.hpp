#pragma once
// The contact forces of the listed pairs, part by part of a ForceSchedule
// (force_schedule.hpp: who evaluates which pair, so that any thread count gives
// the same bits), for any contact law (contact/contact_law.hpp): the pair path
// is written once here and instantiated per law (contact/contact_laws.hpp).
// A part's pairs go through the blocked kernel (contact_kernel.hpp); pairs
// across the periodic boundary through the law's one-contact evaluation.
//
// A law with per-pair state reads and advances its pairs' slots
// (pair_history.hpp), each written by the pair's one evaluator: the part
// that owns the pair, or, for face pairs and pairs across the periodic
// boundary, the thread that evaluates them before the sweep
// (evaluate_faces, evaluate_periodic_ahead).
#include <cstddef>
#include <optional>
#include <vector>

#include "contact/contact_law.hpp"
#include "contact/dissipation.hpp"
#include "state/box.hpp"
#include "engine/contact_kernel.hpp"
#include "engine/force_schedule.hpp"
#include "engine/pair_history.hpp"
#include "state/particles.hpp"
#include "engine/velocity_verlet.hpp"
#include "neighbor/verlet_list.hpp"

namespace dustsim {

// What an evaluation hands the pair path besides the grains: the law, its
// pairs' store (empty for a law without state), the time since the last
// evaluation (the time step; 0 at a set-up's evaluation) [s], and whether the
// step books its losses by mechanism (a law with state then keeps what the
// booking reads in its slots).
template <class Law>
struct LawStep {
  const Law& law;
  PairHistory<typename Law::PairState>& history;
  double dt;
  bool books_losses;
};

class PartForces {
 public:
  // For a new neighbour list: the schedule, its cross slots, a scratch slice
  // per thread (`threads` of them), and whether all grains are alike.
  void build(const VerletList& list, const Box& box, const Particles& p, int threads);

  const ForceSchedule& schedule() const { return schedule_; }
  int parts() const { return schedule_.parts(); }
  // Whether every grain has the same radius, mass and moment of inertia.
  bool like_grains() const { return uniform_.has_value(); }

  // Where part t's forces go: its slice of Particles::force and torque, or,
  // for forces used right after they are computed, the sweeping thread's
  // scratch slice that stays in cache (no store to and reload from memory).
  ForceSlice stored(Particles& p, int t) const {
    const std::size_t first = schedule_.part(t).first_grain;
    return {p.force.data() + first, p.torque.data() + first};
  }
  ForceSlice scratch(int thread) {
    const std::size_t offset = static_cast<std::size_t>(thread) * scratch_stride_;
    return {scratch_force_.data() + offset, scratch_torque_.data() + offset};
  }

  // Zeroes part t's forces in `out`, sums its pairs' contributions and fills
  // its cross slots; returns the contacts it evaluated (each contact once).
  // With `with_faces`, its face pairs' shares come from evaluate_faces.
  template <class Law>
  std::size_t evaluate(int t, const Particles& p, const LawStep<Law>& law, ForceSlice out, bool with_faces);
  // Adds the cross pairs' shares to part t's grains: after every part's
  // evaluate, their forces are then complete.
  void complete(int t, ForceSlice out) const;

  // Booking losses by mechanism (docs/model.md, "Energy by mechanism"), once
  // every part's forces are complete in p.force and p.torque and before any
  // grain is kicked: first each part's full-step velocities v + dt/2 F/m and
  // spins (prepare_full_step), then, once all parts have theirs, each adds
  // to `lost` the step's losses of its contacts: a law without state its
  // loss_rates times dt, through the block kernel; a law with state what
  // each contact's evaluation lost plus its work_lost at the full-step
  // velocities. Each contact is booked by one part (pairs within it, its
  // own_i pairs, its periodic pairs that write i), in list order: the same
  // sums for any thread count.
  void prepare_full_step(int t, const Particles& p, double dt);
  template <class Law>
  void book_losses(int t, const Particles& p, const LawStep<Law>& law, Dissipation& lost) const;

  // The pairs between the threads' runs of parts (split: thread k sweeps parts
  // [split[k], split[k + 1])), evaluated before each sweep: ThreadFaces.
  void find_faces(const std::vector<int>& split);
  std::size_t face_pairs() const { return faces_.size(); }
  // Evaluates face pairs [begin, end): grain i's share for evaluate, grain j's
  // to its cross slot. The same arithmetic as in evaluate: the same bits.
  template <class Law>
  void evaluate_faces(std::size_t begin, std::size_t end, const Particles& p, const LawStep<Law>& law);

  // A law with per-pair state: part t's pairs across the periodic boundary
  // that it owns (write_i), evaluated before the sweep (each slot then has
  // one writer); both parts of such a pair add the stored result in their
  // sweep. Before a set-up's evaluation every part's, before a step's sweep
  // each thread its parts'.
  template <class Law>
  void evaluate_periodic_ahead(int t, const Particles& p, const LawStep<Law>& law);
  std::size_t periodic_pairs() const { return periodic_pairs_; }

 private:
  // The block kernel over part t's pairs (both grains here, and i here up to `cut`).
  template <class Law>
  std::size_t evaluate_listed(int t, const Particles& p, const LawStep<Law>& law, ForceSlice out, std::size_t cut);
  // The face pairs' shares for part t's grains i, own_i pairs [cut, end).
  std::size_t add_face_shares(int t, ForceSlice out, std::size_t cut) const;
  // Part t's pairs across the periodic boundary, by the one-contact law.
  template <class Law>
  std::size_t evaluate_periodic(int t, const Particles& p, const LawStep<Law>& law, ForceSlice out) const;
  // A law with per-pair state: part t's contacts' losses (book_losses).
  template <class Law>
  void book_stateful(int t, const Particles& p, const LawStep<Law>& law, Dissipation& lost) const;

  ForceSchedule schedule_;
  // What the cross pairs (and face pairs) do to their grains j, by cross slot.
  std::vector<CrossShare> cross_;
  // The face pairs of the current split, what each does to its grain i, and
  // whether it was evaluated (bit 0) and is a contact after (bit 1).
  ThreadFaces faces_;
  std::vector<CrossShare> face_share_;
  std::vector<unsigned char> face_touching_;
  // A law with per-pair state: what each periodic pair did, by its slot less
  // the first periodic slot, and whether it is a contact after.
  std::vector<ContactForces> periodic_result_;
  std::vector<unsigned char> periodic_contact_;
  std::size_t periodic_pairs_ = 0;
  std::vector<Vec3> scratch_force_, scratch_torque_;  // a part's worth per thread
  std::size_t scratch_stride_ = 0;                     // the largest part's grains
  std::optional<UniformPair> uniform_;                 // set when all grains are alike
  std::vector<Vec3> full_velocity_, full_spin_;        // booking losses: every grain's full-step v, w
};

}  // namespace dustsim
