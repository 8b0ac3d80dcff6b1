#pragma once
// Collision set-up (SPEC 5): two clusters, each randomly rotated about its centre
// of mass, approach along x at relative speed v (+-v/2 in the centre-of-mass
// frame), their centres offset in y by b = (b/R) R with R the mean of the two
// clusters' bounding radii, starting just out of contact, centred in the
// periodic cubic box.
#include <array>
#include <cstdint>
#include <string>

#include "analysis/filling_factor.hpp"
#include "core/material.hpp"
#include "engine/box.hpp"
#include "engine/particles.hpp"

namespace dustsim {

struct CollisionSpec {
  std::size_t grains = 1000;        // N, grains per cluster (alias n)
  double filling_factor = 0.205;    // target mean local filling factor (alias phi)
  double speed = 5.0;               // relative speed v [m/s] (alias v)
  double impact_parameter = 0.0;    // b / R, in [0, 1) (alias b)
  double duration = 1.5e-5;         // simulated time t_end [s] (alias t_end); the reference study: 1e-4
  std::uint64_t seed = 1;           // master seed: cluster and rotation seeds derive from it (alias seed)
  double box = 5e-4;                // periodic box side [m] (alias box)
  std::string cluster_a, cluster_b; // cluster files to use instead of growing (both or neither)

  void validate() const;
};

// Seeds of the random pieces, derived from the master seed (recorded in results).
struct CollisionSeeds {
  std::uint64_t cluster_a, cluster_b, rotation;
  static CollisionSeeds from(std::uint64_t master);
};

struct ClusterInfo {
  ClusterStructure structure;  // as grown (or read), before rotation
  int max_probe_count = 0;     // growth cap used (0 if read from a file)
  std::string source;          // "grown" or the file name
};

struct CollisionSetup {
  Particles particles;               // cluster A (origin 0) then B (origin 1)
  Box box{5e-4};
  std::array<ClusterInfo, 2> clusters;
  CollisionSeeds seeds{};
  double cluster_radius = 0.0;       // R = mean bounding radius [m]
  double impact_offset = 0.0;        // b [m]
};

// A grown cluster at rest, centred on the origin, as a single-origin grain set.
Particles grow_cluster_particles(const Material& mat, std::size_t grains, double filling_factor,
                                 std::uint64_t seed, int* cap_used = nullptr);

CollisionSetup set_up_collision(const Material& mat, const CollisionSpec& spec);

// The smallest shift s along +x such that cluster b, moved by s, is nowhere
// closer than `gap` to touching cluster a (surface to surface), given that b's
// grains are offset from a's in y and z as they are. Used to start "just out of contact".
double separation_for_contact(const Particles& a, const Particles& b, double gap);

}  // namespace dustsim
