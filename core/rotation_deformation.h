#pragma once
// The multiple-components deformation of the seed paper (docs/method.md §2 steps 6–7, §3): the
// deformed buffer X is rotated, cycle by cycle, by λa times the angle between the observed
// buffer O = F and the desired buffer D in the space augmented by the buffer dimension.

#include <cstdint>
#include <vector>

#include "core/abstract_rotation.h"
#include "core/deformation.h"
#include "core/deformation_kind.h"
#include "core/numbers.h"
#include "core/scenario.h"

namespace fpi {

template <class N = ScalarNumbers>
class RotationDeformation {
  using T = typename N::T;
  using Index = typename N::Index;

 public:
  static constexpr bool kRotation = true;
  // Its parameters R and λa are the controller's own (controller.R, controller.lambda_a).
  static constexpr DeformationInfo kInfo{
      "abstract-rotation", "abstract rotation",
      "the multiple-components iteration of the seed paper, which rotates a buffer of positions", kRotation};

  // `keepDesired`: non-adaptive cycles keep X = D because an event may switch the
  // adaptation on (otherwise they need no buffers at all).
  RotationDeformation(int length, const ControllerParams& c, double cycleTime_s, bool keepDesired)
      : L_(length),
        dt2_(N::splat(cycleTime_s * cycleTime_s)),
        invDt2_(N::splat(1.0 / (cycleTime_s * cycleTime_s))),
        keepDesired_(keepDesired),
        w_(static_cast<std::size_t>(length) + 1),
        desired_(static_cast<std::size_t>(length)),
        deformed_(static_cast<std::size_t>(length)) {
    setParameters(c);
  }

  void setParameters(const ControllerParams& c, int lane = 0) {
    N::set(R_, lane, c.R);
    N::set(lambdaA_, lane, c.lambda_a);
  }
  // A new run in `lane` (the lockstep sweep).
  void enter(int lane, const ControllerParams& c, double cycleTime_s) {
    N::set(dt2_, lane, cycleTime_s * cycleTime_s);
    N::set(invDt2_, lane, 1.0 / (cycleTime_s * cycleTime_s));
    setParameters(c, lane);
  }

  T* shiftedTarget(bool adaptive) { return adaptive || keepDesired_ ? desired_.data() : nullptr; }

  DeformedOf<N> adapt(Index i, const T* fitted, T qddDesired, T /*qddObserved*/) {
    const int L = L_;
    T* const D = desired_.data();
    T* const X = deformed_.data();
    // D_i = [F_i[2 … L], qᴺᵉˣᵗᴰᵉˢ_{i+1}] (seed eq. 4); the filter wrote the shifted F_i already.
    D[L - 1] = qddDesired * dt2_ + 2.0 * fitted[L - 1] - fitted[L - 2];
    const typename N::Mask early = N::less(i, L - 1);  // the buffer does not hold L real samples yet
    T phi = N::splat(0.0);
    typename N::Mask failed = N::noLanes();
    if (N::all(early)) {
      for (int k = 0; k < L; ++k) X[k] = D[k];
    } else {
      const RotationOf<N> r = rotate<N>(fitted, D, X, w_.data(), L, R_, lambdaA_, early);
      if (N::all(r.failed)) return {N::splat(0.0), N::splat(0.0), r.failed};
      phi = r.phi;
      failed = r.failed;
    }
    // q̈ᴰᵉᶠ from the last three entries of X (seed eq. 5).
    return {(X[L - 1] - 2.0 * X[L - 2] + X[L - 3]) * invDt2_, phi, failed};
  }

  void follow(Index /*i*/, const T* fitted, T qddDesired) {
    if (!keepDesired_) return;
    const int L = L_;
    desired_[L - 1] = qddDesired * dt2_ + 2.0 * fitted[L - 1] - fitted[L - 2];
    for (int k = 0; k < L; ++k) deformed_[k] = desired_[k];
  }

  bool keepsDesired() const { return keepDesired_; }
  const std::vector<T>& desiredBuffer() const { return desired_; }
  const std::vector<T>& deformedBuffer() const { return deformed_; }

 private:
  int L_;
  T dt2_, invDt2_;  // δt², 1/δt²
  bool keepDesired_;
  T R_ = N::splat(0.0), lambdaA_ = N::splat(0.0);
  std::vector<T> w_;         // the rotation's w = â − c·e1 (L + 1)
  std::vector<T> desired_;   // D_i
  std::vector<T> deformed_;  // X_i
};

}  // namespace fpi
