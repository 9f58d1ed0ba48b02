#pragma once
// The window's own copy of the run being shown: for each side (a run, or a run and its
// twin) the recording, the outcome and the metrics, filled from the worker's batches on
// the GUI thread. Plots and exports read it; nothing here computes a simulation.

#include <cstdint>
#include <string>
#include <vector>

#include <QString>

#include "core/metrics.h"
#include "core/recording.h"
#include "ui/run_worker.h"

namespace fpi::ui {

class LiveRun {
 public:
  // A new run: one scenario per side, with its legend label ("adaptive", "non-adaptive").
  void reset(std::uint64_t generation, const std::vector<Scenario>& sides, const std::vector<QString>& labels);

  // Adds a batch of the current generation (others are ignored: they belong to a run that
  // was cancelled). Returns true when it brought rows or an end. Every row the window
  // keeps passes through here: the one place where long runs would be decimated.
  bool append(RunBatch& batch);

  std::uint64_t generation() const { return generation_; }
  int sideCount() const { return static_cast<int>(sides_.size()); }
  const RunRecord& record(int side) const { return sides_[static_cast<std::size_t>(side)].record; }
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
    RunRecord record;
    MetricsAccumulator metrics{0.0, 1.0};
    QString label;
  };
  std::uint64_t generation_ = 0;
  std::vector<Side> sides_;
  bool finished_ = false;
  bool stopped_ = false;
  std::string error_;
};

}  // namespace fpi::ui
