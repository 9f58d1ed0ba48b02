#include "core/controller.h"

#include <algorithm>
#include <cmath>

namespace fpi {

FpiController::FpiController(const Scenario& s)
    : L_(s.bufferLength),
      dt2_(s.cycleTime_s * s.cycleTime_s),
      invDt_(1.0 / s.cycleTime_s),
      invDt2_(1.0 / (s.cycleTime_s * s.cycleTime_s)),
      adaptive_(s.controller.adaptive),
      R_(s.controller.R),
      lambdaA_(s.controller.lambda_a),
      model_(s.model),
      modelDelayCycles_(static_cast<std::int64_t>(std::llround(s.model.tau_s / s.cycleTime_s))),
      filter_(s.bufferLength),
      kinematic_(s.controller.kinematic, s.controller.Lambda_per_s, s.cycleTime_s),
      rotation_(s.bufferLength),
      ring_(2 * static_cast<std::size_t>(s.bufferLength)),
      fitted_(s.bufferLength),
      desired_(s.bufferLength),
      deformed_(s.bufferLength),
      filteredHistory_(static_cast<std::size_t>(modelDelayCycles_ + 1), FilteredState{0.0, 0.0}) {}

bool FpiController::cycle(std::int64_t i, double qMeasured, const NominalPoint& nominal, Sample& row) {
  const int L = L_;
  // 2. Buffer W_i; before t = 0 it holds q̃_0.
  if (i == 0) {
    std::fill(ring_.begin(), ring_.end(), qMeasured);
    head_ = 0;
  } else {
    head_ = head_ + 1 == L ? 0 : head_ + 1;
    ring_[static_cast<std::size_t>(head_ + L - 1)] = qMeasured;
    if (head_ > 0) ring_[static_cast<std::size_t>(head_ - 1)] = qMeasured;
  }

  // 3. Filter (seed eq. 3) and the filtered state.
  const auto fit = filter_.fit(ring_.data() + head_);
  filter_.evaluate(fit, fitted_.data(), adaptive_ ? desired_.data() : nullptr);
  const double qFilt = fitted_[L - 1];
  const double qFiltDot = (fitted_[L - 1] - fitted_[L - 2]) * invDt_;
  const double qddObserved = (fitted_[L - 1] - 2.0 * fitted_[L - 2] + fitted_[L - 3]) * invDt2_;

  // 4. Kinematic block.
  const double qddDesired = kinematic_.desiredAcceleration(nominal.q, nominal.qDot, nominal.qDdot, qFilt, qFiltDot);

  // 5.–7. Desired next position (seed eq. 4), the buffers, and q̈ᴰᵉᶠ (seed eq. 5).
  double qddDeformed = qddDesired;
  double phi = 0.0;
  if (adaptive_) {
    // D_i = [F_i[1 … L−1], q_{i+1}ᴰᵉˢ]; the filter wrote the shifted F_i already.
    desired_[L - 1] = qddDesired * dt2_ + 2.0 * fitted_[L - 1] - fitted_[L - 2];
    if (i < L - 1) {
      deformed_ = desired_;  // the buffer does not hold L real samples yet
    } else {
      const auto r = rotation_.apply(fitted_, desired_, deformed_, R_, lambdaA_);
      if (!r.exists) return false;
      phi = r.phi;
    }
    qddDeformed = (deformed_[L - 1] - 2.0 * deformed_[L - 2] + deformed_[L - 3]) * invDt2_;
  }

  // 8. Control force from the approximate model, with the filtered state n̂ cycles old
  // (before cycle n̂, the state of cycle 0).
  const std::size_t slots = filteredHistory_.size();
  if (i == 0) historySlot_ = 0;
  else historySlot_ = historySlot_ + 1 == slots ? 0 : historySlot_ + 1;
  filteredHistory_[historySlot_] = FilteredState{qFilt, qFiltDot};
  const std::size_t delayedSlot =
      i < modelDelayCycles_ ? 0 : (historySlot_ + 1 == slots ? 0 : historySlot_ + 1);
  const FilteredState& d = filteredHistory_[delayedSlot];
  const double u = model_.m * qddDeformed + model_.k * d.q - model_.b1 * (model_.a * model_.a - d.q * d.q) * d.qDot +
                   model_.b2 * d.qDot;

  row.q_meas = qMeasured;
  row.q_filt = qFilt;
  row.q_filt_dot = qFiltDot;
  row.qdd_des = qddDesired;
  row.qdd_def = qddDeformed;
  row.qdd_obs = qddObserved;
  row.u = u;
  row.phi = phi;
  return true;
}

}  // namespace fpi
