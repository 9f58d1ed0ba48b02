#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <set>

#include "core/keys.h"
#include "core/run.h"
#include "core/tune.h"

namespace fpi {
namespace {

// A cheap scenario: half a second, 500 cycles.
Scenario shortScenario() {
  Scenario s;
  s.duration_s = 0.5;
  return s;
}

TuneSettings twoKeys(std::size_t budget) {
  TuneSettings t;
  t.axes = {parseTuneAxis("controller.lambda_a=0.1:1"), parseTuneAxis("controller.Lambda_per_s=0.5:20")};
  t.budget = budget;
  return t;
}

std::string refusal(const Scenario& base, TuneSettings t) {
  try {
    checkTune(base, t);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

std::string parseRefusal(const std::string& spec) {
  try {
    parseTuneAxis(spec);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

// The single run of `s` with the keys set one by one, as --set sets them: no tune code.
Metrics singleRun(Scenario s, const std::vector<std::pair<std::string, double>>& set) {
  for (const auto& [key, value] : set) {
    const KeyRow* row = findKey(key, s);
    setKey(s, key, row->type == ValueType::Integer ? KeyValue(static_cast<std::uint64_t>(value)) : KeyValue(value));
  }
  validate(s);
  return runScenario(s, [](const Sample&) {});
}

}  // namespace

TEST(Tune, AxesAreKeyLoHi) {
  const TuneAxis a = parseTuneAxis("controller.lambda_a=0.1:0.95");
  EXPECT_EQ(a.key, "controller.lambda_a");
  EXPECT_EQ(a.lo, 0.1);
  EXPECT_EQ(a.hi, 0.95);
  EXPECT_EQ(parseRefusal("controller.lambda_a"), "--tune expects KEY=LO:HI, got 'controller.lambda_a'");
  EXPECT_EQ(parseRefusal("=1:2"), "--tune expects KEY=LO:HI, got '=1:2'");
  EXPECT_EQ(parseRefusal("controller.lambda_a=0.1"), "--tune controller.lambda_a: a box is LO:HI, got '0.1'");
  EXPECT_EQ(parseRefusal("controller.lambda_a=0.1:0.5:0.9"),
            "--tune controller.lambda_a: a box is LO:HI, got '0.1:0.5:0.9'");
  EXPECT_EQ(parseRefusal("controller.lambda_a=x:1"), "--tune controller.lambda_a: LO must be a finite number, got 'x'");
  EXPECT_EQ(parseRefusal("controller.lambda_a=0:inf"),
            "--tune controller.lambda_a: HI must be a finite number, got 'inf'");
  EXPECT_EQ(parseRefusal("controller.lambda_a=0.5:0.5"),
            "--tune controller.lambda_a: LO must be less than HI, got 0.5:0.5");
  EXPECT_EQ(parseRefusal("controller.lambda_a=0.9:0.5"),
            "--tune controller.lambda_a: LO must be less than HI, got 0.9:0.5");
  EXPECT_NE(parseRefusal("controller.nope=1:2").find("unknown key 'controller.nope'"), std::string::npos);
}

TEST(Tune, ObjectivesAreTheMetricsOfMetricsJson) {
  for (const char* name : {"rms_error", "max_abs_error", "iae", "ise", "rms_u", "max_abs_u", "control_effort"})
    EXPECT_EQ(toString(parseTuneObjective(name)), name);
  EXPECT_THROW(parseTuneObjective("rms"), ScenarioError);
  EXPECT_EQ(parseTuneRobust("worst"), TuneRobust::Worst);
  EXPECT_EQ(parseTuneRobust("mean"), TuneRobust::Mean);
  EXPECT_THROW(parseTuneRobust("max"), ScenarioError);
  // A diverged run's objective is +inf; an ok run's its metric.
  Scenario diverging = shortScenario();
  diverging.bufferLength = 25;  // with λa = 0.9 the buffer norm reaches R (README, Presets)
  const Metrics d = runScenario(diverging, [](const Sample&) {});
  ASSERT_EQ(d.outcome.status, RunStatus::Diverged);
  EXPECT_TRUE(std::isinf(objectiveOf(d, TuneObjective::RmsError)));
  const Metrics ok = runScenario(shortScenario(), [](const Sample&) {});
  EXPECT_EQ(objectiveOf(ok, TuneObjective::Iae), *ok.iae);
  EXPECT_EQ(objectiveOf(ok, TuneObjective::ControlEffort), *ok.controlEffort);
}

TEST(Tune, BadSettingsAreRefusedNamingTheValue) {
  const Scenario s = shortScenario();
  auto with = [](std::vector<std::string> specs, std::vector<std::string> over = {}) {
    TuneSettings t;
    for (const auto& spec : specs) t.axes.push_back(parseTuneAxis(spec));
    for (const auto& spec : over) t.over.push_back(parseSweepAxis(spec, "--over"));
    return t;
  };
  EXPECT_EQ(refusal(s, with({"controller.adaptive=0:1"})),
            "--tune controller.adaptive: controller.adaptive is not a number: it cannot be tuned");
  EXPECT_EQ(refusal(s, with({"seed=1:9"})),
            "--tune seed: the seed chooses the noise: it cannot be tuned (vary it with --over)");
  EXPECT_EQ(refusal(s, with({"controller.lambda_a=0.5:2"})),
            "--tune controller.lambda_a: controller.lambda_a must be a number from 0 to 1, got 2");
  EXPECT_EQ(refusal(s, with({"buffer_length=2.5:9"})),
            "--tune buffer_length: buffer_length must be an integer >= 3, got 2.5");
  EXPECT_EQ(refusal(s, with({"controller.rfpt.K=-10:10"})),
            "--tune controller.rfpt.K: the box -10:10 holds 0, which controller.rfpt.K must not be");
  EXPECT_EQ(refusal(s, with({"plant.k3=1:2"})).rfind("--tune plant.k3: plant.k3 is not a parameter of van-der-pol", 0),
            0u);
  EXPECT_EQ(refusal(s, with({"controller.R=1:2", "controller.R=3:4"})),
            "--tune controller.R: given twice: give one box per key");
  EXPECT_EQ(refusal(s, with({"plant.m=1:2"}, {"plant.m=1,2"})),
            "--tune plant.m: also varied by --over: a key is tuned or varied, not both");
  // δt ≤ T is a rule between keys: the corner where it fails is named.
  EXPECT_EQ(refusal(s, with({"cycle_time_s=0.001:1"})),
            "--tune corner cycle_time_s=1: cycle_time_s must be <= duration_s (0.5), got 1");
  EXPECT_EQ(refusal(s, with({"controller.R=1:2"}, {"plant.m=-1,2"})),
            "--over combination plant.m=-1: plant.m must be a finite number > 0, got -1");
  EXPECT_EQ(refusal(s, with({"controller.R=1:2"}, {"seed=0:2000:1"})),
            "--over gives 2001 variants; at most 1000 are supported");
  EXPECT_EQ(refusal(s, with({"controller.lambda_a=0.1:1", "buffer_length=3:9"})), "");
  // The budget, as --budget and fpilab.tune refuse it (a caller of core that skips them).
  TuneSettings none = with({"controller.R=1:2"});
  none.budget = 0;
  EXPECT_EQ(refusal(s, none), "--budget must be an integer from 1 to 1000000, got 0");
  none.budget = kMaxTuneBudget + 1;
  EXPECT_EQ(refusal(s, none), "--budget must be an integer from 1 to 1000000, got 1000001");
}

// Every point the tune reports is the run of its values: the same metrics as a single run
// with those values set; the best is the least of them; the scenario's own values come
// first; the budget bounds the points, and no point is run twice.
TEST(Tune, EvaluationsAreTheSingleRunsOfTheirValues) {
  const Scenario s = shortScenario();
  TuneSettings t = twoKeys(40);
  checkTune(s, t);
  const TuneResult r = runTune(s, t);
  ASSERT_EQ(r.evaluations.size(), 40u);
  EXPECT_EQ(r.runs, 40u);
  EXPECT_EQ(r.stopReason, "budget");
  EXPECT_EQ(r.evaluations[0].phase, TunePhase::Start);
  EXPECT_EQ(r.evaluations[0].values, (std::vector<double>{0.9, 2.0}));
  EXPECT_EQ(r.globalEvaluations, globalBudget(40));
  EXPECT_EQ(r.globalEvaluations + r.localEvaluations, 40u);
  std::set<std::vector<double>> seen;
  double least = INFINITY;
  for (std::size_t i = 0; i < r.evaluations.size(); ++i) {
    const TuneEvaluation& e = r.evaluations[i];
    EXPECT_TRUE(seen.insert(e.values).second) << "evaluation " << i << " repeats a point";
    EXPECT_GE(e.values[0], 0.1);
    EXPECT_LE(e.values[0], 1.0);
    EXPECT_GE(e.values[1], 0.5);
    EXPECT_LE(e.values[1], 20.0);
    least = std::min(least, e.objective);
    if (i % 7 != 0) continue;  // a sample of them against their single runs
    const Metrics m = singleRun(s, {{"controller.lambda_a", e.values[0]}, {"controller.Lambda_per_s", e.values[1]}});
    EXPECT_EQ(e.objective, objectiveOf(m, TuneObjective::RmsError)) << "evaluation " << i;
  }
  ASSERT_TRUE(r.best);
  EXPECT_EQ(r.evaluations[*r.best].objective, least);
  EXPECT_LE(least, r.evaluations[0].objective);
}

TEST(Tune, TheSameSettingsGiveTheSameEvaluationsForAnyNumberOfThreads) {
  const Scenario s = shortScenario();
  TuneSettings t = twoKeys(30);
  t.over = {parseSweepAxis("plant.m=1.5,3", "--over")};
  checkTune(s, t);
  t.jobs = 1;
  const std::string one = tuneCsv(s, t, runTune(s, t));
  t.jobs = 2;
  const std::string two = tuneCsv(s, t, runTune(s, t));
  const std::string again = tuneCsv(s, t, runTune(s, t));
  EXPECT_EQ(one, two);
  EXPECT_EQ(two, again);
  EXPECT_EQ(std::count(one.begin(), one.end(), '\n'), 1 + 30);
}

TEST(Tune, IntegerKeysAreSearchedOnTheIntegers) {
  const Scenario s = shortScenario();
  TuneSettings t;
  t.axes = {parseTuneAxis("buffer_length=3:9"), parseTuneAxis("controller.lambda_a=0.1:1")};
  t.budget = 40;
  checkTune(s, t);
  EXPECT_TRUE(t.axes[0].integer);
  EXPECT_FALSE(t.axes[1].integer);
  const TuneResult r = runTune(s, t);
  std::set<double> lengths;
  for (const TuneEvaluation& e : r.evaluations) {
    EXPECT_EQ(e.values[0], std::round(e.values[0]));
    EXPECT_GE(e.values[0], 3);
    EXPECT_LE(e.values[0], 9);
    lengths.insert(e.values[0]);
    EXPECT_EQ(tunedScenario(s, t, e.values).bufferLength, static_cast<int>(e.values[0]));
  }
  EXPECT_GT(lengths.size(), 3u) << "the search covers the integers of the box";
  // The CSV writes them as integers.
  const std::string csv = tuneCsv(s, t, r);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "evaluation,phase,buffer_length,controller.lambda_a,objective,rms_error,status");
  EXPECT_NE(csv.find("\n1,start,5,0.9,"), std::string::npos) << csv.substr(0, 200);
}

// The objective of a point with variants is the worst (or the mean) of the variants'
// single runs, each made here with its values set.
TEST(Tune, RobustObjectivesAreTheWorstOrMeanOfTheVariantsSingleRuns) {
  const Scenario s = shortScenario();
  const std::vector<double> masses = {1.5, 3.0, 6.0};
  for (const TuneRobust robust : {TuneRobust::Worst, TuneRobust::Mean}) {
    TuneSettings t = twoKeys(12);
    t.over = {parseSweepAxis("plant.m=1.5,3,6", "--over")};
    t.robust = robust;
    t.objective = TuneObjective::Iae;
    checkTune(s, t);
    const TuneResult r = runTune(s, t);
    ASSERT_EQ(r.evaluations.size(), 12u);
    EXPECT_EQ(r.runs, 36u);
    for (std::size_t i = 0; i < r.evaluations.size(); i += 3) {
      const TuneEvaluation& e = r.evaluations[i];
      std::vector<double> single;
      for (double m : masses)
        single.push_back(objectiveOf(
            singleRun(s,
                      {{"controller.lambda_a", e.values[0]}, {"controller.Lambda_per_s", e.values[1]}, {"plant.m", m}}),
            TuneObjective::Iae));
      const auto worst = std::max_element(single.begin(), single.end());
      EXPECT_EQ(e.worst, static_cast<std::size_t>(worst - single.begin()));
      ASSERT_EQ(e.variants.size(), 3u);
      for (std::size_t v = 0; v < 3; ++v) EXPECT_EQ(*e.variants[v].iae, single[v]);
      if (robust == TuneRobust::Worst) EXPECT_EQ(e.objective, *worst);
      else EXPECT_DOUBLE_EQ(e.objective, (single[0] + single[1] + single[2]) / 3);
    }
  }
}

TEST(Tune, AStopRequestEndsTheTuneWithWhatWasFound) {
  const Scenario s = shortScenario();
  TuneSettings t = twoKeys(100);
  checkTune(s, t);
  std::atomic<bool> stop{false};
  const TuneResult r = runTune(
      s, t, [&](const TuneResult& so) { stop = so.evaluations.size() >= 7; }, &stop);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.stopReason, "interrupted");
  EXPECT_EQ(r.evaluations.size(), 7u);
  ASSERT_TRUE(r.best);
}

// The scenario's own values exactly: λa = 0.45 in 0.1…1 sits at x = 0.35/0.9, and
// 0.1 + x·0.9 would be 0.44999999999999996.
TEST(Tune, ABudgetOfOneIsTheScenarioItself) {
  Scenario s = shortScenario();
  s.controller.lambda_a = 0.45;
  TuneSettings t = twoKeys(1);
  checkTune(s, t);
  const TuneResult r = runTune(s, t);
  ASSERT_EQ(r.evaluations.size(), 1u);
  EXPECT_EQ(r.evaluations[0].phase, TunePhase::Start);
  EXPECT_EQ(r.evaluations[0].values, (std::vector<double>{0.45, 2.0}));
  EXPECT_EQ(r.evaluations[0].objective, objectiveOf(runScenario(s, [](const Sample&) {}), TuneObjective::RmsError));
}

}  // namespace fpi

namespace fpi {

// Every buffer of 25 to 30 diverges at λa = 0.9 (README, Presets): no point to start a local
// search from, so the global phase goes on until every integer has been run, once.
TEST(Tune, ABoxThatDivergesEverywhereIsRunThroughAndEndsConverged) {
  Scenario s = shortScenario();
  TuneSettings t;
  t.axes = {parseTuneAxis("buffer_length=25:30")};
  t.budget = 20;
  checkTune(s, t);
  const TuneResult r = runTune(s, t);
  std::set<double> lengths;
  for (const TuneEvaluation& e : r.evaluations) {
    lengths.insert(e.values[0]);
    EXPECT_TRUE(std::isinf(e.objective));
    s.bufferLength = static_cast<int>(e.values[0]);
    EXPECT_EQ(runScenario(s, [](const Sample&) {}).outcome.status, RunStatus::Diverged) << "L = " << e.values[0];
  }
  EXPECT_EQ(lengths, (std::set<double>{25, 26, 27, 28, 29, 30}));
  EXPECT_EQ(r.evaluations.size(), 6u);
  EXPECT_EQ(r.stopReason, "converged");
  EXPECT_FALSE(r.best);  // a diverged point is never the best
  EXPECT_EQ(r.localStarts, 0u);
}

}  // namespace fpi
