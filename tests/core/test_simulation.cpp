#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/presets.h"
#include "core/keys.h"
#include "core/simulation.h"
#include "core/splitmix64.h"
#include "test_support.h"

namespace fpi {
namespace {

Scenario shortRun(double duration = 2.0) {
  Scenario s;
  s.duration_s = duration;
  return s;
}

bool bitIdentical(const std::vector<Sample>& a, const std::vector<Sample>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Sample)) == 0;
}

}  // namespace

TEST(Simulation, SameScenarioAndSeedGiveBitIdenticalRows) {
  Scenario s = shortRun();
  s.noiseAmplitude = 0.02;
  const auto a = test::runAll(s), b = test::runAll(s);
  ASSERT_EQ(a.rows.size(), 2000u);
  EXPECT_TRUE(bitIdentical(a.rows, b.rows));
  s.seed = 2;
  EXPECT_FALSE(bitIdentical(a.rows, test::runAll(s).rows));
}

// docs/method.md §4: exactly one draw per cycle, q̃_i = q_i + A·2·(0.5 − r_i).
TEST(Simulation, MeasurementUsesOneDrawPerCycle) {
  Scenario s = shortRun(0.5);
  s.noiseAmplitude = 0.05;
  s.seed = 12345;
  const auto run = test::runAll(s);
  SplitMix64 rng(12345);
  for (const auto& row : run.rows) {
    const double r = rng.uniform();
    ASSERT_EQ(row.q_meas(), row.q() + 0.05 * 2.0 * (0.5 - r)) << "t=" << row.t();
  }
}

// Twin runs: the same noise sequence for the adaptive and the non-adaptive controller.
TEST(Simulation, TwinRunsShareTheNoiseSequence) {
  Scenario s = shortRun(1.0);
  s.noiseAmplitude = 0.02;
  const auto adaptive = test::runAll(s), other = test::runAll(twinOf(s));
  EXPECT_TRUE(s.controller.adaptive);
  EXPECT_FALSE(twinOf(s).controller.adaptive);
  ASSERT_EQ(adaptive.rows.size(), other.rows.size());
  bool trajectoriesDiffer = false;
  for (std::size_t i = 0; i < adaptive.rows.size(); ++i) {
    // q̃ − q is the noise alone; allow the rounding of the subtraction.
    const double na = adaptive.rows[i].q_meas() - adaptive.rows[i].q();
    const double nb = other.rows[i].q_meas() - other.rows[i].q();
    ASSERT_NEAR(na, nb, 1e-15) << "cycle " << i;
    trajectoriesDiffer = trajectoriesDiffer || adaptive.rows[i].q() != other.rows[i].q();
  }
  EXPECT_TRUE(trajectoriesDiffer);
}

TEST(Simulation, NonAdaptiveDeformedEqualsDesiredAndMakesNoRotation) {
  Scenario s = shortRun();
  s.controller.adaptive = false;
  s.noiseAmplitude = 0.01;
  for (const auto& row : test::runAll(s).rows) {
    ASSERT_EQ(row.qdd_def(), row.qdd_des()) << "t=" << row.t();
    ASSERT_EQ(row.phi(), 0.0);
  }
}

// While the buffer is not yet full of real samples (i < L−1), X = D and no rotation is made.
TEST(Simulation, AdaptiveStartsRotatingWhenTheBufferIsFull) {
  Scenario s = shortRun(0.1);
  s.bufferLength = 7;
  const auto run = test::runAll(s);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(run.rows[i].phi(), 0.0) << "cycle " << i;
  EXPECT_GT(run.rows[6].phi(), 0.0);
  // X = D gives q̈ᴰᵉᶠ = q̈ᴰᵉˢ up to the rounding of (qᴺᵉˣᵗᴰᵉˢ − 2F[L] + F[L−1])/δt².
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(run.rows[i].qdd_def(), run.rows[i].qdd_des(), 1e-7) << "cycle " << i;
}

// The adaptive controller realises the desired acceleration (the fixed point), the
// non-adaptive one through the imprecise model does not.
TEST(Simulation, AdaptiveRealisesTheDesiredAccelerationBetterThanItsTwin) {
  Scenario s = shortRun(5.0);
  s.metricsFrom_s = 1.0;
  const auto adaptive = test::runAll(s), plain = test::runAll(twinOf(s));
  ASSERT_TRUE(adaptive.metrics.rmsError && plain.metrics.rmsError);
  EXPECT_LT(*adaptive.metrics.rmsError, 0.5 * *plain.metrics.rmsError);
  double adaptiveGap = 0, plainGap = 0;
  for (std::size_t i = 1000; i < adaptive.rows.size(); ++i) {
    adaptiveGap += std::abs(adaptive.rows[i].qdd() - adaptive.rows[i].qdd_des());
    plainGap += std::abs(plain.rows[i].qdd() - plain.rows[i].qdd_des());
  }
  EXPECT_LT(adaptiveGap, 0.5 * plainGap);
}

