#pragma once
// The worker that computes the window's runs off the GUI thread.
//
// One std::thread lives as long as the RunWorker. start() hands it copies of the
// scenarios (one, or two for the adaptive / non-adaptive twins) and bumps a generation
// counter; the thread abandons whatever it was computing as soon as it sees the new
// generation, so a cancelled run stops within one control cycle. Computed rows go into a
// pending batch guarded by a mutex; the GUI takes the whole batch (a swap) on its own
// timer. The pending batch is bounded: when the GUI falls behind the worker waits, so
// memory never grows with the gap. The worker never touches a widget and never calls
// into Qt.

#include <array>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/channels.h"
#include "core/scenario.h"
#include "core/simulation.h"

namespace fpi::ui {

inline constexpr int kMaxSides = 2;  // a run, or a run with its twin

// What the GUI takes from the worker in one swap.
struct RunBatch {
  std::uint64_t generation = 0;            // the run these rows belong to
  std::array<std::vector<Sample>, kMaxSides> rows;
  // Set in the batch in which that side ended (all cycles done or diverged).
  std::array<std::optional<RunOutcome>, kMaxSides> ended;
  bool finished = false;                   // every side ended, or the run was stopped
  bool stopped = false;                    // ended by stop() before its last cycle
  std::string error;                       // set when the run could not be computed
  bool empty() const { return rows[0].empty() && rows[1].empty() && !finished; }
};

class RunWorker {
 public:
  // Rows per side the pending batch holds before the worker waits for the GUI.
  static constexpr std::size_t kPendingCapacity = 1 << 17;

  RunWorker();
  ~RunWorker();  // cancels the run and joins the thread
  RunWorker(const RunWorker&) = delete;
  RunWorker& operator=(const RunWorker&) = delete;

  // Starts a new run from t = 0 (cancelling the current one). `sides` are valid
  // scenarios with equal duration and cycle time (1 or 2 of them). `speed` is simulated
  // seconds per wall-clock second; 0 means as fast as possible. Returns the run's
  // generation; batches of older generations are never handed out again.
  std::uint64_t start(std::vector<Scenario> sides, double speed, bool paused = false);
  // Ends the current run after the cycle being computed; what was computed stays.
  void stop();
  // Abandons the current run at once; nothing more of it is handed out.
  void cancel();
  void setPaused(bool paused);
  void setSpeed(double speed);

  // Takes everything computed since the last call (of the current generation).
  RunBatch take();

  std::uint64_t generation() const { return generation_.load(); }
  bool paused() const { return paused_.load(); }

 private:
  struct Request {
    std::uint64_t generation = 0;
    std::vector<Scenario> sides;
  };

  void threadMain();
  void compute(const Request& request);
  // Moves `chunk` into the pending batch; waits while it is full. False when the run was
  // cancelled meanwhile.
  bool deliver(std::uint64_t generation, std::array<std::vector<Sample>, kMaxSides>& chunk,
               const std::array<std::optional<RunOutcome>, kMaxSides>& ended, bool finished, bool stopped);
  bool cancelled(std::uint64_t generation) const {
    return quit_.load(std::memory_order_relaxed) || generation_.load(std::memory_order_relaxed) != generation;
  }

  mutable std::mutex mutex_;
  std::condition_variable wake_;       // new request, resume, speed change, stop, quit
  std::condition_variable spaceFreed_; // the GUI took the pending batch
  std::optional<Request> request_;     // guarded by mutex_
  RunBatch pending_;                   // guarded by mutex_

  std::atomic<std::uint64_t> generation_{0};
  std::atomic<bool> quit_{false};
  std::atomic<bool> paused_{false};
  std::atomic<bool> stopRequested_{false};
  std::atomic<double> speed_{0.0};
  std::atomic<std::uint64_t> timingEpoch_{0};  // bumped on resume / speed change

  std::thread thread_;  // last: starts after every member above exists
};

}  // namespace fpi::ui
