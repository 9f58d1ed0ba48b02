#include <gtest/gtest.h>

#include "core/presets.h"

namespace fpi {

// SPEC.md §8, row by row.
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
  ASSERT_EQ(presets().size(), std::size(table));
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
    EXPECT_NE(msg.find("paper-dt10ms-noise-nonadaptive)"), std::string::npos);
  }
}

}  // namespace fpi
