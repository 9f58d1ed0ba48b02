#pragma once
// The lockstep kernel (lockstep_batch.h): the cycle of simulation.cpp — the plant, the
// controller, the noise, the stop rules and the metrics — on a pack of lanes N
// (core/lane_numbers.h), one run per lane. The plant and the controller are the single
// run's templates (delayed_plant.h, controller.h) instantiated for N; what this file adds
// is what one run does by stopping: a lane whose run stops leaves the others running,
// and a run that enters a free lane starts at its own cycle 0.
//
// Included by the kernels of one instruction set each (lockstep_sse2.cpp, …) only.

#include <cstdint>
#include <memory>

#include "core/controller.h"
#include "core/delayed_plant.h"
#include "core/lockstep_batch.h"
#include "core/plant_kinds.h"
#include "core/deformation_kinds.h"

namespace fpi::lockstep {

template <class N, class PlantKind, class ModelKind, template <class> class Deformation>
class LaneKernel final : public Kernel {
  using T = typename N::T;
  using Mask = typename N::Mask;

 public:
  LaneKernel(const Scenario& shape, const FilterBasis& basis)
      : plant_(shape.plant, shape.cycleTime_s), controller_(shape, false, &basis) {
    lanes = N::kLanes;
  }

  void enter(int lane, const LaneRun& run) override {
    const Scenario& s = *run.scenario;
    plant_.enter(lane, s.plant, s.cycleTime_s, run.disturbance);
    controller_.enter(lane, s);
    N::set(i_, lane, 0.0);
    N::set(dt_, lane, s.cycleTime_s);
    N::set(invDt_, lane, 1.0 / s.cycleTime_s);
    N::set(noise_, lane, s.noiseAmplitude);
    N::set(metricsFrom_, lane, s.metricsFrom_s);
    N::set(total_, lane, static_cast<double>(run.totalCycles));
    nextEvent[lane] = run.nextEvent;
    for (T* sum : {&count_, &sumE2_, &sumAbsE_, &maxAbsE_, &sumU2_, &maxAbsU_}) N::set(*sum, lane, 0.0);
    N::setBits(rng_, lane, s.seed);
    // The slots the other lanes have left in this block; the next block fills it with them.
    if (nominalSlot < kNominalBlock) refillNominal(context, *this, lane, 0, nominalSlot);
    steps[lane] = 0;
    status[lane] = kRunning;
    reason[lane] = kNone;
  }

  void setParameters(int lane, const Scenario& live) override {
    plant_.setParameters(live.plant, lane);
    controller_.setParameters(live, lane);
    N::set(noise_, lane, live.noiseAmplitude);
  }

