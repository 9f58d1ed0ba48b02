#include "core/delayed_plant.h"

#include <cmath>

namespace fpi {

DelayedPlant::DelayedPlant(const PlantParams& p, double cycleTime_s)
    : p_(p),
      invM_(1.0 / p.m),
      h_(cycleTime_s / p.substeps),
      // n_τ + 1 slots, n_τ = round(τ/h)
      history_(static_cast<std::size_t>(std::llround(p.tau_s / (cycleTime_s / p.substeps))) + 1, State{p.q0, p.qdot0}),
      q_(p.q0),
      qDot_(p.qdot0) {}

void DelayedPlant::advanceCycle(double u) {
  const std::size_t slots = history_.size();
  for (int n = 0; n < p_.substeps; ++n) {
    // The delayed state of fine step j is the state of step max(j − n_τ, 0). Slot
    // (j+1) mod (n_τ+1) holds step j − n_τ, or, while j < n_τ, the initial state the
    // slots were filled with: the same thing, since the history before t = 0 is q0, q̇0.
    const std::size_t next = slot_ + 1 == slots ? 0 : slot_ + 1;
    const State& d = history_[next];
    const double qdd = acceleration(d.q, d.qDot, u);
    if (p_.integrator == Integrator::SemiImplicitEuler) {
      qDot_ += h_ * qdd;
      q_ += h_ * qDot_;
    } else {
      q_ += h_ * qDot_;
      qDot_ += h_ * qdd;
    }
    history_[next] = State{q_, qDot_};
    slot_ = next;
  }
}

}  // namespace fpi
