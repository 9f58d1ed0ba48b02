#include "ui/run_worker.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>

namespace fpi::ui {

namespace {
using Clock = std::chrono::steady_clock;
// Rows per variant computed between two looks at the flags and two hand-overs in the
// as-fast-as-possible mode: small enough to hand over often, large enough that the lock
// costs nothing next to the simulation.
constexpr std::int64_t kChunkCycles = 4096;
// A cycle costs O(L), and a cancel (a new run, a close) waits for the chunk under way: the
// chunk's work is bounded, not only its cycles (cancelBlockCycles). With L = 100 000, 4096
// cycles took seconds (20 s under ASan, the monkey's seed 1, whose window then closed that
// late).
std::int64_t chunkCycles(const std::vector<Scenario>& variants) {
  std::int64_t perCycle = 0;
  for (const Scenario& s : variants) perCycle += cycleWork(s);
  return cancelBlockCycles(kChunkCycles, perCycle);
}
// Longest single sleep of a throttled run, so that a speed change is felt at once.
constexpr auto kMaxSleep = std::chrono::milliseconds(20);
}  // namespace

bool RunBatch::empty() const {
  if (finished || !applied.empty()) return false;
  for (const auto& r : rows)
    if (!r.empty()) return false;
  for (const auto& e : ended)
    if (e) return false;
  return true;
}

void RunBatch::resize(std::size_t variants) {
  rows.resize(variants);
  ended.resize(variants);
  buffers.resize(variants);
}

RunWorker::RunWorker() : thread_([this] { threadMain(); }) {}

RunWorker::~RunWorker() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  spaceFreed_.notify_all();
  thread_.join();
}

std::uint64_t RunWorker::start(std::vector<Scenario> variants, double speed, bool paused) {
  std::uint64_t generation;
  {
    std::lock_guard lock(mutex_);
    generation = generation_.load() + 1;
    generation_ = generation;  // the running computation sees this and gives up
    speed_ = std::max(0.0, speed);
    paused_ = paused;
    ++timingEpoch_;
    live_.clear();
    liveQueued_ = false;
    liveGeneration_ = generation;
    pending_ = RunBatch{};
    pending_.generation = generation;
    pending_.resize(variants.size());
    request_ = Request{generation, std::move(variants)};
  }
  wake_.notify_all();
  spaceFreed_.notify_all();
  return generation;
}

void RunWorker::stop(std::uint64_t generation) {
  {
    std::lock_guard lock(mutex_);
    stopGeneration_ = generation;
  }
  wake_.notify_all();
}

void RunWorker::cancel() {
  {
    std::lock_guard lock(mutex_);
    generation_ = generation_.load() + 1;
    request_.reset();
    live_.clear();
    liveQueued_ = false;
    pending_ = RunBatch{};
    pending_.generation = generation_.load();
  }
  wake_.notify_all();
  spaceFreed_.notify_all();
}

void RunWorker::setPaused(bool paused) {
  {
    std::lock_guard lock(mutex_);
    paused_ = paused;
    ++timingEpoch_;  // a resumed run measures wall time from the moment of resuming
  }
  wake_.notify_all();
}

void RunWorker::setSpeed(double speed) {
  {
    std::lock_guard lock(mutex_);
    speed_ = std::max(0.0, speed);
    ++timingEpoch_;
  }
  wake_.notify_all();
}

void RunWorker::applyLive(std::uint64_t generation, LiveChange change) {
  {
    std::lock_guard lock(mutex_);
    if (generation != generation_.load() || generation != liveGeneration_) return;
    live_.push_back(std::move(change));
    liveQueued_ = true;
  }
  wake_.notify_all();
}

RunBatch RunWorker::take() {
  RunBatch out;
  {
    std::lock_guard lock(mutex_);
    std::swap(out, pending_);
    pending_.generation = out.generation;
    pending_.resize(out.rows.size());
  }
  spaceFreed_.notify_all();
  return out;
}

void RunWorker::threadMain() {
  for (;;) {
    Request request;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return quit_.load() || request_.has_value(); });
      if (quit_) return;
      request = std::move(*request_);
      request_.reset();
    }
    try {
      compute(request);
    } catch (const std::exception& e) {  // e.g. out of memory: end the run, never the program
      std::lock_guard lock(mutex_);
      if (!cancelled(request.generation)) {
        pending_.finished = pending_.stopped = true;
        pending_.error = e.what();
      }
    }
  }
}

bool RunWorker::deliver(std::uint64_t generation, std::vector<std::vector<Sample>>& chunk,
                        std::vector<std::optional<CycleBuffers>>& buffers, std::vector<std::optional<RunOutcome>>& ended, std::vector<AppliedChange>& applied,
                        bool finished, bool stopped) {
  std::unique_lock lock(mutex_);
  // Bounded hand-over: wait while the GUI has not taken the previous rows.
  spaceFreed_.wait(lock, [&] {
    if (cancelled(generation)) return true;
    for (std::size_t s = 0; s < chunk.size(); ++s)
      if (!pending_.rows[s].empty() && pending_.rows[s].size() + chunk[s].size() > kPendingCapacity) return false;
    return true;
  });
  if (cancelled(generation)) return false;
  for (std::size_t s = 0; s < chunk.size(); ++s) {
    auto& dst = pending_.rows[s];
    if (dst.empty()) std::swap(dst, chunk[s]);
    else dst.insert(dst.end(), chunk[s].begin(), chunk[s].end());
    chunk[s].clear();
    if (ended[s]) pending_.ended[s] = ended[s];
    ended[s].reset();
    if (buffers[s]) pending_.buffers[s] = std::move(buffers[s]);
    buffers[s].reset();
  }
  for (AppliedChange& a : applied) pending_.applied.push_back(std::move(a));
  applied.clear();
  pending_.finished = pending_.finished || finished;
  pending_.stopped = pending_.stopped || stopped;
  return true;
}

