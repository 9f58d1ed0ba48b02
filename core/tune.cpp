#include "core/tune.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <nlopt.hpp>

#include "core/keys.h"
#include "core/rules.h"

namespace fpi {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// What the search is handed for a point whose objective is +inf (a run that diverged): a
// finite value above any metric, so that DIRECT's hull and Subplex's comparisons and
// differences stay finite (tune.csv and tune.json keep +inf).
constexpr double kDivergedForSearch = 1e300;
// Local searches start from the best points not within this distance (in each normalised
// coordinate) of an earlier start or of where an earlier local search ended.
constexpr double kRestartRadius = 0.1;
// A local search's first step (normalised) and when it has converged.
constexpr double kLocalInitialStep = 0.1;
constexpr double kLocalTolerance = 1e-6;
// Calls of the search per point of the budget, at most: a search that only asks points
// it has seen (an integer key's plateau) ends there.
constexpr std::size_t kCallsPerPoint = 20;

// An error about one tuned key; the command line shows it after "--tune KEY".
ScenarioError tuneError(const std::string& key, const std::string& message) {
  return ScenarioError::about(key, message).within("--tune " + key);
}

double parseBound(const std::string& key, const std::string& text, const char* what) {
  double v = 0;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || res.ec != std::errc() || res.ptr != text.data() + text.size() || !std::isfinite(v))
    throw tuneError(key, std::string(what) + " must be a finite number, got '" + text + "'");
  return v;
}

// 17 significant digits, as sweep.csv and trajectory.csv; +inf as "inf".
std::string formatValue(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17);
  return std::string(buf, res.ptr);
}

// The value of a key at normalised coordinate x: LO + x·(HI − LO) within [LO, HI]; for an
// integer key the integers LO…HI share [0, 1] in equal parts (rounding LO − ½ + x·(HI − LO + 1)).
double valueAt(const TuneAxis& a, double x) {
  x = std::clamp(x, 0.0, 1.0);
  if (a.integer) {
    const double n = a.hi - a.lo + 1;
    return a.lo + std::min(std::floor(x * n), n - 1);
  }
  if (x >= 1.0) return a.hi;
  if (!std::isfinite(a.hi - a.lo)) return std::clamp(a.lo * (1.0 - x) + a.hi * x, a.lo, a.hi);  // ±1e308
  return std::clamp(a.lo + x * (a.hi - a.lo), a.lo, a.hi);
}

// Where a value lies in normalised coordinates (the middle of an integer's part).
double positionOf(const TuneAxis& a, double v) {
  if (a.integer) return (v - a.lo + 0.5) / (a.hi - a.lo + 1);
  if (!std::isfinite(a.hi - a.lo)) return (v / 2 - a.lo / 2) / (a.hi / 2 - a.lo / 2);
  return (v - a.lo) / (a.hi - a.lo);
}

std::string axisValues(const TuneSettings& settings, const std::vector<double>& values) {
  std::string out;
  for (std::size_t i = 0; i < settings.axes.size(); ++i)
    out += (out.empty() ? "" : " ") + settings.axes[i].key + "=" + formatNumber(values[i]);
  return out;
}

// The objective of a point from its variants' objectives; the worst variant (the first of
// the greatest).
std::pair<double, std::size_t> combine(const std::vector<double>& objectives, TuneRobust robust) {
  std::size_t worst = 0;
  double sum = 0.0;
  for (std::size_t v = 0; v < objectives.size(); ++v) {
    if (objectives[v] > objectives[worst]) worst = v;
    sum += objectives[v];
  }
  if (objectives.empty()) return {kInf, 0};
  if (robust == TuneRobust::Worst) return {objectives[worst], worst};
  return {std::isinf(sum) ? kInf : sum / static_cast<double>(objectives.size()), worst};
}

