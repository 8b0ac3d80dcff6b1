// collision.cluster_kind (docs/collision.md, "Aggregate families"): the key
// and its errors, one entry point for every kind, and the collision set-up
// with the new kinds.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <functional>

#include "contact/derived_constants.hpp"
#include "analysis/aggregate_shape.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/material.hpp"
#include "generate/aggregate.hpp"
#include "generate/collision_setup.hpp"
#include "io/config.hpp"

namespace dustsim {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

CollisionSpec kind(const std::string& name, std::size_t n) {
  CollisionSpec s;
  s.cluster_kind = name;
  s.grains = n;
  return s;
}

// Growth of every kind stops on SIGINT / SIGTERM (the flag the handler sets),
// with the signal and what was interrupted, instead of growing on.
TEST(ClusterKind, EveryKindsGrowthStopsOnASignal) {
  for (const std::string_view name : kClusterKindNames) {
    raise_interrupt(SIGTERM);
    try {
      grow_aggregate(silica(), ModelSettings{}, kind(std::string(name), 256), 3);
      ADD_FAILURE() << name << ": grew on after SIGTERM";
    } catch (const Interrupted& e) {
      EXPECT_EQ(e.signal(), SIGTERM) << name;
      EXPECT_NE(std::string(e.what()).find("interrupted by signal 15 while"), std::string::npos) << e.what();
    }
    clear_interrupt();
  }
  EXPECT_NO_THROW(grow_aggregate(silica(), ModelSettings{}, kind("bpca", 256), 3));
}

TEST(ClusterKind, KeyAcceptsTheKindsAndListsThemOtherwise) {
  for (const std::string_view name : kClusterKindNames) {
    const Config c = load_config(std::nullopt, {"collision.cluster_kind=" + std::string(name)});
    EXPECT_EQ(c.collision.cluster_kind, name);
    EXPECT_EQ(cluster_kind_name(parse_cluster_kind(std::string(name))), name);
  }
  EXPECT_EQ(load_config(std::nullopt, {}).collision.cluster_kind, "random");
  const std::string listed = "must be \"random\", \"bpca\", \"bcca\", \"bam1\", \"bam2\" or \"compact\"";
  const std::string from_config = error_of([] { load_config(std::nullopt, {"collision.cluster_kind=dla"}); });
  EXPECT_NE(from_config.find("collision.cluster_kind = \"dla\": " + listed), std::string::npos) << from_config;
  const std::string from_code = error_of([] { parse_cluster_kind("BPCA"); });
  EXPECT_NE(from_code.find("collision.cluster_kind = \"BPCA\": " + listed), std::string::npos) << from_code;
}

TEST(ClusterKind, RandomIsTheFixedRadiusGrowth) {
  CollisionSpec s = kind("random", 300);
  s.filling_factor = 0.17;
  const Aggregate a = grow_aggregate(silica(), ModelSettings{}, s, 5);
  const GrownParticles g = grow_cluster_particles(silica(), 300, 0.17, reference_cluster_radius(0.76e-6, 300), 5);
  ASSERT_EQ(a.grown.particles.size(), 300u);
  for (std::size_t i = 0; i < 300; ++i) ASSERT_EQ(a.grown.particles.position[i], g.particles.position[i]);
  EXPECT_DOUBLE_EQ(a.cluster_radius, reference_cluster_radius(0.76e-6, 300));
  EXPECT_FALSE(a.fractal);
}

TEST(ClusterKind, BallisticKindsReportTheirShape) {
  for (const char* name : {"bpca", "bcca", "bam1", "bam2"}) {
    const Aggregate a = grow_aggregate(silica(), ModelSettings{}, kind(name, 256), 3);
    ASSERT_EQ(a.grown.particles.size(), 256u) << name;
    // b is measured against R_c = sqrt(5/3) R_gyr.
    const double rc = measure_aggregate(a.grown.particles.position, 0.76e-6).characteristic_radius;
    EXPECT_DOUBLE_EQ(a.cluster_radius, rc) << name;
    ASSERT_TRUE(a.fractal) << name;
    EXPECT_EQ(a.fractal->largest, 256u);
    EXPECT_GT(a.trajectories, 0u);
    for (std::size_t i = 0; i < 256; ++i) ASSERT_DOUBLE_EQ(a.grown.particles.mass[i], derive(silica()).grain_mass);
  }
  EXPECT_EQ(grow_aggregate(silica(), ModelSettings{}, kind("bam2", 256), 3).arrival_contacts[1], 1u);
}

TEST(ClusterKind, KeysAKindCannotUseAreErrors) {
  CollisionSpec s = kind("bpca", 100);
  s.cluster_radius = 2e-5;
  const std::string radius = error_of([&] { grow_aggregate(silica(), ModelSettings{}, s, 1); });
  EXPECT_NE(radius.find("collision.cluster_radius = 2e-05: only collision.cluster_kind = \"random\""),
            std::string::npos)
      << radius;
  const std::string grains = error_of([] { grow_aggregate(silica(), ModelSettings{}, kind("bcca", 300), 1); });
  EXPECT_NE(grains.find("collision.grains = 300"), std::string::npos) << grains;
  CollisionSpec sparse = kind("compact", 200);
  sparse.filling_factor = 0.05;
  const std::string phi = error_of([&] { grow_aggregate(silica(), ModelSettings{}, sparse, 1); });
  EXPECT_NE(phi.find("collision.filling_factor = 0.05"), std::string::npos) << phi;
}

TEST(ClusterKind, CollisionSetUpGrowsTheKind) {
  CollisionSpec s = kind("bam1", 128);
  s.impact_parameter = 0.5;
  s.box = 2e-4;
  const CollisionSetup setup = set_up_collision(silica(), s);
  ASSERT_EQ(setup.particles.size(), 256u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(setup.clusters[k].source, "grown");
    EXPECT_DOUBLE_EQ(setup.clusters[k].cluster_radius,
                     kCharacteristicRadiusFactor * setup.clusters[k].structure.radius_of_gyration);
  }
  EXPECT_DOUBLE_EQ(setup.impact_offset, 0.5 * setup.cluster_radius);
  // The clusters differ (their own seeds) and start apart.
  EXPECT_NE(setup.clusters[0].structure.radius_of_gyration, setup.clusters[1].structure.radius_of_gyration);
}

}  // namespace
}  // namespace dustsim
