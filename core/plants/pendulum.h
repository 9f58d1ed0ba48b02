#pragma once
// A pendulum driven by a torque: q is the angle in rad, m the moment of inertia and
// G = m·g·l the gravity torque.

#include <cmath>

#include "core/plant_kind.h"

namespace fpi {

struct Pendulum {
  enum Slot { G, B };
  static constexpr PlantParameter kParameters[] = {
      {"G", G, 30.0, 20.0, Rule::Finite, "N·m", "G", "Gravity torque G",
       "G = m·g·l, the largest torque gravity exerts on the pendulum (at q = ±π/2)."},
      {"b", B, 0.5, 0.2, Rule::Finite, "N·m·s", "b", "Damping b", "Viscous friction b·q̇ in the pivot."},
      kMassParameter,
      kDelayParameter,
  };
  static constexpr PlantKindInfo kInfo{"pendulum", "pendulum", "g(q, q̇) = G·sin q + b·q̇", kParameters, "rad", "N·m"};

  template <class N = ScalarNumbers, class T = typename N::T>
  static T g(const T* v, T q, T qDot) { return v[G] * N::sin(q) + v[B] * qDot; }
};

}  // namespace fpi
