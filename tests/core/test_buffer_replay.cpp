// The buffers of any cycle by replay (core/buffer_replay.h), and the rotation's plane.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/buffer_replay.h"
#include "core/keys.h"
#include "core/presets.h"
#include "core/simulation.h"
#include "test_support.h"

namespace fpi {
namespace {

bool sameRow(const Sample& a, const Sample& b) { return std::memcmp(a.data(), b.data(), sizeof(Sample)) == 0; }

// The buffers of the cycle the run just computed, stepping one cycle at a time.
std::vector<CycleBuffers> stepped(const Scenario& s, std::int64_t cycles) {
  Simulation sim(s);
  std::vector<CycleBuffers> out;
  Sample row;
  for (std::int64_t i = 0; i < cycles && sim.step(row); ++i) out.push_back({sim.buffers(), row});
  return out;
}

}  // namespace

// Replays in any order give the buffers and the row the run had at that cycle.
TEST(BufferReplay, AnyCycleEqualsTheRunSteppedToIt) {
  Scenario s = presetScenario("paper-L5-noise-adaptive");
  s.duration_s = 0.5;
  const auto truth = stepped(s, 500);
  ASSERT_EQ(truth.size(), 500u);
  BufferReplay replay;
  for (std::int64_t k : {0, 3, 4, 250, 499, 100, 101, 7}) {
    const auto b = replay.at(s, k);
    ASSERT_TRUE(b) << k;
    const CycleBuffers& t = truth[static_cast<std::size_t>(k)];
    EXPECT_EQ(b->buffers.cycle, k);
    EXPECT_TRUE(sameRow(b->row, t.row)) << k;
    EXPECT_EQ(b->buffers.measured, t.buffers.measured) << k;
    EXPECT_EQ(b->buffers.fitted, t.buffers.fitted) << k;
    EXPECT_EQ(b->buffers.desired, t.buffers.desired) << k;
    EXPECT_EQ(b->buffers.deformed, t.buffers.deformed) << k;
  }
  EXPECT_FALSE(replay.at(s, 500));  // the run has 500 cycles
  EXPECT_FALSE(replay.at(s, -1));
  // A changed scenario is replayed anew, not continued.
  Scenario other = s;
  other.seed = 7;
  const auto b = replay.at(other, 250);
  ASSERT_TRUE(b);
  EXPECT_NE(b->buffers.measured, truth[250].buffers.measured);
}

// A long buffer is replayed a few cycles between two looks at the cancel flag (with
// L = 100 000 the window waited seconds for 4096 of them when another cycle was chosen), and
// a replay continued block after block gives the run's buffers.
TEST(BufferReplay, ALongBufferIsReplayedInShortBlocks) {
  Scenario s = presetScenario("paper-L5-adaptive");
  EXPECT_EQ(BufferReplay::blockCycles(s), 4096);
  s.bufferLength = kMaxBufferLength;
  EXPECT_GE(BufferReplay::blockCycles(s), 1);
  EXPECT_LE(BufferReplay::blockCycles(s), 8);
  s.bufferLength = 2000;  // 258 cycles a block
  ASSERT_LT(BufferReplay::blockCycles(s), 300);
  s.duration_s = 0.3;
  const auto truth = stepped(s, 300);
  ASSERT_EQ(truth.size(), 300u);
  BufferReplay replay;
  for (std::int64_t k : {299, 60}) {  // across blocks; then anew from the start
    const auto b = replay.at(s, k);
    ASSERT_TRUE(b) << k;
    const CycleBuffers& t = truth[static_cast<std::size_t>(k)];
    EXPECT_TRUE(sameRow(b->row, t.row)) << k;
    EXPECT_EQ(b->buffers.fitted, t.buffers.fitted) << k;
    EXPECT_EQ(b->buffers.deformed, t.buffers.deformed) << k;
  }
}

// docs/method.md §2: W ends with q̃_i, F = O ends with q̄_i, D ends with the next desired position
// (seed eq. 4), q̈ᴰᵉᶠ comes from X's last three entries (seed eq. 5), and the plane's φ
// is the recorded φ; λa and R are those in force.
TEST(BufferReplay, BuffersAgreeWithTheRecordedChannels) {
  Scenario s = presetScenario("paper-L5-noise-adaptive");
  s.duration_s = 0.3;
  const double dt = s.cycleTime_s, dt2 = dt * dt;
  const int L = s.bufferLength;
  for (const CycleBuffers& c : stepped(s, 300)) {
    const BufferSnapshot& b = c.buffers;
    ASSERT_EQ(b.measured.size(), static_cast<std::size_t>(L));
    ASSERT_EQ(b.desired.size(), static_cast<std::size_t>(L));
    EXPECT_TRUE(b.adaptive);
    EXPECT_EQ(b.R, s.controller.R);
    EXPECT_EQ(b.lambdaA, s.controller.lambda_a);
    EXPECT_EQ(b.measured.back(), c.row.q_meas());
    EXPECT_EQ(b.fitted.back(), c.row.q_filt());
    EXPECT_NEAR(b.desired.back(), c.row.qdd_des() * dt2 + 2 * b.fitted[L - 1] - b.fitted[L - 2], 1e-15);
    const double qddDef = (b.deformed[L - 1] - 2 * b.deformed[L - 2] + b.deformed[L - 3]) / dt2;
    EXPECT_NEAR(qddDef, c.row.qdd_def(), 1e-9 * (1 + std::abs(c.row.qdd_def())));
    const RotationPlane p = rotationPlane(b);
    ASSERT_TRUE(p.exists);
    if (b.cycle >= L - 1) {
      EXPECT_EQ(p.phi, c.row.phi()) << b.cycle;
      EXPECT_GT(p.phi, 0.0);
    }
    EXPECT_DOUBLE_EQ(p.theta, s.controller.lambda_a * p.phi);
    EXPECT_LE(p.x1 * p.x1 + p.x2 * p.x2, 1.0 + 1e-12);  // a unit vector's projection
    EXPECT_GT(p.x1, 0.99);                             // X is close to O when R ≫ ‖buffers‖
  }
}

// A non-adaptive run keeps no D and X (no rotation can follow); RFPT has no rotation.
TEST(BufferReplay, NoRotationWithoutTheRotation) {
  Scenario s = presetScenario("paper-L5-nonadaptive");
  s.duration_s = 0.05;
  auto b = BufferReplay().at(s, 20);
  ASSERT_TRUE(b);
  EXPECT_FALSE(b->buffers.adaptive);
  EXPECT_TRUE(b->buffers.desired.empty());
  EXPECT_EQ(b->buffers.fitted.size(), static_cast<std::size_t>(s.bufferLength));
  EXPECT_FALSE(rotationPlane(b->buffers).exists);

  Scenario r = presetScenario("beyond-rfpt-L5");
  r.duration_s = 0.05;
  b = BufferReplay().at(r, 20);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->buffers.deformation, DeformationKind::Rfpt);
  EXPECT_TRUE(b->buffers.desired.empty());
  EXPECT_FALSE(rotationPlane(b->buffers).exists);
}

// A run that diverges: the last cycle shown is the one before the divergence, with the
// buffers it left (the stepped run's buffers of that cycle).
TEST(BufferReplay, DivergedRunEndsAtTheCycleBeforeIt) {
  Scenario s = presetScenario("paper-L5-adaptive");
  s.controller.R = 2.0;  // ‖buffers‖ reaches R soon: "buffer norm ≥ R"
  setKey(s, "nominal.offset", 1.5);
  const auto truth = test::runAll(s);
  ASSERT_EQ(truth.metrics.outcome.status, RunStatus::Diverged);
  const std::int64_t steps = truth.metrics.outcome.steps;
  ASSERT_GT(steps, 0);
  const auto stepsTruth = stepped(s, steps);
  BufferReplay replay;
  const auto last = replay.at(s, steps - 1);
  ASSERT_TRUE(last);
  EXPECT_TRUE(sameRow(last->row, truth.rows.back()));
  EXPECT_EQ(last->buffers.deformed, stepsTruth.back().buffers.deformed);
  EXPECT_FALSE(replay.at(s, steps));
}

}  // namespace fpi
