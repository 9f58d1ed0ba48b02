#pragma once
// The simulation loop (docs/method.md §2, §5, §9): events, measurement, the controller's cycle,
// the plant, the stop rules. All state of a run lives in one Simulation object; the
// Scenario is an immutable copy, so two runs never share mutable data (twin runs and
// sweeps run in parallel freely).
//
// The plant's kind, the model's kind and the deformation are chosen once, when the
// Simulation is made: it holds one engine instantiated for them. run() computes many
// cycles per call into the engine; step() computes one (a virtual call per cycle, for
// callers that need single cycles).

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/channels.h"
#include "core/scenario.h"
#include "core/stop_cause.h"

namespace fpi {

enum class RunStatus { Running, Ok, Diverged };

struct RunOutcome {
  RunStatus status = RunStatus::Running;
  std::int64_t steps = 0;                  // cycles computed (rows exported)
  std::optional<double> divergedAt_s;      // t_i of the cycle that stopped the run
  StopCause cause = StopCause::None;       // which stop rule ended it, or who stopped it
  int channel = -1;                        // a NonFinite cause's channel (index in kChannels)
  std::string reason;                      // the cause in English, as the files write it
};

// Sets the outcome's cause, channel and English reason together.
inline void setStopCause(RunOutcome& o, StopCause cause, int channel = -1) {
  o.cause = cause;
  o.channel = cause == StopCause::NonFinite ? channel : -1;
  o.reason = stopCauseText(cause, o.channel);
}

inline constexpr double kDivergenceLimit = 1e6;  // |q| above this stops the run

// The buffers of the controller after a cycle (the window's buffer view).
struct BufferSnapshot {
  std::int64_t cycle = -1;                // the cycle they belong to; -1 before the first
  std::vector<double> measured;           // W_i, oldest first
  std::vector<double> fitted;             // F_i = O_i
  std::vector<double> desired, deformed;  // D_i and X_i of the rotation (empty for RFPT, or unused)
  // The controller's parameters in force at that cycle (events may change them).
  bool adaptive = false;
  DeformationKind deformation = DeformationKind::AbstractRotation;
  double R = 0.0, lambdaA = 0.0;
};

namespace detail {
class Engine;
}

class Simulation {
 public:
  explicit Simulation(const Scenario& s);  // s must be valid (fpi::validate)
  // A run of an engine made elsewhere (core/engine.h: a test's own deformation).
  explicit Simulation(std::unique_ptr<detail::Engine> engine);
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  // Computes the next cycle into `row`. Returns false (and computes nothing) when the
  // run has ended: all N cycles done, or the cycle just attempted diverged.
  bool step(Sample& row);
  // Computes up to rows.size() cycles into `rows`; returns how many (fewer only when the
  // run ended).
  std::size_t run(std::span<Sample> rows);

  // A change of parameters from the next cycle on (the window's live edits): appended to
  // the scenario's events with t_s = i·δt of that cycle, so that the scenario() run anew
  // computes the same cycles. The keys must be ones an event may set (checked: throws
  // ScenarioError). Returns the event's t_s.
  double addEvent(std::vector<Assignment> set);
  // A disturbance term that starts with the next cycle (a kick during a run): appended to
  // the scenario's disturbance with t_s = i·δt of that cycle. Returns that t_s.
  double addDisturbance(Disturbance d);

  // The scenario of the run, with the events added while it ran.
  const Scenario& scenario() const;
  std::int64_t totalCycles() const;
  std::int64_t cyclesDone() const;
  const RunOutcome& outcome() const;
  bool running() const { return outcome().status == RunStatus::Running; }
  BufferSnapshot buffers() const;

 private:
  std::unique_ptr<detail::Engine> engine_;
};

// The first cycle i with i·δt ≥ t (docs/method.md §9.3), or `never` when none below `never`.
std::int64_t firstCycleAtOrAfter(double t, double cycleTime_s, std::int64_t never);

}  // namespace fpi
