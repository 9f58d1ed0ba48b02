#include "core/delayed_plant.h"

#include <cmath>

namespace fpi {

DelayedPlant::DelayedPlant(const PlantParams& p, double cycleTime_s)
    : p_(p),
      h_(cycleTime_s / p.substeps),
      delaySteps_(static_cast<std::int64_t>(std::llround(p.tau_s / (cycleTime_s / p.substeps)))),
      history_(static_cast<std::size_t>(delaySteps_ + 1), State{p.q0, p.qdot0}),
      q_(p.q0),
      qDot_(p.qdot0) {}

void DelayedPlant::advanceCycle(double u) {
  const auto slots = static_cast<std::int64_t>(history_.size());
  for (int n = 0; n < p_.substeps; ++n) {
    // The delayed state of fine step j is the state of step max(j − n_τ, 0); before t = 0
    // the history equals the initial state, which the slots were filled with.
    const std::int64_t delayed = fineStep_ > delaySteps_ ? fineStep_ - delaySteps_ : 0;
    const State& d = history_[static_cast<std::size_t>(delayed % slots)];
    const double qdd = acceleration(d.q, d.qDot, u);
    if (p_.integrator == Integrator::SemiImplicitEuler) {
      qDot_ += h_ * qdd;
      q_ += h_ * qDot_;
    } else {
      q_ += h_ * qDot_;
      qDot_ += h_ * qdd;
    }
    ++fineStep_;
    history_[static_cast<std::size_t>(fineStep_ % slots)] = State{q_, qDot_};
  }
}

}  // namespace fpi