void RunWorker::compute(const Request& request) {
  const std::uint64_t gen = request.generation;
  if (cancelled(gen) || request.variants.empty()) return;
  const std::size_t count = request.variants.size();

  std::vector<Simulation> sims;
  sims.reserve(count);
  for (const Scenario& s : request.variants) sims.emplace_back(s);
  const double dt = request.variants[0].cycleTime_s;
  const std::int64_t chunkLength = chunkCycles(request.variants);

  std::vector<std::vector<Sample>> chunk(count);
  std::vector<std::optional<RunOutcome>> endedNow(count);
  std::vector<std::optional<CycleBuffers>> buffers(count);
  std::vector<AppliedChange> applied;
  std::vector<bool> ended(count, false);

  auto flush = [&](bool finished, bool stopped) { return deliver(gen, chunk, buffers, endedNow, applied, finished, stopped); };

  // Live changes take effect at the next cycle of every variant still running; they all
  // stand at the same cycle here, between two chunks.
  auto applyQueued = [&] {
    if (!liveQueued_.load()) return;
    std::vector<LiveChange> changes;
    {
      std::lock_guard lock(mutex_);
      changes.swap(live_);
      liveQueued_ = false;
    }
    for (LiveChange& c : changes) {
      AppliedChange done{0.0, c};
      bool any = false;
      for (std::size_t s = 0; s < count; ++s) {
        if (ended[s] || !sims[s].running()) continue;
        if (s < c.set.size() && !c.set[s].empty()) done.t_s = sims[s].addEvent(c.set[s]);
        if (c.disturbance) done.t_s = sims[s].addDisturbance(*c.disturbance);
        any = true;
      }
      if (!any) continue;
      if (done.change.disturbance) done.change.disturbance->t_s = done.t_s;
      applied.push_back(std::move(done));
    }
  };

  // Throttling: cycle n is due at refWall + (n − refCycles)·δt / speed.
  std::uint64_t epochSeen = ~std::uint64_t{0};
  Clock::time_point refWall;
  std::int64_t refCycles = 0;
  std::int64_t cycles = 0;

  for (;;) {
    if (cancelled(gen)) return;
    if (stopRequested(gen)) {
      flush(true, true);
      return;
    }
    applyQueued();
    if (paused_.load()) {
      if (!flush(false, false)) return;
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return !paused_.load() || stopRequested(gen) || cancelled(gen) || liveQueued_.load(); });
      continue;
    }
    if (const auto epoch = timingEpoch_.load(); epoch != epochSeen) {
      epochSeen = epoch;
      refWall = Clock::now();
      refCycles = cycles;
    }

    std::int64_t budget = chunkLength;
    if (const double speed = speed_.load(); speed > 0.0) {
      const double elapsed_s = std::chrono::duration<double>(Clock::now() - refWall).count();
      const auto allowed = refCycles + static_cast<std::int64_t>(std::floor(elapsed_s * speed / dt)) + 1;
      if (cycles >= allowed) {
        if (!flush(false, false)) return;
        const auto due = refWall + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>((cycles - refCycles) * dt / speed));
        const auto until = std::min(due, Clock::now() + kMaxSleep);
        std::unique_lock lock(mutex_);
        wake_.wait_until(lock, until, [&] {
          return cancelled(gen) || stopRequested(gen) || paused_.load() || timingEpoch_.load() != epochSeen ||
                 liveQueued_.load();
        });
        continue;
      }
      budget = std::min(budget, allowed - cycles);
    }

    // Each variant computes the chunk's cycles in one call into its engine.
    bool allEnded = true;
    std::int64_t advanced = 0;
    for (std::size_t s = 0; s < count; ++s) {
      if (ended[s]) continue;
      auto& rows = chunk[s];
      const std::size_t before = rows.size();
      rows.resize(before + static_cast<std::size_t>(budget));
      const std::size_t n = sims[s].run(std::span<Sample>(rows.data() + before, static_cast<std::size_t>(budget)));
      rows.resize(before + n);
      // O(L): the buffers of the variant's newest cycle, unless that cycle's successor
      // diverged (its attempt changed them; the view replays a diverged run instead).
      if (n > 0 && sims[s].outcome().status != RunStatus::Diverged) buffers[s] = CycleBuffers{sims[s].buffers(), rows.back()};
      advanced = std::max<std::int64_t>(advanced, static_cast<std::int64_t>(n));
      if (!sims[s].running()) {
        ended[s] = true;
        endedNow[s] = sims[s].outcome();
      } else {
        allEnded = false;
      }
      if (cancelled(gen)) return;
    }
    cycles += advanced;
    if (allEnded) {
      flush(true, false);
      return;
    }
    if (!flush(false, false)) return;
  }
}

}  // namespace fpi::ui
