#include "generate/aggregate.hpp"

#include <string>

#include "contact/derived_constants.hpp"
#include "contact/jkr_dt_model.hpp"
#include "core/error.hpp"
#include "core/validate.hpp"
#include "generate/cluster_cluster.hpp"
#include "generate/compaction.hpp"
#include "generate/particle_cluster.hpp"

namespace dustsim {

ClusterKind parse_cluster_kind(const std::string& name) {
  for (std::size_t k = 0; k < kClusterKindNames.size(); ++k)
    if (name == kClusterKindNames[k]) return static_cast<ClusterKind>(k);
  throw InputError("collision.cluster_kind", "\"" + name + "\"",
                   "must be " + quoted_choices({kClusterKindNames.begin(), kClusterKindNames.end()}));
}

namespace {

Particles at_rest(const Material& m, const std::vector<Vec3>& positions) {
  Particles p;
  p.reserve(positions.size());
  for (const Vec3& x : positions) p.add(x, {}, m.grain_radius, m.density, 0);
  return p;
}

}  // namespace

Aggregate grow_aggregate(const Material& material, const ModelSettings& law, const CollisionSpec& spec,
                         std::uint64_t seed) {
  Aggregate a;
  a.kind = parse_cluster_kind(spec.cluster_kind);
  if (a.kind == ClusterKind::random) {
    a.cluster_radius = resolved_cluster_radius(material, spec);
    a.grown = grow_cluster_particles(material, spec.grains, spec.filling_factor, a.cluster_radius, seed, law);
    return a;
  }
  if (material.grain_radius_spread != 0.0)
    throw InputError("material.grain_radius_spread", format_value(material.grain_radius_spread),
                     "grains of several radii are grown by collision.cluster_kind = \"random\" only; \"" +
                         spec.cluster_kind +
                         "\" places like grains (give 0, or clusters as files, whose grains carry their own radii)");
  if (spec.cluster_radius != 0.0)
    throw InputError("collision.cluster_radius", format_value(spec.cluster_radius),
                     "only collision.cluster_kind = \"random\" grows inside a fixed radius; give 0 with \"" +
                         spec.cluster_kind + "\"");
  BallisticSpec b;
  b.grains = spec.grains;
  b.seed = seed;
  b.grain_radius = material.grain_radius;
  b.contact_distance = 2.0 * material.grain_radius - resting_overlap(material, law);
  std::vector<Vec3> positions;
  switch (a.kind) {
    case ClusterKind::bcca: {
      ClusterCluster c = grow_cluster_cluster(b);
      a.trajectories = c.trajectories;
      a.fractal = fit_fractal_dimension(c.positions, b.grain_radius, GrowthHistory::blocks);
      positions = std::move(c.positions);
      break;
    }
    case ClusterKind::compact: {
      CompactionSpec cs;
      cs.ballistic = b;
      cs.filling_factor = spec.filling_factor;
      CompactedCluster c = compact_cluster(material, law, cs);
      a.initial_filling_factor = c.initial_filling_factor;
      a.rounds = c.rounds;
      a.steps = c.compression_steps + c.relaxation_steps;
      a.max_speed = c.max_speed;
      a.reattached = c.reattached;
      positions = std::move(c.positions);
      break;
    }
    default: {
      const int migrations = a.kind == ClusterKind::bpca ? 0 : a.kind == ClusterKind::bam1 ? 1 : 2;
      ParticleCluster c = grow_particle_cluster(b, migrations);
      a.trajectories = c.trajectories;
      a.arrival_contacts = c.arrival_contacts;
      a.fractal = fit_fractal_dimension(c.positions, b.grain_radius, GrowthHistory::prefixes);
      positions = std::move(c.positions);
      break;
    }
  }
  a.cluster_radius = measure_aggregate(positions, b.grain_radius).characteristic_radius;
  if (!(a.cluster_radius > 0.0)) a.cluster_radius = b.grain_radius;  // one grain
  a.grown.particles = at_rest(material, positions);
  return a;
}

}  // namespace dustsim
