#pragma once
// The simulation loop (SPEC.md §2, §5): measurement, controller cycle, plant, stop rules.
// All state of a run lives in one Simulation object; the Scenario is an immutable copy,
// so two runs never share mutable data (twin runs and sweeps run in parallel freely).

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/channels.h"
#include "core/controller.h"
#include "core/delayed_plant.h"
#include "core/nominal.h"
#include "core/scenario.h"
#include "core/splitmix64.h"

namespace fpi {

enum class RunStatus { Running, Ok, Diverged };

struct RunOutcome {
  RunStatus status = RunStatus::Running;
  std::int64_t steps = 0;                  // cycles computed (rows exported)
  std::optional<double> divergedAt_s;      // t_i of the cycle that stopped the run
  std::string reason;                      // which rule of SPEC.md §5 stopped it
};

inline constexpr double kDivergenceLimit = 1e6;  // |q| above this stops the run

class Simulation {
 public:
  explicit Simulation(const Scenario& s);  // s must be valid (fpi::validate)

  // Computes the next cycle into `row`. Returns false (and computes nothing) when the
  // run has ended: all N cycles done, or the cycle just attempted diverged.
  bool step(Sample& row);

  const Scenario& scenario() const { return scenario_; }
  std::int64_t totalCycles() const { return totalCycles_; }
  std::int64_t cyclesDone() const { return outcome_.steps; }
  const RunOutcome& outcome() const { return outcome_; }
  bool running() const { return outcome_.status == RunStatus::Running; }

 private:
  void stop(RunStatus status, std::string reason);

  Scenario scenario_;
  std::int64_t totalCycles_;
  double invDt_;
  DelayedPlant plant_;
  FpiController controller_;
  NominalSource nominal_;
  SplitMix64 noise_;
  RunOutcome outcome_;
};

// The scenario with the other controller: adaptive ↔ non-adaptive, same seed and so the
// same noise sequence (SPEC.md §4).
Scenario twinOf(const Scenario& s);

}  // namespace fpi
