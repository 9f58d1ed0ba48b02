#pragma once
// The window's own copy of the run being shown: for each side (a run, or a run and its
// twin) the recording, the outcome and the metrics, filled from the worker's batches on
// the GUI thread. Plots and exports read it; nothing here computes a simulation.
//
// Memory is bounded for runs of any length: each side keeps a DecimatedRecording (every
// row up to its capacity, then the rows of each channel's extremes per bucket), and the
// side's RunRecord mirrors its kept rows for the figures. The metrics are exact (they see
// every row); a CSV export of a decimated run recomputes the run (see decimated()).

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <QString>

#include "core/decimated_recording.h"
#include "core/metrics.h"
#include "core/recording.h"
#include "ui/run_worker.h"

namespace fpi::ui {

class LiveRun {
 public:
  // Rows kept per side: every row of runs up to 32 768 cycles (32 s at δt = 1 ms), still
  // dozens of points per pixel column beyond. A quarter of the core's default: each
  // coarsening pass runs on the GUI thread and costs time in proportion (~15 ms here;
  // 2^16 rows gave twin runs event-loop gaps of 150–190 ms on this machine).
  static constexpr std::size_t kDefaultCapacity = 1u << 15;
  explicit LiveRun(std::size_t capacity = kDefaultCapacity) : capacity_(capacity) {}

  // A new run: one scenario per side (a comparison's variants), with its legend label
  // ("adaptive", "non-adaptive", "RFPT").
  void reset(std::uint64_t generation, const std::vector<Scenario>& sides, const std::vector<QString>& labels);

  // Adds a batch of the current generation (others are ignored: they belong to a run that
  // was cancelled). Returns true when it brought rows or an end. Every row the window
  // keeps passes through here: the one place where long runs are decimated. Works for
  // about `budget` at most: rows left over stay in a backlog of this one batch, taken first
  // by the next call (pass an empty batch, and take no new one from the worker while
  // hasBacklog(): the worker waits meanwhile, so nothing grows).
  bool append(RunBatch& batch, std::chrono::steady_clock::duration budget = std::chrono::steady_clock::duration::max());
  bool hasBacklog() const { return haveBacklog_; }
  // The live changes that took effect since the last call (each side's scenario has them
  // already: its events and disturbance grew by them).
  std::vector<AppliedChange> takeApplied();

  std::uint64_t generation() const { return generation_; }
  int sideCount() const { return static_cast<int>(sides_.size()); }
  // The kept rows of a side, as the figures draw them (all rows while not decimated).
  const RunRecord& record(int side) const { return sides_[static_cast<std::size_t>(side)].record; }
  // Changes whenever the kept rows of `side` were merged into coarser buckets (or a new
  // run began): a plot that has drawn rows [0, n) of the record must redraw from row 0.
  std::uint64_t rowsGeneration(int side) const { return sides_[static_cast<std::size_t>(side)].rowsGeneration; }
  std::vector<std::uint64_t> rowsGenerations() const;
  // The controller's buffers after the newest cycle of `side` the worker handed over
  // (maybe a batch ahead of the rows taken so far); none before the first, or once the
  // side diverged.
  const std::optional<CycleBuffers>& latestBuffers(int side) const {
    return sides_[static_cast<std::size_t>(side)].latest;
  }
  // Cycles computed so far (every one of them went into the metrics).
  std::int64_t cycles(int side) const { return sides_[static_cast<std::size_t>(side)].rows.cyclesSeen(); }
  // The record of `side` lacks rows: an exact export must compute the run again.
  bool decimated(int side) const;
  std::size_t capacity() const { return capacity_; }
  QString label(int side) const { return sides_[static_cast<std::size_t>(side)].label; }
  Metrics metrics(int side) const;
  std::vector<const RunRecord*> records() const;

  bool active() const { return !sides_.empty() && !finished_; }  // still streaming
  bool finished() const { return finished_; }
  bool stopped() const { return stopped_; }   // ended by the user before its last cycle
  const std::string& error() const { return error_; }  // the worker could not compute it
  double simulatedTime_s() const;             // end of the longest side so far
  double duration_s() const { return sides_.empty() ? 0.0 : sides_.front().record.scenario.duration_s; }

 private:
  struct Side {
    explicit Side(std::size_t capacity) : rows(capacity) {}
    RunRecord record;          // record.recording mirrors rows.rows()
    DecimatedRecording rows;
    std::uint64_t mirrored = 0;        // rows.generation() that record.recording copies
    std::uint64_t rowsGeneration = 0;  // for the plots: bumped on every mirror rebuild
    MetricsAccumulator metrics{0.0, 1.0};
    QString label;
    std::optional<CycleBuffers> latest;
  };
  void mirror(Side& side);

  RunBatch backlog_;  // the batch being consumed, and how far
  std::vector<std::size_t> consumed_;
  std::vector<AppliedChange> applied_;
  bool haveBacklog_ = false;
  std::size_t capacity_;
  std::uint64_t rowsGenerationCounter_ = 0;
  std::uint64_t generation_ = 0;
  std::vector<Side> sides_;
  bool finished_ = false;
  bool stopped_ = false;
  std::string error_;
};

}  // namespace fpi::ui
