#pragma once
// The nominal trajectory qᴺ(t) with its exact derivatives (SPEC.md §2).

#include <array>
#include <cmath>
#include <cstdint>

#include "core/scenario.h"

namespace fpi {

struct NominalPoint {
  double q, qDot, qDdot;
};

// The nominal and its derivatives from s = sin(ωt) and c = cos(ωt).
inline NominalPoint nominalFrom(const NominalParams& n, double s, double c) {
  const double w = n.omega_rad_per_s;
  return {n.offset + n.amplitude * s, n.amplitude * w * c, -n.amplitude * w * w * s};
}

inline NominalPoint nominalAt(const NominalParams& n, double t) {
  const double phase = n.omega_rad_per_s * t;
  return nominalFrom(n, std::sin(phase), std::cos(phase));
}

// The nominal at the cycle times t_i = i·δt, for the simulation loop. The library's sin
// and cos are evaluated once per block of 64 cycles, at the block's first cycle a; the
// cycles in between use sin(x + y) = sin x·cos y + cos x·sin y with y = ω·(i − a)·δt from
// a table made once. Each value is within a few ulps of nominalAt's (no error accumulates
// from cycle to cycle) and costs six multiplications and additions instead of a sincos.
class NominalSource {
 public:
  NominalSource(const NominalParams& n, double cycleTime_s) : n_(n), cycleTime_s_(cycleTime_s) {
    for (int j = 0; j < kBlock; ++j) {
      const double y = n.omega_rad_per_s * (j * cycleTime_s);
      sinStep_[static_cast<std::size_t>(j)] = std::sin(y);
      cosStep_[static_cast<std::size_t>(j)] = std::cos(y);
    }
  }

  // Cheapest when called for increasing i (one library call per block).
  NominalPoint at(std::int64_t i) {
    const std::int64_t a = i - (i & (kBlock - 1));
    if (a != anchor_) {
      anchor_ = a;
      const double x = n_.omega_rad_per_s * (static_cast<double>(a) * cycleTime_s_);
      sinAnchor_ = std::sin(x);
      cosAnchor_ = std::cos(x);
    }
    const auto j = static_cast<std::size_t>(i - a);
    return nominalFrom(n_, sinAnchor_ * cosStep_[j] + cosAnchor_ * sinStep_[j],
                       cosAnchor_ * cosStep_[j] - sinAnchor_ * sinStep_[j]);
  }

 private:
  static constexpr std::int64_t kBlock = 64;
  NominalParams n_;
  double cycleTime_s_;
  std::array<double, kBlock> sinStep_{}, cosStep_{};
  std::int64_t anchor_ = -1;
  double sinAnchor_ = 0.0, cosAnchor_ = 1.0;
};

}  // namespace fpi
