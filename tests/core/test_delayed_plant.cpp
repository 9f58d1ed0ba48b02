#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "core/delayed_plant.h"

namespace fpi {
namespace {

PlantParams harmonic(Integrator integrator) {
  PlantParams p;
  p.values[VanDerPol::K] = 150.0;
  p.m = 1.5;  // ω² = 100
  p.tau_s = 0.0;
  p.values[VanDerPol::B1] = 0.0;
  p.values[VanDerPol::B2] = 0.0;
  p.q0 = 1.0;
  p.qdot0 = 0.3;
  p.integrator = integrator;
  return p;
}

}  // namespace

// Explicit Euler on q̈ = −ω²q multiplies ω²q² + q̇² by exactly (1 + h²ω²) per step.
TEST(DelayedPlant, ExplicitEulerEnergyGrowthIsExact) {
  const double h = 1e-3, w2 = 100.0;
  DelayedPlant<VanDerPol> plant(harmonic(Integrator::ExplicitEuler), h);
  const int n = 2000;
  for (int i = 0; i < n; ++i) plant.advanceCycle(0.0);
  const double energy = w2 * plant.q() * plant.q() + plant.qDot() * plant.qDot();
  const double expected = (w2 * 1.0 + 0.09) * std::pow(1.0 + h * h * w2, n);
  EXPECT_NEAR(energy / expected, 1.0, 1e-12);
}

// Semi-implicit (symplectic) Euler keeps ω²q² + q̇² − hω²·q·q̇ constant.
TEST(DelayedPlant, SemiImplicitEulerKeepsItsModifiedEnergy) {
  const double h = 1e-3, w2 = 100.0;
  DelayedPlant<VanDerPol> plant(harmonic(Integrator::SemiImplicitEuler), h);
  auto invariant = [&] { return w2 * plant.q() * plant.q() + plant.qDot() * plant.qDot() - h * w2 * plant.q() * plant.qDot(); };
  plant.advanceCycle(0.0);
  const double first = invariant();
  for (int i = 0; i < 20000; ++i) plant.advanceCycle(0.0);
  EXPECT_NEAR(invariant() / first, 1.0, 1e-10);
}

// The free motion of the harmonic oscillator: cos/sin to O(h).
TEST(DelayedPlant, FollowsTheFreeHarmonicMotion) {
  PlantParams p = harmonic(Integrator::SemiImplicitEuler);
  p.substeps = 10;
  DelayedPlant<VanDerPol> plant(p, 1e-3);
  for (int i = 0; i < 1000; ++i) plant.advanceCycle(0.0);
  const double t = 1.0, w = 10.0;
  EXPECT_NEAR(plant.q(), std::cos(w * t) + 0.3 / w * std::sin(w * t), 2e-3);
}

// Substeps refine the same cycle: h = δt/substeps, so 10 cycles with 10 substeps equal
// 100 cycles of δt/10 with 1 substep.
TEST(DelayedPlant, SubstepsEqualAFinerCycle) {
  PlantParams coarse = harmonic(Integrator::SemiImplicitEuler);
  coarse.tau_s = 6e-3;
  coarse.values[VanDerPol::B1] = 1.5;
  coarse.values[VanDerPol::B2] = 2.5;
  coarse.substeps = 10;
  PlantParams fine = coarse;
  fine.substeps = 1;
  DelayedPlant<VanDerPol> a(coarse, 1e-3), b(fine, 1e-4);
  for (int i = 0; i < 10; ++i) a.advanceCycle(0.7);
  for (int i = 0; i < 100; ++i) b.advanceCycle(0.7);
  EXPECT_EQ(a.q(), b.q());
  EXPECT_EQ(a.qDot(), b.qDot());
}

// For the first n_τ + 1 fine steps the delayed state is the initial state, so q̈ is the
// constant −k·q0/m and q̇ grows linearly.
TEST(DelayedPlant, DelayUsesTheInitialHistory) {
  PlantParams p;
  p.q0 = 1.0;
  p.qdot0 = 0.0;
  p.tau_s = 6e-3;  // n_τ = 6 at h = 1 ms
  DelayedPlant<VanDerPol> plant(p, 1e-3);
  const double qdd = (-p.values[VanDerPol::K] * 1.0) / p.m;
  for (int j = 1; j <= 7; ++j) {
    plant.advanceCycle(0.0);
    EXPECT_NEAR(plant.qDot(), j * 1e-3 * qdd, 1e-12) << "fine step " << j;
  }
  plant.advanceCycle(0.0);  // step 7 sees the state of step 1, no longer the initial one
  EXPECT_GT(std::abs(plant.qDot() - 8e-3 * qdd), 1e-9);
}

// docs/method.md §1: with u = 0 a small deviation from q = 0 grows into a limit cycle.
TEST(DelayedPlant, SmallDeviationGrowsIntoALimitCycle) {
  PlantParams p;  // the default exact plant
  p.q0 = 0.01;
  DelayedPlant<VanDerPol> plant(p, 1e-3);
  auto amplitudeOver = [&](int cycles) {
    double peak = 0.0;
    for (int i = 0; i < cycles; ++i) {
      plant.advanceCycle(0.0);
      peak = std::max(peak, std::abs(plant.q()));
    }
    return peak;
  };
  const double early = amplitudeOver(1000);
  amplitudeOver(40000);
  const double late1 = amplitudeOver(5000);
  const double late2 = amplitudeOver(5000);
  EXPECT_LT(early, 0.05);
  EXPECT_GT(late1, 0.3);               // it grew by far more than the initial deviation
  EXPECT_LT(late1, 5.0);               // and stays bounded
  EXPECT_NEAR(late2 / late1, 1.0, 0.02);  // on a limit cycle the amplitude is steady
}

// With no delay and net positive damping, q = 0 is stable.
TEST(DelayedPlant, WithoutDelayTheDefaultDampingIsStable) {
  PlantParams p;
  p.tau_s = 0.0;  // b1·a² − b2 = −0.34 < 0: damping
  p.q0 = 0.01;
  DelayedPlant<VanDerPol> plant(p, 1e-3);
  for (int i = 0; i < 30000; ++i) plant.advanceCycle(0.0);
  EXPECT_LT(std::abs(plant.q()), 1e-3);
}

// The ring of n_τ + 1 states against the obvious delay line that keeps every state: the
// same arithmetic on the same delayed states, so the same bits, for several delays,
// substep counts and both integrators, past many wraps of the ring.
TEST(DelayedPlant, RingEqualsAFullHistory) {
  for (int substeps : {1, 3}) {
    for (double tau : {0.0, 1e-3, 6e-3, 7.5e-3}) {
      for (Integrator integ : {Integrator::SemiImplicitEuler, Integrator::ExplicitEuler}) {
        PlantParams p;  // the default van der Pol plant, far from linear
        p.q0 = 0.2;
        p.qdot0 = -0.1;
        p.tau_s = tau;
        p.substeps = substeps;
        p.integrator = integ;
        const double dt = 1e-3, h = dt / substeps;
        DelayedPlant<VanDerPol> plant(p, dt);
        const auto nTau = static_cast<std::size_t>(std::llround(tau / h));
        std::vector<std::pair<double, double>> all{{p.q0, p.qdot0}};
        double q = p.q0, qDot = p.qdot0;
        for (int i = 0; i < 400; ++i) {
          const double u = 30.0 * std::sin(0.05 * i);
          plant.advanceCycle(u);
          for (int n = 0; n < substeps; ++n) {
            const std::size_t j = all.size() - 1;
            const auto& d = all[j > nTau ? j - nTau : 0];
            const double qdd = plant.acceleration(d.first, d.second, u);
            if (integ == Integrator::SemiImplicitEuler) {
              qDot += h * qdd;
              q += h * qDot;
            } else {
              q += h * qDot;
              qDot += h * qdd;
            }
            all.emplace_back(q, qDot);
          }
          ASSERT_EQ(plant.q(), q) << "substeps=" << substeps << " tau=" << tau << " cycle " << i;
          ASSERT_EQ(plant.qDot(), qDot) << "substeps=" << substeps << " tau=" << tau << " cycle " << i;
        }
      }
    }
  }
}

}  // namespace fpi
