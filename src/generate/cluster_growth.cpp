#include "generate/cluster_growth.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

#include <fmt/format.h>

#include "analysis/filling_factor.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/random.hpp"
#include "core/validate.hpp"
#include "generate/grain_radii.hpp"

namespace dustsim {

namespace {

// An incremental hash grid over the growing cluster, cells of side 5 R_g, so the
// 27 cells around a point hold every grain within 5 R_g of it.
class GrowthGrid {
 public:
  explicit GrowthGrid(double cell) : cell_(cell), inv_cell_(1.0 / cell) {}

  void insert(const Vec3& p, std::uint32_t index) { cells_[key(coord(p.x), coord(p.y), coord(p.z))].push_back(index); }

  template <class Fn>
  void for_each_near(const Vec3& p, Fn&& fn) const {
    const long x = coord(p.x), y = coord(p.y), z = coord(p.z);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) visit_cell(x + dx, y + dy, z + dz, fn);
  }

  // The grain nearest to p among `positions` (the grid's grains), searched in
  // shells of cells around p's cell; -1 if the grid is empty within max_shells.
  long nearest(const Vec3& p, const std::vector<Vec3>& positions, long max_shells) const {
    const long x = coord(p.x), y = coord(p.y), z = coord(p.z);
    long best = -1;
    double best_d2 = 1e300;
    const auto consider = [&](std::uint32_t j) {
      const double d2 = norm2(positions[j] - p);
      if (d2 < best_d2) {
        best_d2 = d2;
        best = j;
      }
    };
    for (long s = 0; s <= max_shells; ++s) {
      // The cells at Chebyshev distance s from p's cell.
      for (long a = -s; a <= s; ++a)
        for (long b = -s; b <= s; ++b) {
          const bool side = std::labs(a) == s || std::labs(b) == s;
          for (long c = -s; c <= s; c += side ? 1 : std::max(2 * s, 1L)) visit_cell(x + a, y + b, z + c, consider);
        }
      // Any grain in shell s + 1 or beyond is at least s cells from p.
      const double covered = static_cast<double>(s) * cell_;
      if (best >= 0 && best_d2 <= covered * covered) break;
    }
    return best;
  }

 private:
  long coord(double v) const { return static_cast<long>(std::floor(v * inv_cell_)); }
  static std::uint64_t key(long x, long y, long z) {
    // Offsets keep the signed cell coordinates positive in 21 bits each.
    const auto c = [](long v) { return static_cast<std::uint64_t>(v + (1L << 20)) & ((1u << 21) - 1); };
    return c(x) | (c(y) << 21) | (c(z) << 42);
  }
  template <class Fn>
  void visit_cell(long x, long y, long z, Fn&& fn) const {
    const auto it = cells_.find(key(x, y, z));
    if (it == cells_.end()) return;
    for (std::uint32_t j : it->second) fn(j);
  }

