#pragma once
// The controller's cycle (docs/method.md §2 steps 2–8): buffer, window filter, kinematic block,
// the adaptive deformation, and the control force from the approximate model. The
// model's kind and the deformation are template parameters, chosen once per run; N is
// the number type (core/numbers.h): one run, or one run per lane of the lockstep sweep,
// which share L, n̂, the kinematic block's kind and whether they adapt.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "core/deformation.h"
#include "core/kinematic_block.h"
#include "core/numbers.h"
#include "core/plant_kinds.h"
#include "core/scenario.h"
#include "core/window_filter.h"

namespace fpi {

// What a cycle of the controller computes (the channels q_meas … u, phi of a row).
template <class N>
struct ControllerOutput {
  typename N::T qFilt, qFiltDot, qddDesired, qddDeformed, qddObserved, u, phi;
  typename N::Mask failed;  // the deformation failed (the rest is not computed where it did)
};

namespace detail {
// The lanes of the lockstep sweep share the filter of their batch (its basis is given).
struct SharedFilter {
  explicit SharedFilter(int /*length*/) {}
};
}  // namespace detail

template <class ModelKind, template <class> class Deformation, class N = ScalarNumbers>
class FpiController {
  using T = typename N::T;
  using Mask = typename N::Mask;
  using Index = typename N::Index;

 public:
  // `keepDesired`: an event may switch the adaptation on (see RotationDeformation).
  // `basis`: the filter's, for the lanes of the lockstep sweep (one run makes its own).
  FpiController(const Scenario& s, bool keepDesired, const FilterBasis* basis = nullptr)
      : L_(s.bufferLength),
        invDt_(N::splat(1.0 / s.cycleTime_s)),
        invDt2_(N::splat(1.0 / (s.cycleTime_s * s.cycleTime_s))),
        modelDelayCycles_(static_cast<std::int64_t>(std::llround(s.model.tau_s / s.cycleTime_s))),
        filter_(s.bufferLength),
        basis_(basisOf(filter_, basis)),
        kinematic_(s.controller.kinematic, s.controller.Lambda_per_s, s.cycleTime_s),
        deformation_(s.bufferLength, s.controller, s.cycleTime_s, keepDesired),
        ring_(2 * static_cast<std::size_t>(s.bufferLength)),
        fitted_(static_cast<std::size_t>(s.bufferLength)),
        filteredHistory_(static_cast<std::size_t>(modelDelayCycles_ + 1), FilteredState{N::splat(0.0), N::splat(0.0)}) {
    setParameters(s);
  }

  // The parameters an event may change (adaptive, Λ, R, λa, K, B, A, the model's m and
  // values); from the next cycle on. The lanes of the lockstep sweep share `adaptive`.
  void setParameters(const Scenario& s, int lane = 0) {
    adaptive_ = s.controller.adaptive;
    kinematic_.setLambda(s.controller.Lambda_per_s, lane);
    deformation_.setParameters(s.controller, lane);
    for (int j = 0; j < kMaxKindValues; ++j) N::set(modelValues_[static_cast<std::size_t>(j)], lane, s.model.values[static_cast<std::size_t>(j)]);
    N::set(modelMass_, lane, s.model.m);
  }

  // A new run in `lane` (the lockstep sweep); its first cycle fills the buffers.
  void enter(int lane, const Scenario& s) {
    N::set(invDt_, lane, 1.0 / s.cycleTime_s);
    N::set(invDt2_, lane, 1.0 / (s.cycleTime_s * s.cycleTime_s));
    kinematic_.enter(lane, s.cycleTime_s);
    deformation_.enter(lane, s.controller, s.cycleTime_s);
    setParameters(s, lane);
  }

