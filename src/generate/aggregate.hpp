#pragma once
// One cluster of the kind collision.cluster_kind names (cluster_kind.hpp), grown
// for a seed: the single entry point of `dustsim grow` and the collision set-up.
#include <array>
#include <cstdint>
#include <optional>

#include "analysis/aggregate_shape.hpp"
#include "core/material.hpp"
#include "core/cluster_kind.hpp"
#include "core/collision_spec.hpp"
#include "generate/grown_particles.hpp"

namespace dustsim {

struct Aggregate {
  ClusterKind kind = ClusterKind::random;
  GrownParticles grown;        // the grains, at rest, centred on the centre of mass
  // The radius that b = (b/R) R is measured against: "random": the fixed
  // radius R it grew inside; the other kinds: R_c = sqrt(5/3) R_gyr [m].
  double cluster_radius = 0.0;
  std::optional<FractalFit> fractal;  // from the growth history (bpca, bcca, bam1, bam2)
  std::uint64_t trajectories = 0;     // ballistic trajectories drawn, misses included
  std::array<std::size_t, 4> arrival_contacts{};  // bpca, bam1, bam2: see ParticleCluster
  // compact: phi_c of the BPCA aggregate it was shrunk from, shrink-and-rest
  // rounds, steps of the law run, grains knocked loose and put back, and the
  // fastest grain at the end [m/s].
  double initial_filling_factor = 0.0;
  int rounds = 0;
  std::uint64_t steps = 0;
  std::size_t reattached = 0;
  double max_speed = 0.0;
};

// Grows spec.grains grains of kind spec.cluster_kind with the given seed.
// "random" uses spec.filling_factor (mean local) and spec.cluster_radius;
// "compact" uses spec.filling_factor as its target phi_c = N (R_g/R_c)^3 and
// relaxes under `law`; the ballistic kinds take neither and throw InputError
// if collision.cluster_radius is set (non-zero) for them.
Aggregate grow_aggregate(const Material& material, const ModelSettings& law, const CollisionSpec& spec,
                         std::uint64_t seed);

}  // namespace dustsim
