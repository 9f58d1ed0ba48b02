#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "core/metrics.h"

namespace fpi {
namespace {

Sample row(double t, double qN, double q, double u) {
  Sample s;
  s.t() = t;
  s.qN() = qN;
  s.q() = q;
  s.u() = u;
  return s;
}

}  // namespace

TEST(Metrics, ClosedFormOverHandMadeRows) {
  MetricsAccumulator acc(0.0, 0.5);
  acc.add(row(0.0, 1.0, 0.0, 2.0));   // e = 1
  acc.add(row(0.5, 0.0, 3.0, -4.0));  // e = −3
  RunOutcome done;
  done.status = RunStatus::Ok;
  done.steps = 2;
  const Metrics m = acc.finish(done);
  EXPECT_DOUBLE_EQ(*m.rmsError, std::sqrt(5.0));
  EXPECT_DOUBLE_EQ(*m.maxAbsError, 3.0);
  EXPECT_DOUBLE_EQ(*m.iae, 2.0);
  EXPECT_DOUBLE_EQ(*m.ise, 5.0);
  EXPECT_DOUBLE_EQ(*m.rmsU, std::sqrt(10.0));
  EXPECT_DOUBLE_EQ(*m.maxAbsU, 4.0);
  EXPECT_DOUBLE_EQ(*m.controlEffort, 10.0);
}

TEST(Metrics, OnlyCyclesFromMetricsFromCount) {
  MetricsAccumulator acc(1.0, 0.5);
  acc.add(row(0.5, 10.0, 0.0, 100.0));
  acc.add(row(1.0, 1.0, 0.0, 1.0));
  EXPECT_EQ(acc.count(), 1);
  EXPECT_DOUBLE_EQ(*acc.finish({}).maxAbsError, 1.0);
}

TEST(Metrics, NullWhenNoCycleFallsInTheWindow) {
  MetricsAccumulator acc(5.0, 0.1);
  acc.add(row(0.0, 1.0, 0.0, 1.0));
  RunOutcome out;
  out.status = RunStatus::Diverged;
  out.steps = 1;
  out.divergedAt_s = 0.1;
  out.reason = "buffer norm ≥ R";
  const auto j = nlohmann::json::parse(metricsToJson(acc.finish(out)));
  EXPECT_EQ(j["status"], "diverged");
  EXPECT_EQ(j["steps"], 1);
  EXPECT_EQ(j["diverged_at_s"], 0.1);
  EXPECT_EQ(j["reason"], "buffer norm ≥ R");
  for (const char* key : {"rms_error", "max_abs_error", "iae", "ise", "rms_u", "max_abs_u", "control_effort"})
    EXPECT_TRUE(j[key].is_null()) << key;
}

TEST(Metrics, JsonOfAnOkRunHasNoDivergenceKeys) {
  MetricsAccumulator acc(0.0, 0.1);
  acc.add(row(0.0, 0.25, 0.0, 1.0));
  RunOutcome out;
  out.status = RunStatus::Ok;
  out.steps = 1;
  const auto j = nlohmann::json::parse(metricsToJson(acc.finish(out)));
  EXPECT_EQ(j["status"], "ok");
  EXPECT_FALSE(j.contains("diverged_at_s"));
  EXPECT_FALSE(j.contains("reason"));
  EXPECT_EQ(j["max_abs_error"], 0.25);
}

}  // namespace fpi
