#pragma once
// A cube root without branches or library calls, so that a loop over vector
// lanes that needs one still vectorizes (libm's cbrt is a call the compiler
// cannot vectorize; the jkr-dt law's contact radius takes one per contact and
// step: contact/jkr.hpp).
//
// For a positive, normal x: the classic first guess from the exponent bits
// (dividing the high word of x by 3 divides its exponent by 3; the constant
// B1 = 715094163 = (1023 - 1023/3 - 0.03306235651) 2^20 centres the guess's
// error, about 1/30 at most), then three Halley steps
//   t <- t (t^3 + 2 x) / (2 t^3 + x),
// each of which triples the correct bits (5 -> 15 -> 45 -> 53); what is left
// is rounding: within 5 ulp of libm's cbrt for x in [2^-1000, 2^1000]
// (tests/unit/test_cube_root.cpp). Not for 0, negative, subnormal or
// non-finite x, nor within a factor 2^23 of the largest double (2 t^3 + x
// overflows).
#include <bit>
#include <cstdint>

namespace dustsim {

inline double cube_root(double x) {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
  // The high 32 bits over 3, as a 32 x 32 -> 64-bit product (0xAAAAAAAB =
  // ceil(2^33 / 3)): exact for every 32-bit value, and vectorizable.
  const std::uint64_t high = bits >> 32;
  const std::uint64_t third = (high * 0xAAAAAAABull) >> 33;
  double t = std::bit_cast<double>((third + 715094163ull) << 32);
  for (int step = 0; step < 3; ++step) {
    const double t3 = t * t * t;
    t *= (t3 + 2.0 * x) / (2.0 * t3 + x);
  }
  return t;
}

}  // namespace dustsim
