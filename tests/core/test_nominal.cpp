#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "core/nominal.h"

namespace fpi {

// The simulation's nominal source (one library sincos per 64 cycles and the addition
// theorem in between) against sin and cos evaluated at every cycle: within a few ulps of
// the values, plus the rounding of the phase itself, which grows with t for both.
TEST(NominalSource, AgreesWithTheLibraryAtEveryCycle) {
  for (double dt : {1e-3, 1e-4, 3.7e-3}) {
    NominalParams n;
    n.values[SineNominal::Amplitude] = 1.3;
    n.values[SineNominal::Omega] = 2.0;
    n.values[SineNominal::Offset] = -0.2;
    const double amplitude = 1.3, omega = 2.0;
    NominalSource source(n, dt);
    auto check = [&](std::int64_t i) {
      const double t = static_cast<double>(i) * dt;
      const NominalPoint got = source.at(i), want = nominalAt(n, t);
      const double phase = omega * t;
      const double tol = 8e-16 + 4e-16 * phase;  // per unit of amplitude·ω^k
      EXPECT_NEAR(got.q, want.q, tol * amplitude) << "dt=" << dt << " i=" << i;
      EXPECT_NEAR(got.qDot, want.qDot, tol * amplitude * omega) << "dt=" << dt << " i=" << i;
      EXPECT_NEAR(got.qDdot, want.qDdot, tol * amplitude * omega * omega)
          << "dt=" << dt << " i=" << i;
    };
    for (std::int64_t i = 0; i < 20000; ++i) check(i);
    // Far into a long run, on both sides of a block boundary, and out of order.
    for (std::int64_t i : {std::int64_t{3'600'000'063}, std::int64_t{3'600'000'064}, std::int64_t{1'000'000'000'001},
                           std::int64_t{5}, std::int64_t{64}})
      check(i);
  }
}

// Cycle 0 is exactly the library's value (the anchor itself).
TEST(NominalSource, AnchorsAreTheLibraryValues) {
  NominalParams n;
  NominalSource source(n, 1e-3);
  for (std::int64_t i : {0, 64, 128, 6400}) {
    const NominalPoint got = source.at(i), want = nominalAt(n, static_cast<double>(i) * 1e-3);
    EXPECT_EQ(got.q, want.q) << i;
    EXPECT_EQ(got.qDot, want.qDot) << i;
    EXPECT_EQ(got.qDdot, want.qDdot) << i;
  }
}

}  // namespace fpi
