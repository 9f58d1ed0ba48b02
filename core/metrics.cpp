#include "core/metrics.h"

#include <cmath>

#include <nlohmann/json.hpp>

namespace fpi {

Metrics MetricsAccumulator::finish(const RunOutcome& outcome) const {
  Metrics m;
  m.outcome = outcome;
  if (count_ == 0) return m;
  const auto n = static_cast<double>(count_);
  m.rmsError = std::sqrt(sumE2_ / n);
  m.maxAbsError = maxAbsE_;
  m.iae = sumAbsE_ * dt_;
  m.ise = sumE2_ * dt_;
  m.rmsU = std::sqrt(sumU2_ / n);
  m.maxAbsU = maxAbsU_;
  m.controlEffort = sumU2_ * dt_;
  return m;
}

std::string_view toString(RunStatus s) {
  switch (s) {
    case RunStatus::Running: return "running";
    case RunStatus::Ok: return "ok";
    case RunStatus::Diverged: return "diverged";
  }
  return "";
}

std::string metricsToJson(const Metrics& m) {
  nlohmann::ordered_json j;
  j["status"] = std::string(toString(m.outcome.status));
  j["steps"] = m.outcome.steps;
  if (m.outcome.status == RunStatus::Diverged) {
    j["diverged_at_s"] = m.outcome.divergedAt_s.value_or(0.0);
    j["reason"] = m.outcome.reason;
  }
  auto put = [&j](const char* key, const std::optional<double>& v) {
    if (v) j[key] = *v;
    else j[key] = nullptr;
  };
  put("rms_error", m.rmsError);
  put("max_abs_error", m.maxAbsError);
  put("iae", m.iae);
  put("ise", m.ise);
  put("rms_u", m.rmsU);
  put("max_abs_u", m.maxAbsU);
  put("control_effort", m.controlEffort);
  return j.dump(2) + "\n";
}

}  // namespace fpi
