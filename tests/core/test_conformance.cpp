// Conformance of all fifteen channels with the reference trajectories, which were
// computed by a separate implementation of docs/method.md (tests/data/, copied from the
// project's shared reference data).
//
// Tolerances. The two implementations evaluate the same formulas with different, equally
// exact arithmetic (the filter here uses the orthogonal polynomial basis instead of a hat
// matrix; dot products sum in another order), so they differ by rounding. A rounding
// difference of ~1e-16·|q| in a fitted position is divided by δt = 1e-3 in q̄̇ and by
// δt² = 1e-6 in q̈ᴼᵇˢ, q̈ᴰᵉᶠ (and u = m̂·q̈ᴰᵉᶠ + …), so those channels carry ~1e-10 relative
// noise per cycle, and the closed loop feeds it back into q. We therefore compare each
// channel with |got − ref| ≤ atol + rtol·scale, scale = the channel's largest magnitude
// over the run, with rtol = 1e-9 for every channel. That is six orders of magnitude below
// any modelling error (a wrong sign, index shift or delay changes channels at the 1e-3
// level or more) yet above the rounding noise the loop accumulates over 2000 cycles.
// The adaptive runs sit closest to it (~1.5e-10 relative): at R = 1e4 the rotation's
// w = â − c·e1 subtracts two unit vectors that differ by φ ≈ 4e-7 rad, so a rounding of
// 1e-16 in either becomes 1e-16 / 4e-7 ≈ 2.5e-10 relative in e2 — the same for any two
// exact implementations of docs/method.md §3, and still a factor of ~7 inside the tolerance.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "core/scenario.h"
#include "test_support.h"

