// Numerical edges: each gives a result or a refusal that names the value, never a crash,
// a hang or an overflow.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "core/scenario.h"
#include "core/simulation.h"
#include "test_support.h"

namespace fpi {
namespace {

Scenario brief(double duration = 0.5) {
  Scenario s;
  s.duration_s = duration;
  return s;
}

// A finished run: either all cycles, or a divergence with a reason and only finite rows.
void expectCleanOutcome(const test::Run& run, const Scenario& s) {
  const auto& o = run.metrics.outcome;
  ASSERT_NE(o.status, RunStatus::Running);
  EXPECT_EQ(static_cast<std::int64_t>(run.rows.size()), o.steps);
  if (o.status == RunStatus::Ok) {
    EXPECT_EQ(o.steps, s.cycleCount());
  } else {
    EXPECT_FALSE(o.reason.empty());
    ASSERT_TRUE(o.divergedAt_s.has_value());
    EXPECT_DOUBLE_EQ(*o.divergedAt_s, static_cast<double>(o.steps) * s.cycleTime_s);
  }
  for (const auto& row : run.rows)
    for (std::size_t c = 0; c < kChannelCount; ++c) ASSERT_TRUE(std::isfinite(row.data()[c])) << kChannels[c].csvName;
}

std::string refusal(const std::string& json) {
  try {
    scenarioFromJson(json);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(NumericalEdges, ShortestAndLongBuffers) {
  Scenario s = brief();
  s.bufferLength = 3;  // no smoothing: the fit through three points is the points
  auto run = test::runAll(s);
  expectCleanOutcome(run, s);
  EXPECT_EQ(run.metrics.outcome.status, RunStatus::Ok);
  for (const auto& r : run.rows) ASSERT_NEAR(r.q_filt(), r.q_meas(), 1e-12);
  s.bufferLength = 200;  // beyond the stability boundary at λa = 0.9: diverges cleanly
  s.duration_s = 3.0;
  run = test::runAll(s);
  expectCleanOutcome(run, s);
  EXPECT_EQ(run.metrics.outcome.status, RunStatus::Diverged);
  s.controller.lambda_a = 0.02;
  expectCleanOutcome(test::runAll(s), s);
}

TEST(NumericalEdges, InterpolationFactorAtItsEnds) {
  Scenario s = brief(2.0);
  s.controller.lambda_a = 0.0;  // no deformation: X keeps the buffer of cycle L−2
  auto run = test::runAll(s);
  expectCleanOutcome(run, s);
  s.controller.lambda_a = 1.0;
  run = test::runAll(s);
  expectCleanOutcome(run, s);
  EXPECT_EQ(run.metrics.outcome.status, RunStatus::Ok);
}

// R just below the first rotation's buffer norm stops the run there; just above, it runs.
TEST(NumericalEdges, RAroundTheBufferNorm) {
  Scenario s = brief(0.01);
  s.plant.q0 = 0.5;
  s.plant.qdot0 = 0.0;
  s.controller.R = 1e4;
  // The first rotation (cycle L−1 = 4) sees the filtered buffer, about 0.5 in each of 5
  // entries: ‖·‖ ≈ 0.5·√5 ≈ 1.118.
  const double norm = 0.5 * std::sqrt(5.0);
  s.controller.R = norm * 0.999;
  auto below = test::runAll(s);
  EXPECT_EQ(below.metrics.outcome.status, RunStatus::Diverged);
  EXPECT_EQ(below.metrics.outcome.reason, "buffer norm ≥ R");
  EXPECT_EQ(below.metrics.outcome.steps, 4);
  s.controller.R = norm * 1.01;
  auto above = test::runAll(s);
  EXPECT_GT(above.metrics.outcome.steps, 4);
  expectCleanOutcome(above, s);
}

TEST(NumericalEdges, FineCycleManySubstepsAndNoDelay) {
  Scenario s = brief(0.05);
  s.cycleTime_s = 1e-5;  // 5000 cycles; n̂ = round(10e-3 / 1e-5) = 1000 cycles of model delay
  expectCleanOutcome(test::runAll(s), s);
  s = brief(0.2);
  s.plant.substeps = 1000;
  auto run = test::runAll(s);
  expectCleanOutcome(run, s);
  EXPECT_EQ(run.metrics.outcome.status, RunStatus::Ok);
  s = brief(0.5);
  s.plant.tau_s = 0.0;
  s.model.tau_s = 0.0;
  run = test::runAll(s);
  expectCleanOutcome(run, s);
  EXPECT_EQ(run.metrics.outcome.status, RunStatus::Ok);
}

TEST(NumericalEdges, NoNoiseAndHugeNoise) {
  Scenario s = brief();
  s.noiseAmplitude = 0.0;
  expectCleanOutcome(test::runAll(s), s);
  s.noiseAmplitude = 1.0;
  const auto run = test::runAll(s);
  expectCleanOutcome(run, s);
  for (const auto& r : run.rows) ASSERT_LE(std::abs(r.q_meas() - r.q()), 1.0 + 1e-12);
}

TEST(NumericalEdges, HugeAndTinyParametersEndCleanly) {
  for (const char* key : {"plant.k", "plant.b1", "model.k", "model.m", "plant.m", "controller.Lambda_per_s", "plant.a"}) {
    for (const char* value : {"1e300", "1e-300"}) {
      SCOPED_TRACE(std::string(key) + "=" + value);
      const Scenario s = applyOverrides(brief(0.2), {{key, value}});
      expectCleanOutcome(test::runAll(s), s);
    }
  }
  const Scenario tinyR = applyOverrides(brief(0.2), {{"controller.R", "1e-300"}});
  const auto run = test::runAll(tinyR);
  EXPECT_EQ(run.metrics.outcome.reason, "buffer norm ≥ R");
  const Scenario hugeR = applyOverrides(brief(0.2), {{"controller.R", "1e300"}});
  expectCleanOutcome(test::runAll(hugeR), hugeR);  // R² overflows to ∞: the rotation degenerates, cleanly
}

// More than 2³¹ cycles: counted in 64 bits and streamed (a run is never held whole).
TEST(NumericalEdges, CycleCountsBeyondThirtyTwoBits) {
  Scenario s;
  s.duration_s = 3e6;
  s.cycleTime_s = 1e-3;
  validate(s);
  EXPECT_EQ(s.cycleCount(), 3'000'000'000LL);
  Simulation sim(s);
  EXPECT_EQ(sim.totalCycles(), 3'000'000'000LL);
  Sample row;
  for (int i = 0; i < 100; ++i) ASSERT_TRUE(sim.step(row));
  EXPECT_NE(refusal(R"({"duration_s": 1e10, "cycle_time_s": 1e-5})").find("control cycles; at most"), std::string::npos);
}

TEST(NumericalEdges, IntegerKeysRefuseFractionsAndHugeValues) {
  EXPECT_EQ(refusal(R"({"buffer_length": 5.5})"), "buffer_length must be an integer >= 3, got 5.5");
  EXPECT_EQ(refusal(R"({"plant": {"substeps": 1e30}})"), "plant.substeps must be an integer <= 1000000, got 1e+30");
  EXPECT_EQ(refusal(R"({"seed": 1e30})"), "seed must be an integer <= 18446744073709551615, got 1e+30");
  EXPECT_EQ(scenarioFromJson(R"({"seed": 18446744073709551615})").seed, 18446744073709551615ULL);
  EXPECT_EQ(refusal(R"({"seed": 18446744073709551616})"),
            "seed must be an integer <= 18446744073709551615, got 18446744073709551616");
}

TEST(NumericalEdges, NonFiniteLiteralsAreNotJson) {
  for (const char* text : {R"({"noise_amplitude": NaN})", R"({"noise_amplitude": Infinity})",
                           R"({"noise_amplitude": -Infinity})", R"({"noise_amplitude": nan})"})
    EXPECT_NE(refusal(text).find("not valid JSON: line 1, column"), std::string::npos) << text;
}

TEST(NumericalEdges, HugeDirectoryAndUnreadableScenarioFiles) {
  const auto dir = std::filesystem::temp_directory_path() / ("fpi-edges-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto big = dir / "big.json";
  {
    std::ofstream out(big);
    out << "{}";
  }
  std::filesystem::resize_file(big, 100u << 20);  // 100 MB (sparse)
  try {
    loadScenarioFile(big.string());
    ADD_FAILURE() << "a 100 MB file was read";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("is 104857600 bytes; at most 1048576 are read"), std::string::npos) << e.what();
  }
  try {
    loadScenarioFile(dir.string());
    ADD_FAILURE() << "a directory was read";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot read scenario file '" + dir.string() + "': it is a directory");
  }
  const auto locked = dir / "locked.json";
  {
    std::ofstream out(locked);
    out << "{}";
  }
  std::filesystem::permissions(locked, std::filesystem::perms::none);
  if (::geteuid() != 0) {  // root reads it anyway
    try {
      loadScenarioFile(locked.string());
      ADD_FAILURE() << "an unreadable file was read";
    } catch (const ScenarioError& e) {
      EXPECT_EQ(std::string(e.what()), "cannot read scenario file '" + locked.string() + "'");
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace fpi