  double cell_, inv_cell_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

// A point uniformly distributed in the ball |x| <= radius (rejection from the cube).
Vec3 uniform_in_ball(Random& rng, double radius) {
  for (;;) {
    const Vec3 u{2.0 * rng.uniform() - 1.0, 2.0 * rng.uniform() - 1.0, 2.0 * rng.uniform() - 1.0};
    if (norm2(u) <= 1.0) return radius * u;
  }
}

void check(const GrowthSpec& spec) {
  if (spec.grains < 1) throw InputError("collision.grains", "0", "a cluster needs at least one grain");
  if (spec.grains > (1u << 31)) throw InputError("collision.grains", std::to_string(spec.grains), "must be below 2^31");
  if (spec.max_probe_count < 2 || spec.max_probe_count > 92)
    throw InputError("max_probe_count", std::to_string(spec.max_probe_count),
                     "must be in [2, 92]: a probe of 5 R_g holds at most 92 grain centres at 0.74 packing");
  require_positive("material.grain_radius", spec.grain_radius, "m");
  const double bond = spec.contact_distance;
  if (!(bond > 0.0 && bond <= 2.0 * spec.grain_radius))
    throw InputError("contact_distance", format_value(bond), "must be in (0, 2 R_g]");
  if (!spec.radii.empty() && spec.radii.size() != spec.grains)
    throw InputError("radii", std::to_string(spec.radii.size()), "must give one radius per grain");
  for (const double r : spec.radii)
    if (!(r > 0.0 && 2.0 * r < kFillingProbeRadii * spec.grain_radius))
      throw InputError("radii", format_value(r), "grain radii must be in (0, 2.5 R_g)");
  if (!(spec.cluster_radius >= spec.grain_radius) || !std::isfinite(spec.cluster_radius))
    throw InputError("collision.cluster_radius", format_value(spec.cluster_radius),
                     "must be at least the grain radius " + format_value(spec.grain_radius) + " m");
  require_in_closed("spread_fraction", spec.spread_fraction, 0.0, 1.0);
}

[[noreturn]] void stopped(const GrowthSpec& spec, std::size_t grown) {
  throw InputError("collision.cluster_radius", format_value(spec.cluster_radius),
                   "the cluster stopped growing at " + std::to_string(grown) + " of " + std::to_string(spec.grains) +
                       " grains (filling-factor cap " + std::to_string(spec.max_probe_count) +
                       "/125): too small a radius for this many grains, or too low a cap");
}

// Moves the cluster (and its origin) so that its centre of mass is at 0
// (grains of several radii weighted by their volume, R^3).
void centre_on_mass(GrownCluster& c, const std::vector<double>& radii) {
  Vec3 com;
  if (radii.empty()) {
    for (const Vec3& p : c.positions) com += p;
    com = com / static_cast<double>(c.positions.size());
  } else {
    double volume = 0.0;
    for (std::size_t k = 0; k < c.positions.size(); ++k) {
      const double w = radii[k] * radii[k] * radii[k];
      com += w * c.positions[k];
      volume += w;
    }
    com = com / volume;
  }
  for (Vec3& p : c.positions) p -= com;
  c.origin = -1.0 * com;
}

// What the growth derives from its spec once: the grains' radii and bond
// distances, the sphere they must stay in, and the test whether a grain fits.
struct GrowthRules {
  const GrowthSpec& spec;
  double r, bond;
  bool like;
  double like_overlap;
  // Centres closer than the bond distance overlap more deeply than delta_equ
  // (a relative 1e-9 slack absorbs round-off in placing at exactly `bond`).
  double min_dist2;
  double probe, probe2;
  // A centre lies at most R - R_g from the origin: the whole grain inside R.
  double reach, reach2;

  explicit GrowthRules(const GrowthSpec& s)
      : spec(s), r(s.grain_radius), bond(s.contact_distance), like(s.radii.empty()), like_overlap(2.0 * r - bond),
        min_dist2(bond * bond * (1.0 - 1e-9)), probe(kFillingProbeRadii * r), probe2(probe * probe),
        reach(s.cluster_radius - r), reach2(reach * reach) {}

  // Grain k's radius, and the bond distance of grains k and j.
  double radius(std::size_t k) const { return like ? r : spec.radii[k]; }
  double bond_of(std::size_t k, std::size_t j) const {
    return like ? bond : equilibrium_bond(spec.radii[k], spec.radii[j], r, like_overlap);
  }
  // Grains of several radii: grain k's share of the cap, (R_k / R_g)^3.
  double volume(std::size_t k) const { return like ? 1.0 : std::pow(spec.radii[k] / r, 3); }

