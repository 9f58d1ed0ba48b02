#include "ui/live_run.h"

#include <algorithm>

namespace fpi::ui {

void LiveRun::reset(std::uint64_t generation, const std::vector<Scenario>& sides, const std::vector<QString>& labels) {
  generation_ = generation;
  backlog_ = RunBatch{};
  haveBacklog_ = false;
  applied_.clear();
  consumed_.assign(sides.size(), 0);
  finished_ = false;
  stopped_ = false;
  error_.clear();
  sides_.clear();
  sides_.reserve(sides.size());
  for (std::size_t i = 0; i < sides.size(); ++i) {
    Side side(capacity_);
    side.record.scenario = sides[i];
    side.metrics = MetricsAccumulator(sides[i].metricsFrom_s, sides[i].cycleTime_s);
    side.label = i < labels.size() ? labels[i] : QString();
    side.mirrored = side.rows.generation();
    side.rowsGeneration = ++rowsGenerationCounter_;
    const auto cycles = sides[i].cycleCount();
    side.record.recording.reserve(static_cast<std::size_t>(std::clamp<std::int64_t>(cycles, 0, 1 << 14)));
    sides_.push_back(std::move(side));
  }
}

// The record follows the kept rows: appended while the decimation keeps its buckets,
// copied anew (at most capacity rows, a few times per run) when it coarsened them.
void LiveRun::mirror(Side& side) {
  const Recording& kept = side.rows.rows();
  Recording& shown = side.record.recording;
  if (side.mirrored != side.rows.generation()) {
    shown = kept;
    side.mirrored = side.rows.generation();
    side.rowsGeneration = ++rowsGenerationCounter_;
    return;
  }
  for (std::size_t r = shown.size(); r < kept.size(); ++r) shown.append(kept.row(r));
}

bool LiveRun::append(RunBatch& batch, std::chrono::steady_clock::duration budget) {
  if (finished_) return false;
  if (batch.generation == generation_ && !batch.empty()) {
    // Live changes: each side's scenario records them as the saved scenario will.
    for (const AppliedChange& a : batch.applied) {
      for (std::size_t i = 0; i < sides_.size(); ++i) {
        Scenario& s = sides_[i].record.scenario;
        if (i < a.change.set.size() && !a.change.set[i].empty()) s.events.push_back(Event{a.t_s, a.change.set[i]});
        if (a.change.disturbance) s.disturbance.push_back(*a.change.disturbance);
      }
      applied_.push_back(a);
    }
    batch.applied.clear();
    batch.resize(sides_.size());
    for (std::size_t i = 0; i < sides_.size(); ++i) {
      if (batch.buffers[i]) sides_[i].latest = std::move(batch.buffers[i]);
      if (batch.ended[i] && batch.ended[i]->status == RunStatus::Diverged) sides_[i].latest.reset();
    }
    if (!haveBacklog_) {
      backlog_ = std::move(batch);
      consumed_.assign(sides_.size(), 0);
      haveBacklog_ = true;
    } else {  // a caller that took another batch meanwhile: keep it too
      for (std::size_t i = 0; i < sides_.size(); ++i) {
        backlog_.rows[i].insert(backlog_.rows[i].end(), batch.rows[i].begin(), batch.rows[i].end());
        if (batch.ended[i]) backlog_.ended[i] = batch.ended[i];
      }
      backlog_.finished = backlog_.finished || batch.finished;
      backlog_.stopped = backlog_.stopped || batch.stopped;
      if (!batch.error.empty()) backlog_.error = batch.error;
    }
    batch = RunBatch{};
  }
  if (!haveBacklog_) return false;

  using Clock = std::chrono::steady_clock;
  const auto now = Clock::now();
  const auto deadline = budget >= Clock::time_point::max() - now ? Clock::time_point::max() : now + budget;
  constexpr std::size_t kChunk = 2048;  // rows per side between two looks at the clock
  bool changed = false, more = true;
  while (more) {
    more = false;
    for (std::size_t i = 0; i < sides_.size() && i < backlog_.rows.size(); ++i) {
      Side& side = sides_[i];
      const auto& rows = backlog_.rows[i];
      const std::size_t last = std::min(rows.size(), consumed_[i] + kChunk);
      for (std::size_t r = consumed_[i]; r < last; ++r) {
        side.rows.append(rows[r]);
        side.metrics.add(rows[r]);
      }
      changed = changed || last > consumed_[i];
      consumed_[i] = last;
      more = more || last < rows.size();
      // Looked at after each side: twins coarsen at the same cycle, not in the same frame.
      if (more && Clock::now() >= deadline) break;
    }
    if (more && Clock::now() >= deadline) break;
  }

  bool all = true;
  for (std::size_t i = 0; i < sides_.size() && i < backlog_.rows.size(); ++i) {
    Side& side = sides_[i];
    const bool done = consumed_[i] == backlog_.rows[i].size();
    all = all && done;
    if (done && backlog_.ended[i]) {
      side.rows.flush();
      side.record.outcome = *backlog_.ended[i];
      backlog_.ended[i].reset();
      changed = true;
    } else if (side.record.outcome.status == RunStatus::Running) {
      if (done && backlog_.finished) {  // stopped: what was computed stays, and says so
        side.rows.flush();
        // Its status stays Running: the run did not end by a rule of its own.
        if (backlog_.stopped) setStopCause(side.record.outcome, StopCause::StoppedByUser);
      }
      side.record.outcome.steps = side.rows.cyclesSeen();
    }
    mirror(side);
  }
  if (!all) return changed;
  if (backlog_.finished) {
    finished_ = true;
    stopped_ = backlog_.stopped;
    error_ = backlog_.error;
    changed = true;
  }
  backlog_ = RunBatch{};
  haveBacklog_ = false;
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

std::vector<AppliedChange> LiveRun::takeApplied() {
  std::vector<AppliedChange> out;
  out.swap(applied_);
  return out;
}

std::vector<std::uint64_t> LiveRun::rowsGenerations() const {
  std::vector<std::uint64_t> out;
  for (const Side& s : sides_) out.push_back(s.rowsGeneration);
  return out;
}

bool LiveRun::decimated(int side) const {
  const Side& s = sides_[static_cast<std::size_t>(side)];
  return s.rows.bucketSize() > 1 || static_cast<std::int64_t>(s.record.recording.size()) != s.rows.cyclesSeen();
}

double LiveRun::simulatedTime_s() const {
  double t = 0.0;
  for (const Side& s : sides_) {
    const auto n = s.rows.cyclesSeen();
    if (s.record.outcome.status == RunStatus::Ok) t = std::max(t, s.record.scenario.duration_s);
    else if (n > 0) t = std::max(t, static_cast<double>(n) * s.record.scenario.cycleTime_s);
  }
  return t;
}

}  // namespace fpi::ui
