// docs/method.md §9 against closed forms and against the rows of the runs themselves: the plant
// kinds' restoring forces and the model's force, disturbance timing on the fine grid, the
// RFPT recursion, the nominal kinds, events (their cycle, their order, their end), live
// changes, and the twin with events.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/comparison.h"
#include "core/delayed_plant.h"
#include "core/keys.h"
#include "core/nominal.h"
#include "core/presets.h"
#include "core/simulation.h"
#include "test_support.h"

namespace fpi {
namespace {

bool bitIdentical(const std::vector<Sample>& a, const std::vector<Sample>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Sample)) == 0;
}

double value(const Scenario& s, const char* key) { return numberOf(getKey(s, key)); }

Scenario ofKind(const char* kind) {
  Scenario s;
  s.duration_s = 0.5;
  setKey(s, "plant.kind", std::string(kind));
  return s;
}

// g(q, q̇) of each kind as docs/method.md §9.1's table writes it, from the scenario's keys.
double gOf(const Scenario& s, const std::string& section, double q, double qd) {
  auto v = [&](const char* k) { return value(s, (section + "." + k).c_str()); };
  const std::string kind = std::get<std::string>(getKey(s, section + ".kind"));
  if (kind == "van-der-pol") return v("k") * q - v("b1") * (v("a") * v("a") - q * q) * qd + v("b2") * qd;
  if (kind == "duffing") return v("k") * q + v("k3") * q * q * q + v("b") * qd;
  if (kind == "pendulum") return v("G") * std::sin(q) + v("b") * qd;
  return v("k") * q + v("b") * qd;  // mass-spring-damper
}

}  // namespace

// One fine step without delay from (q0, q̇0): semi-implicit Euler gives
// q̇1 = q̇0 + h·(−g(q0, q̇0) + u)/m, for every kind.
TEST(PlantKinds, OneStepFollowsTheRestoringForceOfTheSpec) {
  for (const char* kind : {"van-der-pol", "duffing", "pendulum", "mass-spring-damper"}) {
    SCOPED_TRACE(kind);
    Scenario s = ofKind(kind);
    s.plant.tau_s = 0.0;
    s.plant.q0 = 0.7;
    s.plant.qdot0 = -0.4;
    const double u = 3.0, h = 1e-3;
    const double expected = -0.4 + h * (-gOf(s, "plant", 0.7, -0.4) + u) / s.plant.m;
    double got = 0.0;
    withKind(s.plant.kind, PlantKinds{}, [&]<class K>() {
      DelayedPlant<K> plant(s.plant, h);
      plant.advanceCycle(u);
      got = plant.qDot();
      return 0;
    });
    EXPECT_NEAR(got, expected, 1e-15 * std::max(1.0, std::abs(expected)));
  }
}

// Cycle 0 of a non-adaptive run: the buffer holds q̃_0 = q0 L times, so q̄ = q0 and q̄̇ = 0
// (to rounding), and u_0 = m̂·q̈ᴰᵉᶠ_0 + ĝ(q̄_0, q̄̇_0) with the model's kind (docs/method.md §9.1), also when the model's
// kind differs from the plant's.
TEST(PlantKinds, TheModelsForceUsesItsOwnKind) {
  for (const char* plant : {"van-der-pol", "duffing", "pendulum", "mass-spring-damper"})
    for (const char* model : {"van-der-pol", "duffing", "pendulum", "mass-spring-damper"}) {
      SCOPED_TRACE(std::string(plant) + " / " + model);
      Scenario s = ofKind(plant);
      setKey(s, "model.kind", std::string(model));
      s.controller.adaptive = false;
      s.plant.q0 = 0.3;
      validate(s);
      const Sample row = test::runAll(s).rows.at(0);
      EXPECT_NEAR(row.q_filt(), 0.3, 1e-15);
      EXPECT_NEAR(row.q_filt_dot(), 0.0, 1e-12);
      const double expected = s.model.m * row.qdd_def() + gOf(s, "model", row.q_filt(), row.q_filt_dot());
      EXPECT_NEAR(row.u(), expected, 1e-12 * std::max(1.0, std::abs(expected)));
    }
}

