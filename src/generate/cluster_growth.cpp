#include "generate/cluster_growth.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/error.hpp"
#include "core/random.hpp"
#include "core/validate.hpp"
#include "analysis/filling_factor.hpp"

namespace dustsim {

namespace {

// An incremental hash grid over the growing cluster, cells of side 5 R_g, so the
// 27 cells around a point hold every grain within 5 R_g of it.
class GrowthGrid {
 public:
  explicit GrowthGrid(double cell) : inv_cell_(1.0 / cell) {}

  void insert(const Vec3& p, std::uint32_t index) { cells_[key(p, 0, 0, 0)].push_back(index); }

  template <class Fn>
  void for_each_near(const Vec3& p, Fn&& fn) const {
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(key(p, dx, dy, dz));
          if (it == cells_.end()) continue;
          for (std::uint32_t j : it->second) fn(j);
        }
  }

 private:
  std::uint64_t key(const Vec3& p, int dx, int dy, int dz) const {
    // Offsets keep the signed cell coordinates positive in 21 bits each.
    auto c = [&](double x, int d) {
      return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(x * inv_cell_)) + d + (1 << 20)) &
             ((1u << 21) - 1);
    };
    return c(p.x, dx) | (c(p.y, dy) << 21) | (c(p.z, dz) << 42);
  }

  double inv_cell_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

}  // namespace

GrownCluster grow_cluster(const GrowthSpec& spec) {
  if (spec.grains < 1) throw InputError("n", "0", "a cluster needs at least one grain");
  if (spec.grains > (1u << 31)) throw InputError("n", std::to_string(spec.grains), "must be below 2^31");
  if (spec.max_probe_count < 2 || spec.max_probe_count > 92)
    throw InputError("max_probe_count", std::to_string(spec.max_probe_count),
                     "must be in [2, 92]: a probe of 5 R_g holds at most 92 grain centres at 0.74 packing");
  require_positive("material.grain_radius", spec.grain_radius, "m");
  const double r = spec.grain_radius;
  const double bond = spec.contact_distance;
  if (!(bond > 0.0 && bond <= 2.0 * r))
    throw InputError("contact_distance", format_value(bond), "must be in (0, 2 R_g]");

  // Centres closer than the bond distance overlap more deeply than delta_equ
  // (a relative 1e-9 slack absorbs round-off in placing at exactly `bond`).
  const double min_dist2 = bond * bond * (1.0 - 1e-9);
  const double probe = 5.0 * r;
  const double probe2 = probe * probe;
  const int max_count = spec.max_probe_count;

  Random rng(spec.seed);
  GrownCluster out;
  out.positions.reserve(spec.grains);
  out.positions.push_back({0, 0, 0});
  GrowthGrid grid(probe);
  grid.insert(out.positions[0], 0);

  std::vector<std::uint32_t> sites{0};  // grains new neighbours may attach to
  std::vector<int> failures{0};
  while (out.positions.size() < spec.grains) {
    if (sites.empty())
        throw InputError("phi", format_value(spec.max_probe_count / 125.0),
                       "the cluster stopped growing at " + std::to_string(out.positions.size()) +
                           " grains: the filling-factor cap is too low for growth");
    const std::size_t s = rng.below(sites.size());
    const Vec3 candidate = out.positions[sites[s]] + bond * rng.unit_vector();
    ++out.attempts;

    bool ok = true;
    int count = 1;  // the candidate itself
    grid.for_each_near(candidate, [&](std::uint32_t j) {
      if (!ok) return;
      const double d2 = norm2(out.positions[j] - candidate);
      if (d2 < min_dist2) ok = false;
      else if (d2 < probe2) ++count;
    });
    if (ok && count > max_count) ok = false;

    if (!ok) {
      if (++failures[s] >= spec.retire_after_failures) {
        sites[s] = sites.back();
        failures[s] = failures.back();
        sites.pop_back();
        failures.pop_back();
      }
      continue;
    }
    failures[s] = 0;
    const auto index = static_cast<std::uint32_t>(out.positions.size());
    out.positions.push_back(candidate);
    grid.insert(candidate, index);
    sites.push_back(index);
    failures.push_back(0);
  }

  Vec3 com;
  for (const Vec3& p : out.positions) com += p;
  com = com / static_cast<double>(out.positions.size());
  for (Vec3& p : out.positions) p -= com;
  return out;
}

CalibratedCluster grow_cluster_to_filling_factor(GrowthSpec spec, double target) {
  if (!(target > 0.0 && target < 0.74))
    throw InputError("phi", format_value(target), "filling factor must be in (0, 0.74)");
  CalibratedCluster best;
  double best_error = 1e300;
  auto try_cap = [&](int cap) {
    spec.max_probe_count = cap;
    GrownCluster c = grow_cluster(spec);
    const std::vector<double> radii(c.positions.size(), spec.grain_radius);
    // A box far larger than the cluster: no periodic images.
    const double phi = measure_structure(c.positions, radii, Box{1.0}).filling_factor;
    ++best.growths;
    if (std::abs(phi - target) < best_error) {
      best_error = std::abs(phi - target);
      best.cluster = std::move(c);
      best.max_probe_count = cap;
      best.filling_factor = phi;
    }
    return phi;
  };
  // The mean exceeds the cap by ~15 % at N ~ 1e4: start there, then step the cap
  // (one centre per probe, 0.008 in phi_cap) toward the target until it is bracketed.
  int cap = std::clamp(static_cast<int>(std::lround(target * 125.0 / 1.15)), 2, 92);
  const double first = try_cap(cap);
  const int step = first < target ? 1 : -1;
  for (int k = 0; k < 90; ++k) {
    cap += step;
    if (cap < 2 || cap > 92) break;
    double phi;
    try {
      phi = try_cap(cap);
    } catch (const InputError&) {
      if (best.growths > 0) break;  // this cap is too low to grow: keep the best so far
      throw;
    }
    if ((step > 0 && phi >= target) || (step < 0 && phi <= target)) break;
  }
  return best;
}

}  // namespace dustsim