  [[gnu::flatten]] int advance(int cycles) override {
    // The lanes that run, and how many cycles they may run before a lane's events are due
    // (the caller applies them before that cycle's measurement, as the single run does).
    T running = N::splat(0.0);
    std::int64_t limit = cycles;
    for (int k = 0; k < N::kLanes; ++k)
      if (status[k] == kRunning) {
        N::set(running, k, 1.0);
        if (nextEvent[k] - steps[k] < limit) limit = nextEvent[k] - steps[k];
      }
    Mask active = running != 0.0;
    int done = 0;
    bool stopped = !N::any(active);
    while (!stopped && done < limit) {
      const auto stop = [&](Mask m, int why) {
        for (int k = 0; k < N::kLanes; ++k)
          if (m[k]) {
            status[k] = kDiverged;
            reason[k] = why;
          }
        active &= ~m;
        stopped = true;
      };

      const T i = i_;
      const T t = i * dt_;
      const T q = plant_.q(), qDot = plant_.qDot();
      if (const Mask big = (N::abs(q) > 1e6) & active; N::any(big)) stop(big, kBigQ);

      // 1. Measurement: one draw per cycle, also without noise.
      const T r = N::uniform(rng_, active);
      if (nominalSlot == kNominalBlock) {
        for (int k = 0; k < N::kLanes; ++k)
          if (active[k]) refillNominal(context, *this, k, static_cast<std::int64_t>(N::get(i, k)), 0);
        nominalFilled(context, *this);
        nominalSlot = 0;
      }
      T qN, qNDot, qNDdot;
      if (nominalFrom >= 0) {  // one nominal for every lane (a sweep's usual case)
        qN = N::splat(nominalLanes[0][nominalSlot][nominalFrom]);
        qNDot = N::splat(nominalLanes[1][nominalSlot][nominalFrom]);
        qNDdot = N::splat(nominalLanes[2][nominalSlot][nominalFrom]);
      } else {
        qN = N::load(nominalLanes[0][nominalSlot]);
        qNDot = N::load(nominalLanes[1][nominalSlot]);
        qNDdot = N::load(nominalLanes[2][nominalSlot]);
      }
      ++nominalSlot;
      const T qMeasured = q + noise_ * 2.0 * (0.5 - r);

      const ControllerOutput<N> c = controller_.cycle(i, qMeasured, qN, qNDot, qNDdot);
      if (const Mask fails = c.failed & active; N::any(fails)) stop(fails, kNorm);

      // 9. Plant over [t_i, t_{i+1}] with u_i held.
      plant_.advanceCycle(c.u, i);
      const T qddRealised = (plant_.qDot() - qDot) * invDt_;

      // A row with a non-finite value stops its run (x·0 is 0 exactly for finite x).
      const T zero = t * 0.0 + qN * 0.0 + qNDot * 0.0 + qNDdot * 0.0 + q * 0.0 + qDot * 0.0 + qMeasured * 0.0 +
                     c.qFilt * 0.0 + c.qFiltDot * 0.0 + c.qddDesired * 0.0 + c.qddDeformed * 0.0 +
                     c.qddObserved * 0.0 + qddRealised * 0.0 + c.u * 0.0 + c.phi * 0.0;
      if (const Mask nonFinite = (zero != 0.0) & active; N::any(nonFinite)) {
        for (int k = 0; k < N::kLanes; ++k) {
          if (!nonFinite[k]) continue;
          const T values[15] = {t, qN, qNDot, qNDdot, q, qDot, qMeasured, c.qFilt, c.qFiltDot, c.qddDesired,
                                c.qddDeformed, c.qddObserved, qddRealised, c.u, c.phi};
          for (int j = 0; j < 15; ++j) row[k][j] = N::get(values[j], k);
        }
        stop(nonFinite, kNonFinite);
      }

      // The cycle counts: the metrics (metrics.h) over t ≥ metrics_from_s, in the order of
      // MetricsAccumulator::add.
      const Mask counted = ~(t < metricsFrom_) & active;
      const T err = qN - q;
      const T absErr = N::abs(err), absU = N::abs(c.u);
      count_ = N::select(counted, count_ + 1.0, count_);
      sumE2_ = N::select(counted, sumE2_ + err * err, sumE2_);
      sumAbsE_ = N::select(counted, sumAbsE_ + absErr, sumAbsE_);
      maxAbsE_ = N::select(counted & (maxAbsE_ < absErr), absErr, maxAbsE_);
      sumU2_ = N::select(counted, sumU2_ + c.u * c.u, sumU2_);
      maxAbsU_ = N::select(counted & (maxAbsU_ < absU), absU, maxAbsU_);
      const T next = i + 1.0;
      i_ = N::select(active, next, i);
      if (const Mask finished = (next == total_) & active; N::any(finished)) {
        for (int k = 0; k < N::kLanes; ++k)
          if (finished[k]) {
            status[k] = kOk;
            reason[k] = kNone;
          }
        stopped = true;
      }
      ++done;
    }
    for (int k = 0; k < N::kLanes; ++k) {
      if (status[k] == kEmpty) continue;
      steps[k] = static_cast<std::int64_t>(N::get(i_, k));
      count[k] = N::get(count_, k);
      sumE2[k] = N::get(sumE2_, k);
      sumAbsE[k] = N::get(sumAbsE_, k);
      maxAbsE[k] = N::get(maxAbsE_, k);
      sumU2[k] = N::get(sumU2_, k);
      maxAbsU[k] = N::get(maxAbsU_, k);
    }
    return done;
  }

 private:
  DelayedPlant<PlantKind, N> plant_;
  FpiController<ModelKind, Deformation, N> controller_;
  typename N::Bits rng_{};  // SplitMix64 states (docs/method.md §4), one per lane
  T i_ = N::splat(0.0), dt_ = N::splat(0.0), invDt_ = N::splat(0.0), noise_ = N::splat(0.0),
    metricsFrom_ = N::splat(0.0), total_ = N::splat(0.0);
  T count_ = N::splat(0.0), sumE2_ = count_, sumAbsE_ = count_, maxAbsE_ = count_, sumU2_ = count_, maxAbsU_ = count_;
};

// The kernel for the kinds of `shape`.
template <class N>
std::unique_ptr<Kernel> makeKernel(const Scenario& shape, const FilterBasis& basis) {
  return withKind(shape.plant.kind, PlantKinds{}, [&]<class Plant>() {
    return withKind(shape.model.kind, PlantKinds{}, [&]<class Model>() {
      return withDeformation(shape.controller.deformation, DeformationKinds{},
                             [&]<template <class> class Deformation>() -> std::unique_ptr<Kernel> {
                               return std::make_unique<LaneKernel<N, Plant, Model, Deformation>>(shape, basis);
                             });
    });
  });
}

}  // namespace fpi::lockstep