// The model follows the plant's kind while it has it; an explicit model kind stays.
TEST(PlantKinds, TheModelFollowsThePlantsKindUnlessGivenItsOwn) {
  const Scenario a = scenarioFromJson(R"({"plant": {"kind": "pendulum"}})");
  EXPECT_EQ(std::get<std::string>(getKey(a, "model.kind")), "pendulum");
  EXPECT_EQ(value(a, "model.G"), 20.0);
  EXPECT_EQ(value(a, "plant.G"), 30.0);
  const Scenario b = scenarioFromJson(R"({"model": {"kind": "mass-spring-damper"}, "plant": {"kind": "duffing"}})");
  EXPECT_EQ(std::get<std::string>(getKey(b, "model.kind")), "mass-spring-damper");
  EXPECT_EQ(value(b, "model.k"), 100.0);
  EXPECT_EQ(value(b, "plant.k3"), 50.0);
}

// d(t) on the fine grid t = i·δt + j·h (docs/method.md §9.3): a free unit mass gains h·d(t_j) of
// velocity per fine step, so a cycle's gain counts the fine steps at which each term acts.
TEST(Disturbance, ActsOnTheFineStepsOfItsWindow) {
  Scenario s = ofKind("mass-spring-damper");
  setKey(s, "plant.k", 0.0);
  setKey(s, "plant.b", 0.0);
  setKey(s, "plant.m", 1.0);
  s.plant.tau_s = 0.0;
  s.plant.substeps = 4;
  const double dt = 1e-3, h = dt / 4;
  // A step from the third fine step of cycle 5 and a pulse over fine steps 1–2 of cycle 8.
  const std::vector<Disturbance> terms = {
      Disturbance{DisturbanceKind::Step, 5 * dt + 2 * h, 10.0, 0.0, 0.0, 0.0},
      Disturbance{DisturbanceKind::Pulse, 8 * dt + 0.5 * h, 100.0, 2 * h, 0.0, 0.0},
  };
  DelayedPlant<MassSpringDamper> plant(s.plant, dt, &terms);
  const double expectedGain[] = {0, 0, 0, 0, 0, 2 * 10 * h, 4 * 10 * h, 4 * 10 * h, (4 * 10 + 2 * 100) * h, 4 * 10 * h};
  for (int i = 0; i < 10; ++i) {
    const double before = plant.qDot();
    plant.advanceCycle(0.0, i);
    EXPECT_NEAR(plant.qDot() - before, expectedGain[i], 1e-15) << "cycle " << i;
  }
  // A sine term: F·sin(ω(t − T0) + φ0) for t ≥ T0.
  const std::vector<Disturbance> sine = {Disturbance{DisturbanceKind::Sine, 2 * dt, 3.0, 0.0, 40.0, 0.25}};
  DelayedPlant<MassSpringDamper> waving(s.plant, dt, &sine);
  for (int i = 0; i < 6; ++i) {
    double gain = 0.0;
    for (int j = 0; j < 4; ++j) {
      const double t = i * dt + j * h;
      if (t >= 2 * dt) gain += h * 3.0 * std::sin(40.0 * (t - 2 * dt) + 0.25);
    }
    const double before = waving.qDot();
    waving.advanceCycle(0.0, i);
    EXPECT_NEAR(waving.qDot() - before, gain, 1e-15) << "cycle " << i;
  }
}

// The RFPT recursion of docs/method.md §9.2, recomputed from each run's own recorded channels.
TEST(Rfpt, EveryCycleFollowsTheRecursionOfTheSpec) {
  for (const char* sigmoid : {"tanh", "algebraic"}) {
    SCOPED_TRACE(sigmoid);
    Scenario s = presetScenario("beyond-rfpt-L5-noise-K1e7");
    s.duration_s = 1.0;
    setKey(s, "controller.rfpt.sigmoid", std::string(sigmoid));
    const auto rows = test::runAll(s).rows;
    ASSERT_EQ(rows.size(), 1000u);
    const double K = numberOf(getKey(s, "controller.rfpt.K")), B = numberOf(getKey(s, "controller.rfpt.B")),
                 A = numberOf(getKey(s, "controller.rfpt.A"));
    for (std::size_t i = 0; i < rows.size(); ++i) {
      EXPECT_EQ(rows[i].phi(), 0.0);
      if (i < 4) {  // i < L − 1
        EXPECT_EQ(rows[i].qdd_def(), rows[i].qdd_des()) << i;
        continue;
      }
      const double x = A * (rows[i].qdd_obs() - rows[i].qdd_des());
      const double sig = std::string(sigmoid) == "tanh" ? std::tanh(x) : x / (1.0 + std::abs(x));
      const double expected = (K + rows[i - 1].qdd_def()) * (1.0 + B * sig) - K;
      ASSERT_NEAR(rows[i].qdd_def(), expected, 1e-9 * std::max(1.0, std::abs(expected))) << "cycle " << i;
    }
  }
}

