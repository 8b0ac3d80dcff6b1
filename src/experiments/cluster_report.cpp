#include "experiments/cluster_report.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "analysis/aggregate_shape.hpp"
#include "analysis/filling_factor.hpp"
#include "analysis/radial_profile.hpp"
#include "generate/aggregate.hpp"
#include "io/config_keys.hpp"
#include "io/grain_file.hpp"
#include "io/json_report.hpp"

namespace dustsim {

namespace {

// What is reported for the kinds other than "random" (docs/collision.md,
// "Aggregate families").
nlohmann::json aggregate_json(const Aggregate& a, const Particles& p, double grain_radius) {
  const AggregateShape shape = measure_aggregate(p.position, grain_radius);
  nlohmann::json j;
  j["characteristic_radius"] = shape.characteristic_radius;
  j["filling_factor_characteristic"] = shape.filling_factor;
  j["contact_histogram"] = shape.contact_histogram;
  j["grains_with_2_contacts"] = shape.contact_histogram.size() > 2 ? shape.contact_histogram[2] : 0;
  j["grains_with_3_contacts"] = shape.contact_histogram.size() > 3 ? shape.contact_histogram[3] : 0;
  // Contacts beyond a tree's N - 1 (loops).
  j["extra_contacts"] = static_cast<long long>(shape.contacts) - static_cast<long long>(p.size()) + 1;
  if (a.fractal) {
    j["fractal_dimension"] = a.fractal->dimension;
    j["fractal_prefactor"] = a.fractal->prefactor;
    j["fractal_fit"] = {{"smallest", a.fractal->smallest}, {"largest", a.fractal->largest},
                        {"sizes", a.fractal->points},
                        {"method", a.kind == ClusterKind::bcca
                                       ? "ln n against ln R_gyr over the clusters of each level (mean R_gyr of the "
                                         "blocks of n grains), n = N/64 .. N"
                                       : "ln n against ln R_gyr of the first n grains, n = N/64 .. N"}};
  }
  if (a.kind == ClusterKind::compact) {
    j["initial_filling_factor"] = a.initial_filling_factor;
    j["rounds"] = a.rounds;
    j["steps"] = a.steps;  // of the law, shrinking and coming to rest
    j["reattached_grains"] = a.reattached;
    j["max_speed"] = a.max_speed;
  } else {
    j["trajectories"] = a.trajectories;
    if (a.kind != ClusterKind::bcca)
      j["arrival_contacts"] = {a.arrival_contacts[1], a.arrival_contacts[2], a.arrival_contacts[3]};
  }
  return j;
}

// The structure of the grains, and where R is known the volume fraction
// inside it and the radial profile about `profile_centre`.
void describe(DescribedCluster& cl, const Config& c, const Vec3* profile_centre) {
  const ClusterStructure s = measure_structure(cl.particles.position, cl.particles.radius, Box{1.0});
  nlohmann::json& j = cl.json;
  j.update(to_json(s));
  if (cl.cluster_radius > 0.0) {
    double grain_volume = 0.0;
    for (const double r : cl.particles.radius) grain_volume += r * r * r;
    j["cluster_radius"] = cl.cluster_radius;
    j["volume_fraction"] = grain_volume / std::pow(cl.cluster_radius, 3);
    j["radial_profile"] = to_json(radial_profile(cl.particles.position, cl.particles.radius,
                                                 profile_centre ? *profile_centre : s.centre, cl.cluster_radius, 10));
  }
  j["material"] = section_json(c, "material");
  j["code"] = version_json();
}

}  // namespace

DescribedCluster read_described_cluster(const std::string& path, const Config& c) {
  DescribedCluster cl;
  GrainFile f = read_grain_file(path);
  cl.particles = std::move(f.particles);
  cl.json["source"] = path;
  cl.cluster_radius = f.metadata.value("cluster_radius", 0.0);
  describe(cl, c, nullptr);
  return cl;
}

DescribedCluster grow_described_cluster(const Config& c) {
  const auto started = std::chrono::steady_clock::now();
  const Aggregate a = grow_aggregate(c.material, c.model, c.collision, c.collision.seed);
  DescribedCluster cl;
  nlohmann::json& j = cl.json;
  j["growth_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  cl.particles = a.grown.particles;
  cl.cluster_radius = a.cluster_radius;
  cl.kind = a.kind;
  j["cluster_kind"] = std::string(cluster_kind_name(a.kind));
  j["seed"] = c.collision.seed;
  if (a.kind != ClusterKind::random) {
    j.update(aggregate_json(a, cl.particles, c.material.grain_radius));
    if (a.kind == ClusterKind::compact) j["filling_factor_target"] = c.collision.filling_factor;
    describe(cl, c, nullptr);
    return cl;
  }
  cl.cap = a.grown.max_probe_count;
  j["filling_factor_target"] = c.collision.filling_factor;
  j["max_probe_count"] = cl.cap;
  // Every grain inside R about the growth origin: the largest |x - origin| + R_g.
  double extent = 0.0;
  for (std::size_t i = 0; i < cl.particles.size(); ++i)
    extent = std::max(extent, norm(cl.particles.position[i] - a.grown.growth_origin) + cl.particles.radius[i]);
  j["extent_about_growth_origin"] = extent;
  describe(cl, c, &a.grown.growth_origin);
  return cl;
}

nlohmann::json cluster_file_metadata(const DescribedCluster& cl, const Config& c) {
  nlohmann::json meta = cl.json;
  meta["kind"] = "cluster";
  meta["density"] = c.material.density;
  return meta;
}

}  // namespace dustsim
