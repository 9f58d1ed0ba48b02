#pragma once
// The exact plant of docs/method.md §1 and §9.1, m·q̈(t) = −g(q(t−τ), q̇(t−τ)) + u(t) + d(t) with
// the restoring force g of a plant kind, integrated by Euler steps with u held over each
// control cycle. The kind is a template parameter: chosen once per run, never per step.

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/disturbance.h"
#include "core/plant_kinds.h"
#include "core/scenario.h"

namespace fpi {

template <class Kind>
class DelayedPlant {
 public:
  // `disturbance` (may be null) must outlive the plant; an empty list means none.
  DelayedPlant(const PlantParams& p, double cycleTime_s, const std::vector<Disturbance>* disturbance = nullptr)
      : values_(p.values),
        invM_(1.0 / p.m),
        cycleTime_s_(cycleTime_s),
        h_(cycleTime_s / p.substeps),
        integrator_(p.integrator),
        substeps_(p.substeps),
        // n_τ + 1 slots, n_τ = round(τ/h)
        history_(static_cast<std::size_t>(std::llround(p.tau_s / (cycleTime_s / p.substeps))) + 1, State{p.q0, p.qdot0}),
        disturbance_(disturbance && !disturbance->empty() ? disturbance : nullptr),
        q_(p.q0),
        qDot_(p.qdot0) {}

  double q() const { return q_; }
  double qDot() const { return qDot_; }

  // The parameters an event may change: m and the kind's values (not τ, the integrator or
  // the substeps, which shape the run). Takes effect from the next cycle on.
  void setParameters(const PlantParams& p) {
    values_ = p.values;
    invM_ = 1.0 / p.m;
  }

  // The disturbance list changed (a term added during the run).
  void setDisturbance(const std::vector<Disturbance>* disturbance) {
    disturbance_ = disturbance && !disturbance->empty() ? disturbance : nullptr;
  }

  // q̈ for a delayed state and a force, without disturbance; (P) of §1 for van der Pol.
  double acceleration(double qDelayed, double qDotDelayed, double u) const {
    return (negativeG<Kind>(values_.data(), qDelayed, qDotDelayed) + u) * invM_;
  }

  // Integrates over control cycle `cycle` with u held constant (`substeps` fine steps).
  void advanceCycle(double u, std::int64_t cycle = 0) {
    const std::size_t slots = history_.size();
    const double cycleStart_s = static_cast<double>(cycle) * cycleTime_s_;  // i·δt
    for (int n = 0; n < substeps_; ++n) {
      // The delayed state of fine step j is the state of step max(j − n_τ, 0). Slot
      // (j+1) mod (n_τ+1) holds step j − n_τ, or, while j < n_τ, the initial state the
      // slots were filled with: the same thing, since the history before t = 0 is q0, q̇0.
      const std::size_t next = slot_ + 1 == slots ? 0 : slot_ + 1;
      const State& d = history_[next];
      double qdd;
      if (disturbance_) {
        // d at t = i·δt + j·h, added last in the numerator (docs/method.md §9.1, §9.3).
        const double t = cycleStart_s + static_cast<double>(n) * h_;
        qdd = (negativeG<Kind>(values_.data(), d.q, d.qDot) + u + disturbanceAt(*disturbance_, t)) * invM_;
      } else {
        qdd = acceleration(d.q, d.qDot, u);
      }
      if (integrator_ == Integrator::SemiImplicitEuler) {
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

 private:
  struct State {
    double q, qDot;
  };
  std::array<double, kMaxKindValues> values_;  // the kind's parameters by slot
  double invM_;                 // 1/m
  double cycleTime_s_;
  double h_;                    // fine step δt/substeps
  Integrator integrator_;
  int substeps_;
  std::vector<State> history_;  // states j−n_τ … j, slot j mod (n_τ+1)
  std::size_t slot_ = 0;        // j mod (n_τ+1)
  const std::vector<Disturbance>* disturbance_;
  double q_, qDot_;
};

}  // namespace fpi
