#include "generate/cluster_cluster.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/interrupt.hpp"

namespace dustsim {

namespace {

// Largest distance of a centre from the origin.
double reach_of(const std::vector<Vec3>& x) {
  double r2 = 0.0;
  for (const Vec3& p : x) r2 = std::max(r2, norm2(p));
  return std::sqrt(r2);
}

// Sticks `moving` onto `fixed` (both centred on their centres of mass) by one
// ballistic collision; returns the merged cluster, centred, fixed's grains first.
std::vector<Vec3> collide(const std::vector<Vec3>& fixed, std::vector<Vec3> moving, double d, Random& rng,
                          std::uint64_t& trajectories) {
  const Mat3 turn = rng.rotation();
  for (Vec3& x : moving) x = turn * x;
  const double reach = reach_of(fixed) + reach_of(moving);
  for (;;) {
    throw_if_interrupted("growing a cluster");
    ++trajectories;
    const Vec3 u = rng.unit_vector();
    Vec3 e1, e2;
    perpendicular_basis(u, e1, e2);
    // Start wholly behind `fixed` along u: its centre reach + 2d back.
    const Vec3 start = uniform_in_disc(rng, e1, e2, reach + d) - (reach + 2.0 * d) * u;
    std::vector<Vec3> placed(moving.size());
    for (std::size_t i = 0; i < moving.size(); ++i) placed[i] = moving[i] + start;
    const std::optional<double> shift = first_contact_shift(fixed, placed, u, d);
    if (!shift) continue;
    std::vector<Vec3> merged = fixed;
    merged.reserve(fixed.size() + placed.size());
    Vec3 com;
    for (const Vec3& x : fixed) com += x;
    for (const Vec3& x : placed) {
      merged.push_back(x + *shift * u);
      com += merged.back();
    }
    com = com / static_cast<double>(merged.size());
    for (Vec3& x : merged) x -= com;
    return merged;
  }
}

}  // namespace

ClusterCluster grow_cluster_cluster(const BallisticSpec& spec) {
  check_ballistic_spec(spec);
  if (!is_power_of_two(spec.grains)) {
    std::size_t below = 1;
    while (2 * below < spec.grains) below *= 2;
    throw InputError("collision.grains", std::to_string(spec.grains),
                     "BCCA (collision.cluster_kind = \"bcca\") needs N = 2^k grains, e.g. " + std::to_string(below) +
                         " or " + std::to_string(2 * below));
  }
  Random rng(spec.seed);
  ClusterCluster out;
  std::vector<std::vector<Vec3>> level(spec.grains, std::vector<Vec3>{Vec3{}});
  while (level.size() > 1) {
    std::vector<std::vector<Vec3>> next(level.size() / 2);
    for (std::size_t m = 0; m < next.size(); ++m)
      next[m] = collide(level[2 * m], std::move(level[2 * m + 1]), spec.contact_distance, rng, out.trajectories);
    level = std::move(next);
  }
  out.positions = std::move(level[0]);
  return out;
}

}  // namespace dustsim
