#include <gtest/gtest.h>

#include <cstring>
#include <malloc.h>

#include "core/run.h"
#include "core/sweep.h"

namespace fpi {
namespace {

std::string refusal(const std::string& spec) {
  try {
    parseSweepAxis(spec);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

Scenario shortScenario() {
  Scenario s;
  s.duration_s = 0.5;
  return s;
}

}  // namespace

TEST(Sweep, RangesAreInclusiveWithinTheTolerance) {
  EXPECT_EQ(parseSweepAxis("buffer_length=3:9:2").values, (std::vector<std::string>{"3", "5", "7", "9"}));
  EXPECT_EQ(parseSweepAxis("controller.lambda_a=1:0:-0.5").values, (std::vector<std::string>{"1", "0.5", "0"}));
  // STOP is kept when START + k·STEP passes it by at most 1e-9·|STEP| (docs/method.md §7).
  EXPECT_EQ(parseSweepAxis("controller.R=1:2.0000000004:0.5").values, (std::vector<std::string>{"1", "1.5", "2"}));
  EXPECT_EQ(parseSweepAxis("controller.R=1:1.9999999999:0.5").values, (std::vector<std::string>{"1", "1.5", "2"}));
  EXPECT_EQ(parseSweepAxis("controller.R=1:1.999999999:0.5").values, (std::vector<std::string>{"1", "1.5"}));
  EXPECT_EQ(parseSweepAxis("controller.lambda_a=0.2:0.2:0.1").values, (std::vector<std::string>{"0.2"}));
  EXPECT_EQ(parseSweepAxis("controller.kinematic=PID,PD").values, (std::vector<std::string>{"PID", "PD"}));
}

// docs/method.md §7: START + k·STEP rounded to the most decimal places written in START, STOP or
// STEP. In binary, 0.3 + 2·0.3 is 0.8999999999999999 and 0.1 + 2·0.1 is 0.30000000000000004.
TEST(Sweep, RangesAreTheDecimalsTyped) {
  EXPECT_EQ(parseSweepAxis("controller.lambda_a=0.3:0.9:0.3").values, (std::vector<std::string>{"0.3", "0.6", "0.9"}));
  const auto tenths = parseSweepAxis("controller.lambda_a=0.1:1.0:0.1").values;
  EXPECT_EQ(tenths, (std::vector<std::string>{"0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "0.7", "0.8", "0.9", "1"}));
  // 1e-3 counts as three places; the most places of the three wins.
  EXPECT_EQ(parseSweepAxis("cycle_time_s=1e-3:3e-3:1e-3").values, (std::vector<std::string>{"0.001", "0.002", "0.003"}));
  EXPECT_EQ(parseSweepAxis("controller.R=0.5:1:0.25").values, (std::vector<std::string>{"0.5", "0.75", "1"}));
  EXPECT_EQ(parseSweepAxis("controller.R=1:2:0.35").values, (std::vector<std::string>{"1", "1.35", "1.7"}));
  EXPECT_EQ(parseSweepAxis("noise_amplitude=0:0.03:0.01").values, (std::vector<std::string>{"0", "0.01", "0.02", "0.03"}));
  EXPECT_EQ(parseSweepAxis("controller.lambda_a=-0.3:-0.9:-0.3").values,
            (std::vector<std::string>{"-0.3", "-0.6", "-0.9"}));
  EXPECT_EQ(parseSweepAxis("controller.R=2.5e1:5e1:1.25e1").values, (std::vector<std::string>{"25", "37.5", "50"}));
  // Beyond 17 digits at those places, binary arithmetic remains (exact enough at 1e300).
  EXPECT_EQ(parseSweepAxis("controller.R=1e300:3e300:1e300").values.size(), 3u);
}

// A zero may carry any exponent: "0e99999999999" is 0, not a failure to read the exponent, and
// values below one are read with their leading zeros. Each value is shown as the shortest text
// that reads back to it (README, --sweep): "5e-04" is shorter than "0.0005", "1e+06" than "1000000".
TEST(Sweep, ZerosWithHugeExponentsAndSmallValuesAreNumbersLikeAnyOther) {
  EXPECT_EQ(parseSweepAxis("controller.R=0e99999999999:2:1").values, (std::vector<std::string>{"0", "1", "2"}));
  EXPECT_EQ(parseSweepAxis("controller.R=0e-99999999999:2:1").values, (std::vector<std::string>{"0", "1", "2"}));
  EXPECT_EQ(parseSweepAxis("controller.R=0E+2147483648:1:0.5").values, (std::vector<std::string>{"0", "0.5", "1"}));
  EXPECT_EQ(parseSweepAxis("noise_amplitude=0.0005:0.0015:0.0005").values,
            (std::vector<std::string>{"5e-04", "0.001", "0.0015"}));
  EXPECT_EQ(parseSweepAxis("controller.lambda_a=-0.002:0:0.001").values, (std::vector<std::string>{"-0.002", "-0.001", "0"}));
  EXPECT_EQ(parseSweepAxis("controller.R=-12.5:-10:1.25").values, (std::vector<std::string>{"-12.5", "-11.25", "-10"}));
  // The largest range there is: 10⁶ values, the last one exactly STOP.
  const auto million = parseSweepAxis("seed=1:1000000:1").values;
  ASSERT_EQ(million.size(), 1'000'000u);
  EXPECT_EQ(million[999'998], "999999");
  EXPECT_EQ(million.back(), "1e+06");
}

// The runs use the values the CSV shows: the doubles nearest to 0.3, 0.6 and 0.9.
TEST(Sweep, RunsUseTheRoundedValues) {
  const auto plan = planSweep(shortScenario(), {parseSweepAxis("controller.lambda_a=0.3:0.9:0.3")});
  ASSERT_EQ(plan.size(), 3u);
  EXPECT_EQ(plan.scenario(0).controller.lambda_a, 0.3);
  EXPECT_EQ(plan.scenario(1).controller.lambda_a, 0.6);
  EXPECT_EQ(plan.scenario(2).controller.lambda_a, 0.9);
  SweepResult none;
  none.metrics.resize(3);
  none.done.assign(3, true);
  const auto csv = sweepCsv(plan, none);
  EXPECT_NE(csv.find("\n0.3,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n0.6,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n0.9,"), std::string::npos) << csv;
}

TEST(Sweep, BadSpecificationsNameTheProblem) {
  EXPECT_EQ(refusal("controller.foo=1:2:1"), "--sweep controller.foo: unknown key 'controller.foo' (valid keys in controller: Lambda_per_s, R, adaptive, "
            "deformation, kinematic, lambda_a, rfpt)");
  EXPECT_EQ(refusal("buffer_length=3:9:0"), "--sweep buffer_length: STEP must not be 0");
  EXPECT_EQ(refusal("buffer_length=9:3:1"), "--sweep buffer_length: the range 9:3:1 is empty");
  EXPECT_EQ(refusal("buffer_length=3:x:1"), "--sweep buffer_length: STOP must be a finite number, got 'x'");
  EXPECT_EQ(refusal("buffer_length=3:9"), "--sweep buffer_length: a range is START:STOP:STEP, got '3:9'");
  EXPECT_EQ(refusal("buffer_length="), "--sweep buffer_length: no values given");
  EXPECT_EQ(refusal("buffer_length=3,,5"), "--sweep buffer_length: empty value in '3,,5'");
  EXPECT_EQ(refusal("buffer_length"), "--sweep expects KEY=START:STOP:STEP or KEY=V1,V2,..., got 'buffer_length'");
  EXPECT_EQ(refusal("seed=0:1e9:1"), "--sweep seed: the range 0:1e9:1 has more than 1000000 values");
}

// A STEP that does not move the values (the spacing of doubles near 1.2e19 is 2048) made
// START + k·STEP stay at START for ever: the range grew until memory ran out (found by the
// window's monkey test, typing into the stability map's fields).
TEST(Sweep, AStepBelowThePrecisionOfTheValuesIsRefused) {
  EXPECT_EQ(refusal("controller.R=12345678901234567890:12345678901234567890:5e-324"),
            "--sweep controller.R: the range 12345678901234567890:12345678901234567890:5e-324 has a STEP below the "
            "precision of its values");
  EXPECT_EQ(refusal("controller.R=1e19:1.0000000000000001e19:1"),
            "--sweep controller.R: the range 1e19:1.0000000000000001e19:1 has a STEP below the precision of its values");
  // A step that does move them is taken: 2048 is the spacing there.
  EXPECT_EQ(parseSweepAxis("controller.R=9223372036854775808:9223372036854779904:2048").values.size(), 3u);
}

TEST(Sweep, PlanIsTheProductWithTheLastKeyFastest) {
  const auto plan = planSweep(shortScenario(), {parseSweepAxis("buffer_length=3,4"), parseSweepAxis("seed=1:3:1")});
  ASSERT_EQ(plan.size(), 6u);
  EXPECT_EQ(plan.scenario(0).bufferLength, 3);
  EXPECT_EQ(plan.scenario(0).seed, 1u);
  EXPECT_EQ(plan.scenario(2).seed, 3u);
  EXPECT_EQ(plan.scenario(3).bufferLength, 4);
  EXPECT_EQ(plan.scenario(3).seed, 1u);
}

TEST(Sweep, InvalidCombinationIsRefusedBeforeAnythingRuns) {
  try {
    planSweep(shortScenario(), {parseSweepAxis("buffer_length=1:5:1")});
    ADD_FAILURE();
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(), "--sweep combination buffer_length=1: buffer_length must be an integer >= 3, got 1");
  }
}

// The plan is made lazily: 10⁷ combinations are their axes (about 1200 values), not 10⁷
// scenarios (a scenario is about 1 KiB: 10 GB). The combination's scenario is the base
// with its values, made when asked for.
TEST(Sweep, TenMillionCombinationsArePlannedWithoutKeepingThem) {
  const std::vector<SweepAxis> axes{parseSweepAxis("buffer_length=3:102:1"), parseSweepAxis("controller.lambda_a=0.001:1:0.001"),
                                    parseSweepAxis("noise_amplitude=0:0.099:0.001")};
  ASSERT_EQ(axes[0].values.size(), 100u);
  ASSERT_EQ(axes[1].values.size(), 1000u);
  ASSERT_EQ(axes[2].values.size(), 100u);
  const std::size_t before = mallinfo2().uordblks;
  const SweepPlan plan = planSweep(shortScenario(), axes);
  const std::size_t used = mallinfo2().uordblks - before;
  EXPECT_EQ(plan.size(), 10'000'000u);
  EXPECT_LT(used, std::size_t{1} << 20) << "bytes held by the plan";
  // Combination c = (i·1000 + j)·100 + k: L = 3 + i, λa = (j + 1)/1000, noise k/1000.
  const std::size_t c = (57 * 1000 + 431) * 100 + 9;
  EXPECT_EQ(plan.indexOf(c), (std::vector<std::size_t>{57, 431, 9}));
  const Scenario s = plan.scenario(c);
  EXPECT_EQ(s.bufferLength, 60);
  EXPECT_EQ(s.controller.lambda_a, 0.432);
  EXPECT_EQ(s.noiseAmplitude, 0.009);
  Scenario expected = shortScenario();
  expected.bufferLength = 60;
  expected.controller.lambda_a = 0.432;
  expected.noiseAmplitude = 0.009;
  EXPECT_TRUE(s == expected);
  EXPECT_TRUE(plan.scenario(plan.size() - 1).bufferLength == 102);
}

// Beyond kCheckEveryCombination combinations the rules between keys are checked at the
// corners of the numeric axes: a cycle time above the shortest duration is refused.
TEST(Sweep, LargePlansRefuseCombinationsThatBreakARuleBetweenKeys) {
  const std::vector<SweepAxis> axes{parseSweepAxis("duration_s=0.01:10:0.01"), parseSweepAxis("cycle_time_s=0.001:0.02:0.001"),
                                    parseSweepAxis("seed=1:10:1")};
  ASSERT_GT(combinationCount(axes), kCheckEveryCombination);
  try {
    planSweep(shortScenario(), axes);
    ADD_FAILURE();
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(), "--sweep combination duration_s=0.01, cycle_time_s=0.02, seed=1: cycle_time_s must be <= "
                           "duration_s (0.01), got 0.02");
  }
  // The same axes without the too long cycle times are accepted.
  const std::vector<SweepAxis> fine{axes[0], parseSweepAxis("cycle_time_s=0.001:0.01:0.001"), axes[2]};
  EXPECT_EQ(planSweep(shortScenario(), fine).size(), 1000u * 10u * 10u);
}

// A swept kind changes which keys a combination has: such a plan applies each
// combination's values as --set does, in the order of the axes.
TEST(Sweep, SweptKindsApplyTheirValuesInAxisOrder) {
  const auto plan = planSweep(shortScenario(), {parseSweepAxis("plant.kind=duffing,van-der-pol"), parseSweepAxis("plant.m=1,2")});
  ASSERT_EQ(plan.size(), 4u);
  EXPECT_EQ(plan.scenario(1).plant.m, 2.0);
  EXPECT_EQ(plan.scenario(1).plant.kind, plan.scenario(0).plant.kind);
  EXPECT_NE(plan.scenario(2).plant.kind, plan.scenario(0).plant.kind);
}

// Each row equals the single run with the same values, and the CSV does not depend on
// the number of threads.
TEST(Sweep, RowsEqualSingleRunsForAnyNumberOfJobs) {
  Scenario base = shortScenario();
  base.noiseAmplitude = 0.01;
  const auto plan = planSweep(base, {parseSweepAxis("buffer_length=3:12:1"), parseSweepAxis("controller.lambda_a=0.5,1")});
  const auto one = runSweep(plan, 1, {});
  const auto two = runSweep(plan, 2, {});
  const auto three = runSweep(plan, 3, {});
  EXPECT_EQ(sweepCsv(plan, one), sweepCsv(plan, two));
  EXPECT_EQ(sweepCsv(plan, one), sweepCsv(plan, three));
  ASSERT_EQ(one.completed, plan.size());
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const Metrics single = runScenario(plan.scenario(i), [](const Sample&) {});
    EXPECT_EQ(std::memcmp(&*single.rmsError, &*two.metrics[i].rmsError, sizeof(double)), 0) << i;
    EXPECT_EQ(single.outcome.steps, two.metrics[i].outcome.steps);
  }
}

TEST(Sweep, CsvHasTheKeysAsGivenThenStatusAndMetrics) {
  const auto plan = planSweep(shortScenario(), {parseSweepAxis("controller.R=0.01,10000")});
  const auto csv = sweepCsv(plan, runSweep(plan, 2, {}));
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "controller.R,status,diverged_at_s,steps,rms_error,max_abs_error,iae,ise,rms_u,max_abs_u,control_effort,reason");
  // The small R diverges: its row holds diverged_at_s = steps·δt.
  const auto row = csv.find("\n0.01,diverged,");
  ASSERT_NE(row, std::string::npos) << csv;
  std::size_t at = row + std::strlen("\n0.01,diverged,"), used = 0;
  const double divergedAt = std::stod(csv.substr(at), &used);
  const long steps = std::stol(csv.substr(at + used + 1));
  EXPECT_GT(steps, 0);
  EXPECT_EQ(divergedAt, steps * 1e-3);
  EXPECT_NE(csv.find(",buffer norm ≥ R\n"), std::string::npos);
  EXPECT_NE(csv.find("\n10000,ok,,500,"), std::string::npos) << csv;
}

TEST(Sweep, CancelKeepsTheFinishedRows) {
  const auto plan = planSweep(shortScenario(), {parseSweepAxis("seed=1:200:1")});
  std::atomic<bool> cancel{false};
  const auto result = runSweep(plan, 2, [&](std::size_t done, std::size_t) { if (done >= 10) cancel = true; }, &cancel);
  EXPECT_TRUE(result.cancelled);
  EXPECT_GE(result.completed, 10u);
  EXPECT_LT(result.completed, 200u);
  const auto csv = sweepCsv(plan, result);
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), result.completed + 1);
}

// A cancel stops a combination that is already running, at its next cycle, and that
// combination counts as not run (without it, this test would compute 10⁸ cycles).
TEST(Sweep, CancelStopsRunningCombinations) {
  Scenario base = shortScenario();
  const auto plan = planSweep(base, {parseSweepAxis("duration_s=1,100000")});
  ASSERT_EQ(plan.scenario(1).cycleCount(), 100'000'000);
  std::atomic<bool> cancel{false};
  const auto result = runSweep(plan, 2, [&](std::size_t, std::size_t) { cancel = true; }, &cancel);
  EXPECT_TRUE(result.cancelled);
  EXPECT_EQ(result.completed, 1u);
  EXPECT_TRUE(result.done[0]);
  EXPECT_FALSE(result.done[1]);
  EXPECT_EQ(result.metrics[1].outcome.steps, 0);
}

// Shards: the K-th of N runs exactly the combinations c ≡ K (mod N), and the N shards
// together give every row of the whole sweep, with the same metrics.
TEST(Sweep, ShardsAreInterleavedSlicesThatMakeTheWholeSweep) {
  const auto plan = planSweep(shortScenario(), {parseSweepAxis("buffer_length=3:9:1"), parseSweepAxis("seed=1,2")});
  ASSERT_EQ(plan.size(), 14u);
  const auto whole = runSweep(plan, 2, {});
  std::vector<int> runs(plan.size(), 0);
  for (std::uint64_t k = 0; k < 3; ++k) {
    const auto part = runSweep(plan, 1, {}, nullptr, SweepShard{k, 3});
    EXPECT_FALSE(part.cancelled);
    for (std::size_t c = 0; c < plan.size(); ++c) {
      EXPECT_EQ(part.done[c], c % 3 == k) << "shard " << k << " combination " << c;
      if (!part.done[c]) continue;
      ++runs[c];
      EXPECT_EQ(part.metrics[c].rmsError, whole.metrics[c].rmsError);
      EXPECT_EQ(part.metrics[c].outcome.steps, whole.metrics[c].outcome.steps);
    }
  }
  for (int n : runs) EXPECT_EQ(n, 1);
}

}  // namespace fpi
