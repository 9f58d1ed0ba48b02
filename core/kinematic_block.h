#pragma once
// The kinematic block (seed eq. 1 for a 2nd order system): the desired acceleration that
// would drive the tracking error to zero, from the filtered state.

#include "core/numbers.h"
#include "core/scenario.h"

namespace fpi {

template <class N = ScalarNumbers>
class KinematicBlock {
  using T = typename N::T;

 public:
  KinematicBlock(Kinematic kind, double Lambda_per_s, double cycleTime_s)
      : kind_(kind), Lambda_(N::splat(Lambda_per_s)), cycleTime_s_(N::splat(cycleTime_s)) {}

  // q̈ᴰᵉˢ_i from the nominal (qᴺ, q̇ᴺ, q̈ᴺ) and the filtered state (q̄, q̄̇); then
  // accumulates E with e_i·δt, so that cycle i uses E_i = Σ_{j<i} e_j·δt.
  T desiredAcceleration(T qN, T qNDot, T qNDdot, T qFilt, T qFiltDot) {
    const T e = qN - qFilt;
    const T eDot = qNDot - qFiltDot;
    T qddDesired;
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

  T errorIntegral() const { return errorIntegral_; }
  void setLambda(double Lambda_per_s, int lane = 0) { N::set(Lambda_, lane, Lambda_per_s); }  // an event: from the next cycle on
  // A new run in `lane` (the lockstep sweep): its δt, and E = 0.
  void enter(int lane, double cycleTime_s) {
    N::set(cycleTime_s_, lane, cycleTime_s);
    N::set(errorIntegral_, lane, 0.0);
  }

 private:
  Kinematic kind_;
  T Lambda_;
  T cycleTime_s_;
  T errorIntegral_ = N::splat(0.0);  // E_i
};

}  // namespace fpi
