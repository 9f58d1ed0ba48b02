#pragma once
// The controller's cycle (SPEC.md §2 steps 2–8): buffer, window filter, kinematic block,
// the buffers of the fixed point iteration, the abstract rotation, and the control force
// from the approximate model.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/abstract_rotation.h"
#include "core/channels.h"
#include "core/kinematic_block.h"
#include "core/nominal.h"
#include "core/scenario.h"
#include "core/window_filter.h"

namespace fpi {

class FpiController {
 public:
  explicit FpiController(const Scenario& s);

  // Cycle i with the measurement q̃_i and the nominal at t_i. Fills the controller's
  // channels of `row` (q_meas … u, phi). Returns false when the rotation does not exist.
  bool cycle(std::int64_t i, double qMeasured, const NominalPoint& nominal, Sample& row);

  int length() const { return L_; }
  const Eigen::VectorXd& deformedBuffer() const { return deformed_; }

 private:
  struct FilteredState {
    double q, qDot;
  };

  int L_;
  double dt2_, invDt_, invDt2_;  // δt², 1/δt, 1/δt²
  bool adaptive_;
  double R_, lambdaA_;
  ModelParams model_;
  std::int64_t modelDelayCycles_;  // n̂ = round(τ̂/δt)

  QuadraticWindowFilter filter_;
  KinematicBlock kinematic_;
  AbstractRotation rotation_;

  // W_i, the measured positions, is ring_[head_ … head_+L−1], newest last: each sample is
  // stored twice (at j and j+L) so that the window is always contiguous and moving it on
  // costs one store instead of a copy of L−1 values.
  std::vector<double> ring_;
  Eigen::Index head_ = 0;
  Eigen::VectorXd fitted_;    // F_i = O_i, the observed buffer
  Eigen::VectorXd desired_;   // D_i
  Eigen::VectorXd deformed_;  // X_i
  std::vector<FilteredState> filteredHistory_;  // q̄, q̄̇ of cycles i−n̂ … i, cycle i in slot i mod (n̂+1)
  std::size_t historySlot_ = 0;                 // i mod (n̂+1)
};

}  // namespace fpi
