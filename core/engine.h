#pragma once
// The simulation's engine (docs/method.md §2, §5, §9): what Simulation runs. Engine holds what
// every run shares (the parameters, the events, the noise, the nominal, the outcome);
// EngineFor the plant, the controller and the cycle, for the kinds and the deformation
// chosen once per run (simulation.cpp makes it from the lists PlantKinds and
// DeformationKinds; a test may make one for a deformation of its own).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "core/controller.h"
#include "core/delayed_plant.h"
#include "core/keys.h"
#include "core/nominal.h"
#include "core/numbers.h"
#include "core/plant_kinds.h"
#include "core/simulation.h"
#include "core/splitmix64.h"

namespace fpi::detail {

// What every engine shares: the run's parameters, the events, the noise, the nominal and
// the outcome. The kinds live in EngineFor below.
class Engine {
 public:
  Engine(const Scenario& s, NominalSource nominal)
      : scenario_(s),
        live_(s),
        totalCycles_(s.cycleCount()),
        cycleTime_s_(s.cycleTime_s),
        invDt_(1.0 / s.cycleTime_s),
        noiseAmplitude_(s.noiseAmplitude),
        nominal_(std::move(nominal)),
        noise_(s.seed) {
    for (const Event& e : s.events) schedule(e);
  }
  virtual ~Engine() = default;

  virtual bool step(Sample& row) = 0;
  virtual std::size_t run(Sample* rows, std::size_t count) = 0;
  virtual BufferSnapshot buffers() const = 0;

  double addEvent(std::vector<Assignment> set) {
    for (const Assignment& a : set) {
      const KeyRow* row = findKey(a.key, live_);
      if (!row || !row->eventable)
        throw ScenarioError::about(a.key, a.key + " cannot be changed during a run (an event may set " +
                                              eventableKeys(live_) + ")");
      checkedValue(*row, a.value);
    }
    const double t = static_cast<double>(outcome_.steps) * cycleTime_s_;
    scenario_.events.push_back(Event{t, std::move(set)});
    schedule(scenario_.events.back());
    return t;
  }

  double addDisturbance(Disturbance d) {
    d.t_s = static_cast<double>(outcome_.steps) * cycleTime_s_;
    scenario_.disturbance.push_back(d);
    disturbanceChanged();
    return d.t_s;
  }

  const Scenario& scenario() const { return scenario_; }
  std::int64_t totalCycles() const { return totalCycles_; }
  const RunOutcome& outcome() const { return outcome_; }

 protected:
  // The parameters in force changed: hand them to the plant and the controller.
  virtual void applyParameters() = 0;
  virtual void disturbanceChanged() = 0;

  void stop(RunStatus status, StopCause cause = StopCause::None, int channel = -1) {
    outcome_.status = status;
    setStopCause(outcome_, cause, channel);
    if (status == RunStatus::Diverged) outcome_.divergedAt_s = static_cast<double>(outcome_.steps) * cycleTime_s_;
  }

  // Applies the events due at cycle i (== nextEventCycle_), in the order of the list.
  void applyDueEvents(std::int64_t i) {
    while (nextEvent_ < scheduled_.size() && scheduled_[nextEvent_].cycle == i) {
      for (const Resolved& a : scheduled_[nextEvent_].set) a.row->assign(live_, a.value);
      ++nextEvent_;
    }
    nextEventCycle_ = nextEvent_ < scheduled_.size() ? scheduled_[nextEvent_].cycle : kNever;
    noiseAmplitude_ = live_.noiseAmplitude;
    applyParameters();
  }

  static constexpr std::int64_t kNever = std::numeric_limits<std::int64_t>::max();

  Scenario scenario_;  // as given, with the events added while running
  Scenario live_;      // the parameters in force
  std::int64_t totalCycles_;
  double cycleTime_s_, invDt_;
  double noiseAmplitude_;
  NominalSource nominal_;
  SplitMix64 noise_;
  RunOutcome outcome_;
  std::int64_t nextEventCycle_ = kNever;

 private:
  struct Resolved {
    const KeyRow* row;
    KeyValue value;
  };
  struct Scheduled {
    std::int64_t cycle;
    std::vector<Resolved> set;
  };

  // Inserted after every event that takes effect in the same cycle or earlier: the events
  // of a cycle apply in the order of the list, whatever their t_s.
  void schedule(const Event& e) {
    const std::int64_t cycle = firstCycleAtOrAfter(e.t_s, cycleTime_s_, totalCycles_);
    if (cycle >= totalCycles_ || cycle < outcome_.steps) return;  // after the run's end: never
    Scheduled entry{cycle, {}};
    for (const Assignment& a : e.set) entry.set.push_back(Resolved{findKey(a.key, live_), a.value});
    const auto at = std::upper_bound(scheduled_.begin() + static_cast<std::ptrdiff_t>(nextEvent_), scheduled_.end(),
                                     cycle, [](std::int64_t c, const Scheduled& s) { return c < s.cycle; });
    scheduled_.insert(at, std::move(entry));
    nextEventCycle_ = scheduled_[nextEvent_].cycle;
  }

