#pragma once
// The worker that computes the window's runs off the GUI thread.
//
// One std::thread lives as long as the RunWorker. start() hands it copies of the
// scenarios (one per variant of a comparison: a run, a run with its twin, three
// controllers) and bumps a generation counter; the thread abandons whatever it was
// computing as soon as it sees the new generation, so a cancelled run stops within a few
// control cycles. Computed rows go into a pending batch guarded by a mutex; the GUI takes
// the whole batch (a swap) on its own timer. The pending batch is bounded: when the GUI
// falls behind the worker waits, so memory never grows with the gap. Live changes
// (events, a kick) are queued for a generation and applied by the thread between two
// cycles, at the same cycle for every variant. The worker never touches a widget and
// never calls into Qt.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/buffer_replay.h"
#include "core/channels.h"
#include "core/scenario.h"
#include "core/simulation.h"

namespace fpi::ui {

// A live change of a run: per variant, the keys an event sets (the comparison's twin
// flips controller.adaptive), and/or a disturbance term that starts at the change's time.
struct LiveChange {
  std::vector<Assignment> baseSet;           // the event as the comparison's scenario has it
  std::vector<std::vector<Assignment>> set;  // per variant; empty: no event
  std::optional<Disturbance> disturbance;     // its t_s is set to the time it takes effect
};

// A live change as it took effect: the cycle time it applies from.
struct AppliedChange {
  double t_s = 0.0;
  LiveChange change;
};

// What the GUI takes from the worker in one swap.
struct RunBatch {
  std::uint64_t generation = 0;            // the run these rows belong to
  std::vector<std::vector<Sample>> rows;   // per variant
  // Set in the batch in which that variant ended (all cycles done or diverged).
  std::vector<std::optional<RunOutcome>> ended;
  std::vector<AppliedChange> applied;      // live changes, in the order they took effect
  // Per variant: the controller's buffers after its last row in this batch (the buffer
  // view follows the run with them); none for a variant that brought no rows or diverged.
  std::vector<std::optional<CycleBuffers>> buffers;
  bool finished = false;                   // every variant ended, or the run was stopped
  bool stopped = false;                    // ended by stop() before its last cycle
  std::string error;                       // set when the run could not be computed
  bool empty() const;
  void resize(std::size_t variants);
};

class RunWorker {
 public:
  // Rows per variant the pending batch holds before the worker waits for the GUI.
  static constexpr std::size_t kPendingCapacity = 1 << 17;

  RunWorker();
  ~RunWorker();  // cancels the run and joins the thread
  RunWorker(const RunWorker&) = delete;
  RunWorker& operator=(const RunWorker&) = delete;

  // Starts a new run from t = 0 (cancelling the current one). `variants` are valid
  // scenarios with equal duration and cycle time. `speed` is simulated seconds per
  // wall-clock second; 0 means as fast as possible. Returns the run's generation; batches
  // of older generations are never handed out again.
  std::uint64_t start(std::vector<Scenario> variants, double speed, bool paused = false);
  // Ends the run of `generation` after the cycle being computed; what was computed stays.
  // A stop for a generation that is no longer running does nothing.
  void stop(std::uint64_t generation);
  void stop() { stop(generation()); }
  // Abandons the current run at once; nothing more of it is handed out.
  void cancel();
  void setPaused(bool paused);
  void setSpeed(double speed);
  // Applies `change` from the next cycle of the run of `generation` on; the batch that
  // follows reports the time it took effect (RunBatch::applied). Ignored for another
  // generation or a run that has ended.
  void applyLive(std::uint64_t generation, LiveChange change);

  // Takes everything computed since the last call (of the current generation).
  RunBatch take();

  std::uint64_t generation() const { return generation_.load(); }
  bool paused() const { return paused_.load(); }

 private:
  struct Request {
    std::uint64_t generation = 0;
    std::vector<Scenario> variants;
  };

  void threadMain();
  void compute(const Request& request);
  // Moves `chunk` into the pending batch; waits while it is full. False when the run was
  // cancelled meanwhile.
  bool deliver(std::uint64_t generation, std::vector<std::vector<Sample>>& chunk,
               std::vector<std::optional<CycleBuffers>>& buffers, std::vector<std::optional<RunOutcome>>& ended, std::vector<AppliedChange>& applied, bool finished,
               bool stopped);
  bool cancelled(std::uint64_t generation) const {
    return quit_.load(std::memory_order_relaxed) || generation_.load(std::memory_order_relaxed) != generation;
  }
  bool stopRequested(std::uint64_t generation) const { return stopGeneration_.load() == generation; }

  mutable std::mutex mutex_;
  std::condition_variable wake_;       // new request, resume, speed change, stop, live change, quit
  std::condition_variable spaceFreed_; // the GUI took the pending batch
  std::optional<Request> request_;     // guarded by mutex_
  RunBatch pending_;                   // guarded by mutex_
  std::vector<LiveChange> live_;       // guarded by mutex_: changes for liveGeneration_
  std::uint64_t liveGeneration_ = 0;   // guarded by mutex_

  std::atomic<std::uint64_t> generation_{0};
  std::atomic<std::uint64_t> stopGeneration_{0};  // the generation asked to stop
  std::atomic<bool> liveQueued_{false};
  std::atomic<bool> quit_{false};
  std::atomic<bool> paused_{false};
  std::atomic<double> speed_{0.0};
  std::atomic<std::uint64_t> timingEpoch_{0};  // bumped on resume / speed change

  std::thread thread_;  // last: starts after every member above exists
};

}  // namespace fpi::ui
