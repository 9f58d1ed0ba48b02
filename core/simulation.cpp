#include "core/simulation.h"

#include <cmath>

#include <Eigen/Core>

namespace fpi {

Simulation::Simulation(const Scenario& s)
    : scenario_(s),
      totalCycles_(s.cycleCount()),
      invDt_(1.0 / s.cycleTime_s),
      plant_(s.plant, s.cycleTime_s),
      controller_(s),
      nominal_(s.nominal, s.cycleTime_s),
      noise_(s.seed) {}

void Simulation::stop(RunStatus status, std::string reason) {
  outcome_.status = status;
  outcome_.reason = std::move(reason);
  if (status == RunStatus::Diverged) outcome_.divergedAt_s = static_cast<double>(outcome_.steps) * scenario_.cycleTime_s;
}

bool Simulation::step(Sample& row) {
  if (outcome_.status != RunStatus::Running) return false;
  const std::int64_t i = outcome_.steps;
  if (i >= totalCycles_) {
    stop(RunStatus::Ok, {});
    return false;
  }
  const double dt = scenario_.cycleTime_s;
  const double t = static_cast<double>(i) * dt;
  const double q = plant_.q(), qDot = plant_.qDot();
  if (std::abs(q) > kDivergenceLimit) {
    stop(RunStatus::Diverged, "|q| > 1e6");
    return false;
  }

  // 1. Measurement: exactly one draw per cycle, also without noise.
  const double r = noise_.uniform();
  const double qMeasured = q + scenario_.noiseAmplitude * 2.0 * (0.5 - r);

  const NominalPoint nominal = nominal_.at(i);
  row.t = t;
  row.qN = nominal.q;
  row.qN_dot = nominal.qDot;
  row.qN_ddot = nominal.qDdot;
  row.q = q;
  row.q_dot = qDot;
  if (!controller_.cycle(i, qMeasured, nominal, row)) {
    stop(RunStatus::Diverged, "buffer norm ≥ R");
    return false;
  }

  // 9. Plant over [t_i, t_{i+1}] with u_i held.
  plant_.advanceCycle(row.u);
  row.qdd = (plant_.qDot() - qDot) * invDt_;

  // x·0 is 0 for every finite x and NaN for ±∞ and NaN, so the sum is 0 exactly when
  // the row is finite (in any order: one vectorised sum instead of fifteen tests).
  using Row = Eigen::Array<double, static_cast<int>(kChannelCount), 1>;
  if ((Eigen::Map<const Row>(row.data()) * 0.0).sum() != 0.0) {
    for (std::size_t c = 0; c < kChannelCount; ++c)
      if (!std::isfinite(row.data()[c])) {
        stop(RunStatus::Diverged, "non-finite value of " + std::string(kChannels[c].csvName));
        return false;
      }
  }
  ++outcome_.steps;
  if (outcome_.steps == totalCycles_) stop(RunStatus::Ok, {});
  return true;
}

Scenario twinOf(const Scenario& s) {
  Scenario twin = s;
  twin.controller.adaptive = !s.controller.adaptive;
  return twin;
}

}  // namespace fpi
