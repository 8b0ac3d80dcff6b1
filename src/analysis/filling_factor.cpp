#include "analysis/filling_factor.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "neighbor/cell_table.hpp"

namespace dustsim {

namespace {

std::vector<std::uint32_t> all_or(const std::vector<std::uint32_t>& members, std::size_t n) {
  if (!members.empty()) return members;
  std::vector<std::uint32_t> all(n);
  std::iota(all.begin(), all.end(), 0u);
  return all;
}

// Calls fn(k, l, distance^2) for every pair of members (k < l, as indices into
// `sel`) closer than `reach`, using hashed cells of side >= reach.
template <class Fn>
void for_each_close_pair(const std::vector<Vec3>& sel, const Box& box, double reach, Fn&& fn) {
  CellTable cells;
  cells.build(sel, box, reach);
  const int nc = cells.cells_per_side();
  const double reach2 = reach * reach;
  for (std::uint32_t k = 0; k < sel.size(); ++k) {
    auto visit = [&](std::uint32_t l) {
      if (l <= k) return;
      const double d2 = norm2(box.minimum_image(sel[k] - sel[l]));
      if (d2 < reach2) fn(k, l, d2);
    };
    if (nc < 3) {
      for (std::uint32_t l = k + 1; l < sel.size(); ++l) visit(l);
      continue;
    }
    cells.for_each_near(sel[k], visit);
  }
}

}  // namespace

std::vector<double> local_filling_factors(const std::vector<Vec3>& positions, const std::vector<double>& radii,
                                          const Box& box, const std::vector<std::uint32_t>& members) {
  const std::vector<std::uint32_t> idx = all_or(members, positions.size());
  std::vector<Vec3> sel(idx.size());
  double max_r = 0;
  for (std::size_t k = 0; k < idx.size(); ++k) {
    sel[k] = positions[idx[k]];
    max_r = std::max(max_r, radii[idx[k]]);
  }
  // Volume inside each probe, in units of r^3 (the 4/3 pi cancels); self included.
  std::vector<double> inside(idx.size());
  for (std::size_t k = 0; k < idx.size(); ++k) inside[k] = std::pow(radii[idx[k]], 3);
  for_each_close_pair(sel, box, kFillingProbeRadii * max_r, [&](std::uint32_t k, std::uint32_t l, double d2) {
    const double rk = kFillingProbeRadii * radii[idx[k]], rl = kFillingProbeRadii * radii[idx[l]];
    if (d2 < rk * rk) inside[k] += std::pow(radii[idx[l]], 3);
    if (d2 < rl * rl) inside[l] += std::pow(radii[idx[k]], 3);
  });
  std::vector<double> phi(idx.size());
  for (std::size_t k = 0; k < idx.size(); ++k) phi[k] = inside[k] / std::pow(kFillingProbeRadii * radii[idx[k]], 3);
  return phi;
}

ClusterStructure measure_structure(const std::vector<Vec3>& positions, const std::vector<double>& radii,
                                   const Box& box, const std::vector<std::uint32_t>& members,
                                   std::vector<double>* local_phi) {
  const std::vector<std::uint32_t> idx = all_or(members, positions.size());
  ClusterStructure s;
  s.grains = idx.size();
  if (idx.empty()) return s;
  // Unwrap around the first member, weight by volume (like mass for one material).
  const Vec3 origin = positions[idx[0]];
  std::vector<Vec3> rel(idx.size());
  double volume = 0;
  Vec3 weighted;
  for (std::size_t k = 0; k < idx.size(); ++k) {
    rel[k] = box.minimum_image(positions[idx[k]] - origin);
    const double w = std::pow(radii[idx[k]], 3);
    weighted += w * rel[k];
    volume += w;
  }
  const Vec3 c = weighted / volume;
  double sum_r2 = 0, max_extent = 0;
  for (std::size_t k = 0; k < idx.size(); ++k) {
    const double d = norm(rel[k] - c);
    sum_r2 += d * d;
    max_extent = std::max(max_extent, d + radii[idx[k]]);
  }
  s.centre = origin + c;
  s.radius = max_extent;
  s.radius_of_gyration = std::sqrt(sum_r2 / static_cast<double>(idx.size()));
  s.filling_factor_global = volume / std::pow(max_extent, 3);
  const std::vector<double> phi = local_filling_factors(positions, radii, box, idx);
  s.filling_factor = std::accumulate(phi.begin(), phi.end(), 0.0) / static_cast<double>(phi.size());
  if (local_phi) *local_phi = phi;

  double max_r = 0;
  for (auto i : idx) max_r = std::max(max_r, radii[i]);
  std::vector<Vec3> sel(idx.size());
  for (std::size_t k = 0; k < idx.size(); ++k) sel[k] = positions[idx[k]];
  for_each_close_pair(sel, box, 2.0 * max_r, [&](std::uint32_t k, std::uint32_t l, double d2) {
    const double reach = radii[idx[k]] + radii[idx[l]];
    if (d2 < reach * reach) ++s.contacts;
  });
  return s;
}

}  // namespace dustsim
