#pragma once
// Changes made while a run goes on (docs/method.md §9.3). Keys an event may set, edited while a
// paced run is in progress, become events from the worker's next cycle on; a kick becomes
// a pulse disturbance. The window then has two views of its scenario, kept here: the
// scenario of the run (as at t = 0, with each change appended as the event or disturbance
// the worker applied — the one to save, since it computes the run shown) and the values in
// force now (what the panel shows).

#include <cstdint>
#include <vector>

#include "core/comparison.h"
#include "core/scenario.h"
#include "ui/run_worker.h"

namespace fpi::ui {

class LiveChanges {
 public:
  // A new run from t = 0 of `run`.
  void reset(const Scenario& run) { inForce_ = run; }
  const Scenario& inForce() const { return inForce_; }

  // Hands the change from inForce() to `edited` to the worker as an event of each variant
  // of `comparison` (the twin flips controller.adaptive), when every changed key is one an
  // event may set. False (and nothing sent) otherwise: the run must start again.
  bool request(RunWorker& worker, std::uint64_t generation, const Comparison& comparison, const Scenario& run,
               const Scenario& edited);

  // A kick of `amplitude` (N) for `width_s`: a pulse from the time it takes effect.
  static LiveChange kick(double amplitude, double width_s);

  // Appends the changes the worker applied to `run` (the scenario of the run) and to the
  // values in force. True when there were any.
  bool record(const std::vector<AppliedChange>& applied, Scenario& run);

 private:
  Scenario inForce_;
};

}  // namespace fpi::ui
