// Spatial sorting of grains: the Morton key, the permutation, and what it keeps.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "engine/spatial_order.hpp"
#include "support/grain_systems.hpp"

namespace dustsim {
namespace {

TEST(MortonKey, InterleavesBitsXLowest) {
  EXPECT_EQ(morton_key(0, 0, 0), 0u);
  EXPECT_EQ(morton_key(1, 0, 0), 1u);
  EXPECT_EQ(morton_key(0, 1, 0), 2u);
  EXPECT_EQ(morton_key(0, 0, 1), 4u);
  EXPECT_EQ(morton_key(3, 0, 0), 0b1001u);
  EXPECT_EQ(morton_key(0b101, 0b011, 0b110), 0b101'110'011u);  // bits (z y x) per level, highest level first
  const std::uint32_t top = (1u << 21) - 1;
  EXPECT_EQ(morton_key(top, top, top), (std::uint64_t{1} << 63) - 1);
  EXPECT_EQ(morton_key(1u << 21, 0, 0), 0u);  // only the low 21 bits count
}

TEST(SpatialOrder, IsAPermutationThatGroupsNeighbours) {
  const Material m = silica();
  Particles p = test::random_clump(m, 4096, {5e-5, 5e-5, 5e-5}, 1.0, 1e5, 9);
  // Scramble the storage order, as cluster growth does.
  std::vector<std::uint32_t> scramble(p.size());
  std::iota(scramble.begin(), scramble.end(), 0u);
  std::mt19937_64 rng(4);
  std::shuffle(scramble.begin(), scramble.end(), rng);
  permute(p, scramble);

  const Box box{1e-4};
  const std::vector<std::uint32_t> order = spatial_order(p.position, box, 1.72e-6);
  std::vector<std::uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::uint32_t k = 0; k < sorted.size(); ++k) ASSERT_EQ(sorted[k], k);

  // Mean distance between grains adjacent in memory: 1.5 lattice spacings after
  // sorting (the curve jumps between octants now and then), 10 before.
  const auto mean_step = [](const Particles& q) {
    double sum = 0;
    for (std::size_t k = 1; k < q.size(); ++k) sum += norm(q.position[k] - q.position[k - 1]);
    return sum / static_cast<double>(q.size() - 1);
  };
  const double before = mean_step(p);
  const Particles original = p;
  permute(p, order);
  const double after = mean_step(p);
  EXPECT_LT(after, 0.25 * before);
  EXPECT_LT(after, 4 * m.grain_radius);

  // Every array moved together: each grain's data still matches its id.
  for (std::size_t k = 0; k < p.size(); ++k) {
    const std::size_t old = order[k];
    EXPECT_EQ(p.id[k], original.id[old]);
    EXPECT_EQ(p.position[k], original.position[old]);
    EXPECT_EQ(p.velocity[k], original.velocity[old]);
    EXPECT_EQ(p.spin[k], original.spin[old]);
    EXPECT_EQ(p.force[k], original.force[old]);
    EXPECT_EQ(p.torque[k], original.torque[old]);
    EXPECT_EQ(p.radius[k], original.radius[old]);
    EXPECT_EQ(p.mass[k], original.mass[old]);
    EXPECT_EQ(p.inv_mass[k], original.inv_mass[old]);
    EXPECT_EQ(p.inv_inertia[k], original.inv_inertia[old]);
    EXPECT_EQ(p.origin[k], original.origin[old]);
  }
}

// Two clumps side by side along one axis, centred on the box centre in the
// other two (as the collision set-up places them), where every level of the
// curve has a boundary. The curve's first split must run between the clumps
// whichever axis they lie along: the first half of the order is one clump.
// With a fixed axis order (z most significant), the split cuts both clumps
// through their middles for clumps along x or y, and threads sharing the grains
// at the middle of the order then share hundreds of pairs.
TEST(SpatialOrder, FirstSplitRunsAcrossTheWidestExtent) {
  const Material m = silica();
  const double side = 1e-4, c = side / 2, offset = 12 * m.grain_radius;
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 shift{};
    (axis == 0 ? shift.x : axis == 1 ? shift.y : shift.z) = offset;
    Particles p = test::random_clump(m, 512, Vec3{c, c, c} - shift, 1.0, 1e5, 3);
    const Particles right = test::random_clump(m, 512, Vec3{c, c, c} + shift, 1.0, 1e5, 5);
    for (std::size_t k = 0; k < right.size(); ++k)
      p.add(right.position[k], right.velocity[k], right.radius[k], m.density, 1, right.spin[k]);
    const std::vector<std::uint32_t> order = spatial_order(p.position, Box{side}, 1.72e-6);
    for (std::size_t k = 0; k < order.size(); ++k) {
      SCOPED_TRACE(::testing::Message() << "axis " << axis << ", place " << k);
      ASSERT_EQ(p.origin[order[k]], k < 512 ? 0 : 1);
    }
  }
}

}  // namespace
}  // namespace dustsim
