#include "generate/grown_particles.hpp"

#include <cmath>

#include "contact/jkr_dt_model.hpp"
#include "generate/cluster_growth.hpp"
#include "generate/grain_radii.hpp"

namespace dustsim {

double reference_cluster_radius(double grain_radius, std::size_t grains) {
  return grain_radius * std::cbrt(static_cast<double>(grains) / kReferenceVolumeFraction);
}

double resolved_cluster_radius(const Material& mat, const CollisionSpec& spec) {
  if (spec.cluster_radius > 0.0) return spec.cluster_radius;
  const double mean_volume_radius = mat.grain_radius_spread == 0.0
                                        ? mat.grain_radius
                                        : mat.grain_radius * std::cbrt(mean_cubed_radius_ratio(mat));
  return reference_cluster_radius(mean_volume_radius, spec.grains);
}

GrownParticles grow_cluster_particles(const Material& mat, std::size_t grains, double filling_factor,
                                      double cluster_radius, std::uint64_t seed, const ModelSettings& law) {
  GrowthSpec g;
  g.grains = grains;
  g.cluster_radius = cluster_radius;
  g.seed = seed;
  g.grain_radius = mat.grain_radius;
  g.contact_distance = 2.0 * mat.grain_radius - resting_overlap(mat, law);
  if (mat.grain_radius_spread > 0.0) g.radii = draw_grain_radii(mat, grains, seed);
  const CalibratedCluster c = grow_cluster_to_filling_factor(g, filling_factor);
  GrownParticles out;
  out.max_probe_count = c.max_probe_count;
  out.growth_origin = c.cluster.origin;
  out.particles.reserve(grains);
  for (std::size_t k = 0; k < c.cluster.positions.size(); ++k)
    out.particles.add(c.cluster.positions[k], {}, g.radii.empty() ? mat.grain_radius : g.radii[k], mat.density, 0);
  return out;
}

}  // namespace dustsim