// docs/method.md §9.5's first claim: without noise RFPT (A·K·|B| = 1 per cycle) tracks as the
// rotation does (λa = 0.9 per cycle at large R): the rms errors agree within 2 %.
TEST(Rfpt, WithoutNoiseItTracksAsTheRotationDoes) {
  const auto rotation = test::runAll(presetScenario("paper-L5-adaptive")).metrics;
  const auto rfpt = test::runAll(presetScenario("beyond-rfpt-L5")).metrics;
  const auto plain = test::runAll(presetScenario("paper-L5-nonadaptive")).metrics;
  ASSERT_EQ(rfpt.outcome.status, RunStatus::Ok);
  EXPECT_NEAR(*rfpt.rmsError / *rotation.rmsError, 1.0, 0.02);
  EXPECT_LT(*rfpt.rmsError, 0.2 * *plain.rmsError);
}

TEST(Nominal, KindsHaveConsistentExactDerivatives) {
  NominalParams multi;
  resetToNominalKind(multi, findNominalKind("multisine"));
  multi.values[MultisineNominal::Offset] = 0.1;
  multi.terms = {{0.7, 2.0, 0.0}, {0.3, 5.0, 0.5}};
  NominalParams step;
  resetToNominalKind(step, findNominalKind("smooth-step"));
  step.values = {0.1, -0.6, 0.2, 0.8};  // from, to, t_s, rise_s
  const double h = 1e-6;
  for (const NominalParams& n : {multi, step}) {
    for (double t : {0.0, 0.1, 0.25, 0.5, 0.73, 0.99, 1.3, 2.0}) {
      const NominalPoint p = nominalAt(n, t), a = nominalAt(n, t - h), b = nominalAt(n, t + h);
      EXPECT_NEAR(p.qDot, (b.q - a.q) / (2 * h), 1e-6) << nominalKind(n.kind).name << " t=" << t;
      EXPECT_NEAR(p.qDdot, (b.qDot - a.qDot) / (2 * h), 1e-5) << nominalKind(n.kind).name << " t=" << t;
    }
  }
  // Closed forms: the multisine at t = 0 and the step's midpoint.
  EXPECT_DOUBLE_EQ(nominalAt(multi, 0.0).q, 0.1 + 0.3 * std::sin(0.5));
  EXPECT_DOUBLE_EQ(nominalAt(multi, 0.0).qDot, 0.7 * 2.0 + 0.3 * 5.0 * std::cos(0.5));
  EXPECT_DOUBLE_EQ(nominalAt(step, 0.6).q, 0.1 + (-0.7) * 0.5);
  EXPECT_DOUBLE_EQ(nominalAt(step, 0.6).qDot, -0.7 * 30 * 0.0625 / 0.8);
  EXPECT_NEAR(nominalAt(step, 0.6).qDdot, 0.0, 1e-12);
  EXPECT_EQ(nominalAt(step, 0.1).q, 0.1);
  EXPECT_EQ(nominalAt(step, 1.5).q, -0.6);
  EXPECT_EQ(nominalAt(step, 1.5).qDot, 0.0);

  // The simulation's block source against nominalAt at every cycle.
  for (const NominalParams& n : {multi, step}) {
    NominalSource source(n, 1e-3);
    for (std::int64_t i = 0; i < 5000; ++i) {
      const NominalPoint got = source.at(i), want = nominalAt(n, static_cast<double>(i) * 1e-3);
      ASSERT_NEAR(got.q, want.q, 1e-13) << i;
      ASSERT_NEAR(got.qDot, want.qDot, 1e-12) << i;
      ASSERT_NEAR(got.qDdot, want.qDdot, 1e-11) << i;
    }
  }
}

