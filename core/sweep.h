#pragma once
// Parameter sweeps: every combination of the swept values, run independently and in
// parallel. Each combination is a whole run of its own scenario, so a sweep row equals
// the single run with the same values, whatever the number of threads.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/metrics.h"
#include "core/scenario.h"

namespace fpi {

// One swept key and its values, as JSON texts (taken as strings when not JSON, as --set does).
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
};

// KEY=START:STOP:STEP (values START + k·STEP while they do not pass STOP by more than
// 1e-9·|STEP|, each rounded to the most decimal places written in START, STOP or STEP) or
// KEY=V1,V2,...; throws ScenarioError naming the problem.
SweepAxis parseSweepAxis(const std::string& spec);

struct SweepPlan {
  std::vector<SweepAxis> axes;
  std::vector<Scenario> scenarios;             // one per combination, the last axis varying fastest
  std::vector<std::vector<std::size_t>> index;  // per combination: the value index on each axis
};

// Builds and validates every combination; throws ScenarioError naming the combination.
SweepPlan planSweep(const Scenario& base, const std::vector<SweepAxis>& axes);
// The number of combinations (the product of the axes' sizes), saturating.
std::uint64_t combinationCount(const std::vector<SweepAxis>& axes);

struct SweepResult {
  std::vector<Metrics> metrics;  // one per combination (steps = 0, status Running where not run)
  std::vector<bool> done;
  std::size_t completed = 0;
  bool cancelled = false;   // some combination of the shard was not run
};

// The K-th of N interleaved slices of a plan: the combinations c with c mod N = K, so that
// every slice gets a share of each region of the grid (a sweep spread over machines).
struct SweepShard {
  std::uint64_t index = 0;  // K, 0 <= K < N
  std::uint64_t count = 1;  // N
  bool contains(std::uint64_t combination) const { return combination % count == index; }
};

// Runs the plan (or one shard of it) on `jobs` threads (0: the number of cores).
// `progress(completed, total)` is called from the worker threads, serialised; total
// counts the shard's combinations. Stops as soon as *cancel is true: no new combination
// starts, and running ones stop within a block of cycles and count as not run.
SweepResult runSweep(const SweepPlan& plan, unsigned jobs, const std::function<void(std::size_t, std::size_t)>& progress,
                     const std::atomic<bool>* cancel = nullptr, SweepShard shard = {});

// sweep.csv: the swept keys (named as given), status, diverged_at_s, steps, the metrics,
// and the reason; one row per finished combination, in combination order.
std::string sweepCsv(const SweepPlan& plan, const SweepResult& result);

}  // namespace fpi
