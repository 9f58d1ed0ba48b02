// Sweeps in lockstep (core/lockstep.h): every row equals the single run's, bit for bit, on
// the SSE2 and the AVX2 kernel, whatever the lanes next to it do.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <cstring>
#include <set>
#include <string>

#include "core/keys.h"
#include "core/lockstep.h"
#include "core/run.h"
#include "core/splitmix64.h"
#include "core/sweep.h"

namespace fpi {
namespace {

bool sameBits(const std::optional<double>& a, const std::optional<double>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || std::memcmp(&*a, &*b, sizeof(double)) == 0;
}

// The whole row of sweep.csv: outcome and metrics, compared bit for bit.
void expectSameRow(const Metrics& got, const Metrics& single, const std::string& where) {
  EXPECT_EQ(got.outcome.status, single.outcome.status) << where;
  EXPECT_EQ(got.outcome.steps, single.outcome.steps) << where;
  EXPECT_EQ(got.outcome.reason, single.outcome.reason) << where;
  EXPECT_TRUE(sameBits(got.outcome.divergedAt_s, single.outcome.divergedAt_s)) << where;
  EXPECT_TRUE(sameBits(got.rmsError, single.rmsError)) << where;
  EXPECT_TRUE(sameBits(got.maxAbsError, single.maxAbsError)) << where;
  EXPECT_TRUE(sameBits(got.iae, single.iae)) << where;
  EXPECT_TRUE(sameBits(got.ise, single.ise)) << where;
  EXPECT_TRUE(sameBits(got.rmsU, single.rmsU)) << where;
  EXPECT_TRUE(sameBits(got.maxAbsU, single.maxAbsU)) << where;
  EXPECT_TRUE(sameBits(got.controlEffort, single.controlEffort)) << where;
}

// Forces a kernel for the scope of a test (FPI_LOCKSTEP, as a user would set it).
struct ForcedPath {
  explicit ForcedPath(const char* path) { setenv("FPI_LOCKSTEP", path, 1); }
  ~ForcedPath() { unsetenv("FPI_LOCKSTEP"); }
};

Scenario shortScenario() {
  Scenario s;
  s.duration_s = 0.3;
  return s;
}

// Runs the plan's combinations through one Runner (no single-run fallback) and compares
// each with its single run.
void expectLockstepEqualsSingle(lockstep::Path path, const SweepPlan& plan) {
  lockstep::Runner runner(path);
  std::vector<std::optional<Metrics>> got(plan.size());
  std::size_t nextCell = 0, finished = 0;
  while (finished < plan.size()) {
    while (nextCell < plan.size() && runner.accepts(plan.scenario(nextCell))) {
      ASSERT_TRUE(lockstep::eligible(plan.scenario(nextCell)));
      runner.add(nextCell, plan.scenario(nextCell));
      ++nextCell;
    }
    ASSERT_GT(runner.running(), 0u);
    runner.advance(1000, [&](std::size_t id, Metrics m) {
      got[id] = std::move(m);
      ++finished;
    });
  }
  for (std::size_t c = 0; c < plan.size(); ++c) {
    ASSERT_TRUE(got[c].has_value()) << c;
    const Metrics single = runScenario(plan.scenario(c), [](const Sample&) {});
    expectSameRow(*got[c], single, std::string(lockstep::name(path)) + " combination " + std::to_string(c));
  }
}

std::vector<lockstep::Path> paths() {
  std::vector<lockstep::Path> p{lockstep::Path::Sse2};
  if (lockstep::avx2Available()) p.push_back(lockstep::Path::Avx2);
  if (lockstep::avx512Available()) p.push_back(lockstep::Path::Avx512);
  return p;
}

// Several keys at once, noise included; R = 0.05 stops runs with "buffer norm ≥ R",
// k = −10⁴ with |q| > 1e6 and k = −10³⁰⁰ (three substeps a cycle, no delay) with a non-finite value
// within a cycle, at different cycles, so that lanes are refilled in the middle of their
// neighbours' runs.
std::vector<SweepAxis> manyKeys() {
  return {parseSweepAxis("buffer_length=3,4,10"),     parseSweepAxis("controller.lambda_a=0.3,0.9"),
          parseSweepAxis("controller.R=0.05,10000"),  parseSweepAxis("noise_amplitude=0,0.01"),
          parseSweepAxis("cycle_time_s=0.001,0.0005"), parseSweepAxis("plant.k=150,-10000,-1e300"),
          parseSweepAxis("seed=1,7")};
}

}  // namespace

Scenario threeSubsteps() {
  Scenario s = shortScenario();
  s.plant.substeps = 3;
  s.plant.tau_s = 0.0;  // the overflow of k = −10³⁰⁰ within a cycle
  return s;
}

TEST(Lockstep, EveryRowEqualsTheSingleRunOnEachKernel) {
  const SweepPlan plan = planSweep(threeSubsteps(), manyKeys());
  ASSERT_EQ(plan.size(), 3u * 2 * 2 * 2 * 2 * 3 * 2);
  for (lockstep::Path path : paths()) expectLockstepEqualsSingle(path, plan);
}

TEST(Lockstep, TheDivergingCellsStopAsTheirSingleRunsDo) {
  const SweepPlan plan = planSweep(threeSubsteps(), manyKeys());
  std::set<std::string> reasons;
  for (std::size_t c = 0; c < plan.size(); ++c) reasons.insert(runScenario(plan.scenario(c), [](const Sample&) {}).outcome.reason);
  // The sweep above meets every way a run can stop.
  EXPECT_TRUE(reasons.count(""));
  EXPECT_TRUE(reasons.count("buffer norm ≥ R"));
  EXPECT_TRUE(reasons.count("|q| > 1e6"));
  bool nonFinite = false;
  for (const auto& r : reasons) nonFinite |= r.rfind("non-finite value of ", 0) == 0;
  EXPECT_TRUE(nonFinite) << [&] { std::string all; for (const auto& r : reasons) all += r + "; "; return all; }();
}

// The shapes' other choices: PD, not adaptive, explicit Euler, substeps and delays, the
// metrics from a later time, the other nominals.
TEST(Lockstep, OtherShapesAndNominalsEqualTheSingleRun) {
  Scenario base = shortScenario();
  base.metricsFrom_s = 0.1;
  base.noiseAmplitude = 0.02;
  const std::vector<SweepAxis> axes{parseSweepAxis("buffer_length=5,6"), parseSweepAxis("plant.substeps=1,3"),
                                    parseSweepAxis("plant.tau_s=0,0.004"), parseSweepAxis("model.tau_s=0,0.003"),
                                    parseSweepAxis("controller.lambda_a=0.2,0.5")};
  for (int variant = 0; variant < 4; ++variant) {
    Scenario s = base;
    if (variant == 1) s.controller.kinematic = Kinematic::PD;
    if (variant == 2) s.controller.adaptive = false;
    if (variant == 3) {
      s.plant.integrator = Integrator::ExplicitEuler;
      setKey(s, "nominal.kind", std::string("smooth-step"));
    }
    const SweepPlan plan = planSweep(s, axes);
    for (lockstep::Path path : paths()) expectLockstepEqualsSingle(path, plan);
  }
}

// Lanes that start a block at the same cycle with the same nominal share its values
// (core/lockstep.cpp, Runner::Impl::refill); neighbours whose nominal or cycle time differ,
// or that entered at another cycle (after a shorter run ended in the middle of a block), make
// their own. The amplitude changes from lane to lane, and the sum of sines' offset with it
// (−0 is not 0).
TEST(Lockstep, LanesShareTheirNominalOnlyWhereItIsTheSame) {
  Scenario base = shortScenario();
  base.noiseAmplitude = 0.01;
  const std::vector<SweepAxis> sine{parseSweepAxis("seed=1,2"), parseSweepAxis("duration_s=0.1,0.3"),
                                    parseSweepAxis("cycle_time_s=0.001,0.0005"),
                                    parseSweepAxis("nominal.amplitude=1,2,1")};
  for (lockstep::Path path : paths()) expectLockstepEqualsSingle(path, planSweep(base, sine));
  Scenario multisine = base;
  setKey(multisine, "nominal.kind", std::string("multisine"));
  multisine.nominal.terms = {MultisineTerm{1.0, 2.0, 0.0}, MultisineTerm{0.3, 7.0, 0.5}};
  const std::vector<SweepAxis> sums{parseSweepAxis("seed=1,2,3"), parseSweepAxis("duration_s=0.1,0.3"),
                                    parseSweepAxis("nominal.offset=0,-0,0.5")};
  for (lockstep::Path path : paths()) expectLockstepEqualsSingle(path, planSweep(multisine, sums));
}

// RFPT's tanh in the lanes: glibc's tanh (fdlibm's) is a few IEEE operations around expm1,
// which the kernels do in the pack with expm1 lane by lane (core/lane_numbers.h). A million
// inputs: each branch's edges a few ulps either way, the specials, and random ones over the
// exponents from 2⁻¹⁰⁷⁴ to 2¹⁰, each compared bit for bit with std::tanh on every kernel.
TEST(Lockstep, TheLanesTanhAroundExpm1IsTheLibrarysBitForBit) {
#if !defined(__GLIBC__)
  GTEST_SKIP() << "the kernels' tanh around expm1 is glibc's; elsewhere they call tanh lane by lane";
#endif
  std::vector<double> x;
  for (double edge : {0x1p-55, 1.0, 22.0, 0x1p-1022, 0x1p-1074}) {
    double below = edge, above = edge;
    for (int k = 0; k < 64; ++k) {
      x.insert(x.end(), {below, -below, above, -above});
      below = std::nextafter(below, 0.0);
      above = std::nextafter(above, 1e300);
    }
  }
  for (double v : {0.0, 1e300, 1e308, std::numeric_limits<double>::max(), std::numeric_limits<double>::infinity(),
                   std::numeric_limits<double>::quiet_NaN()})
    x.insert(x.end(), {v, -v});
  SplitMix64 r(7);
  while (x.size() < (1u << 20)) {
    const std::uint64_t z = r.next();
    const int exponent = static_cast<int>(z % 1085) - 1074;  // 2⁻¹⁰⁷⁴ … 2¹⁰
    x.push_back((z & 1 ? -1.0 : 1.0) * std::ldexp(1.0 + r.uniform(), exponent));
  }
  x.resize(x.size() / 8 * 8);
  for (lockstep::Path path : paths()) EXPECT_TRUE(lockstep::tanhFromExpm1Agrees(path, x)) << lockstep::name(path);
}

// The pendulum's sin q in the lanes: glibc's sin as its libm compiles it for processors with
// FMA, which the AVX2 and AVX-512 kernels do in the pack (core/lane_numbers.h). Four million
// inputs: each way's edges a few ulps either way, the half-way points where the table's
// entry changes, the specials, and random ones up to 2⁴ (beyond 2.43 the library's own),
// each compared bit for bit with std::sin on every kernel; where this glibc picks that sin,
// the two wide kernels must run it in the pack.
TEST(Lockstep, TheLanesSinIsTheLibrarysBitForBit) {
#if !defined(__GLIBC__)
  GTEST_SKIP() << "the kernels' sin is glibc's; elsewhere they call sin lane by lane";
#endif
  std::vector<double> x;
  auto around = [&x](double edge) {
    double below = edge, above = edge;
    for (int k = 0; k < 16; ++k) {
      x.insert(x.end(), {below, -below, above, -above});
      below = std::nextafter(below, 0.0);
      above = std::nextafter(above, 1e300);
    }
  };
  for (double edge : {0x1p-26, 0.126, 0x1.b6p-1, 0x1.368fdp1, 0x1.921fb54442d18p0}) around(edge);
  for (int i = 0; i <= 110; ++i) {
    around((i + 0.5) / 128);                          // |x| where k rounds to the next entry
    around(0x1.921fb54442d18p0 - (i + 0.5) / 128);    // and π/2 − |x| there, either side
    if (i < 95) around(0x1.921fb54442d18p0 + (i + 0.5) / 128);
  }
  for (double v : {0.0, 0x1p-1074, 1e300, std::numeric_limits<double>::infinity(),
                   std::numeric_limits<double>::quiet_NaN()})
    x.insert(x.end(), {v, -v});
  SplitMix64 r(11);
  while (x.size() < (1u << 22)) {
    const std::uint64_t z = r.next();
    const int exponent = static_cast<int>(z % 34) - 30;  // 2⁻³⁰ … 2⁴
    x.push_back((z & 1 ? -1.0 : 1.0) * std::ldexp(1.0 + r.uniform(), exponent));
  }
  x.resize(x.size() / 8 * 8);
  for (lockstep::Path path : paths()) {
    bool inPack = false;
    EXPECT_TRUE(lockstep::sinAgrees(path, x, &inPack)) << lockstep::name(path);
    if (path == lockstep::Path::Avx2 || path == lockstep::Path::Avx512)
      EXPECT_EQ(inPack, __builtin_cpu_supports("fma") != 0) << lockstep::name(path);
  }
}

// runSweep takes the kernel FPI_LOCKSTEP names (and runs singly with off): the same CSV.
TEST(Lockstep, SweepCsvIsTheSameOnEveryPath) {
  const SweepPlan plan = planSweep(threeSubsteps(), manyKeys());
  std::string off;
  {
    ForcedPath p("off");
    ASSERT_EQ(lockstep::chosenPath(), lockstep::Path::Off);
    off = sweepCsv(plan, runSweep(plan, 2, {}));
  }
  for (const char* name : {"sse2", "avx2", "avx512"}) {
    ForcedPath p(name);
    if (std::string(name) == "avx2" && !lockstep::avx2Available()) {
      EXPECT_EQ(lockstep::chosenPath(), lockstep::Path::Sse2);
      continue;
    }
    if (std::string(name) == "avx512" && !lockstep::avx512Available()) {
      EXPECT_NE(lockstep::chosenPath(), lockstep::Path::Avx512);
      continue;
    }
    EXPECT_STREQ(lockstep::name(lockstep::chosenPath()), name);
    EXPECT_EQ(sweepCsv(plan, runSweep(plan, 2, {})), off) << name;
  }
}

// Every plant and model kind, both deformations (and both sigmoids of RFPT), disturbances
// of each kind: every row equals the single run's on each kernel.
TEST(Lockstep, EveryKindDeformationAndDisturbanceEqualsTheSingleRun) {
  Scenario base = shortScenario();
  base.noiseAmplitude = 0.01;
  const std::vector<SweepAxis> axes{parseSweepAxis("plant.kind=van-der-pol,duffing,pendulum,mass-spring-damper"),
                                    parseSweepAxis("buffer_length=4,7"), parseSweepAxis("seed=1:3:1")};
  for (int variant = 0; variant < 8; ++variant) {
    Scenario s = base;
    s.model.kind = variant % 4;
    resetToKind(s.model, s.model.kind, true);
    if (variant >= 4) {
      s.controller.deformation = DeformationKind::Rfpt;
      setKey(s, "controller.rfpt.K", 1e5);
      if (variant >= 6) setKey(s, "controller.rfpt.sigmoid", std::string("algebraic"));
    }
    if (variant % 2 == 1) {
      s.disturbance.push_back(Disturbance{DisturbanceKind::Step, 0.05, 3.0});
      s.disturbance.push_back(Disturbance{DisturbanceKind::Pulse, 0.1, 20.0, 0.01});
      s.disturbance.push_back(Disturbance{DisturbanceKind::Sine, 0.02, 2.0, 0.0, 30.0, 0.3});
    }
    const SweepPlan plan = planSweep(s, axes);
    for (lockstep::Path path : paths()) expectLockstepEqualsSingle(path, plan);
  }
}

// Events in lockstep, each lane its own schedule: runs of different δt meet their events at
// different cycles, the events of one cycle apply in the order of the list, and a run
// whose event is at t = 0 has it before its first cycle.
TEST(Lockstep, EventsEqualTheSingleRun) {
  Scenario s = shortScenario();
  s.noiseAmplitude = 0.01;
  s.events.push_back(Event{0.1, {Assignment{"plant.m", 2.5}, Assignment{"controller.lambda_a", 0.4}}});
  s.events.push_back(Event{0.05, {Assignment{"noise_amplitude", 0.03}, Assignment{"model.k", 120.0}}});
  s.events.push_back(Event{0.1, {Assignment{"controller.lambda_a", 0.6}, Assignment{"controller.R", 2e4}}});
  s.events.push_back(Event{0.0, {Assignment{"controller.Lambda_per_s", 3.0}}});
  const SweepPlan plan = planSweep(s, {parseSweepAxis("cycle_time_s=0.001,0.0007,0.0013"), parseSweepAxis("buffer_length=4,6"),
                                      parseSweepAxis("seed=1:3:1")});
  ASSERT_TRUE(lockstep::eligible(plan.scenario(0)));
  for (lockstep::Path path : paths()) expectLockstepEqualsSingle(path, plan);
  Scenario rfpt = s;
  rfpt.controller.deformation = DeformationKind::Rfpt;
  rfpt.events.push_back(Event{0.12, {Assignment{"controller.rfpt.K", 2e5}, Assignment{"controller.rfpt.B", -0.5}}});
  const SweepPlan rfptPlan = planSweep(rfpt, {parseSweepAxis("seed=1:5:1")});
  for (lockstep::Path path : paths()) expectLockstepEqualsSingle(path, rfptPlan);
}

// Runs with an event that switches the adaptation run singly in the same sweep as the
// ones in lockstep.
TEST(Lockstep, RunsOutsideTheKernelRunSinglyInTheSameSweep) {
  Scenario rfpt = shortScenario();
  rfpt.controller.deformation = DeformationKind::Rfpt;
  EXPECT_TRUE(lockstep::eligible(rfpt));
  Scenario event = shortScenario();
  event.events.push_back(Event{0.1, {Assignment{"controller.lambda_a", 0.5}}});
  EXPECT_TRUE(lockstep::eligible(event));
  Scenario switching = shortScenario();
  switching.controller.adaptive = false;
  switching.events.push_back(Event{0.1, {Assignment{"controller.adaptive", true}}});
  EXPECT_FALSE(lockstep::eligible(switching));
  EXPECT_TRUE(lockstep::eligible(shortScenario()));
  const SweepPlan plan =
      planSweep(switching, {parseSweepAxis("plant.kind=van-der-pol,duffing"), parseSweepAxis("seed=1:5:1")});
  const SweepResult r = runSweep(plan, 2, {});
  ASSERT_EQ(r.completed, plan.size());
  for (std::size_t c = 0; c < plan.size(); ++c)
    expectSameRow(r.metrics[c], runScenario(plan.scenario(c), [](const Sample&) {}), "combination " + std::to_string(c));
}

}  // namespace fpi