TEST(Events, TakeEffectAtTheFirstCycleAtOrAfterTheirTime) {
  EXPECT_EQ(firstCycleAtOrAfter(0.0, 1e-3, 100), 0);
  EXPECT_EQ(firstCycleAtOrAfter(0.5, 1e-3, 10000), 500);
  EXPECT_EQ(firstCycleAtOrAfter(0.5000001, 1e-3, 10000), 501);
  EXPECT_EQ(firstCycleAtOrAfter(0.4999999, 1e-3, 10000), 500);
  EXPECT_EQ(firstCycleAtOrAfter(1e300, 1e-3, 10000), 10000);
  // Every i·δt is found again as the time of cycle i, for awkward δt.
  for (double dt : {1e-3, 0.1 / 7.0, 3.3e-4})
    for (std::int64_t i : {0, 1, 3, 999, 123457}) EXPECT_EQ(firstCycleAtOrAfter(static_cast<double>(i) * dt, dt, 1 << 30), i);

  // The noise switched on at 0.5 s: cycles before it measure q exactly, from cycle 500 on not.
  Scenario s;
  s.duration_s = 1.0;
  s.events = {Event{0.5, {Assignment{"noise_amplitude", 0.02}}}};
  validate(s);
  const auto rows = test::runAll(s).rows;
  for (std::size_t i = 0; i < 500; ++i) ASSERT_EQ(rows[i].q_meas(), rows[i].q()) << i;
  EXPECT_NE(rows[500].q_meas(), rows[500].q());
}

// Events of one cycle apply in the order of the list, whatever their t_s; an event after
// the run's end never does.
TEST(Events, OfOneCycleApplyInListOrderAndAfterTheEndNever) {
  Scenario base;
  base.duration_s = 1.0;
  Scenario listed = base, single = base, late = base;
  listed.events = {Event{0.0105, {Assignment{"plant.m", 2.0}}}, Event{0.0101, {Assignment{"plant.m", 3.0}}}};
  single.events = {Event{0.011, {Assignment{"plant.m", 3.0}}}};
  late.events = {Event{1.0, {Assignment{"plant.m", 0.1}}}, Event{7.0, {Assignment{"plant.m", 0.1}}}};
  for (const Scenario* s : {&listed, &single, &late}) validate(*s);
  EXPECT_TRUE(bitIdentical(test::runAll(listed).rows, test::runAll(single).rows));
  EXPECT_TRUE(bitIdentical(test::runAll(late).rows, test::runAll(base).rows));
  EXPECT_FALSE(bitIdentical(test::runAll(single).rows, test::runAll(base).rows));
}

// A change during a run (the window's live edits and kicks): the scenario the Simulation
// reports, run anew from t = 0, computes the same rows bit for bit.
TEST(Events, ChangesDuringARunAreReproducedByTheScenarioTheyLeave) {
  Scenario s = presetScenario("paper-L5-noise-adaptive");
  s.duration_s = 1.5;
  s.plant.substeps = 3;
  Simulation sim(s);
  std::vector<Sample> rows(1500);
  std::size_t n = sim.run(std::span<Sample>(rows.data(), 400));
  EXPECT_EQ(sim.addEvent({Assignment{"controller.lambda_a", 0.4}, Assignment{"model.k", 130.0}}), 0.4);
  n += sim.run(std::span<Sample>(rows.data() + n, 300));
  Disturbance kick;
  kick.kind = DisturbanceKind::Pulse;
  kick.amplitude = 300.0;
  kick.width_s = 0.02;
  EXPECT_DOUBLE_EQ(sim.addDisturbance(kick), 0.7);
  n += sim.run(std::span<Sample>(rows.data() + n, 1500 - n));
  ASSERT_EQ(n, 1500u);
  const Scenario& left = sim.scenario();
  ASSERT_EQ(left.events.size(), 1u);
  ASSERT_EQ(left.disturbance.size(), 1u);
  // Through its JSON too, as a saved file would be.
  const Scenario again = scenarioFromJson(scenarioToJson(left));
  EXPECT_EQ(again, left);
  EXPECT_TRUE(bitIdentical(test::runAll(again).rows, rows));
  EXPECT_FALSE(bitIdentical(test::runAll(s).rows, rows));
  EXPECT_THROW(sim.addEvent({Assignment{"plant.tau_s", 0.0}}), ScenarioError);
}

