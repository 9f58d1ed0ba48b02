#pragma once
// The controller's cycle (docs/method.md §2 steps 2–8): buffer, window filter, kinematic block,
// the adaptive deformation, and the control force from the approximate model. The
// model's kind and the deformation are template parameters, chosen once per run.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/channels.h"
#include "core/deformation.h"
#include "core/kinematic_block.h"
#include "core/nominal.h"
#include "core/plant_kinds.h"
#include "core/scenario.h"
#include "core/window_filter.h"

namespace fpi {

template <class ModelKind, class Deformation>
class FpiController {
 public:
  // `keepDesired`: an event may switch the adaptation on (see RotationDeformation).
  FpiController(const Scenario& s, bool keepDesired)
      : L_(s.bufferLength),
        invDt_(1.0 / s.cycleTime_s),
        invDt2_(1.0 / (s.cycleTime_s * s.cycleTime_s)),
        modelDelayCycles_(static_cast<std::int64_t>(std::llround(s.model.tau_s / s.cycleTime_s))),
        filter_(s.bufferLength),
        kinematic_(s.controller.kinematic, s.controller.Lambda_per_s, s.cycleTime_s),
        deformation_(s.bufferLength, s.controller, s.cycleTime_s, keepDesired),
        ring_(2 * static_cast<std::size_t>(s.bufferLength)),
        fitted_(s.bufferLength),
        filteredHistory_(static_cast<std::size_t>(modelDelayCycles_ + 1), FilteredState{0.0, 0.0}) {
    setParameters(s);
  }

  // The parameters an event may change (adaptive, Λ, R, λa, K, B, A, the model's m and
  // values); from the next cycle on.
  void setParameters(const Scenario& s) {
    adaptive_ = s.controller.adaptive;
    kinematic_.setLambda(s.controller.Lambda_per_s);
    deformation_.setParameters(s.controller);
    modelValues_ = s.model.values;
    modelMass_ = s.model.m;
  }

  // Cycle i with the measurement q̃_i and the nominal at t_i. Fills the controller's
  // channels of `row` (q_meas … u, phi). A failure (the rotation does not exist) leaves
  // the row unfinished.
  Deformed cycle(std::int64_t i, double qMeasured, const NominalPoint& nominal, Sample& row) {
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
    filter_.evaluate(fit, fitted_.data(), deformation_.shiftedTarget(adaptive_));
    const double qFilt = fitted_[L - 1];
    const double qFiltDot = (fitted_[L - 1] - fitted_[L - 2]) * invDt_;
    const double qddObserved = (fitted_[L - 1] - 2.0 * fitted_[L - 2] + fitted_[L - 3]) * invDt2_;

    // 4. Kinematic block.
    const double qddDesired = kinematic_.desiredAcceleration(nominal.q, nominal.qDot, nominal.qDdot, qFilt, qFiltDot);

    // 5.–7. The deformation of the demand (the non-adaptive controller passes it on).
    Deformed deformed{qddDesired, 0.0, StopCause::None};
    if (adaptive_) {
      deformed = deformation_.adapt(i, fitted_, qddDesired, qddObserved);
      if (deformed.failure != StopCause::None) return deformed;
    } else {
      deformation_.follow(i, fitted_, qddDesired);
    }

    // 8. Control force from the approximate model, with the filtered state n̂ cycles old
    // (before cycle n̂, the state of cycle 0).
    const std::size_t slots = filteredHistory_.size();
    if (i == 0) historySlot_ = 0;
    else historySlot_ = historySlot_ + 1 == slots ? 0 : historySlot_ + 1;
    filteredHistory_[historySlot_] = FilteredState{qFilt, qFiltDot};
    const std::size_t delayedSlot = i < modelDelayCycles_ ? 0 : (historySlot_ + 1 == slots ? 0 : historySlot_ + 1);
    const FilteredState& d = filteredHistory_[delayedSlot];
    const double u = modelForce<ModelKind>(modelValues_.data(), modelMass_, deformed.qddDeformed, d.q, d.qDot);

    row.q_meas() = qMeasured;
    row.q_filt() = qFilt;
    row.q_filt_dot() = qFiltDot;
    row.qdd_des() = qddDesired;
    row.qdd_def() = deformed.qddDeformed;
    row.qdd_obs() = qddObserved;
    row.u() = u;
    row.phi() = deformed.phi;
    return deformed;
  }

  int length() const { return L_; }
  // The buffers of the last cycle: W (oldest first), F = O, and the deformation's.
  const double* measuredBuffer() const { return ring_.data() + head_; }
  const Eigen::VectorXd& fittedBuffer() const { return fitted_; }
  const Deformation& deformation() const { return deformation_; }

 private:
  struct FilteredState {
    double q, qDot;
  };

  int L_;
  double invDt_, invDt2_;  // 1/δt, 1/δt²
  bool adaptive_ = true;
  std::int64_t modelDelayCycles_;  // n̂ = round(τ̂/δt)
  std::array<double, kMaxKindValues> modelValues_{};
  double modelMass_ = 1.0;

  QuadraticWindowFilter filter_;
  KinematicBlock kinematic_;
  Deformation deformation_;

  // W_i, the measured positions, is ring_[head_ … head_+L−1], newest last: each sample is
  // stored twice (at j and j+L) so that the window is always contiguous and moving it on
  // costs one store instead of a copy of L−1 values.
  std::vector<double> ring_;
  Eigen::Index head_ = 0;
  Eigen::VectorXd fitted_;  // F_i = O_i, the observed buffer
  std::vector<FilteredState> filteredHistory_;  // q̄, q̄̇ of cycles i−n̂ … i, cycle i in slot i mod (n̂+1)
  std::size_t historySlot_ = 0;                 // i mod (n̂+1)
};

}  // namespace fpi