TEST(Simulation, ARotationThatDoesNotExistStopsTheRun) {
  Scenario s = shortRun();
  s.plant.q0 = 0.5;
  s.controller.R = 0.5;  // ‖b‖ ≈ 0.5·√5 > R at the first rotation
  const auto run = test::runAll(s);
  EXPECT_EQ(run.metrics.outcome.status, RunStatus::Diverged);
  EXPECT_EQ(run.metrics.outcome.reason, "buffer norm ≥ R");
  EXPECT_EQ(run.metrics.outcome.steps, 4);  // cycles 0…3 are computed, cycle 4 = L−1 stops
  EXPECT_EQ(run.rows.size(), 4u);
  ASSERT_TRUE(run.metrics.outcome.divergedAt_s.has_value());
  EXPECT_DOUBLE_EQ(*run.metrics.outcome.divergedAt_s, 4 * 1e-3);
}

TEST(Simulation, APositionBeyondTheLimitStopsTheRun) {
  Scenario s = shortRun(10.0);
  s.controller.adaptive = false;
  setKey(s, "plant.k", -2000.0);  // a plant far more unstable than the model: the loop blows up
  const auto run = test::runAll(s);
  ASSERT_EQ(run.metrics.outcome.status, RunStatus::Diverged);
  EXPECT_TRUE(run.metrics.outcome.reason == "|q| > 1e6" || run.metrics.outcome.reason.rfind("non-finite", 0) == 0)
      << run.metrics.outcome.reason;
  // Every exported row is finite and the last one is below the limit.
  for (const auto& row : run.rows)
    for (std::size_t c = 0; c < kChannelCount; ++c) ASSERT_TRUE(std::isfinite(row.data()[c]));
  EXPECT_EQ(static_cast<std::int64_t>(run.rows.size()), run.metrics.outcome.steps);
  EXPECT_DOUBLE_EQ(*run.metrics.outcome.divergedAt_s, run.metrics.outcome.steps * 1e-3);
}

// docs/method.md §8: L = 10 with λa = 0.9 diverges under the rules of the spec.
TEST(Simulation, PaperL10AdaptiveDivergesAndKeepsWhatItComputed) {
  const auto run = test::runAll(presetScenario("paper-L10-adaptive"));
  EXPECT_EQ(run.metrics.outcome.status, RunStatus::Diverged);
  EXPECT_GT(run.metrics.outcome.steps, 9);
  EXPECT_LT(run.metrics.outcome.steps, 10000);
  EXPECT_EQ(static_cast<std::int64_t>(run.rows.size()), run.metrics.outcome.steps);
  EXPECT_TRUE(run.metrics.rmsError.has_value());
}

TEST(Simulation, RunsExactlyRoundOfDurationOverCycleTime) {
  Scenario s;
  s.duration_s = 0.0105;
  s.cycleTime_s = 1e-3;  // 10.5 → round → 11 cycles (round half away from zero)
  EXPECT_EQ(test::runAll(s).rows.size(), 11u);
  s.duration_s = 1e-3;
  EXPECT_EQ(test::runAll(s).rows.size(), 1u);
  const auto rows = test::runAll(shortRun(0.01)).rows;
  for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(rows[i].t(), static_cast<double>(i) * 1e-3);
}

TEST(Simulation, PdKinematicBlockHasNoIntegralTerm) {
  Scenario s = shortRun(0.01);
  s.controller.kinematic = Kinematic::PD;
  s.controller.adaptive = false;
  const auto rows = test::runAll(s).rows;
  // Cycle 0: e = 0, ė = q̇ᴺ(0) = 2 → q̈ᴰᵉˢ = 2Λ·2 = 8 (PID would give 3Λ·2 = 12).
  EXPECT_DOUBLE_EQ(rows[0].qdd_des(), 8.0);
  s.controller.kinematic = Kinematic::PID;
  EXPECT_DOUBLE_EQ(test::runAll(s).rows[0].qdd_des(), 12.0);
}

}  // namespace fpi
