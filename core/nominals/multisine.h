#pragma once
// A sum of sines (docs/method.md §9.4): qᴺ(t) = c + Σ Aₖ·sin(ωₖt + φₖ) over the list
// nominal.terms (1 to kMaxMultisineTerms terms).

#include <cmath>
#include <span>
#include <vector>

#include "core/nominal_kind.h"
#include "core/scenario.h"

namespace fpi {

struct MultisineNominal {
  enum Slot { Offset };
  static constexpr NominalParameter kParameters[] = {
      {"offset", Offset, 0.0, Rule::Finite, "m", "c", "Offset c", "Shifts the whole nominal trajectory."},
  };
  static constexpr NominalKindInfo kInfo{
      "multisine", "c + Σ A·sin(ωt + φ) over 1 to 8 terms", kParameters,
      "The multisine's terms, each {\"amplitude\": A, \"omega_rad_per_s\": ω, \"phase_rad\": φ} (A and ω required, φ "
      "defaults to 0): 1 to 8 of them."};

  static NominalPoint at(const NominalParams& n, double t) {
    NominalPoint p{n.values[Offset], 0.0, 0.0};
    for (const MultisineTerm& term : n.terms) {
      const double w = term.omega_rad_per_s, x = w * t + term.phase_rad;
      const double s = std::sin(x), c = std::cos(x);
      p.q += term.amplitude * s;
      p.qDot += term.amplitude * w * c;
      p.qDdot -= term.amplitude * w * w * s;
    }
    return p;
  }
  static void sines(const NominalParams& n, std::vector<NominalSine>& out) {
    for (const MultisineTerm& t : n.terms) out.push_back({t.amplitude, t.omega_rad_per_s, t.phase_rad});
  }
  static void fill(const NominalParams& n, std::span<const NominalSteps> steps, double a_s, NominalBlock& block) {
    block.fill(NominalPoint{n.values[Offset], 0.0, 0.0});
    for (const NominalSteps& t : steps) {
      const double x = t.omega * a_s + t.phase;
      const double sinAnchor = std::sin(x), cosAnchor = std::cos(x);
      const double w = t.omega;
      for (std::size_t j = 0; j < block.size(); ++j) {
        const double s = sinAnchor * t.cosStep[j] + cosAnchor * t.sinStep[j];
        const double c = cosAnchor * t.cosStep[j] - sinAnchor * t.sinStep[j];
        block[j].q += t.amplitude * s;
        block[j].qDot += t.amplitude * w * c;
        block[j].qDdot -= t.amplitude * w * w * s;
      }
    }
  }
};

}  // namespace fpi
