#pragma once
// A rest-to-rest move (docs/method.md §9.4): with x = clamp((t − T₀)/T_r, 0, 1),
// qᴺ = q₀ + (q₁ − q₀)·(10x³ − 15x⁴ + 6x⁵), whose velocity and acceleration vanish at both ends.

#include <algorithm>

#include "core/nominal_kind.h"
#include "core/scenario.h"

namespace fpi {

struct SmoothStepNominal {
  enum Slot { From, To, Start, Rise };
  static constexpr NominalParameter kParameters[] = {
      {"from", From, 0.0, Rule::Finite, "m", "q₀", "From", "Where the smooth step starts (qᴺ before t_s)."},
      {"to", To, 1.0, Rule::Finite, "m", "q₁", "To", "Where the smooth step ends (qᴺ after t_s + rise_s)."},
      {"t_s", Start, 1.0, Rule::Finite, "s", "T₀", "Start", "When the smooth step starts."},
      {"rise_s", Rise, 1.0, Rule::Positive, "s", "T_r", "Rise time",
       "How long the smooth step takes; shorter rises ask for larger accelerations."},
  };
  static constexpr NominalKindInfo kInfo{
      "smooth-step", "a quintic rise from one position to another with zero velocity and acceleration at both ends",
      kParameters};

  static NominalPoint at(const NominalParams& n, double t) {
    const double rise = n.values[Rise];
    const double x = std::clamp((t - n.values[Start]) / rise, 0.0, 1.0);
    const double delta = n.values[To] - n.values[From];
    const double x2 = x * x, x3 = x2 * x;
    return {n.values[From] + delta * (10.0 * x3 - 15.0 * x3 * x + 6.0 * x3 * x2),
            delta * 30.0 * x2 * (1.0 - x) * (1.0 - x) / rise,
            delta * 60.0 * x * (1.0 - x) * (1.0 - 2.0 * x) / (rise * rise)};
  }
};

}  // namespace fpi
