#pragma once
// The linear mass–spring–damper.

#include "core/plant_kind.h"

namespace fpi {

struct MassSpringDamper {
  enum Slot { K, B };
  static constexpr PlantParameter kParameters[] = {
      {"k", K, 150.0, 100.0, Rule::Finite, "N/m", "k", "Stiffness k", "The spring's restoring force k·q."},
      {"b", B, 2.5, 2.0, Rule::Finite, "N·s/m", "b", "Damping b", "Viscous damping b·q̇."},
      kMassParameter,
      kDelayParameter,
  };
  static constexpr PlantKindInfo kInfo{"mass-spring-damper", "mass–spring–damper", "g(q, q̇) = k·q + b·q̇",
                                       kParameters};

  template <class N = ScalarNumbers, class T = typename N::T>
  static T g(const T* v, T q, T qDot) { return v[K] * q + v[B] * qDot; }
};

}  // namespace fpi
