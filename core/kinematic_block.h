#pragma once
// The kinematic block (seed eq. 1 for a 2nd order system): the desired acceleration that
// would drive the tracking error to zero, from the filtered state.

#include "core/scenario.h"

namespace fpi {

class KinematicBlock {
 public:
  KinematicBlock(Kinematic kind, double Lambda_per_s, double cycleTime_s)
      : kind_(kind), Lambda_(Lambda_per_s), cycleTime_s_(cycleTime_s) {}

  // q̈ᴰᵉˢ_i from the nominal (qᴺ, q̇ᴺ, q̈ᴺ) and the filtered state (q̄, q̄̇); then
  // accumulates E with e_i·δt, so that cycle i uses E_i = Σ_{j<i} e_j·δt.
  double desiredAcceleration(double qN, double qNDot, double qNDdot, double qFilt, double qFiltDot) {
    const double e = qN - qFilt;
    const double eDot = qNDot - qFiltDot;
    double qddDesired;
    if (kind_ == Kinematic::PID) {
      // (d/dt + Λ)³ ∫e = 0
      qddDesired = qNDdot + 3.0 * Lambda_ * eDot + 3.0 * Lambda_ * Lambda_ * e + Lambda_ * Lambda_ * Lambda_ * errorIntegral_;
    } else {
      // (d/dt + Λ)² e = 0
      qddDesired = qNDdot + 2.0 * Lambda_ * eDot + Lambda_ * Lambda_ * e;
    }
    errorIntegral_ += e * cycleTime_s_;
    return qddDesired;
  }

  double errorIntegral() const { return errorIntegral_; }
  void setLambda(double Lambda_per_s) { Lambda_ = Lambda_per_s; }  // an event: from the next cycle on

 private:
  Kinematic kind_;
  double Lambda_;
  double cycleTime_s_;
  double errorIntegral_ = 0.0;  // E_i
};

}  // namespace fpi
