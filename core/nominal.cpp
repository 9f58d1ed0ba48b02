#include "core/nominal.h"

#include <algorithm>

namespace fpi {
namespace {

// The smooth step of §9.4: x = clamp((t − T0)/Tr, 0, 1), qᴺ = q0 + Δ·(10x³ − 15x⁴ + 6x⁵).
NominalPoint smoothStepAt(const NominalParams& n, double t) {
  const double x = std::clamp((t - n.t_s) / n.rise_s, 0.0, 1.0);
  const double delta = n.to - n.from;
  const double x2 = x * x, x3 = x2 * x;
  return {n.from + delta * (10.0 * x3 - 15.0 * x3 * x + 6.0 * x3 * x2),
          delta * 30.0 * x2 * (1.0 - x) * (1.0 - x) / n.rise_s,
          delta * 60.0 * x * (1.0 - x) * (1.0 - 2.0 * x) / (n.rise_s * n.rise_s)};
}

}  // namespace

NominalPoint nominalAt(const NominalParams& n, double t) {
  switch (n.kind) {
    case NominalKind::Sine: {
      const double phase = n.omega_rad_per_s * t;
      return nominalFrom(n, std::sin(phase), std::cos(phase));
    }
    case NominalKind::Multisine: {
      NominalPoint p{n.offset, 0.0, 0.0};
      for (const MultisineTerm& term : n.terms) {
        const double w = term.omega_rad_per_s, x = w * t + term.phase_rad;
        const double s = std::sin(x), c = std::cos(x);
        p.q += term.amplitude * s;
        p.qDot += term.amplitude * w * c;
        p.qDdot -= term.amplitude * w * w * s;
      }
      return p;
    }
    case NominalKind::SmoothStep: return smoothStepAt(n, t);
  }
  return {0.0, 0.0, 0.0};
}

NominalSource::NominalSource(const NominalParams& n, double cycleTime_s) : n_(n), cycleTime_s_(cycleTime_s) {
  auto addTerm = [&](double amplitude, double omega, double phase) {
    Term t{amplitude, omega, phase, {}, {}};
    for (int j = 0; j < kBlock; ++j) {
      const double y = omega * (j * cycleTime_s);
      t.sinStep[static_cast<std::size_t>(j)] = std::sin(y);
      t.cosStep[static_cast<std::size_t>(j)] = std::cos(y);
    }
    terms_.push_back(t);
  };
  if (n.kind == NominalKind::Sine) addTerm(n.amplitude, n.omega_rad_per_s, 0.0);
  else if (n.kind == NominalKind::Multisine)
    for (const MultisineTerm& t : n.terms) addTerm(t.amplitude, t.omega_rad_per_s, t.phase_rad);
}

void NominalSource::fill(std::int64_t a) {
  anchor_ = a;
  switch (n_.kind) {
    case NominalKind::Sine: {
      const Term& t = terms_.front();
      const double x = t.omega * (static_cast<double>(a) * cycleTime_s_);
      const double sinAnchor = std::sin(x), cosAnchor = std::cos(x);
      for (std::size_t j = 0; j < kBlock; ++j)
        block_[j] = nominalFrom(n_, sinAnchor * t.cosStep[j] + cosAnchor * t.sinStep[j],
                                cosAnchor * t.cosStep[j] - sinAnchor * t.sinStep[j]);
      return;
    }
    case NominalKind::Multisine: {
      block_.fill(NominalPoint{n_.offset, 0.0, 0.0});
      for (const Term& t : terms_) {
        const double x = t.omega * (static_cast<double>(a) * cycleTime_s_) + t.phase;
        const double sinAnchor = std::sin(x), cosAnchor = std::cos(x);
        const double w = t.omega;
        for (std::size_t j = 0; j < kBlock; ++j) {
          const double s = sinAnchor * t.cosStep[j] + cosAnchor * t.sinStep[j];
          const double c = cosAnchor * t.cosStep[j] - sinAnchor * t.sinStep[j];
          block_[j].q += t.amplitude * s;
          block_[j].qDot += t.amplitude * w * c;
          block_[j].qDdot -= t.amplitude * w * w * s;
        }
      }
      return;
    }
    case NominalKind::SmoothStep:
      for (std::size_t j = 0; j < kBlock; ++j)
        block_[j] = smoothStepAt(n_, static_cast<double>(a + static_cast<std::int64_t>(j)) * cycleTime_s_);
      return;
  }
}

}  // namespace fpi
