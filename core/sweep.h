#pragma once
// Parameter sweeps: every combination of the swept values, run independently and in
// parallel. Each combination is a whole run of its own scenario, so a sweep row equals
// the single run with the same values, whatever the number of threads.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/keys.h"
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
// KEY=V1,V2,...; throws ScenarioError naming the problem, and the option that took it
// ("--sweep", or "--over" for a tune's variants).
SweepAxis parseSweepAxis(const std::string& spec, const std::string& option = "--sweep");

// The combinations of a sweep, made one at a time when asked for (the last axis varying
// fastest): a combination is its index, its scenario the base with the combination's
// values assigned through the table of keys. Nothing per combination is kept, so a plan
// of 10⁷ combinations costs its axes and a few vectors of their size.
class SweepPlan {
 public:
  std::vector<SweepAxis> axes;

  std::size_t size() const { return size_; }
  // The index on `axis` of the value that combination `c` takes.
  std::size_t valueIndex(std::size_t c, std::size_t axis) const { return c / strides_[axis] % axes[axis].values.size(); }
  std::vector<std::size_t> indexOf(std::size_t c) const;
  // The scenario of combination c (valid: planSweep checked it).
  Scenario scenario(std::size_t c) const;
  const Scenario& base() const { return base_; }

 private:
  friend SweepPlan planSweep(const Scenario& base, const std::vector<SweepAxis>& axes);
  Scenario base_;
  std::size_t size_ = 0;
  std::vector<std::size_t> strides_;  // combinations per step of each axis
  // When no axis changes which keys a scenario has (a kind), each axis's row and its
  // values, checked once; otherwise each combination applies its values as --set does.
  bool typed_ = false;
  std::vector<const KeyRow*> rows_;
  std::vector<std::vector<KeyValue>> values_;
};

// Builds the plan and checks the combinations; throws ScenarioError naming the first
// combination refused. Every value is checked against its key's rule; the rules between
// keys (δt ≤ T, the number of cycles, the delay lines) are checked for every combination
// of plans up to kCheckEveryCombination combinations and, beyond, for the combinations of
// each numeric axis's least and greatest value with every value of the other axes: those
// rules are monotone in each key, so a combination passes when those corners do.
inline constexpr std::size_t kCheckEveryCombination = 65536;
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
// `finished(c, metrics)`, when given, is called (serialised, before progress) for each
// combination as it finishes: a view can draw the cells as they come.
//
// Runs without events run a kernel's lanes at a time in lockstep (core/lockstep.h), the
// others singly; every row is the single run's, bit for bit. FPI_LOCKSTEP=off|sse2|avx2|avx512
// chooses the kernel.
SweepResult runSweep(const SweepPlan& plan, unsigned jobs, const std::function<void(std::size_t, std::size_t)>& progress,
                     const std::atomic<bool>* cancel = nullptr, SweepShard shard = {},
                     const std::function<void(std::size_t, const Metrics&)>& finished = {});

// sweep.csv: the swept keys (named as given), status, diverged_at_s, steps, the metrics,
// and the reason; one row per finished combination, in combination order.
std::string sweepCsv(const SweepPlan& plan, const SweepResult& result);

}  // namespace fpi