struct ObjectiveName {
  TuneObjective objective;
  const char* name;
  std::optional<double> Metrics::*member;
};
constexpr ObjectiveName kObjectives[] = {
    {TuneObjective::RmsError, "rms_error", &Metrics::rmsError},
    {TuneObjective::MaxAbsError, "max_abs_error", &Metrics::maxAbsError},
    {TuneObjective::Iae, "iae", &Metrics::iae},
    {TuneObjective::Ise, "ise", &Metrics::ise},
    {TuneObjective::RmsU, "rms_u", &Metrics::rmsU},
    {TuneObjective::MaxAbsU, "max_abs_u", &Metrics::maxAbsU},
    {TuneObjective::ControlEffort, "control_effort", &Metrics::controlEffort},
};

}  // namespace

TuneAxis parseTuneAxis(const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0) throw ScenarioError("--tune expects KEY=LO:HI, got '" + spec + "'");
  TuneAxis axis;
  axis.key = spec.substr(0, eq);
  if (!isScenarioKey(axis.key))
    throw unknownKeyError(axis.key, Scenario{}).withoutContext().within("--tune " + axis.key);
  const std::string rest = spec.substr(eq + 1);
  const auto colon = rest.find(':');
  if (colon == std::string::npos || rest.find(':', colon + 1) != std::string::npos)
    throw tuneError(axis.key, "a box is LO:HI, got '" + rest + "'");
  axis.loText = rest.substr(0, colon);
  axis.hiText = rest.substr(colon + 1);
  axis.lo = parseBound(axis.key, axis.loText, "LO");
  axis.hi = parseBound(axis.key, axis.hiText, "HI");
  if (!(axis.lo < axis.hi)) throw tuneError(axis.key, "LO must be less than HI, got " + rest);
  return axis;
}

TuneObjective parseTuneObjective(std::string_view name) {
  std::string valid;
  for (const auto& o : kObjectives) {
    if (name == o.name) return o.objective;
    valid += (valid.empty() ? "" : ", ") + std::string(o.name);
  }
  throw ScenarioError("--objective: unknown metric '" + std::string(name) + "' (valid: " + valid + ")");
}

std::string_view toString(TuneObjective o) {
  for (const auto& entry : kObjectives)
    if (entry.objective == o) return entry.name;
  return "rms_error";
}

double objectiveOf(const Metrics& m, TuneObjective o) {
  if (m.outcome.status != RunStatus::Ok) return kInf;
  for (const auto& entry : kObjectives)
    if (entry.objective == o) return (m.*entry.member).value_or(kInf);
  return kInf;
}

TuneRobust parseTuneRobust(std::string_view name) {
  if (name == "worst") return TuneRobust::Worst;
  if (name == "mean") return TuneRobust::Mean;
  throw ScenarioError("--robust must be worst or mean, got '" + std::string(name) + "'");
}

std::string_view toString(TuneRobust r) { return r == TuneRobust::Worst ? "worst" : "mean"; }

std::string_view toString(TunePhase p) {
  switch (p) {
    case TunePhase::Start: return "start";
    case TunePhase::Global: return "global";
    case TunePhase::Local: return "local";
  }
  return "global";
}

std::size_t globalBudget(std::size_t budget) { return (budget + 1) / 2; }

SweepPlan tuneVariants(const Scenario& s, const TuneSettings& settings) { return planSweep(s, settings.over); }

std::string variantName(const SweepPlan& variants, std::size_t v) {
  std::string name;
  for (std::size_t a = 0; a < variants.axes.size(); ++a)
    name += (name.empty() ? "" : " ") + variants.axes[a].key + "=" + variants.axes[a].values[variants.valueIndex(v, a)];
  return name;
}

Scenario tunedScenario(const Scenario& base, const TuneSettings& settings, const std::vector<double>& values) {
  Scenario s = base;
  for (std::size_t i = 0; i < settings.axes.size(); ++i) {
    const KeyRow* row = findKey(settings.axes[i].key, base);
    row->assign(s, checkedValue(*row, KeyValue(values[i])));
  }
  return s;
}

