#pragma once
// The exact plant (P) of SPEC.md §1: a van der Pol oscillator whose restoring, van der
// Pol and damping terms act on the state delayed by τ, integrated by Euler steps.

#include <cstdint>
#include <vector>

#include "core/scenario.h"

namespace fpi {

class DelayedPlant {
 public:
  DelayedPlant(const PlantParams& p, double cycleTime_s);

  double q() const { return q_; }
  double qDot() const { return qDot_; }

  // Integrates over one control cycle with u held constant (`substeps` fine steps).
  void advanceCycle(double u);

  // q̈ of (P) for a delayed state and a force.
  double acceleration(double qDelayed, double qDotDelayed, double u) const {
    return (-p_.k * qDelayed + p_.b1 * (p_.a * p_.a - qDelayed * qDelayed) * qDotDelayed - p_.b2 * qDotDelayed + u) *
           invM_;
  }

 private:
  struct State {
    double q, qDot;
  };
  PlantParams p_;
  double invM_;                 // 1/m
  double h_;                    // fine step δt/substeps
  std::vector<State> history_;  // states j−n_τ … j, slot j mod (n_τ+1)
  std::size_t slot_ = 0;        // j mod (n_τ+1)
  double q_, qDot_;
};

}  // namespace fpi