  // Cycle i with the measurement q̃_i and the nominal at t_i. Where the deformation fails
  // (the rotation does not exist) `failed` says so and the rest is not finished.
  ControllerOutput<N> cycle(Index i, T qMeasured, T qN, T qNDot, T qNDdot) {
    const int L = L_;
    T* const ring = ring_.data();
    // 2. Buffer W_i; before t = 0 it holds q̃_0.
    const Mask first = N::isZero(i);
    if (N::all(first)) {
      for (int j = 0; j < 2 * L; ++j) ring[j] = qMeasured;
      head_ = 0;
    } else {
      head_ = head_ + 1 == L ? 0 : head_ + 1;
      ring[head_ + L - 1] = qMeasured;
      if (head_ > 0) ring[head_ - 1] = qMeasured;
      if constexpr (N::kLanes > 1)
        if (N::any(first))
          for (int j = 0; j < 2 * L; ++j) ring[j] = N::select(first, qMeasured, ring[j]);
    }

    // 3. Filter (seed eq. 3) and the filtered state.
    T* const F = fitted_.data();
    evaluateFit<N>(basis_, fitWindow<N>(basis_, ring + head_), F, deformation_.shiftedTarget(adaptive_));
    ControllerOutput<N> out;
    out.qFilt = F[L - 1];
    out.qFiltDot = (F[L - 1] - F[L - 2]) * invDt_;
    out.qddObserved = (F[L - 1] - 2.0 * F[L - 2] + F[L - 3]) * invDt2_;

    // 4. Kinematic block.
    out.qddDesired = kinematic_.desiredAcceleration(qN, qNDot, qNDdot, out.qFilt, out.qFiltDot);

    // 5.–7. The deformation of the demand (the non-adaptive controller passes it on).
    out.qddDeformed = out.qddDesired;
    out.phi = N::splat(0.0);
    out.failed = N::noLanes();
    if (adaptive_) {
      const DeformedOf<N> d = deformation_.adapt(i, F, out.qddDesired, out.qddObserved);
      out.failed = d.failed;
      if (N::all(d.failed)) {
        if constexpr (N::kLanes > 1) out.u = N::splat(0.0);  // every lane stops; the lockstep kernel reads it
        return out;
      }
      out.qddDeformed = d.qddDeformed;
      out.phi = d.phi;
    } else {
      deformation_.follow(i, F, out.qddDesired);
    }

    // 8. Control force from the approximate model, with the filtered state n̂ cycles old
    // (before cycle n̂, the state of cycle 0: every slot holds it from cycle 0 on).
    const std::size_t slots = filteredHistory_.size();
    FilteredState* const history = filteredHistory_.data();
    if (N::all(first)) {
      historySlot_ = 0;
      for (std::size_t j = 0; j < slots; ++j) history[j] = FilteredState{out.qFilt, out.qFiltDot};
    } else {
      historySlot_ = historySlot_ + 1 == slots ? 0 : historySlot_ + 1;
      history[historySlot_] = FilteredState{out.qFilt, out.qFiltDot};
      if constexpr (N::kLanes > 1)
        if (N::any(first))
          for (std::size_t j = 0; j < slots; ++j)
            history[j] = FilteredState{N::select(first, out.qFilt, history[j].q), N::select(first, out.qFiltDot, history[j].qDot)};
    }
    const FilteredState& d = history[historySlot_ + 1 == slots ? 0 : historySlot_ + 1];
    out.u = modelForce<ModelKind, N>(modelValues_.data(), modelMass_, out.qddDeformed, d.q, d.qDot);
    return out;
  }

  int length() const { return L_; }
  // The buffers of the last cycle: W (oldest first), F = O, and the deformation's.
  const T* measuredBuffer() const { return ring_.data() + head_; }
  const std::vector<T>& fittedBuffer() const { return fitted_; }
  const Deformation<N>& deformation() const { return deformation_; }
  Deformation<N>& deformation() { return deformation_; }

 private:
  struct FilteredState {
    T q, qDot;
  };

  int L_;
  T invDt_, invDt2_;  // 1/δt, 1/δt²
  bool adaptive_ = true;
  std::int64_t modelDelayCycles_;  // n̂ = round(τ̂/δt)
  std::array<T, kMaxKindValues> modelValues_{};
  T modelMass_ = N::splat(1.0);

  static FilterBasis basisOf(const QuadraticWindowFilter& f, const FilterBasis*) { return f.basis(); }
  static FilterBasis basisOf(const detail::SharedFilter&, const FilterBasis* given) { return *given; }

  std::conditional_t<N::kLanes == 1, QuadraticWindowFilter, detail::SharedFilter> filter_;
  FilterBasis basis_;
  KinematicBlock<N> kinematic_;
  Deformation<N> deformation_;

  // W_i, the measured positions, is ring_[head_ … head_+L−1], newest last: each sample is
  // stored twice (at j and j+L) so that the window is always contiguous and moving it on
  // costs one store instead of a copy of L−1 values.
  std::vector<T> ring_;
  int head_ = 0;
  std::vector<T> fitted_;  // F_i = O_i, the observed buffer
  std::vector<FilteredState> filteredHistory_;  // q̄, q̄̇ of cycles i−n̂ … i, cycle i in slot i mod (n̂+1)
  std::size_t historySlot_ = 0;                 // i mod (n̂+1)
};

}  // namespace fpi
