#pragma once
// The multiple-components deformation of the seed paper (docs/method.md §2 steps 6–7, §3): the
// deformed buffer X is rotated, cycle by cycle, by λa times the angle between the observed
// buffer O = F and the desired buffer D in the space augmented by the buffer dimension.

#include <cstdint>

#include <Eigen/Core>

#include "core/abstract_rotation.h"
#include "core/deformation.h"
#include "core/scenario.h"

namespace fpi {

class RotationDeformation {
 public:
  // `keepDesired`: non-adaptive cycles keep X = D because an event may switch the
  // adaptation on (otherwise they need no buffers at all).
  RotationDeformation(int length, const ControllerParams& c, double cycleTime_s, bool keepDesired)
      : L_(length),
        dt2_(cycleTime_s * cycleTime_s),
        invDt2_(1.0 / (cycleTime_s * cycleTime_s)),
        keepDesired_(keepDesired),
        rotation_(length),
        desired_(length),
        deformed_(length) {
    setParameters(c);
  }

  void setParameters(const ControllerParams& c) {
    R_ = c.R;
    lambdaA_ = c.lambda_a;
  }

  double* shiftedTarget(bool adaptive) { return adaptive || keepDesired_ ? desired_.data() : nullptr; }

  Deformed adapt(std::int64_t i, const Eigen::VectorXd& fitted, double qddDesired, double /*qddObserved*/) {
    const int L = L_;
    // D_i = [F_i[2 … L], qᴺᵉˣᵗᴰᵉˢ_{i+1}] (seed eq. 4); the filter wrote the shifted F_i already.
    desired_[L - 1] = qddDesired * dt2_ + 2.0 * fitted[L - 1] - fitted[L - 2];
    double phi = 0.0;
    if (i < L - 1) {
      deformed_ = desired_;  // the buffer does not hold L real samples yet
    } else {
      const auto r = rotation_.apply(fitted, desired_, deformed_, R_, lambdaA_);
      if (!r.exists) return {0.0, 0.0, StopCause::BufferNorm};
      phi = r.phi;
    }
    // q̈ᴰᵉᶠ from the last three entries of X (seed eq. 5).
    return {(deformed_[L - 1] - 2.0 * deformed_[L - 2] + deformed_[L - 3]) * invDt2_, phi, StopCause::None};
  }

  void follow(std::int64_t /*i*/, const Eigen::VectorXd& fitted, double qddDesired) {
    if (!keepDesired_) return;
    const int L = L_;
    desired_[L - 1] = qddDesired * dt2_ + 2.0 * fitted[L - 1] - fitted[L - 2];
    deformed_ = desired_;
  }

  bool keepsDesired() const { return keepDesired_; }
  const Eigen::VectorXd& desiredBuffer() const { return desired_; }
  const Eigen::VectorXd& deformedBuffer() const { return deformed_; }

 private:
  int L_;
  double dt2_, invDt2_;  // δt², 1/δt²
  bool keepDesired_;
  double R_ = 0.0, lambdaA_ = 0.0;
  AbstractRotation rotation_;
  Eigen::VectorXd desired_;   // D_i
  Eigen::VectorXd deformed_;  // X_i
};

}  // namespace fpi
