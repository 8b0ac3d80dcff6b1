#pragma once
// Who evaluates which listed pair, so threads never write the same grain.
//
// The grains are split into contiguous index ranges ("parts"), one per thread,
// holding about equal numbers of listed pairs. A part writes forces and torques
// only to its own grains:
//   - a pair with both grains in the part is evaluated once and written to both;
//   - a pair across two parts is evaluated by both (the same code on the same
//     inputs: the same bits), each writing its own grain's share.
// No atomics and no per-thread force buffers; the sums are in a fixed order,
// so a given thread count reproduces bit for bit. With one part every pair is
// in `both`, in the Verlet list's order.
//
// Pairs whose minimum image crosses the periodic boundary keep the image shift
// found at the build (valid until the next rebuild: no pair moves by a
// noticeable fraction of the box in between) and go through a separate, scalar
// path; in the reference set-up (clusters far from the box faces) there are none.
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"
#include "engine/box.hpp"
#include "engine/contact_kernel.hpp"
#include "neighbor/verlet_list.hpp"

namespace dustsim {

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

// A pair across the periodic boundary: x_i - x_j - shift is its minimum image.
struct PeriodicPair {
  std::uint32_t i, j;
  Vec3 shift;
  bool write_i, write_j;  // which of the two grains this part owns
};

struct ForcePart {
  std::size_t first_grain = 0, last_grain = 0;  // grains [first, last) belong to this part
  PairList both;    // both grains here
  PairList own_i;   // only i here: counts the contact
  PairList own_j;   // only j here
  std::vector<PeriodicPair> periodic;
};

class ForceSchedule {
 public:
  // Splits the grains into `parts` ranges and sorts the list's pairs into them;
  // `positions` are those the list was built from (they fix the image shifts).
  void build(const VerletList& list, const std::vector<Vec3>& positions, const Box& box, int parts);

  int parts() const { return static_cast<int>(parts_.size()); }
  const ForcePart& part(int t) const { return parts_[t]; }
  int owner_of(std::size_t grain) const;

 private:
  std::vector<ForcePart> parts_;
};

}  // namespace dustsim
