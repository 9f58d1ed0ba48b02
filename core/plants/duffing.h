#pragma once
// A Duffing oscillator: a hardening (k₃ > 0) or softening (k₃ < 0) spring with damping.

#include "core/plant_kind.h"

namespace fpi {

struct Duffing {
  enum Slot { K, K3, B };
  static constexpr PlantParameter kParameters[] = {
      {"k", K, 100.0, 80.0, Rule::Finite, "N/m", "k", "Linear stiffness k", "The linear part k·q of the spring."},
      {"k3", K3, 50.0, 30.0, Rule::Finite, "N/m³", "k₃", "Cubic stiffness k₃",
       "The cubic part k₃·q³ of the spring: the spring hardens for k₃ > 0 and softens for k₃ < 0."},
      {"b", B, 2.0, 1.5, Rule::Finite, "N·s/m", "b", "Damping b", "Viscous damping b·q̇."},
      kMassParameter,
      kDelayParameter,
  };
  static constexpr PlantKindInfo kInfo{"duffing", "Duffing oscillator", "g(q, q̇) = k·q + k₃·q³ + b·q̇", kParameters};

  template <class N = ScalarNumbers, class T = typename N::T>
  static T g(const T* v, T q, T qDot) { return v[K] * q + v[K3] * q * q * q + v[B] * qDot; }
};

}  // namespace fpi
