#include <gtest/gtest.h>

#include "core/keys.h"
#include "core/presets.h"

namespace fpi {

// docs/method.md §8, row by row.
TEST(Presets, TheTwelveOfTheSpec) {
  struct Row {
    const char* name;
    bool adaptive;
    int L;
    double dt, noise;
  };
  const Row table[] = {
      {"paper-L5-nonadaptive", false, 5, 1e-3, 0},       {"paper-L5-adaptive", true, 5, 1e-3, 0},
      {"paper-L25-nonadaptive", false, 25, 1e-3, 0},     {"paper-L25-adaptive", true, 25, 1e-3, 0},
      {"paper-L10-adaptive", true, 10, 1e-3, 0},         {"paper-L10-nonadaptive", false, 10, 1e-3, 0},
      {"paper-L5-noise-nonadaptive", false, 5, 1e-3, 0.02}, {"paper-L5-noise-adaptive", true, 5, 1e-3, 0.02},
      {"paper-L10-noise-nonadaptive", false, 10, 1e-3, 0.02}, {"paper-L10-noise-adaptive", true, 10, 1e-3, 0.02},
      {"paper-dt10ms-noise-adaptive", true, 5, 1e-2, 0.02}, {"paper-dt10ms-noise-nonadaptive", false, 5, 1e-2, 0.02},
  };
  ASSERT_EQ(presets().size(), std::size(table) + 12);  // and the twelve of §9.5
  for (const auto& r : table) {
    SCOPED_TRACE(r.name);
    const Scenario s = presetScenario(r.name);
    EXPECT_EQ(s.controller.adaptive, r.adaptive);
    EXPECT_EQ(s.bufferLength, r.L);
    EXPECT_EQ(s.cycleTime_s, r.dt);
    EXPECT_EQ(s.noiseAmplitude, r.noise);
    EXPECT_EQ(s.controller.Lambda_per_s, 2.0);
    EXPECT_EQ(s.controller.R, 1e4);
    EXPECT_EQ(s.controller.lambda_a, 0.9);
    EXPECT_EQ(s.duration_s, 10.0);
    EXPECT_EQ(s.plant, PlantParams{});
    EXPECT_EQ(s.model, ModelParams{});
    EXPECT_FALSE(findPreset(r.name)->description.empty());
  }
}

TEST(Presets, UnknownNameListsTheValidOnes) {
  try {
    presetScenario("paper-L7");
    ADD_FAILURE();
  } catch (const ScenarioError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("unknown preset 'paper-L7' (valid presets: paper-L5-nonadaptive, paper-L5-adaptive,", 0), 0u) << msg;
    EXPECT_NE(msg.find("paper-dt10ms-noise-nonadaptive, beyond-rfpt-L5,"), std::string::npos) << msg;
    EXPECT_NE(msg.find("beyond-multisine)"), std::string::npos) << msg;
  }
}

// docs/method.md §9.5: each starts from paper-L5-adaptive and changes only what the table lists.
TEST(Presets, TheTwelveBeyondThePaperChangeOnlyWhatTheSpecLists) {
  const Scenario base = presetScenario("paper-L5-adaptive");
  auto with = [&](std::initializer_list<std::pair<const char*, KeyValue>> keys) {
    Scenario s = base;
    for (const auto& [key, value] : keys) setKey(s, key, value);
    return s;
  };
  auto event = [](double t, const char* key, double value) { return Event{t, {Assignment{key, value}}}; };
  std::vector<std::pair<const char*, Scenario>> expected;
  expected.emplace_back("beyond-rfpt-L5", with({{"controller.deformation", std::string("rfpt")}}));
  expected.emplace_back("beyond-rfpt-L5-noise",
                        with({{"controller.deformation", std::string("rfpt")}, {"noise_amplitude", 0.02}}));
  expected.emplace_back("beyond-rfpt-L5-noise-K1e7", with({{"controller.deformation", std::string("rfpt")},
                                                            {"controller.rfpt.K", 1e7},
                                                            {"controller.rfpt.A", 1e-7},
                                                            {"noise_amplitude", 0.02}}));
  Scenario s = base;
  s.events = {event(5.0, "plant.m", 6.0)};
  expected.emplace_back("beyond-mass-jump", s);
  s.events = {event(5.0, "plant.m", 0.5)};
  expected.emplace_back("beyond-mass-drop", s);
  s.events = {event(5.0, "plant.b2", 20.0)};
  expected.emplace_back("beyond-damping-jump", s);
  s = base;
  s.disturbance = {Disturbance{DisturbanceKind::Step, 4.0, 50.0, 0.0, 0.0, 0.0}};
  expected.emplace_back("beyond-load-step", s);
  s.disturbance = {Disturbance{DisturbanceKind::Pulse, 3.0, 400.0, 0.05, 0.0, 0.0}};
  expected.emplace_back("beyond-kick", s);
  expected.emplace_back("beyond-duffing", with({{"plant.kind", std::string("duffing")}}));
  expected.emplace_back("beyond-duffing-linear-model", with({{"plant.kind", std::string("duffing")},
                                                              {"model.kind", std::string("mass-spring-damper")}}));
  s = with({{"plant.kind", std::string("pendulum")}, {"nominal.kind", std::string("smooth-step")}});
  for (const auto& [key, value] :
       {std::pair{"nominal.from", 0.0}, {"nominal.to", 1.0}, {"nominal.t_s", 1.0}, {"nominal.rise_s", 1.0}})
    setKey(s, key, value);
  expected.emplace_back("beyond-pendulum-step", s);
  s = with({{"nominal.kind", std::string("multisine")}, {"nominal.offset", 0.1}});
  s.nominal.terms = {{0.7, 2.0, 0.0}, {0.3, 5.0, 0.5}};
  expected.emplace_back("beyond-multisine", s);

  ASSERT_EQ(expected.size(), 12u);
  for (const auto& [name, scenario] : expected) {
    SCOPED_TRACE(name);
    ASSERT_NE(findPreset(name), nullptr);
    EXPECT_EQ(presetScenario(name), scenario) << scenarioToJson(presetScenario(name));
    EXPECT_FALSE(findPreset(name)->description.empty());
  }
  // Duffing's own defaults (docs/method.md §9.1 table), in both the plant and the model.
  const Scenario duffing = presetScenario("beyond-duffing");
  EXPECT_EQ(numberOf(getKey(duffing, "plant.k3")), 50.0);
  EXPECT_EQ(numberOf(getKey(duffing, "model.k3")), 30.0);
  EXPECT_EQ(numberOf(getKey(duffing, "model.b")), 1.5);
}

}  // namespace fpi
