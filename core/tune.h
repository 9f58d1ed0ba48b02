#pragma once
// Tuning (README, "Tuning"): the values of some numeric keys, each within a box LO…HI, that
// give the smallest objective, a metric of metrics.json, for one scenario or for a family of
// variants of it (the worst variant's objective, or their mean). The box is searched in
// normalised coordinates [0, 1]ⁿ by NLopt: first the scenario's own values (when inside the
// box), then a global phase (DIRECT-L) on half the budget, then local derivative-free
// searches (Subplex) started from the best points found so far, one after another, until
// the budget is spent (when no point is left to start from, DIRECT-L goes on once). Integer keys are rounded to the nearest integer, and a point asked
// again is answered from what it gave the first time, at no cost.
//
// A point is one run of each variant; the variants of a point are a small sweep
// (core/sweep.h): run in parallel and in lockstep where they qualify, each run equal to the
// single run of its scenario bit for bit. So a tune is deterministic: the same settings
// give the same points in the same order, whatever the number of threads.

#include <atomic>
#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/metrics.h"
#include "core/scenario.h"
#include "core/sweep.h"

namespace fpi {

// One tuned key and its box: KEY=LO:HI.
struct TuneAxis {
  std::string key;
  std::string loText, hiText;  // as written
  double lo = 0.0, hi = 0.0;
  bool integer = false;  // an integer key, searched on the integers LO…HI (set by checkTune)
};

// KEY=LO:HI with two finite numbers LO < HI and a known key; throws ScenarioError naming
// the problem. Whether the key can be tuned in a scenario is checkTune's.
TuneAxis parseTuneAxis(const std::string& spec);

// The metrics of metrics.json a tune may minimise.
enum class TuneObjective { RmsError, MaxAbsError, Iae, Ise, RmsU, MaxAbsU, ControlEffort };
// "rms_error", … as metrics.json names them; throws ScenarioError for another name (naming
// --objective).
TuneObjective parseTuneObjective(std::string_view name);
std::string_view toString(TuneObjective o);
// The objective of one run: the metric of a run that ended ok, +inf for a run that diverged
// (or stopped) and where no cycle counted.
double objectiveOf(const Metrics& m, TuneObjective o);

// How the variants of a point make its objective.
enum class TuneRobust { Worst, Mean };
// "worst", "mean"; throws ScenarioError for another name.
TuneRobust parseTuneRobust(std::string_view name);
std::string_view toString(TuneRobust r);

// The most keys tuned at once, and the most variants of a point.
inline constexpr std::size_t kMaxTuneKeys = 10;
inline constexpr std::size_t kMaxTuneVariants = 1000;
inline constexpr std::size_t kMaxTuneBudget = 1'000'000;
inline constexpr std::size_t kDefaultTuneBudget = 300;

struct TuneSettings {
  std::vector<TuneAxis> axes;
  std::vector<SweepAxis> over;  // the variants: every combination of these values (none: the scenario alone)
  TuneObjective objective = TuneObjective::RmsError;
  TuneRobust robust = TuneRobust::Worst;
  std::size_t budget = kDefaultTuneBudget;  // distinct points evaluated, each one run per variant
  unsigned jobs = 0;                        // threads for the variants of a point (0: the number of cores)
};

// Checks the settings against the scenario, before anything runs: every tuned key a number
// or integer of the scenario's kinds other than the seed, not also varied by --over, its LO
// and HI within the key's rule (integers for an integer key; a box that holds 0 for a key
// that must not be 0 is refused), and the scenario valid with every variant at every
// corner of the box (the rules between keys are monotone in each, so the whole box is
// then valid). Sets each axis's `integer`. Throws ScenarioError naming the value.
void checkTune(const Scenario& base, TuneSettings& settings);

enum class TunePhase { Start, Global, Local };
std::string_view toString(TunePhase p);

struct TuneEvaluation {
  TunePhase phase = TunePhase::Global;
  std::vector<double> position;   // in [0, 1]ⁿ, as the search asked
  std::vector<double> values;     // the keys' values as run (integer keys rounded)
  std::vector<Metrics> variants;  // one per variant, in the order of the variants' plan
  double objective = std::numeric_limits<double>::infinity();
  std::size_t worst = 0;  // the variant with the greatest objective (the first of equals)
};

struct TuneResult {
  std::vector<TuneEvaluation> evaluations;  // distinct points, in the order they were run
  std::optional<std::size_t> best;          // the first evaluation of the least objective
  std::size_t repeats = 0;                  // points asked again, answered from the first evaluation
  std::size_t globalEvaluations = 0, localEvaluations = 0, localStarts = 0;
  std::size_t runs = 0;    // evaluations × variants
  std::string stopReason;  // "budget", "converged" or "interrupted"
  bool interrupted = false;
};

// The variants of a tune: the --over combinations of the scenario (one, the scenario itself,
// without --over). Valid after checkTune.
SweepPlan tuneVariants(const Scenario& s, const TuneSettings& settings);
// A variant's name: "plant.m=1.5 seed=2", or "" for the scenario alone.
std::string variantName(const SweepPlan& variants, std::size_t v);

// The scenario with the tuned keys set to `values` (as TuneEvaluation::values holds them).
Scenario tunedScenario(const Scenario& base, const TuneSettings& settings, const std::vector<double>& values);

// The budget of the global phase: half the budget, rounded up (the start point counts
// towards it).
std::size_t globalBudget(std::size_t budget);

// Runs the tune (checkTune first). `progress(result)` is called after each new point; once
// *cancel is true no new point starts, the point in hand is dropped and the result so far
// is returned (stopReason "interrupted").
TuneResult runTune(const Scenario& base, const TuneSettings& settings,
                   const std::function<void(const TuneResult&)>& progress = {},
                   const std::atomic<bool>* cancel = nullptr);

// tune.csv: one row per evaluation in order: evaluation, phase, the tuned keys (as given),
// objective, worst (the worst variant's name, with --over), then per variant its metric
// and status ("<metric>[<variant>]", "status[<variant>]"; without --over "<metric>" and
// "status"). Numbers with 17 significant digits (keys' values: the shortest text that reads
// back), +inf as "inf".
std::string tuneCsv(const Scenario& base, const TuneSettings& settings, const TuneResult& result);
// tune.json: the settings, the best point, its objective, each variant's metrics there and
// which is the worst, the evaluations and runs used and the stop reason.
std::string tuneJson(const Scenario& base, const TuneSettings& settings, const TuneResult& result);

}  // namespace fpi
