// Porous cluster growth (SPEC 4): the rules each grain obeys, reproducibility,
// and the calibrated mean filling factor.
#include <gtest/gtest.h>

#include "analysis/filling_factor.hpp"
#include "analysis/fragments.hpp"
#include "core/error.hpp"
#include "core/material.hpp"
#include "generate/cluster_growth.hpp"

namespace dustsim {
namespace {

GrowthSpec spec(std::size_t n, int cap, std::uint64_t seed = 1) {
  GrowthSpec g;
  g.grains = n;
  g.max_probe_count = cap;
  g.seed = seed;
  g.contact_distance = 2 * g.grain_radius - derive(silica()).equilibrium_overlap;
  return g;
}

TEST(ClusterGrowth, ReproducibleForASeed) {
  const GrownCluster a = grow_cluster(spec(1500, 22, 7)), b = grow_cluster(spec(1500, 22, 7));
  const GrownCluster c = grow_cluster(spec(1500, 22, 8));
  ASSERT_EQ(a.positions.size(), 1500u);
  for (std::size_t i = 0; i < a.positions.size(); ++i) ASSERT_EQ(a.positions[i], b.positions[i]) << i;
  EXPECT_FALSE(a.positions[10] == c.positions[10]);
}

TEST(ClusterGrowth, EveryGrainObeysTheRules) {
  const GrowthSpec g = spec(2000, 22);
  const GrownCluster c = grow_cluster(g);
  const double bond = g.contact_distance, r = g.grain_radius;
  std::size_t bonded_at_equilibrium = 0;
  for (std::size_t i = 1; i < c.positions.size(); ++i) {
    double nearest_earlier = 1e300;
    for (std::size_t j = 0; j < c.positions.size(); ++j) {
      if (j == i) continue;
      const double d = norm(c.positions[i] - c.positions[j]);
      // No overlap deeper than delta_equ (round-off slack 1e-9 relative).
      ASSERT_GE(d, bond * (1 - 1e-9)) << i << " " << j;
      if (j < i) nearest_earlier = std::min(nearest_earlier, d);
    }
    // Each grain was placed in contact, at delta_equ, with an earlier grain.
    if (std::abs(nearest_earlier - bond) < 1e-9 * bond) ++bonded_at_equilibrium;
    // The cap held when it landed: at most 22 centres of grains 0..i within 5 R.
    if (i % 97 == 0) {
      int count = 0;
      for (std::size_t j = 0; j <= i; ++j) count += norm(c.positions[i] - c.positions[j]) < 5 * r;
      ASSERT_LE(count, 22) << i;
    }
  }
  EXPECT_EQ(bonded_at_equilibrium, c.positions.size() - 1);
  // Centred on the centre of mass.
  Vec3 com;
  for (const Vec3& p : c.positions) com += p;
  EXPECT_LT(norm(com / 2000.0), 1e-18);
}

TEST(ClusterGrowth, ClusterIsOneFragment) {
  const GrowthSpec g = spec(1000, 24);
  const GrownCluster c = grow_cluster(g);
  Particles p;
  for (const Vec3& x : c.positions) p.add(x + Vec3{5e-4, 5e-4, 5e-4}, {}, g.grain_radius, 2000);
  const Fragments f = find_fragments(p.size(), find_contacts(p, Box{1e-3}));
  EXPECT_EQ(f.sizes.size(), 1u);
}

TEST(ClusterGrowth, CalibratedMeanFillingFactorHitsTarget) {
  const CalibratedCluster c = grow_cluster_to_filling_factor(spec(2000, 0), 0.205);
  // The cap moves in steps of one centre per probe; the mean moves ~0.006 per step.
  EXPECT_NEAR(c.filling_factor, 0.205, 0.006);
  EXPECT_GE(c.growths, 2);
  const std::vector<double> radii(2000, 0.76e-6);
  EXPECT_DOUBLE_EQ(measure_structure(c.cluster.positions, radii, Box{1.0}).filling_factor, c.filling_factor);
}

TEST(ClusterGrowth, BadSpecsAreInputErrors) {
  EXPECT_THROW(grow_cluster(spec(0, 22)), InputError);
  EXPECT_THROW(grow_cluster(spec(100, 1)), InputError);
  EXPECT_THROW(grow_cluster(spec(100, 200)), InputError);
  EXPECT_THROW(grow_cluster_to_filling_factor(spec(100, 22), 0.8), InputError);
  EXPECT_THROW(grow_cluster_to_filling_factor(spec(100, 22), 0.0), InputError);
}

}  // namespace
}  // namespace dustsim
