#include "engine/force_schedule.hpp"

#include <algorithm>
#include <cmath>

namespace dustsim {

int ForceSchedule::parts_for(std::size_t grains) {
  return static_cast<int>(std::clamp<std::size_t>(grains / kGrainsPerPart, 1, 4096));
}

int ForceSchedule::owner_of(std::size_t grain) const {
  // Parts are contiguous and ascending: the last part starting at or before the grain.
  const auto after = std::upper_bound(parts_.begin(), parts_.end(), grain,
                                      [](std::size_t g, const ForcePart& p) { return g < p.first_grain; });
  return static_cast<int>(after - parts_.begin()) - 1;
}

void ForceSchedule::build(const VerletList& list, const std::vector<Vec3>& positions, const Box& box, int parts) {
  if (parts <= 0) parts = parts_for(positions.size());
  parts_.resize(parts);
  for (int t = 0; t < parts; ++t) {
    ForcePart& p = parts_[t];
    p.first_grain = list.row_split(t, parts);
    p.last_grain = list.row_split(t + 1, parts);
    p.both.clear();
    p.own_i.clear();
    p.incoming_grain.clear();
    p.incoming_slot.clear();
    p.periodic.clear();
    p.lowest_reader = p.highest_reader = t;
  }
  const double side = box.side;
  cross_slots_ = 0;
  for (int ti = 0; ti < parts; ++ti) {
    ForcePart& part = parts_[ti];
    part.first_cross = cross_slots_;
    for (std::size_t i = part.first_grain; i < part.last_grain; ++i) {
      for (const std::uint32_t j : list.neighbors_of(i)) {
        const int tj = j < part.last_grain ? ti : owner_of(j);
        // The image shift L round(d / L) that Box::minimum_image subtracts.
        const Vec3 d = positions[i] - positions[j];
        const Vec3 shift{side * std::nearbyint(d.x / side), side * std::nearbyint(d.y / side),
                         side * std::nearbyint(d.z / side)};
        const auto a = static_cast<std::uint32_t>(i);
        if (!(shift == Vec3{})) {
          part.periodic.push_back({a, j, shift, true, ti == tj});
          if (tj != ti) {
            parts_[tj].periodic.push_back({a, j, shift, false, true});
            part.highest_reader = std::max(part.highest_reader, tj);  // tj > ti (j > i) reads grain i
            parts_[tj].lowest_reader = std::min(parts_[tj].lowest_reader, ti);  // and ti reads grain j
          }
        } else if (tj == ti) {
          part.both.add(a, j);
        } else {
          parts_[tj].lowest_reader = std::min(parts_[tj].lowest_reader, ti);  // ti reads grain j
          parts_[tj].incoming_grain.push_back(j);
          parts_[tj].incoming_slot.push_back(static_cast<std::uint32_t>(part.first_cross + part.own_i.size()));
          part.own_i.add(a, j);
        }
      }
    }
    cross_slots_ += part.own_i.size();
  }
}

}  // namespace dustsim