  std::vector<Scheduled> scheduled_;  // by cycle, then list order
  std::size_t nextEvent_ = 0;
};

// Whether an event may switch the adaptation on: then non-adaptive cycles must leave what
// an adaptive one continues from (docs/method.md §9.3).
inline bool mayStartAdapting(const Scenario& s) {
  for (const Event& e : s.events)
    for (const Assignment& a : e.set)
      if (a.key == "controller.adaptive" && std::get<bool>(a.value)) return true;
  return false;
}

template <class PlantKind, class ModelKind, template <class> class Deformation>
class EngineFor final : public Engine {
 public:
  explicit EngineFor(const Scenario& s) : EngineFor(s, NominalSource(s.nominal, s.cycleTime_s)) {}
  // With a nominal of the caller's (a test's kind, core/nominal_kinds.h).
  EngineFor(const Scenario& s, NominalSource nominal)
      : Engine(s, std::move(nominal)),
        plant_(s.plant, s.cycleTime_s, &scenario_.disturbance),
        controller_(s, mayStartAdapting(s)) {}

  bool step(Sample& row) override { return cycle(row); }

  // Flattened: the whole cycle (controller, filter, rotation, plant) is inlined into this
  // loop, as one direct call per cycle used to be across the translation units with LTO.
  [[gnu::flatten]] std::size_t run(Sample* rows, std::size_t count) override {
    std::size_t n = 0;
    while (n < count && cycle(rows[n])) ++n;
    return n;
  }

  BufferSnapshot buffers() const override {
    BufferSnapshot b;
    b.cycle = outcome_.steps - 1;
    const int L = controller_.length();
    b.measured.assign(controller_.measuredBuffer(), controller_.measuredBuffer() + L);
    b.fitted.assign(controller_.fittedBuffer().data(), controller_.fittedBuffer().data() + L);
    b.adaptive = live_.controller.adaptive;
    b.deformation = live_.controller.deformation;
    b.R = live_.controller.R;
    b.lambdaA = live_.controller.lambda_a;
    if constexpr (Deformation<ScalarNumbers>::kRotation) {
      const auto& d = controller_.deformation();
      if (!b.adaptive && !d.keepsDesired()) return b;  // D and X are not kept: no rotation can follow
      b.desired.assign(d.desiredBuffer().data(), d.desiredBuffer().data() + L);
      b.deformed.assign(d.deformedBuffer().data(), d.deformedBuffer().data() + L);
    }
    return b;
  }

 protected:
  void applyParameters() override {
    plant_.setParameters(live_.plant);
    controller_.setParameters(live_);
  }
  void disturbanceChanged() override { plant_.setDisturbance(&scenario_.disturbance); }

 private:
  bool cycle(Sample& row) {
    if (outcome_.status != RunStatus::Running) return false;
    const std::int64_t i = outcome_.steps;
    if (i >= totalCycles_) {
      stop(RunStatus::Ok);
      return false;
    }
    const double t = static_cast<double>(i) * cycleTime_s_;
    const double q = plant_.q(), qDot = plant_.qDot();
    if (std::abs(q) > kDivergenceLimit) {
      stop(RunStatus::Diverged, StopCause::QLimit);
      return false;
    }
    if (i == nextEventCycle_) applyDueEvents(i);  // before the cycle's measurement

    // 1. Measurement: exactly one draw per cycle, also without noise.
    const double r = noise_.uniform();
    const double qMeasured = q + noiseAmplitude_ * 2.0 * (0.5 - r);

    const NominalPoint nominal = nominal_.at(i);
    row.t() = t;
    row.qN() = nominal.q;
    row.qN_dot() = nominal.qDot;
    row.qN_ddot() = nominal.qDdot;
    row.q() = q;
    row.q_dot() = qDot;
    const ControllerOutput<ScalarNumbers> c = controller_.cycle(i, qMeasured, nominal.q, nominal.qDot, nominal.qDdot);
    if (c.failed) {
      stop(RunStatus::Diverged, StopCause::BufferNorm);
      return false;
    }
    row.q_meas() = qMeasured;
    row.q_filt() = c.qFilt;
    row.q_filt_dot() = c.qFiltDot;
    row.qdd_des() = c.qddDesired;
    row.qdd_def() = c.qddDeformed;
    row.qdd_obs() = c.qddObserved;
    row.u() = c.u;
    row.phi() = c.phi;

    // 9. Plant over [t_i, t_{i+1}] with u_i held.
    plant_.advanceCycle(row.u(), i);
    row.qdd() = (plant_.qDot() - qDot) * invDt_;

    // x·0 is 0 for every finite x and NaN for ±∞ and NaN, so the sum is 0 exactly when
    // the row is finite (in any order: one vectorised sum instead of fifteen tests).
    using Row = Eigen::Array<double, static_cast<int>(kChannelCount), 1>;
    if ((Eigen::Map<const Row>(row.data()) * 0.0).sum() != 0.0) {
      for (std::size_t c = 0; c < kChannelCount; ++c)
        if (!std::isfinite(row.data()[c])) {
          stop(RunStatus::Diverged, StopCause::NonFinite, static_cast<int>(c));
          return false;
        }
    }
    ++outcome_.steps;
    if (outcome_.steps == totalCycles_) stop(RunStatus::Ok);
    return true;
  }

  DelayedPlant<PlantKind> plant_;
  FpiController<ModelKind, Deformation> controller_;
};

}  // namespace fpi::detail
