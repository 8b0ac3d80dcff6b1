// The seeded generator: reproducible, uniform, and its derived deviates.
#include <gtest/gtest.h>

#include <cmath>

#include "core/random.hpp"

namespace dustsim {
namespace {

TEST(Random, SameSeedSameSequenceOtherSeedOther) {
  Random a(42), b(42), c(43);
  for (int k = 0; k < 100; ++k) {
    const auto x = a.next();
    EXPECT_EQ(x, b.next());
    EXPECT_NE(x, c.next());
  }
}

TEST(Random, UniformMomentsAndRange) {
  Random r(1);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int k = 0; k < n; ++k) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  // Mean 1/2 and variance 1/12; standard error of the mean 0.29/sqrt(n) = 6.5e-4.
  EXPECT_NEAR(sum / n, 0.5, 4e-3);
  EXPECT_NEAR(sum2 / n - std::pow(sum / n, 2), 1.0 / 12.0, 2e-3);
}

TEST(Random, BelowStaysInRangeAndHitsEveryValue) {
  Random r(3);
  int seen[7] = {};
  for (int k = 0; k < 7000; ++k) {
    const auto v = r.below(7);
    ASSERT_LT(v, 7u);
    ++seen[v];
  }
  for (int v : seen) EXPECT_NEAR(v, 1000, 150);
}

TEST(Random, UnitVectorsAreIsotropic) {
  Random r(5);
  Vec3 mean;
  double zz = 0;
  const int n = 100000;
  for (int k = 0; k < n; ++k) {
    const Vec3 u = r.unit_vector();
    ASSERT_NEAR(norm(u), 1.0, 1e-12);
    mean += u;
    zz += u.z * u.z;
  }
  EXPECT_LT(norm(mean / n), 0.01);
  EXPECT_NEAR(zz / n, 1.0 / 3.0, 0.01);  // <z^2> = 1/3 for an isotropic direction
}

TEST(Random, RotationsAreProperAndUniform) {
  Random r(9);
  double trace_sum = 0, trace2_sum = 0;
  const int n = 50000;
  for (int k = 0; k < n; ++k) {
    const Mat3 m = r.rotation();
    // Orthonormal rows.
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        double d = 0;
        for (int l = 0; l < 3; ++l) d += m.m[i][l] * m.m[j][l];
        ASSERT_NEAR(d, i == j ? 1.0 : 0.0, 1e-12);
      }
    const Vec3 r0{m.m[0][0], m.m[0][1], m.m[0][2]}, r1{m.m[1][0], m.m[1][1], m.m[1][2]},
        r2{m.m[2][0], m.m[2][1], m.m[2][2]};
    ASSERT_NEAR(dot(cross(r0, r1), r2), 1.0, 1e-12);  // determinant +1
    const double trace = m.m[0][0] + m.m[1][1] + m.m[2][2];
    trace_sum += trace;
    trace2_sum += trace * trace;
  }
  // Haar-uniform rotations: the angle theta has density (1 - cos theta)/pi, so
  // E[trace] = E[1 + 2 cos theta] = 0 and E[trace^2] = 1 (the trace is the character
  // of the 3-dimensional representation). Standard error ~ 1/sqrt(n) = 0.0045.
  EXPECT_NEAR(trace_sum / n, 0.0, 0.02);
  EXPECT_NEAR(trace2_sum / n, 1.0, 0.03);
}

}  // namespace
}  // namespace dustsim