// docs/method.md §9.3: the twin flips controller.adaptive in the scenario and in every event.
TEST(Events, TheTwinFlipsTheAdaptationInEveryEvent) {
  Scenario s;
  s.events = {Event{1.0, {Assignment{"controller.adaptive", false}, Assignment{"plant.m", 2.0}}},
              Event{2.0, {Assignment{"controller.adaptive", true}}}};
  const Scenario twin = twinOf(s);
  EXPECT_FALSE(twin.controller.adaptive);
  EXPECT_EQ(std::get<bool>(twin.events[0].set[0].value), true);
  EXPECT_EQ(std::get<double>(twin.events[0].set[1].value), 2.0);
  EXPECT_EQ(std::get<bool>(twin.events[1].set[0].value), false);
  EXPECT_EQ(twinOf(twin), s);
  // The comparison's non-adaptive variant is that twin; RFPT's is adaptive.
  const Comparison c = controllerComparison(s, kThreeControllers);
  ASSERT_EQ(c.variants.size(), 3u);
  EXPECT_EQ(c.variants[c.baseline].tag, "nonadaptive");
  EXPECT_EQ(c.variants[0].scenario, twin);
  EXPECT_EQ(c.variants[2].scenario.controller.deformation, DeformationKind::Rfpt);
  EXPECT_TRUE(c.variants[2].scenario.controller.adaptive);
}

// A cycle that becomes adaptive continues from X = D of the cycle before: switching the
// adaptation on at 1 s gives, after a transient and not a blow-up, the adaptive
// controller's tracking; the run differs from the non-adaptive one only from that cycle on.
TEST(Events, AdaptationSwitchedOnContinuesFromTheDesiredBuffer) {
  Scenario off = presetScenario("paper-L5-nonadaptive");
  Scenario on = off;
  on.events = {Event{1.0, {Assignment{"controller.adaptive", true}}}};
  validate(on);
  const auto a = test::runAll(off), b = test::runAll(on);
  ASSERT_EQ(b.metrics.outcome.status, RunStatus::Ok);
  for (std::size_t i = 0; i < 1000; ++i) ASSERT_EQ(std::memcmp(&a.rows[i], &b.rows[i], sizeof(Sample)), 0) << i;
  EXPECT_NE(b.rows[1001].qdd_def(), b.rows[1001].qdd_des());
  // After the switch the error falls to the adaptive controller's level.
  double late = 0.0, lateOff = 0.0;
  for (std::size_t i = 8000; i < 10000; ++i) {
    late = std::max(late, std::abs(b.rows[i].qN() - b.rows[i].q()));
    lateOff = std::max(lateOff, std::abs(a.rows[i].qN() - a.rows[i].q()));
  }
  EXPECT_LT(late, 0.05 * lateOff);
}

TEST(Keys, EventableChangesAreThoseAnEventMaySet) {
  Scenario a;
  Scenario b = a;
  b.controller.lambda_a = 0.5;
  setKey(b, "model.k", 120.0);
  const auto changes = eventableChanges(a, b);
  ASSERT_TRUE(changes.has_value());
  ASSERT_EQ(changes->size(), 2u);
  EXPECT_EQ((*changes)[0].key, "controller.lambda_a");
  EXPECT_EQ(std::get<double>((*changes)[0].value), 0.5);
  EXPECT_EQ((*changes)[1].key, "model.k");
  for (auto change : {+[](Scenario& s) { s.bufferLength = 7; }, +[](Scenario& s) { s.plant.tau_s = 0.0; },
                      +[](Scenario& s) { s.cycleTime_s = 2e-3; },
                      +[](Scenario& s) { s.events.push_back(Event{1.0, {Assignment{"plant.m", 2.0}}}); },
                      +[](Scenario& s) { setKey(s, "plant.kind", std::string("duffing")); }}) {
    Scenario c = a;
    change(c);
    EXPECT_FALSE(eventableChanges(a, c).has_value()) << scenarioToJson(c);
  }
  EXPECT_TRUE(eventableChanges(a, a)->empty());
}

