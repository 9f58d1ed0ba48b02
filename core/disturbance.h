#pragma once
// The disturbance force d(t) of docs/method.md §9.3: the sum of step, pulse and sine terms that
// act on the exact plant and that the approximate model does not know.

#include <cmath>
#include <vector>

#include "core/scenario.h"

namespace fpi {

inline double disturbanceTerm(const Disturbance& d, double t) {
  switch (d.kind) {
    case DisturbanceKind::Step: return t >= d.t_s ? d.amplitude : 0.0;
    case DisturbanceKind::Pulse: return t >= d.t_s && t < d.t_s + d.width_s ? d.amplitude : 0.0;
    case DisturbanceKind::Sine:
      return t >= d.t_s ? d.amplitude * std::sin(d.omega_rad_per_s * (t - d.t_s) + d.phase_rad) : 0.0;
  }
  return 0.0;
}

// d(t), the terms added in the order of the list (disturbanceSum: the same, compiled once
// for the baseline instruction set, for the lockstep kernels' lanes).
inline double disturbanceAt(const std::vector<Disturbance>& terms, double t) {
  double d = 0.0;
  for (const Disturbance& term : terms) d += disturbanceTerm(term, t);
  return d;
}

double disturbanceSum(const std::vector<Disturbance>& terms, double t);

}  // namespace fpi
