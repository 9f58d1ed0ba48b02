#include "ui/run_worker.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>

namespace fpi::ui {

namespace {
using Clock = std::chrono::steady_clock;
// Rows per side computed between two looks at the flags and two hand-overs in the
// as-fast-as-possible mode: small enough to hand over often, large enough that the lock
// costs nothing next to the simulation.
constexpr std::int64_t kChunkCycles = 4096;
// Longest single sleep of a throttled run, so that a speed change is felt at once.
constexpr auto kMaxSleep = std::chrono::milliseconds(20);
}  // namespace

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

std::uint64_t RunWorker::start(std::vector<Scenario> sides, double speed, bool paused) {
  std::uint64_t generation;
  {
    std::lock_guard lock(mutex_);
    generation = generation_.load() + 1;
    generation_ = generation;  // the running computation sees this and gives up
    speed_ = std::max(0.0, speed);
    paused_ = paused;
    stopRequested_ = false;
    ++timingEpoch_;
    request_ = Request{generation, std::move(sides)};
    pending_ = RunBatch{};
    pending_.generation = generation;
  }
  wake_.notify_all();
  spaceFreed_.notify_all();
  return generation;
}

void RunWorker::stop() {
  {
    std::lock_guard lock(mutex_);
    stopRequested_ = true;
  }
  wake_.notify_all();
}

void RunWorker::cancel() {
  {
    std::lock_guard lock(mutex_);
    generation_ = generation_.load() + 1;
    request_.reset();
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

RunBatch RunWorker::take() {
  RunBatch out;
  {
    std::lock_guard lock(mutex_);
    std::swap(out, pending_);
    pending_.generation = out.generation;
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

bool RunWorker::deliver(std::uint64_t generation, std::array<std::vector<Sample>, kMaxSides>& chunk,
                        const std::array<std::optional<RunOutcome>, kMaxSides>& ended, bool finished,
                        bool stopped) {
  std::unique_lock lock(mutex_);
  // Bounded hand-over: wait while the GUI has not taken the previous rows.
  spaceFreed_.wait(lock, [&] {
    if (cancelled(generation)) return true;
    for (int s = 0; s < kMaxSides; ++s)
      if (!pending_.rows[s].empty() && pending_.rows[s].size() + chunk[s].size() > kPendingCapacity) return false;
    return true;
  });
  if (cancelled(generation)) return false;
  for (int s = 0; s < kMaxSides; ++s) {
    auto& dst = pending_.rows[s];
    if (dst.empty()) std::swap(dst, chunk[s]);
    else dst.insert(dst.end(), chunk[s].begin(), chunk[s].end());
    chunk[s].clear();
    if (ended[s]) pending_.ended[s] = ended[s];
  }
  pending_.finished = pending_.finished || finished;
  pending_.stopped = pending_.stopped || stopped;
  return true;
}

void RunWorker::compute(const Request& request) {
  const std::uint64_t gen = request.generation;
  if (cancelled(gen) || request.sides.empty()) return;
  const int sideCount = static_cast<int>(std::min<std::size_t>(request.sides.size(), kMaxSides));

  std::vector<Simulation> sims;
  sims.reserve(sideCount);
  for (int s = 0; s < sideCount; ++s) sims.emplace_back(request.sides[s]);
  const double dt = request.sides[0].cycleTime_s;

  std::array<std::vector<Sample>, kMaxSides> chunk;
  for (int s = 0; s < sideCount; ++s) chunk[s].reserve(kChunkCycles);
  std::array<bool, kMaxSides> ended{};
  for (int s = sideCount; s < kMaxSides; ++s) ended[s] = true;
  std::array<std::optional<RunOutcome>, kMaxSides> endedNow;

  auto flush = [&](bool finished, bool stopped) {
    const bool ok = deliver(gen, chunk, endedNow, finished, stopped);
    endedNow = {};
    return ok;
  };

  // Throttling: cycle n is due at refWall + (n − refCycles)·δt / speed.
  std::uint64_t epochSeen = ~std::uint64_t{0};
  Clock::time_point refWall;
  std::int64_t refCycles = 0;
  std::int64_t cycles = 0;
  Sample row;

  for (;;) {
    if (cancelled(gen)) return;
    if (stopRequested_.load()) {
      flush(true, true);
      return;
    }
    if (paused_.load()) {
      if (!flush(false, false)) return;
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return !paused_.load() || stopRequested_.load() || cancelled(gen); });
      continue;
    }
    if (const auto epoch = timingEpoch_.load(); epoch != epochSeen) {
      epochSeen = epoch;
      refWall = Clock::now();
      refCycles = cycles;
    }

    std::int64_t budget = kChunkCycles;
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
          return cancelled(gen) || stopRequested_.load() || paused_.load() || timingEpoch_.load() != epochSeen;
        });
        continue;
      }
      budget = std::min(budget, allowed - cycles);
    }

    bool allEnded = false;
    for (std::int64_t k = 0; k < budget; ++k) {
      allEnded = true;
      for (int s = 0; s < sideCount; ++s) {
        if (ended[s]) continue;
        if (sims[s].step(row)) {
          chunk[s].push_back(row);
          allEnded = false;
        } else {
          ended[s] = true;
          endedNow[s] = sims[s].outcome();
        }
      }
      if (allEnded) break;
      ++cycles;
      if (cancelled(gen)) return;
    }
    if (allEnded) {
      flush(true, false);
      return;
    }
    if (!flush(false, false)) return;
  }
}

}  // namespace fpi::ui