void checkTune(const Scenario& base, TuneSettings& settings) {
  if (settings.axes.empty()) throw ScenarioError("--tune needs at least one KEY=LO:HI");
  if (settings.budget < 1 || settings.budget > kMaxTuneBudget)  // as --budget and fpilab.tune refuse it
    throw ScenarioError("--budget must be an integer from 1 to " + std::to_string(kMaxTuneBudget) + ", got " +
                        std::to_string(settings.budget));
  if (settings.axes.size() > kMaxTuneKeys)
    throw ScenarioError("at most " + std::to_string(kMaxTuneKeys) + " keys can be tuned at once, got " +
                        std::to_string(settings.axes.size()));
  for (std::size_t i = 0; i < settings.axes.size(); ++i) {
    TuneAxis& a = settings.axes[i];
    for (std::size_t j = 0; j < i; ++j)
      if (settings.axes[j].key == a.key) throw tuneError(a.key, "given twice: give one box per key");
    for (const SweepAxis& o : settings.over)
      if (o.key == a.key) throw tuneError(a.key, "also varied by --over: a key is tuned or varied, not both");
    const KeyRow* row = findKey(a.key, base);
    if (!row) throw unknownKeyError(a.key, base).withoutContext().within("--tune " + a.key);
    if (row->type != ValueType::Number && row->type != ValueType::Integer)
      throw tuneError(a.key, a.key + " is not a number: it cannot be tuned");
    if (a.key == "seed") throw tuneError(a.key, "the seed chooses the noise: it cannot be tuned (vary it with --over)");
    a.integer = row->type == ValueType::Integer;
    try {
      a.lo = numberOf(checkedValue(*row, KeyValue(a.lo)));
      a.hi = numberOf(checkedValue(*row, KeyValue(a.hi)));
    } catch (const ScenarioError& e) {
      throw e.withoutContext().within("--tune " + a.key);
    }
    if ((row->rule == Rule::NonZero || row->rule == Rule::SignedUnitNonZero) && row->type == ValueType::Number &&
        a.lo < 0.0 && a.hi > 0.0)
      throw tuneError(a.key, "the box " + a.loText + ":" + a.hiText + " holds 0, which " + a.key + " must not be");
  }
  if (combinationCount(settings.over) > kMaxTuneVariants)
    throw ScenarioError("--over gives " + std::to_string(combinationCount(settings.over)) + " variants; at most " +
                        std::to_string(kMaxTuneVariants) + " are supported");
  // The variants at the scenario's own values, then every corner of the box with each.
  auto variantError = [](const ScenarioError& e) {
    const std::string prefix = "--sweep combination ";
    const std::string& c = e.context();
    return c.rfind(prefix, 0) == 0 ? c.substr(prefix.size()) : std::string();
  };
  try {
    tuneVariants(base, settings);
  } catch (const ScenarioError& e) {
    throw e.withoutContext().within("--over combination " + variantError(e));
  }
  const std::size_t n = settings.axes.size();
  for (std::size_t corner = 0; corner < (std::size_t{1} << n); ++corner) {
    std::vector<double> values(n);
    for (std::size_t i = 0; i < n; ++i) values[i] = corner >> i & 1 ? settings.axes[i].hi : settings.axes[i].lo;
    const std::string where = axisValues(settings, values);
    Scenario s;
    try {
      s = tunedScenario(base, settings, values);
      validate(s);
    } catch (const ScenarioError& e) {
      throw e.withoutContext().within("--tune corner " + where);
    }
    try {
      tuneVariants(s, settings);
    } catch (const ScenarioError& e) {
      throw e.withoutContext().within("--tune corner " + where + ", --over " + variantError(e));
    }
  }
}

namespace {

// The search: every point the optimisers ask goes through evaluate().
class Search {
 public:
  Search(const Scenario& base, const TuneSettings& settings, const std::function<void(const TuneResult&)>& progress,
         const std::atomic<bool>* cancel)
      : base_(base), settings_(settings), progress_(progress), cancel_(cancel) {}

