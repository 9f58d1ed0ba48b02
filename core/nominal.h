#pragma once
// The nominal trajectory qᴺ(t) with its exact derivatives (docs/method.md §2, §9.4): a sine, a
// sum of up to 8 sines, or a quintic smooth step.

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/scenario.h"

namespace fpi {

struct NominalPoint {
  double q, qDot, qDdot;
};

// The sine and its derivatives from s = sin(ωt) and c = cos(ωt).
inline NominalPoint nominalFrom(const NominalParams& n, double s, double c) {
  const double w = n.omega_rad_per_s;
  return {n.offset + n.amplitude * s, n.amplitude * w * c, -n.amplitude * w * w * s};
}

// The nominal at time t, from the library's sin and cos (any kind).
NominalPoint nominalAt(const NominalParams& n, double t);

// The nominal at the cycle times t_i = i·δt, for the simulation loop. Values are made 64
// cycles at a time: the library's sin and cos are evaluated once per block and term, at
// the block's first cycle a, and the cycles in between use sin(x + y) = sin x·cos y +
// cos x·sin y with y = ω·(i − a)·δt from a table made once. Each value is within a few
// ulps of nominalAt's (no error accumulates from cycle to cycle); a cycle costs a lookup.
class NominalSource {
 public:
  NominalSource(const NominalParams& n, double cycleTime_s);

  // Cheapest when called for increasing i (one block fill per 64 cycles).
  NominalPoint at(std::int64_t i) {
    const std::int64_t a = i - (i & (kBlock - 1));
    if (a != anchor_) fill(a);
    return block_[static_cast<std::size_t>(i - a)];
  }

 private:
  static constexpr std::int64_t kBlock = 64;
  struct Term {  // one sine: amplitude, ω, phase, and its step table
    double amplitude, omega, phase;
    std::array<double, kBlock> sinStep, cosStep;
  };
  void fill(std::int64_t a);

  NominalParams n_;
  double cycleTime_s_;
  std::vector<Term> terms_;  // the sine's one term, or the multisine's
  std::array<NominalPoint, kBlock> block_{};
  std::int64_t anchor_ = -1;
};

}  // namespace fpi
