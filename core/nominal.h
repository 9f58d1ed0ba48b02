#pragma once
// The nominal trajectory qᴺ(t) with its exact derivatives (docs/method.md §2, §9.4), of any
// kind of a list (core/nominal_kinds.h).

#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "core/nominal_kinds.h"
#include "core/scenario.h"

namespace fpi {

// The nominal at time t, from the library's sin and cos (any kind of List).
template <class List = NominalKinds>
NominalPoint nominalAt(const NominalParams& n, double t, List list = {}) {
  return withKind(n.kind, list, [&]<class K>() { return K::at(n, t); });
}

// The nominal at the cycle times t_i = i·δt, for the simulation loop. Values are made
// kNominalBlock cycles at a time. A kind that is a sum of sines evaluates the library's sin
// and cos once per block and term, at the block's first cycle a; the cycles in between use
// sin(x + y) = sin x·cos y + cos x·sin y with y = ω·(i − a)·δt from a table made once. Each
// value is within a few ulps of nominalAt's (no error accumulates from cycle to cycle); a
// cycle costs a lookup. Other kinds call at() for every cycle of the block.
class NominalSource {
 public:
  // The kind is chosen once here, from List.
  template <class List = NominalKinds>
  NominalSource(const NominalParams& n, double cycleTime_s, List list = {}) : n_(n), cycleTime_s_(cycleTime_s) {
    withKind(n.kind, list, [&]<class K>() {
      fill_ = &fillWith<K>;
      if constexpr (requires(std::vector<NominalSine>& out) { K::sines(n, out); }) {
        std::vector<NominalSine> sines;
        K::sines(n, sines);
        for (const NominalSine& s : sines) {
          NominalSteps t{s, {}, {}};
          for (int j = 0; j < kNominalBlock; ++j) {
            const double y = s.omega * (j * cycleTime_s);
            t.sinStep[static_cast<std::size_t>(j)] = std::sin(y);
            t.cosStep[static_cast<std::size_t>(j)] = std::cos(y);
          }
          steps_.push_back(t);
        }
      }
      return 0;
    });
  }

  // Cheapest when called for increasing i (one block fill per kNominalBlock cycles).
  NominalPoint at(std::int64_t i) {
    const std::int64_t a = i - (i & (kNominalBlock - 1));
    if (a != anchor_) {
      anchor_ = a;
      fill_(*this, a);
    }
    return block_[static_cast<std::size_t>(i - a)];
  }

 private:
  template <class K>
  static void fillWith(NominalSource& self, std::int64_t a) {
    if constexpr (requires(NominalBlock& b) { K::fill(self.n_, std::span<const NominalSteps>(self.steps_), 0.0, b); })
      K::fill(self.n_, std::span<const NominalSteps>(self.steps_), static_cast<double>(a) * self.cycleTime_s_,
              self.block_);
    else
      for (std::size_t j = 0; j < self.block_.size(); ++j)
        self.block_[j] = K::at(self.n_, static_cast<double>(a + static_cast<std::int64_t>(j)) * self.cycleTime_s_);
  }

  NominalParams n_;
  double cycleTime_s_;
  std::vector<NominalSteps> steps_;  // a sum of sines' terms with their step tables
  NominalBlock block_{};
  std::int64_t anchor_ = -1;
  void (*fill_)(NominalSource&, std::int64_t) = nullptr;
};

}  // namespace fpi
