#pragma once
// The single-variable Robust Fixed Point Transformation (docs/method.md §9.2), the deformation
// that the multiple-components rotation generalises: it acts on the acceleration itself,
//     q̈ᴰᵉᶠ_i = (K + q̈ᴰᵉᶠ_{i−1})·(1 + B·σ(A·(q̈ᴼᵇˢ_i − q̈ᴰᵉˢ_i))) − K    for i ≥ L − 1.
// For small arguments a cycle adds about A·K·|B|·(q̈ᴰᵉˢ − q̈ᴼᵇˢ), so it needs K ≫ |q̈ᴰᵉᶠ|.

#include <cmath>
#include <cstdint>

#include <Eigen/Core>

#include "core/deformation.h"
#include "core/scenario.h"

namespace fpi {

class RfptDeformation {
 public:
  RfptDeformation(int length, const ControllerParams& c, double /*cycleTime_s*/, bool /*keepDesired*/)
      : L_(length) {
    setParameters(c);
  }

  void setParameters(const ControllerParams& c) {
    K_ = c.rfpt.K;
    B_ = c.rfpt.B;
    A_ = c.rfpt.A;
    algebraic_ = c.rfpt.sigmoid == Sigmoid::Algebraic;
  }

  double* shiftedTarget(bool /*adaptive*/) { return nullptr; }

  Deformed adapt(std::int64_t i, const Eigen::VectorXd& /*fitted*/, double qddDesired, double qddObserved) {
    double deformed = qddDesired;  // until the buffer holds L real samples
    if (i >= L_ - 1) {
      const double x = A_ * (qddObserved - qddDesired);
      const double sigma = algebraic_ ? x / (1.0 + std::abs(x)) : std::tanh(x);
      deformed = (K_ + previous_) * (1.0 + B_ * sigma) - K_;
    }
    previous_ = deformed;
    return {deformed, 0.0, StopCause::None};
  }

  // A non-adaptive cycle leaves q̈ᴰᵉᶠ_i = q̈ᴰᵉˢ_i to continue from.
  void follow(std::int64_t /*i*/, const Eigen::VectorXd& /*fitted*/, double qddDesired) { previous_ = qddDesired; }

 private:
  int L_;
  double K_ = 0.0, B_ = 0.0, A_ = 0.0;
  bool algebraic_ = false;
  double previous_ = 0.0;  // q̈ᴰᵉᶠ_{i−1}
};

}  // namespace fpi
