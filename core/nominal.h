#pragma once
// The nominal trajectory qᴺ(t) with its exact derivatives (SPEC.md §2).

#include <cmath>

#include "core/scenario.h"

namespace fpi {

struct NominalPoint {
  double q, qDot, qDdot;
};

inline NominalPoint nominalAt(const NominalParams& n, double t) {
  const double phase = n.omega_rad_per_s * t;
  const double s = std::sin(phase), c = std::cos(phase);
  const double w = n.omega_rad_per_s;
  return {n.offset + n.amplitude * s, n.amplitude * w * c, -n.amplitude * w * w * s};
}

}  // namespace fpi
