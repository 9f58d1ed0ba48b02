#pragma once
// The paper's nominal (docs/method.md §2): qᴺ(t) = c + A·sin(ωt).

#include <cmath>
#include <span>
#include <vector>

#include "core/nominal_kind.h"
#include "core/scenario.h"

namespace fpi {

struct SineNominal {
  enum Slot { Amplitude, Omega, Offset };
  static constexpr NominalParameter kParameters[] = {
      {"amplitude", Amplitude, 1.0, Rule::Finite, "m", "A", "Amplitude A",
       "Amplitude of the nominal sine. Larger amplitudes ask for larger accelerations."},
      {"omega_rad_per_s", Omega, 2.0, Rule::Finite, "rad/s", "ω", "Frequency ω",
       "Angular frequency of the nominal sine. Faster motions ask for accelerations growing like ω² and make the "
       "buffer's lag more visible."},
      {"offset", Offset, 0.0, Rule::Finite, "m", "c", "Offset c", "Shifts the whole nominal trajectory."},
  };
  static constexpr NominalKindInfo kInfo{"sine", "c + A·sin(ωt)", kParameters};

  // The point from s = sin(ωt) and c = cos(ωt).
  static NominalPoint from(const NominalParams& n, double s, double c) {
    const double a = n.values[Amplitude], w = n.values[Omega];
    return {n.values[Offset] + a * s, a * w * c, -a * w * w * s};
  }
  static NominalPoint at(const NominalParams& n, double t) {
    const double phase = n.values[Omega] * t;
    return from(n, std::sin(phase), std::cos(phase));
  }
  static void sines(const NominalParams& n, std::vector<NominalSine>& out) {
    out.push_back({n.values[Amplitude], n.values[Omega], 0.0});
  }
  static void fill(const NominalParams& n, std::span<const NominalSteps> steps, double a_s, NominalBlock& block) {
    const NominalSteps& t = steps.front();
    const double x = t.omega * a_s;
    const double sinAnchor = std::sin(x), cosAnchor = std::cos(x);
    for (std::size_t j = 0; j < block.size(); ++j)
      block[j] = from(n, sinAnchor * t.cosStep[j] + cosAnchor * t.sinStep[j],
                      cosAnchor * t.cosStep[j] - sinAnchor * t.sinStep[j]);
  }
};

}  // namespace fpi