  TuneResult run() {
    const std::size_t n = settings_.axes.size();
    // The scenario's own values first, when they lie in the box: the tune then never
    // reports a point worse than where it began.
    std::vector<double> ownPosition(n), ownValues(n);
    bool inside = true;
    for (std::size_t i = 0; i < n; ++i) {
      const TuneAxis& a = settings_.axes[i];
      ownValues[i] = numberOf(getKey(base_, a.key));
      inside = inside && ownValues[i] >= a.lo && ownValues[i] <= a.hi;
      ownPosition[i] = positionOf(a, std::clamp(ownValues[i], a.lo, a.hi));
    }
    cap_ = std::min(settings_.budget, globalBudget(settings_.budget));
    try {
      // The values themselves, not LO + x·(HI − LO) of their position, which may round.
      if (inside) evaluate(ownPosition, TunePhase::Start, ownValues);
      // The global phase: DIRECT-L (deterministic: no random numbers) over the box.
      nlopt::opt global(nlopt::GN_DIRECT_L, static_cast<unsigned>(n));
      optimise(global, std::vector<double>(n, 0.5), TunePhase::Global);
      // The local phase: Subplex from the best points, one after another.
      cap_ = settings_.budget;
      localPhase();
    } catch (const nlopt::forced_stop&) {
    }
    if (result_.interrupted) result_.stopReason = "interrupted";
    else if (result_.stopReason.empty()) result_.stopReason = "budget";
    return std::move(result_);
  }