namespace fpi {
namespace {

struct Case {
  const char* name;
};

class Conformance : public ::testing::TestWithParam<const char*> {};

TEST_P(Conformance, AllChannelsMatchTheReference) {
  const std::string base = GetParam();
  const Scenario s = scenarioFromJson(test::readFile(test::dataPath(base + ".scenario.json")));
  const test::Csv ref = test::readCsv(test::dataPath(base + ".trajectory.csv"));
  const test::Run run = test::runAll(s);

  ASSERT_EQ(ref.header.size(), kChannelCount);
  for (std::size_t c = 0; c < kChannelCount; ++c) ASSERT_EQ(ref.header[c], kChannels[c].csvName);
  ASSERT_EQ(run.rows.size(), ref.rows.size());

  const double rtol = 1e-9;
  for (std::size_t c = 0; c < kChannelCount; ++c) {
    double scale = 0.0;
    for (const auto& r : ref.rows) scale = std::max(scale, std::abs(r[c]));
    double worst = 0.0;
    std::size_t worstRow = 0;
    for (std::size_t i = 0; i < ref.rows.size(); ++i) {
      const double d = std::abs(run.rows[i].data()[c] - ref.rows[i][c]);
      if (d > worst) worst = d, worstRow = i;
    }
    const double allowed = 1e-300 + rtol * scale;
    EXPECT_LE(worst, allowed) << base << " channel " << kChannels[c].csvName << ": largest deviation " << worst
                              << " at row " << worstRow << " (scale " << scale << ")";
    // Printed so that the largest deviation per channel is on record in the test log.
    std::printf("[conformance] %s %-10s max|dev| = %.3e  relative to scale %.3e\n", base.c_str(),
                std::string(kChannels[c].csvName).c_str(), worst, scale > 0 ? worst / scale : 0.0);
  }
}

TEST_P(Conformance, MetricsMatchTheReference) {
  const std::string base = GetParam();
  const Scenario s = scenarioFromJson(test::readFile(test::dataPath(base + ".scenario.json")));
  const auto ref = nlohmann::json::parse(test::readFile(test::dataPath(base + ".metrics.json")));
  const test::Run run = test::runAll(s);
  EXPECT_EQ(ref["status"], "ok");
  EXPECT_EQ(run.metrics.outcome.status, RunStatus::Ok);
  EXPECT_EQ(run.metrics.outcome.steps, ref["steps"].get<std::int64_t>());
  auto near = [](const std::optional<double>& got, const nlohmann::json& want, const char* key) {
    ASSERT_TRUE(got.has_value()) << key;
    EXPECT_NEAR(*got, want.get<double>(), 1e-9 * std::abs(want.get<double>())) << key;
  };
  near(run.metrics.rmsError, ref["rms_error"], "rms_error");
  near(run.metrics.maxAbsError, ref["max_abs_error"], "max_abs_error");
  near(run.metrics.iae, ref["iae"], "iae");
  near(run.metrics.ise, ref["ise"], "ise");
  near(run.metrics.rmsU, ref["rms_u"], "rms_u");
  near(run.metrics.maxAbsU, ref["max_abs_u"], "max_abs_u");
  near(run.metrics.controlEffort, ref["control_effort"], "control_effort");
}

INSTANTIATE_TEST_SUITE_P(Reference, Conformance,
                         ::testing::Values("paper-L5-adaptive-2s", "paper-L5-nonadaptive-2s",
                                           "paper-L5-noise-adaptive-2s"),
                         [](const auto& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

// The runs beyond the paper (docs/method.md §9): other plants and models, RFPT, disturbances,
// events, nominals. The reference README allows 1e-6 of each channel's scale; the same
// rounding argument as above puts the deviations near 1e-10. A run that diverged is
// compared up to 0.15 s before it stopped (a blow-up amplifies rounding without bound),
// and it must stop in the same cycle, for the same reason.
class BeyondConformance : public ::testing::TestWithParam<const char*> {};

TEST_P(BeyondConformance, AllChannelsMatchTheReference) {
  const std::string base = GetParam();
  const Scenario s = scenarioFromJson(test::readFile(test::dataPath(base + ".scenario.json")));
  const test::Csv ref = test::readCsv(test::dataPath(base + ".trajectory.csv"));
  const auto refMetrics = nlohmann::json::parse(test::readFile(test::dataPath(base + ".metrics.json")));
  const test::Run run = test::runAll(s);
  ASSERT_EQ(run.rows.size(), ref.rows.size());
  EXPECT_EQ(std::string(toString(run.metrics.outcome.status)), refMetrics["status"].get<std::string>());
  EXPECT_EQ(run.metrics.outcome.steps, refMetrics["steps"].get<std::int64_t>());
  std::size_t compared = ref.rows.size();
  if (refMetrics["status"] == "diverged") {
    EXPECT_EQ(run.metrics.outcome.divergedAt_s.value_or(-1.0), refMetrics["diverged_at_s"].get<double>());
    EXPECT_EQ(run.metrics.outcome.reason, "buffer norm ≥ R");
    compared = static_cast<std::size_t>(std::max<double>(0.0, std::floor((refMetrics["diverged_at_s"].get<double>() - 0.15) /
                                                                          s.cycleTime_s)));
  }
  for (std::size_t c = 0; c < kChannelCount; ++c) {
    double scale = 0.0, worst = 0.0;
    for (std::size_t i = 0; i < compared; ++i) {
      scale = std::max(scale, std::abs(ref.rows[i][c]));
      worst = std::max(worst, std::abs(run.rows[i].data()[c] - ref.rows[i][c]));
    }
    EXPECT_LE(worst, 1e-300 + 1e-6 * scale) << base << " channel " << kChannels[c].csvName;
    std::printf("[conformance] %s %-10s max|dev| = %.3e  relative to scale %.3e\n", base.c_str(),
                std::string(kChannels[c].csvName).c_str(), worst, scale > 0 ? worst / scale : 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Reference, BeyondConformance,
                         ::testing::Values("beyond-rfpt-noise-1500ms", "beyond-events-disturbance-1500ms",
                                           "beyond-duffing-multisine-rfpt-1500ms",
                                           "beyond-pendulum-smoothstep-1500ms", "beyond-mass-drop-diverges-3s"),
                         [](const auto& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

}  // namespace
}  // namespace fpi
