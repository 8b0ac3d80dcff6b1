// core/cube_root.hpp against libm's cbrt: its error bound over [2^-1000,
// 2^1000] and on the jkr-dt contact radius's range.
#include "core/cube_root.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>

namespace dustsim {
namespace {

// The distance in units in the last place between two positive doubles.
std::int64_t ulps_apart(double a, double b) {
  return std::abs(std::bit_cast<std::int64_t>(a) - std::bit_cast<std::int64_t>(b));
}

TEST(CubeRoot, WithinFiveUlpOfLibm) {
  // Mantissas uniform in [1, 2), exponents uniform over [-1000, 1000]: the
  // first guess's error depends on both (5 ulp is the largest seen in 2e7 samples).
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(1.0, 2.0);
  std::uniform_int_distribution<int> exponent(-1000, 999);
  std::int64_t worst = 0;
  for (int k = 0; k < 200000; ++k) {
    const double x = std::ldexp(mantissa(rng), exponent(rng));
    worst = std::max(worst, ulps_apart(cube_root(x), std::cbrt(x)));
  }
  EXPECT_LE(worst, 5);
  // The ends of the range.
  EXPECT_LE(ulps_apart(cube_root(std::ldexp(1.0, -1000)), std::cbrt(std::ldexp(1.0, -1000))), 5);
  EXPECT_LE(ulps_apart(cube_root(std::ldexp(1.0, 1000)), std::cbrt(std::ldexp(1.0, 1000))), 5);
}

TEST(CubeRoot, PerfectCubesAndTheContactRadiusRange) {
  for (double r : {1.0, 2.0, 3.0, 10.0, 0.5, 1e-5})
    EXPECT_LE(ulps_apart(cube_root(r * r * r), r), 2) << r;
  // jkr::contact_radius takes cbrt(1/36 + root), root >= 0: from 1/36 up.
  for (double x = 1.0 / 36.0; x < 1e3; x *= 1.01) EXPECT_LE(ulps_apart(cube_root(x), std::cbrt(x)), 5) << x;
}

}  // namespace
}  // namespace dustsim