// The table's defaults are the scenario's: for every plant kind (the model following it) and
// every nominal kind, each key's value in a scenario that set nothing else equals the default
// its row gives (what --help lists and the panel's "reset" restores), field by field.
TEST(Keys, EveryRowsDefaultIsTheValueOfTheDefaultScenario) {
  const KeyRow* nominalKind = findKey("nominal.kind", Scenario{});
  ASSERT_NE(nominalKind, nullptr);
  for (int k = 0; k < plantKindCount(); ++k) {
    for (const std::string& nominal : nominalKind->choices) {
      Scenario s;
      setKey(s, "plant.kind", std::string(plantKind(k).name));
      setKey(s, "nominal.kind", nominal);
      int compared = 0;
      for (const KeyRow* row : keysOf(s)) {
        if (row->type == ValueType::List || !row->get || !row->defaultValue) continue;
        if (row->key == "plant.kind" || row->key == "nominal.kind") continue;  // chosen above
        EXPECT_EQ(row->get(s), row->defaultValue(s))
            << plantKind(k).name << ", nominal " << nominal << ": " << row->key << " is " << describe(row->get(s))
            << ", its row's default " << describe(row->defaultValue(s));
        ++compared;
      }
      EXPECT_GT(compared, 20) << plantKind(k).name << ", " << nominal;
    }
  }
  // The kinds themselves: the default scenario has the rows' default kinds.
  for (const char* key : {"plant.kind", "model.kind", "nominal.kind", "controller.deformation"}) {
    const KeyRow* row = findKey(key, Scenario{});
    ASSERT_NE(row, nullptr) << key;
    EXPECT_EQ(row->get(Scenario{}), row->defaultValue(Scenario{})) << key;
  }
}

// The kinds are marked in the table, not listed by the window: every choice that changes
// which keys a scenario has is a kind, every kind is a choice, and they are the four the
// panel and undo used to list by hand.
TEST(Keys, EveryChoiceThatChangesTheKeysIsMarkedAsAKind) {
  auto keysAfter = [](const KeyRow& row, const std::string& choice) {
    Scenario s;
    setKey(s, row.key, choice);
    std::vector<std::string> keys;
    for (const KeyRow* r : keysOf(s)) keys.push_back(r->key);
    return keys;
  };
  std::vector<std::string> defaults;
  for (const KeyRow* r : keysOf(Scenario{})) defaults.push_back(r->key);
  std::vector<std::string> kinds;
  for (const KeyRow& row : keyTable()) {
    if (row.isKind) {
      kinds.push_back(row.key);
      EXPECT_EQ(row.type, ValueType::Choice) << row.key;
    }
    if (row.type != ValueType::Choice || !row.appliesTo(Scenario{})) continue;
    for (const std::string& choice : row.choices)
      if (keysAfter(row, choice) != defaults) EXPECT_TRUE(row.isKind) << row.key << " = " << choice << " changes the keys";
  }
  std::sort(kinds.begin(), kinds.end());
  EXPECT_EQ(kinds, (std::vector<std::string>{"controller.deformation", "model.kind", "nominal.kind", "plant.kind"}));
}

// The table of keys drives the file: every kind's scenario, with every key at a value other
// than its default, reads back equal; every key of the table has a help text and a label.
TEST(Keys, EveryKindsScenarioRoundTripsThroughJson) {
  for (int k = 0; k < plantKindCount(); ++k) {
    Scenario s;
    setKey(s, "plant.kind", std::string(plantKind(k).name));
    setKey(s, "model.kind", std::string(plantKind((k + 1) % plantKindCount()).name));
    for (const KeyRow* row : keysOf(s))
      if (row->type == ValueType::Number && row->key != "duration_s" && row->key != "cycle_time_s")
        row->assign(s, row->rule == Rule::UnitInterval || row->rule == Rule::SignedUnitNonZero
                           ? numberOf(row->get(s)) * 0.5
                           : numberOf(row->get(s)) * 1.25 + 0.5);
    s.disturbance = {Disturbance{DisturbanceKind::Sine, 0.5, 2.0, 0.0, 3.0, 0.1}};
    s.events = {Event{0.25, {Assignment{"controller.adaptive", false}}}};
    try {
      validate(s);
      EXPECT_EQ(scenarioFromJson(scenarioToJson(s)), s) << scenarioToJson(s);
    } catch (const ScenarioError& e) {
      ADD_FAILURE() << plantKind(k).name << ": " << e.what();
    }
  }
  for (const KeyRow& row : keyTable()) {
    EXPECT_FALSE(row.label.empty()) << row.key;
    EXPECT_FALSE(row.help.empty()) << row.key;
    EXPECT_NE(keyListing().find("  " + row.key), std::string::npos) << row.key;
  }
}

}  // namespace fpi
