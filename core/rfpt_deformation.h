#pragma once
// The single-variable Robust Fixed Point Transformation (docs/method.md §9.2), the deformation
// that the multiple-components rotation generalises: it acts on the acceleration itself,
//     q̈ᴰᵉᶠ_i = (K + q̈ᴰᵉᶠ_{i−1})·(1 + B·σ(A·(q̈ᴼᵇˢ_i − q̈ᴰᵉˢ_i))) − K    for i ≥ L − 1.
// For small arguments a cycle adds about A·K·|B|·(q̈ᴰᵉˢ − q̈ᴼᵇˢ), so it needs K ≫ |q̈ᴰᵉᶠ|.

#include <cstdint>

#include "core/deformation.h"
#include "core/deformation_kind.h"
#include "core/numbers.h"
#include "core/scenario.h"

namespace fpi {

template <class N = ScalarNumbers>
class RfptDeformation {
  using T = typename N::T;
  using Index = typename N::Index;

 public:
  static constexpr bool kRotation = false;
  enum Slot { kK, kB, kA, kSigmoid };  // its values (ControllerParams::deformationValues())
  static constexpr const char* kSigmoids[] = {"tanh", "algebraic"};
  static constexpr DeformationParameter kParameters[] = {
      {"K", kK, 1e5, Rule::NonZero, "m/s²", "K", "RFPT K",
       "The shift of the fixed point transformation: it needs |K| far above |q̈ᴰᵉᶠ|; with noise a larger K (and a "
       "smaller A) keeps the iteration contracting."},
      {"B", kB, -1.0, Rule::SignedUnitNonZero, "", "B", "RFPT B",
       "The sign and size (−1 … 1, not 0) of the correction per cycle; it must have the sign that makes the "
       "iteration contract."},
      {"A", kA, 1e-5, Rule::Positive, "s²/m", "A", "RFPT A",
       "Scales the acceleration error inside the sigmoid: each cycle adds about A·K·|B| times (q̈ᴰᵉˢ − q̈ᴼᵇˢ) to "
       "q̈ᴰᵉᶠ."},
      {"sigmoid", kSigmoid, 0.0, Rule::Finite, "", "σ", "RFPT sigmoid", "tanh, or the algebraic σ(x) = x/(1 + |x|).",
       kSigmoids},
  };
  static constexpr DeformationInfo kInfo{
      "rfpt", "RFPT",
      "the single-variable Robust Fixed Point Transformation it generalises, which deforms the acceleration itself "
      "(docs/method.md §9.2)",
      kRotation, kParameters, "RFPT deformation", "The Robust Fixed Point Transformation (docs/method.md §9.2)"};

  RfptDeformation(int length, const ControllerParams& c, double /*cycleTime_s*/, bool /*keepDesired*/)
      : L_(length) {
    setParameters(c);
    algebraicEverywhere_ = algebraicAnywhere_ = algebraic(c);
  }

  void setParameters(const ControllerParams& c, int lane = 0) {
    const DeformationValues& v = c.deformationValues();
    N::set(K_, lane, v[kK]);
    N::set(B_, lane, v[kB]);
    N::set(A_, lane, v[kA]);
    N::set(algebraic_, lane, algebraic(c) ? 1.0 : 0.0);
    if constexpr (N::kLanes == 1) algebraicEverywhere_ = algebraicAnywhere_ = algebraic(c);
  }
  // A new run in `lane` (the lockstep sweep); `lanes` says which lanes hold runs.
  void enter(int lane, const ControllerParams& c, double /*cycleTime_s*/) { setParameters(c, lane); }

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
  static bool algebraic(const ControllerParams& c) { return c.deformationValues()[kSigmoid] == 1.0; }

  int L_;
  T K_ = N::splat(0.0), B_ = N::splat(0.0), A_ = N::splat(0.0);
  T algebraic_ = N::splat(0.0);  // 1 in the lanes of the algebraic sigmoid
  bool algebraicAnywhere_ = false, algebraicEverywhere_ = false;
  T previous_ = N::splat(0.0);  // q̈ᴰᵉᶠ_{i−1}
};

}  // namespace fpi