  // Whether grain k may go at `candidate`: inside the sphere, no deep overlap, cap held.
  bool fits(const Vec3& candidate, std::size_t k, const GrowthGrid& grid, const std::vector<Vec3>& pos) const {
    if (like) {
      if (norm2(candidate) > reach2) return false;
    } else if (norm(candidate) + radius(k) > spec.cluster_radius) {
      return false;
    }
    bool ok = true;
    double count = volume(k);  // the candidate itself
    grid.for_each_near(candidate, [&](std::uint32_t j) {
      if (!ok) return;
      const double d2 = norm2(pos[j] - candidate);
      const double limit2 = like ? min_dist2 : std::pow(bond_of(k, j), 2) * (1.0 - 1e-9);
      if (d2 < limit2) ok = false;
      else if (d2 < probe2) count += volume(j);
    });
    return ok && count <= spec.max_probe_count;
  }
};

}  // namespace

GrownCluster grow_cluster(const GrowthSpec& spec) {
  check(spec);
  const GrowthRules rules(spec);
  const auto spreading_grains = static_cast<std::size_t>(std::llround(spec.spread_fraction * static_cast<double>(spec.grains)));
  const long max_shells = static_cast<long>(std::ceil(2.0 * spec.cluster_radius / rules.probe)) + 2;
  // Spreading draws fresh points; this many failures in a row mean the sphere is full.
  const std::uint64_t max_spread_failures = 100000;

  Random rng(spec.seed);
  GrownCluster out;
  std::vector<Vec3>& pos = out.positions;
  pos.reserve(spec.grains);
  pos.push_back({0, 0, 0});
  GrowthGrid grid(rules.probe);
  grid.insert(pos[0], 0);
  std::vector<std::uint32_t> sites{0};  // grains new neighbours may attach to (densifying)
  std::vector<int> failures{0};
  std::uint64_t spread_failures = 0;

  while (pos.size() < spec.grains) {
    throw_if_interrupted("growing a cluster");
    const bool spreading = pos.size() < spreading_grains;
    std::size_t s = 0;  // index into sites (densifying)
    std::uint32_t partner;
    if (spreading) {
      partner = static_cast<std::uint32_t>(grid.nearest(uniform_in_ball(rng, rules.reach), pos, max_shells));
    } else {
      if (sites.empty()) stopped(spec, pos.size());
      s = rng.below(sites.size());
      partner = sites[s];
    }
    const std::size_t k = pos.size();
    const Vec3 candidate = pos[partner] + rules.bond_of(k, partner) * rng.unit_vector();
    ++out.attempts;

    if (!rules.fits(candidate, k, grid, pos)) {
      if (spreading) {
        if (++spread_failures >= max_spread_failures) stopped(spec, pos.size());
      } else if (++failures[s] >= spec.retire_after_failures) {
        sites[s] = sites.back();
        failures[s] = failures.back();
        sites.pop_back();
        failures.pop_back();
      }
      continue;
    }
    spread_failures = 0;
    if (!spreading) failures[s] = 0;
    const auto index = static_cast<std::uint32_t>(pos.size());
    pos.push_back(candidate);
    grid.insert(candidate, index);
    sites.push_back(index);
    failures.push_back(0);
  }

  centre_on_mass(out, spec.radii);
  return out;
}

CalibratedCluster grow_cluster_to_filling_factor(GrowthSpec spec, double target) {
  if (!(target > 0.0 && target < 0.74))
    throw InputError("collision.filling_factor", format_value(target), "filling factor must be in (0, 0.74)");
  CalibratedCluster best;
  double best_error = 1e300;
  std::string last_stop;
  // The mean local filling factor of the cluster grown with `cap`, or -1 if it
  // stopped growing (a cap too low for N grains in R).
  auto try_cap = [&](int cap) {
    spec.max_probe_count = cap;
    GrownCluster c;
    try {
      c = grow_cluster(spec);
    } catch (const InputError& e) {
      last_stop = e.what();
      return -1.0;
    }
    const std::vector<double> radii = spec.radii.empty() ? std::vector<double>(c.positions.size(), spec.grain_radius) : spec.radii;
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
  // The mean rises with the cap (about 0.85 of the cap's filling factor near
  // 0.2 at N >= 1000; more slowly at high caps, where the cap seldom binds).
  // Gallop from there toward the target until it is bracketed, then bisect.
  int low = 1, high = 93;  // caps known to give a mean below / above the target (1 and 93: none yet)
  int cap = std::clamp(static_cast<int>(std::lround(target * 125.0 / 0.85)), 2, 92);
  for (int step = 1; low + 1 < high;) {
    const double phi = try_cap(cap);
    if (phi == target) break;
    if (phi < target) {
      low = cap;
      cap = high < 93 ? (low + high) / 2 : std::min(92, cap + step);
    } else {
      high = cap;
      cap = low > 1 ? (low + high) / 2 : std::max(2, cap - step);
    }
    if (cap == low || cap == high) break;  // the bracket is [92, ...) or (..., 2]: no more caps
    step *= 2;
  }
  if (best.growths == 0 || best_error > kFillingFactorTolerance) {
    const double volume_fraction =
        static_cast<double>(spec.grains) * std::pow(spec.grain_radius / spec.cluster_radius, 3);
    const std::string why =
        best.growths == 0 ? last_stop
                          : fmt::format("the nearest mean local filling factor is {:.4f} (cap {}/125), more than {} "
                                        "away; choose another filling factor or radius",
                                        best.filling_factor, best.max_probe_count, kFillingFactorTolerance);
    throw InputError("collision.filling_factor", format_value(target),
                     "cannot be reached by " + std::to_string(spec.grains) + " grains inside collision.cluster_radius = " +
                         format_value(spec.cluster_radius) + " m (volume fraction " + format_value(volume_fraction) +
                         "): " + why);
  }
  return best;
}

}  // namespace dustsim
