#pragma once
// Porous cluster growth (SPEC 4): starting from one central grain, each new grain
// is placed in contact, at the equilibrium overlap delta_equ, with a randomly
// chosen existing grain, in a random direction. It is rejected if it overlaps
// any other grain more deeply than delta_equ (touching a second grain is
// allowed and closes a loop), or if the local filling factor at its position
// (grain centres within 5 R_g, itself included, times (R_g / 5 R_g)^3) would
// exceed a cap.
//
// The cap is applied where the grain lands, but later grains raise the local
// filling factor of earlier ones while surface grains see half-empty probes, so
// the cluster's mean local filling factor is not the cap: at N = 7200 a cap of
// 22/125 = 0.176 gives a mean of 0.205, and the offset grows with N.
// grow_cluster_to_filling_factor() therefore searches the cap (a whole number of
// grain centres per probe) whose cluster has the mean closest to the target.
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"

namespace dustsim {

struct GrowthSpec {
  std::size_t grains = 7200;        // N
  int max_probe_count = 25;         // cap: at most this many centres within 5 R_g of a new grain (phi_cap = count/125)
  std::uint64_t seed = 1;
  double grain_radius = 0.76e-6;    // R_g [m]
  double contact_distance = 0.0;    // centre distance of a new bond, 2 R_g - delta_equ [m]
  // A grain from which this many consecutive placements failed is retired from
  // the list of growth sites (it is buried). Keeps growth O(N) at large N; the
  // chance that such a grain would still have accepted a neighbour is small.
  int retire_after_failures = 64;
};

struct GrownCluster {
  std::vector<Vec3> positions;  // centred on the centre of mass [m]
  std::uint64_t attempts = 0;   // placements tried
};

// Throws InputError if the spec cannot work (N < 1, cap too small to grow).
GrownCluster grow_cluster(const GrowthSpec& spec);

struct CalibratedCluster {
  GrownCluster cluster;
  int max_probe_count = 0;       // the cap chosen
  double filling_factor = 0.0;   // its mean local filling factor
  int growths = 0;               // clusters grown during the search
};

// Grows clusters with the spec's seed for caps around the target and returns the
// one whose mean local filling factor is nearest `target` (in (0, 0.74)).
CalibratedCluster grow_cluster_to_filling_factor(GrowthSpec spec, double target);

}  // namespace dustsim
