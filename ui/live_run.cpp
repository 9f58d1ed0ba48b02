#include "ui/live_run.h"

#include <algorithm>

namespace fpi::ui {

void LiveRun::reset(std::uint64_t generation, const std::vector<Scenario>& sides, const std::vector<QString>& labels) {
  generation_ = generation;
  finished_ = false;
  stopped_ = false;
  error_.clear();
  sides_.clear();
  sides_.reserve(sides.size());
  for (std::size_t i = 0; i < sides.size(); ++i) {
    Side side;
    side.record.scenario = sides[i];
    side.metrics = MetricsAccumulator(sides[i].metricsFrom_s, sides[i].cycleTime_s);
    side.label = i < labels.size() ? labels[i] : QString();
    const auto cycles = sides[i].cycleCount();
    side.record.recording.reserve(static_cast<std::size_t>(std::clamp<std::int64_t>(cycles, 0, 1 << 20)));
    sides_.push_back(std::move(side));
  }
}

bool LiveRun::append(RunBatch& batch) {
  if (batch.generation != generation_ || finished_) return false;
  bool changed = false;
  for (std::size_t i = 0; i < sides_.size() && i < batch.rows.size(); ++i) {
    Side& side = sides_[i];
    for (const Sample& row : batch.rows[i]) {
      side.record.recording.append(row);
      side.metrics.add(row);
    }
    changed = changed || !batch.rows[i].empty();
    if (batch.ended[i]) {
      side.record.outcome = *batch.ended[i];
      changed = true;
    } else if (side.record.outcome.status == RunStatus::Running) {
      side.record.outcome.steps = static_cast<std::int64_t>(side.record.recording.size());
    }
  }
  if (batch.finished) {
    finished_ = true;
    stopped_ = batch.stopped;
    error_ = batch.error;
    changed = true;
  }
  return changed;
}

Metrics LiveRun::metrics(int side) const {
  const Side& s = sides_[static_cast<std::size_t>(side)];
  return s.metrics.finish(s.record.outcome);
}

std::vector<const RunRecord*> LiveRun::records() const {
  std::vector<const RunRecord*> out;
  for (const Side& s : sides_) out.push_back(&s.record);
  return out;
}

double LiveRun::simulatedTime_s() const {
  double t = 0.0;
  for (const Side& s : sides_) {
    const auto n = s.record.recording.size();
    if (s.record.outcome.status == RunStatus::Ok) t = std::max(t, s.record.scenario.duration_s);
    else if (n > 0) t = std::max(t, static_cast<double>(n) * s.record.scenario.cycleTime_s);
  }
  return t;
}

}  // namespace fpi::ui
