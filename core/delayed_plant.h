#pragma once
// The exact plant of docs/method.md §1 and §9.1, m·q̈(t) = −g(q(t−τ), q̇(t−τ)) + u(t) + d(t) with
// the restoring force g of a plant kind, integrated by Euler steps with u held over each
// control cycle. The kind is a template parameter: chosen once per run, never per step.
// N is the number type (core/numbers.h): one run, or one run per lane of the lockstep
// sweep, which share τ, the integrator and the substeps.

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/disturbance.h"
#include "core/numbers.h"
#include "core/plant_kinds.h"
#include "core/scenario.h"

namespace fpi {

template <class Kind, class N = ScalarNumbers>
class DelayedPlant {
  using T = typename N::T;

 public:
  // `disturbance` (may be null) must outlive the plant; an empty list means none.
  DelayedPlant(const PlantParams& p, double cycleTime_s, const std::vector<Disturbance>* disturbance = nullptr)
      : invM_(N::splat(1.0 / p.m)),
        cycleTime_s_(N::splat(cycleTime_s)),
        h_(N::splat(cycleTime_s / p.substeps)),
        integrator_(p.integrator),
        substeps_(p.substeps),
        // n_τ + 1 slots, n_τ = round(τ/h)
        history_(static_cast<std::size_t>(std::llround(p.tau_s / (cycleTime_s / p.substeps))) + 1,
                 State{N::splat(p.q0), N::splat(p.qdot0)}),
        q_(N::splat(p.q0)),
        qDot_(N::splat(p.qdot0)) {
    for (int j = 0; j < kMaxKindValues; ++j) values_[static_cast<std::size_t>(j)] = N::splat(p.values[static_cast<std::size_t>(j)]);
    disturbance_.fill(nullptr);
    setDisturbance(disturbance);
  }

  T q() const { return q_; }
  T qDot() const { return qDot_; }

  // The parameters an event may change: m and the kind's values (not τ, the integrator or
  // the substeps, which shape the run). Takes effect from the next cycle on.
  void setParameters(const PlantParams& p, int lane = 0) {
    for (int j = 0; j < kMaxKindValues; ++j) N::set(values_[static_cast<std::size_t>(j)], lane, p.values[static_cast<std::size_t>(j)]);
    N::set(invM_, lane, 1.0 / p.m);
  }

  // The disturbance list changed (a term added during the run).
  void setDisturbance(const std::vector<Disturbance>* disturbance, int lane = 0) {
    disturbance_[static_cast<std::size_t>(lane)] = disturbance && !disturbance->empty() ? disturbance : nullptr;
    N::set(disturbedLanes_, lane, disturbance_[static_cast<std::size_t>(lane)] ? 1.0 : 0.0);
    disturbed_ = false;
    for (const auto* d : disturbance_) disturbed_ = disturbed_ || d;
  }

  // A new run in `lane` (the lockstep sweep): its parameters, δt, initial state and history.
  void enter(int lane, const PlantParams& p, double cycleTime_s, const std::vector<Disturbance>* disturbance) {
    setParameters(p, lane);
    N::set(cycleTime_s_, lane, cycleTime_s);
    N::set(h_, lane, cycleTime_s / p.substeps);
    N::set(q_, lane, p.q0);
    N::set(qDot_, lane, p.qdot0);
    for (State& s : history_) {  // the history before t = 0: q0, q̇0
      N::set(s.q, lane, p.q0);
      N::set(s.qDot, lane, p.qdot0);
    }
    setDisturbance(disturbance, lane);
  }

  // q̈ for a delayed state and a force, without disturbance; (P) of §1 for van der Pol.
  T acceleration(T qDelayed, T qDotDelayed, T u) const {
    return (negativeG<Kind, N>(values_.data(), qDelayed, qDotDelayed) + u) * invM_;
  }

  // Integrates over control cycle `cycle` with u held constant (`substeps` fine steps).
  void advanceCycle(T u, typename N::Index cycle = 0) {
    const std::size_t slots = history_.size();
    for (int n = 0; n < substeps_; ++n) {
      // The delayed state of fine step j is the state of step max(j − n_τ, 0). Slot
      // (j+1) mod (n_τ+1) holds step j − n_τ, or, while j < n_τ, the initial state the
      // slots were filled with: the same thing, since the history before t = 0 is q0, q̇0.
      const std::size_t next = slot_ + 1 == slots ? 0 : slot_ + 1;
      const State& d = history_[next];
      T qdd;
      if (disturbed_) {
        // d at t = i·δt + j·h, added last in the numerator (docs/method.md §9.1, §9.3).
        const T t = N::real(cycle) * cycleTime_s_ + static_cast<double>(n) * h_;
        if constexpr (N::kLanes == 1) {
          qdd = (negativeG<Kind, N>(values_.data(), d.q, d.qDot) + u + disturbanceAt(*disturbance_[0], t)) * invM_;
        } else {
          T dt = N::splat(0.0);
          for (int k = 0; k < N::kLanes; ++k)
            if (const auto* terms = disturbance_[static_cast<std::size_t>(k)]) N::set(dt, k, disturbanceSum(*terms, N::get(t, k)));
          const T g = negativeG<Kind, N>(values_.data(), d.q, d.qDot);
          qdd = N::select(disturbedLanes_ != 0.0, (g + u + dt) * invM_, (g + u) * invM_);
        }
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
    T q, qDot;
  };
  std::array<T, kMaxKindValues> values_;  // the kind's parameters by slot
  T invM_;                 // 1/m
  T cycleTime_s_;
  T h_;                    // fine step δt/substeps
  Integrator integrator_;
  int substeps_;
  std::vector<State> history_;  // states j−n_τ … j, slot j mod (n_τ+1)
  std::size_t slot_ = 0;        // j mod (n_τ+1)
  std::array<const std::vector<Disturbance>*, N::kLanes> disturbance_;  // per lane, null for none
  T disturbedLanes_ = N::splat(0.0);  // 1 in the lanes with a disturbance
  bool disturbed_ = false;            // any lane has one
  T q_, qDot_;
};

}  // namespace fpi
