#pragma once
// The single-variable Robust Fixed Point Transformation (docs/method.md §9.2), the deformation
// that the multiple-components rotation generalises: it acts on the acceleration itself,
//     q̈ᴰᵉᶠ_i = (K + q̈ᴰᵉᶠ_{i−1})·(1 + B·σ(A·(q̈ᴼᵇˢ_i − q̈ᴰᵉˢ_i))) − K    for i ≥ L − 1.
// For small arguments a cycle adds about A·K·|B|·(q̈ᴰᵉˢ − q̈ᴼᵇˢ), so it needs K ≫ |q̈ᴰᵉᶠ|.

#include <cstdint>

#include "core/deformation.h"
#include "core/numbers.h"
#include "core/scenario.h"

namespace fpi {

template <class N = ScalarNumbers>
class RfptDeformation {
  using T = typename N::T;
  using Index = typename N::Index;

 public:
  static constexpr bool kRotation = false;
  static constexpr DeformationKind kKind = DeformationKind::Rfpt;
  static constexpr const char* kName = "rfpt";
  static constexpr const char* kLabel = "RFPT";
  static constexpr const char* kDescription =
      "the single-variable Robust Fixed Point Transformation it generalises, which deforms the acceleration itself "
      "(docs/method.md §9.2)";

  RfptDeformation(int length, const ControllerParams& c, double /*cycleTime_s*/, bool /*keepDesired*/)
      : L_(length) {
    setParameters(c);
    algebraicEverywhere_ = algebraicAnywhere_ = c.rfpt.sigmoid == Sigmoid::Algebraic;
  }

  void setParameters(const ControllerParams& c, int lane = 0) {
    N::set(K_, lane, c.rfpt.K);
    N::set(B_, lane, c.rfpt.B);
    N::set(A_, lane, c.rfpt.A);
    N::set(algebraic_, lane, c.rfpt.sigmoid == Sigmoid::Algebraic ? 1.0 : 0.0);
    if constexpr (N::kLanes == 1) algebraicEverywhere_ = algebraicAnywhere_ = c.rfpt.sigmoid == Sigmoid::Algebraic;
  }
  // A new run in `lane` (the lockstep sweep); `lanes` says which lanes hold runs.
  void enter(int lane, const ControllerParams& c, double /*cycleTime_s*/) { setParameters(c, lane); }
  // Whether any lane / every lane runs the algebraic sigmoid (the lockstep sweep says it
  // when its lanes change).
  void setSigmoids(bool anyAlgebraic, bool allAlgebraic) {
    algebraicAnywhere_ = anyAlgebraic;
    algebraicEverywhere_ = allAlgebraic;
  }

  T* shiftedTarget(bool /*adaptive*/) { return nullptr; }

  DeformedOf<N> adapt(Index i, const T* /*fitted*/, T qddDesired, T qddObserved) {
    T deformed = qddDesired;  // until the buffer holds L real samples
    const typename N::Mask early = N::less(i, L_ - 1);
    if (!N::all(early)) {
      const T x = A_ * (qddObserved - qddDesired);
      T sigma;
      if (algebraicEverywhere_) {
        sigma = x / (1.0 + N::abs(x));
      } else {
        sigma = N::tanh(x);
        if (algebraicAnywhere_) sigma = N::select(algebraic_ != 0.0, x / (1.0 + N::abs(x)), sigma);
      }
      deformed = N::select(early, deformed, (K_ + previous_) * (1.0 + B_ * sigma) - K_);
    }
    previous_ = deformed;
    return {deformed, N::splat(0.0), N::noLanes()};
  }

  // A non-adaptive cycle leaves q̈ᴰᵉᶠ_i = q̈ᴰᵉˢ_i to continue from.
  void follow(Index /*i*/, const T* /*fitted*/, T qddDesired) { previous_ = qddDesired; }

 private:
  int L_;
  T K_ = N::splat(0.0), B_ = N::splat(0.0), A_ = N::splat(0.0);
  T algebraic_ = N::splat(0.0);  // 1 in the lanes of the algebraic sigmoid
  bool algebraicAnywhere_ = false, algebraicEverywhere_ = false;
  T previous_ = N::splat(0.0);  // q̈ᴰᵉᶠ_{i−1}
};

}  // namespace fpi