 private:
  // Runs an optimiser from x0 until it converges, the phase's cap is reached or it fails.
  void optimise(nlopt::opt& opt, std::vector<double> x, TunePhase phase) {
    const auto n = static_cast<unsigned>(x.size());
    opt.set_lower_bounds(std::vector<double>(n, 0.0));
    opt.set_upper_bounds(std::vector<double>(n, 1.0));
    opt.set_maxeval(static_cast<int>(std::min<std::size_t>(kCallsPerPoint * (cap_ + 1), 1'000'000'000)));
    phase_ = phase;
    opt.set_min_objective(&Search::objective, this);
    double f = 0.0;
    try {
      opt.optimize(x, f);
    } catch (const nlopt::forced_stop&) {
      if (result_.interrupted || result_.evaluations.size() >= settings_.budget) throw;
    } catch (const nlopt::roundoff_limited&) {
    } catch (const std::runtime_error&) {  // NLopt's failure: this search ends, the tune goes on
    } catch (const std::invalid_argument&) {  // NLopt refused a step of its own: the same
    }
    lastEnd_ = x;
  }

  void localPhase() {
    std::vector<std::vector<double>> visited;  // the starts and ends of the local searches
    bool globalResumed = false;
    const std::size_t n = settings_.axes.size();
    while (result_.evaluations.size() < settings_.budget) {
      // The best evaluation not near an earlier start or end (the first of equal objectives).
      std::vector<std::size_t> order(result_.evaluations.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return result_.evaluations[a].objective < result_.evaluations[b].objective;
      });
      std::optional<std::size_t> start;
      for (std::size_t i : order) {
        const auto& p = result_.evaluations[i].position;
        if (std::isinf(result_.evaluations[i].objective)) break;
        const bool near = std::any_of(visited.begin(), visited.end(), [&](const std::vector<double>& q) {
          for (std::size_t k = 0; k < n; ++k)
            if (std::abs(p[k] - q[k]) > kRestartRadius) return false;
          return true;
        });
        if (!near) {
          start = i;
          break;
        }
      }
      if (!start && !globalResumed) {
        // No point left to start from (all diverged, or all near a start or an end) with
        // budget left: the global phase goes on with the rest of it, once.
        globalResumed = true;
        nlopt::opt global(nlopt::GN_DIRECT_L, static_cast<unsigned>(n));
        optimise(global, std::vector<double>(n, 0.5), TunePhase::Global);
        continue;
      }
      if (!start) {
        result_.stopReason = "converged";
        return;
      }
      const std::vector<double> x0 = result_.evaluations[*start].position;
      visited.push_back(x0);
      ++result_.localStarts;
      nlopt::opt local(nlopt::LN_SBPLX, static_cast<unsigned>(n));
      local.set_initial_step(kLocalInitialStep);
      local.set_xtol_abs(kLocalTolerance);
      optimise(local, x0, TunePhase::Local);
      visited.push_back(lastEnd_);
    }
  }

  static double objective(const std::vector<double>& x, std::vector<double>& /*grad*/, void* data) {
    return static_cast<Search*>(data)->evaluate(x, static_cast<Search*>(data)->phase_);
  }

  // The point at position x (its values, unless given), from the cache or run.
  double evaluate(const std::vector<double>& x, TunePhase phase, std::vector<double> values = {}) {
    if (cancel_ && cancel_->load()) {
      result_.interrupted = true;
      throw nlopt::forced_stop();
    }
    const std::size_t n = settings_.axes.size();
    if (values.empty()) {
      values.resize(n);
      for (std::size_t i = 0; i < n; ++i) values[i] = valueAt(settings_.axes[i], x[i]);
    }
    if (const auto seen = cache_.find(values); seen != cache_.end()) {
      ++result_.repeats;
      return forSearch(result_.evaluations[seen->second].objective);
    }
    if (result_.evaluations.size() >= cap_) throw nlopt::forced_stop();

    TuneEvaluation e;
    e.phase = phase;
    e.position = x;
    e.values = values;
    // Valid: checkTune checked the corners of the box with every variant.
    const SweepPlan variants = tuneVariants(tunedScenario(base_, settings_, values), settings_);
    const SweepResult r = runSweep(variants, settings_.jobs, {}, cancel_);
    if (r.cancelled) {
      result_.interrupted = true;
      throw nlopt::forced_stop();
    }
    std::vector<double> objectives;
    for (const Metrics& m : r.metrics) objectives.push_back(objectiveOf(m, settings_.objective));
    e.variants = r.metrics;
    std::tie(e.objective, e.worst) = combine(objectives, settings_.robust);

    cache_.emplace(values, result_.evaluations.size());
    result_.runs += variants.size();
    if (phase == TunePhase::Local) ++result_.localEvaluations;
    else ++result_.globalEvaluations;
    // A diverged point (objective +inf) is never the best: a tune in which every point
    // diverged has none, and writes no best.json.
    if (std::isfinite(e.objective) && (!result_.best || e.objective < result_.evaluations[*result_.best].objective))
      result_.best = result_.evaluations.size();
    result_.evaluations.push_back(std::move(e));
    if (progress_) progress_(result_);
    return forSearch(result_.evaluations.back().objective);
  }

  static double forSearch(double objective) { return std::isinf(objective) ? kDivergedForSearch : objective; }

  const Scenario& base_;
  const TuneSettings& settings_;
  const std::function<void(const TuneResult&)>& progress_;
  const std::atomic<bool>* cancel_;
  TuneResult result_;
  std::map<std::vector<double>, std::size_t> cache_;  // values → the evaluation that ran them
  std::size_t cap_ = 0;                               // the evaluations the phase may reach
  TunePhase phase_ = TunePhase::Global;
  std::vector<double> lastEnd_;  // where the last search ended
};

}  // namespace

TuneResult runTune(const Scenario& base, const TuneSettings& settings,
                   const std::function<void(const TuneResult&)>& progress, const std::atomic<bool>* cancel) {
  TuneSettings checked = settings;
  checkTune(base, checked);
  // DIRECT-L and Subplex draw no random numbers; seeding NLopt's generator from the
  // scenario keeps a tune repeatable should a randomised phase be chosen.
  nlopt::srand(base.seed);
  return Search(base, checked, progress, cancel).run();
}

std::string tuneCsv(const Scenario& base, const TuneSettings& settings, const TuneResult& result) {
  const SweepPlan variants = tuneVariants(base, settings);
  const bool over = !settings.over.empty();
  const std::string metric(toString(settings.objective));
  std::string out = "evaluation,phase";
  for (const auto& a : settings.axes) out += "," + a.key;
  out += ",objective";
  if (over) out += ",worst";
  for (std::size_t v = 0; v < variants.size(); ++v) {
    const std::string suffix = over ? "[" + variantName(variants, v) + "]" : "";
    out += "," + metric + suffix + ",status" + suffix;
  }
  out += "\n";
  for (std::size_t i = 0; i < result.evaluations.size(); ++i) {
    const TuneEvaluation& e = result.evaluations[i];
    out += std::to_string(i + 1) + "," + std::string(toString(e.phase));
    for (double v : e.values) out += "," + formatNumber(v);
    out += "," + formatValue(e.objective);
    if (over) out += "," + variantName(variants, e.worst);
    for (const Metrics& m : e.variants)
      out += "," + formatValue(objectiveOf(m, settings.objective)) + "," + std::string(toString(m.outcome.status));
    out += "\n";
  }
  return out;
}

std::string tuneJson(const Scenario& base, const TuneSettings& settings, const TuneResult& result) {
  using Json = nlohmann::ordered_json;
  const SweepPlan variants = tuneVariants(base, settings);
  auto number = [](double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); };
  auto point = [&](std::size_t i) {
    const TuneEvaluation& e = result.evaluations[i];
    Json p;
    p["evaluation"] = i + 1;
    p["phase"] = toString(e.phase);
    Json values = Json::object();
    for (std::size_t k = 0; k < settings.axes.size(); ++k) {
      if (settings.axes[k].integer) values[settings.axes[k].key] = static_cast<std::uint64_t>(e.values[k]);
      else values[settings.axes[k].key] = e.values[k];
    }
    p["values"] = values;
    p["objective"] = number(e.objective);
    if (!settings.over.empty()) p["worst_variant"] = variantName(variants, e.worst);
    Json list = Json::array();
    for (std::size_t v = 0; v < e.variants.size(); ++v) {
      Json entry;
      if (!settings.over.empty()) {
        entry["variant"] = variantName(variants, v);
        Json set = Json::object();
        for (std::size_t a = 0; a < variants.axes.size(); ++a) {
          const std::string& text = variants.axes[a].values[variants.valueIndex(v, a)];
          Json parsed = Json::parse(text, nullptr, false);
          set[variants.axes[a].key] = parsed.is_discarded() ? Json(text) : parsed;
        }
        entry["set"] = set;
      }
      entry["objective"] = number(objectiveOf(e.variants[v], settings.objective));
      entry["metrics"] = Json::parse(metricsToJson(e.variants[v]));
      list.push_back(entry);
    }
    p["variants"] = list;
    return p;
  };
  Json j;
  j["objective"] = toString(settings.objective);
  if (!settings.over.empty()) j["robust"] = toString(settings.robust);
  Json keys = Json::object();
  for (const auto& a : settings.axes) {
    Json box;
    box["lo"] = a.integer ? Json(static_cast<std::uint64_t>(a.lo)) : Json(a.lo);
    box["hi"] = a.integer ? Json(static_cast<std::uint64_t>(a.hi)) : Json(a.hi);
    box["integer"] = a.integer;
    keys[a.key] = box;
  }
  j["keys"] = keys;
  if (!settings.over.empty()) {
    Json over = Json::object();
    for (const auto& a : settings.over) over[a.key] = a.values;
    j["over"] = over;
  }
  j["budget"] = settings.budget;
  j["evaluations"] = result.evaluations.size();
  j["global_evaluations"] = result.globalEvaluations;
  j["local_evaluations"] = result.localEvaluations;
  j["local_starts"] = result.localStarts;
  j["repeats"] = result.repeats;
  j["runs"] = result.runs;
  j["stop_reason"] = result.stopReason;
  j["best"] = result.best ? point(*result.best) : Json(nullptr);
  if (!result.evaluations.empty() && result.evaluations.front().phase == TunePhase::Start) j["start"] = point(0);
  return j.dump(2) + "\n";
}

}  // namespace fpi
