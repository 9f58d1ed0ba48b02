#pragma once
// The van der Pol oscillator with delay of docs/method.md §1 (the seed paper's plant).

#include "core/plant_kind.h"

namespace fpi {

struct VanDerPol {
  enum Slot { K, A, B1, B2 };
  static constexpr PlantParameter kParameters[] = {
      {"k", K, 150.0, 100.0, Rule::Finite, "N/m", "k", "Stiffness k",
       "Restoring force −k·q(t−τ). Larger k makes the free oscillation faster."},
      kMassParameter,
      kDelayParameter,
      {"a", A, 1.2, 1.0, Rule::Finite, "m", "a", "Separator a",
       "Where the van der Pol term changes sign: it pumps energy in for |q| < a and damps for |q| > a."},
      {"b1", B1, 1.5, 1.0, Rule::Finite, "N·s/m", "b₁", "Excitation b₁",
       "Strength of the van der Pol term b₁(a² − q²)q̇; larger b₁ means a stronger self-excited oscillation."},
      {"b2", B2, 2.5, 2.0, Rule::Finite, "N·s/m", "b₂", "Damping b₂", "Ordinary viscous damping −b₂·q̇."},
  };
  static constexpr PlantKindInfo kInfo{"van-der-pol", "van der Pol oscillator",
                                       "g(q, q̇) = k·q − b₁·(a² − q²)·q̇ + b₂·q̇", kParameters};

  template <class N = ScalarNumbers, class T = typename N::T>
  static T g(const T* v, T q, T qDot) {
    return v[K] * q - v[B1] * (v[A] * v[A] - q * q) * qDot + v[B2] * qDot;
  }
  // (P) of §1 and step 8 of §2, in the order of their operations: every run of §1–§8
  // computes what it computed before kinds existed, to the bit.
  template <class N = ScalarNumbers, class T = typename N::T>
  static T negativeG(const T* v, T q, T qDot) {
    return -v[K] * q + v[B1] * (v[A] * v[A] - q * q) * qDot - v[B2] * qDot;
  }
  template <class N = ScalarNumbers, class T = typename N::T>
  static T modelForce(const T* v, T m, T qdd, T q, T qDot) {
    return m * qdd + v[K] * q - v[B1] * (v[A] * v[A] - q * q) * qDot + v[B2] * qDot;
  }
};

}  // namespace fpi
