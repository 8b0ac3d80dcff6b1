#include "engine/force_schedule.hpp"

#include <cmath>

namespace dustsim {

int ForceSchedule::owner_of(std::size_t grain) const {
  int t = 0;
  while (t + 1 < parts() && grain >= parts_[t + 1].first_grain) ++t;
  return t;
}

void ForceSchedule::build(const VerletList& list, const std::vector<Vec3>& positions, const Box& box, int parts) {
  if (parts < 1) parts = 1;
  parts_.resize(parts);
  for (int t = 0; t < parts; ++t) {
    ForcePart& p = parts_[t];
    p.first_grain = list.row_split(t, parts);
    p.last_grain = list.row_split(t + 1, parts);
    p.both.clear();
    p.own_i.clear();
    p.own_j.clear();
    p.periodic.clear();
  }
  const double side = box.side;
  for (int ti = 0; ti < parts; ++ti) {
    for (std::size_t i = parts_[ti].first_grain; i < parts_[ti].last_grain; ++i) {
      for (const std::uint32_t j : list.neighbors_of(i)) {
        const int tj = owner_of(j);
        // The image shift L round(d / L) that Box::minimum_image subtracts.
        const Vec3 d = positions[i] - positions[j];
        const Vec3 shift{side * std::nearbyint(d.x / side), side * std::nearbyint(d.y / side),
                         side * std::nearbyint(d.z / side)};
        const auto a = static_cast<std::uint32_t>(i);
        if (!(shift == Vec3{})) {
          parts_[ti].periodic.push_back({a, j, shift, true, ti == tj});
          if (tj != ti) parts_[tj].periodic.push_back({a, j, shift, false, true});
        } else if (tj == ti) {
          parts_[ti].both.add(a, j);
        } else {
          parts_[ti].own_i.add(a, j);
          parts_[tj].own_j.add(a, j);
        }
      }
    }
  }
}

}  // namespace dustsim
