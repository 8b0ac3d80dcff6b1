#pragma once
// Who evaluates which listed pair, so that threads never write the same grain
// and the result does not depend on the number of threads.
//
// The grains (sorted along a space-filling curve, so index ranges are compact
// regions of space) are split into contiguous index ranges, "parts", of about
// kGrainsPerPart grains; their number depends on the grain count only, never
// on the threads. Threads take parts one at a time (dynamic scheduling: a
// slower core simply does fewer). A part writes forces only to its own grains:
//   - a pair with both grains in the part is evaluated by it and written to both;
//   - a pair across two parts is evaluated by the part owning i, which writes
//     i's share and leaves j's share in a cross slot; after all parts are done,
//     the part owning j adds the slots of its incoming pairs, in a fixed order.
// Every grain's forces are therefore summed in the same order whichever thread
// does the work: runs are bit-identical for any thread count. No atomics, no
// per-thread force arrays.
//
// A step can then run as one sweep over the parts (Simulation::run; on
// threads, each thread sweeps its run of parts): a part's forces read the
// positions of its own grains and of later parts' only (cross pairs are
// evaluated by the earlier part), so right after part t's forces, once every
// part that reads t's grains is done with this step (earlier parts of the same
// sweep; later parts read t only through periodic pairs), t can kick and drift
// to the next step while its data is still in cache.
// ForcePart::moves_after_forces says when; the other parts move after the
// sweep (on threads, after all threads are done with their forces).
//
// Pairs whose minimum image crosses the periodic boundary keep the image shift
// found at the build (valid until the next rebuild: no pair moves by a
// noticeable fraction of the box in between) and go through a separate, scalar
// path, evaluated by both parts when they differ; in the reference set-up
// (clusters far from the box faces) there are none.
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"
#include "engine/box.hpp"
#include "neighbor/verlet_list.hpp"

namespace dustsim {

// Grains per part: enough parts for dynamic load balance between threads, few
// enough that most pairs stay inside one part.
inline constexpr std::size_t kGrainsPerPart = 1024;

// Pairs (i[k], j[k]) for the block kernel.
struct PairList {
  std::vector<std::uint32_t> i, j;

  std::size_t size() const { return i.size(); }
  void clear() {
    i.clear();
    j.clear();
  }
  void add(std::uint32_t a, std::uint32_t b) {
    i.push_back(a);
    j.push_back(b);
  }
};

// What a cross pair does to its grain j: the force (minus the force on i) and the torque.
struct CrossShare {
  Vec3 force, torque;
};

// A pair across the periodic boundary: x_i - x_j - shift is its minimum image.
struct PeriodicPair {
  std::uint32_t i, j;
  Vec3 shift;
  bool write_i, write_j;  // which of the two grains this part owns
};

struct ForcePart {
  std::size_t first_grain = 0, last_grain = 0;  // grains [first, last) belong to this part
  PairList both;                 // both grains here
  PairList own_i;                // i here, j in a later part; pair k leaves j's share in cross slot first_cross + k
  std::size_t first_cross = 0;
  // Cross slots whose share belongs to a grain of this part: incoming_grain[k] gets slot incoming_slot[k].
  std::vector<std::uint32_t> incoming_grain, incoming_slot;
  std::vector<PeriodicPair> periodic;
  // The first and the last part whose force evaluation reads this part's grains
  // (earlier parts through own_i pairs into this one, which also leave it cross
  // shares; later parts only through periodic pairs); this part's own index
  // when there is none.
  int lowest_reader = 0, highest_reader = 0;

  // Whether a sweep over parts first, first + 1, ... (forces, then kick and
  // drift; one thread's run of parts) may move this part's grains right after
  // its forces: every part that reads them, or leaves them shares, lies in the
  // run no later than this one, so it is done with this step.
  bool moves_after_forces(int index, int first) const { return lowest_reader >= first && highest_reader <= index; }
};

class ForceSchedule {
 public:
  // Splits the grains into parts and sorts the list's pairs into them;
  // `positions` are those the list was built from (they fix the image shifts).
  // parts = 0: the number for the grain count (parts_for).
  void build(const VerletList& list, const std::vector<Vec3>& positions, const Box& box, int parts = 0);
  static int parts_for(std::size_t grains);

  int parts() const { return static_cast<int>(parts_.size()); }
  const ForcePart& part(int t) const { return parts_[t]; }
  int owner_of(std::size_t grain) const;
  // Cross slots in all (own_i pairs of every part).
  std::size_t cross_slots() const { return cross_slots_; }

 private:
  std::vector<ForcePart> parts_;
  std::size_t cross_slots_ = 0;
};

}  // namespace dustsim
