#pragma once
// One "random" cluster's grains as the collision set-up and the aggregate
// families grow them: the radius it grows in and the grown grain set.
#include <cstddef>
#include <cstdint>

#include "core/collision_spec.hpp"
#include "core/material.hpp"
#include "core/vec3.hpp"
#include "state/particles.hpp"

namespace dustsim {

// The reference clusters' volume fraction N (R_g / R)^3 = 7200 (0.76 um / 28 um)^3
// = 0.144 (Ringl et al. 2012: N = 7200 grains of R_g = 0.76 um, R = 28 um).
inline constexpr double kReferenceVolumeFraction = 7200.0 * (0.76 / 28.0) * (0.76 / 28.0) * (0.76 / 28.0);

// The radius that gives N grains of radius R_g the reference's volume fraction:
// R = R_g (N / 0.144)^(1/3) = 28 um (N / 7200)^(1/3) for silica's 0.76 um grains.
double reference_cluster_radius(double grain_radius, std::size_t grains);

// collision.cluster_radius if set, else reference_cluster_radius for N grains
// (of several radii: for grains of the mean volume, R_g cbrt(mean_cubed_radius_ratio)).
double resolved_cluster_radius(const Material& mat, const CollisionSpec& spec);

// A cluster of N grains grown inside the radius R to a mean local filling
// factor, at rest, centred on its centre of mass, as a single-origin grain set;
// grains of several radii (material.grain_radius_spread) drawn from `seed`.
struct GrownParticles {
  Particles particles;
  int max_probe_count = 0;  // the growth cap chosen
  Vec3 growth_origin;       // the centre of the radius R, relative to the centre of mass [m]
};
// Bonds sit at the resting overlap of `law` (contact/jkr_dt_model.hpp,
// resting_overlap): the reference law's delta_equ by default.
GrownParticles grow_cluster_particles(const Material& mat, std::size_t grains, double filling_factor,
                                      double cluster_radius, std::uint64_t seed,
                                      const ModelSettings& law = ModelSettings{});

}  // namespace dustsim
