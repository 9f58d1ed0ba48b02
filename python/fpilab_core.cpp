// fpilab._core: the Python face of the core library (no Qt). Scenarios come in as JSON text
// or a preset's name (fpilab/__init__.py turns dicts into JSON); runs and sweeps compute
// without the GIL, checking for Ctrl+C now and then; errors of the scenario become
// fpilab.ScenarioError (a ValueError) worded for Python from ScenarioError's parts.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <charconv>
#include <atomic>
#include <chrono>
#include <thread>
#include <limits>
#include <tuple>
#include <utility>
#include <vector>

#include "core/channels.h"
#include "core/keys.h"
#include "core/metrics.h"
#include "core/presets.h"
#include "core/run.h"
#include "core/scenario.h"
#include "core/sweep.h"
#include "core/sweep_parts.h"
#include "core/tune.h"

namespace py = pybind11;

namespace {

using namespace fpi;
using Clock = std::chrono::steady_clock;

// How often a computation looks for Ctrl+C (it takes the GIL for that).
constexpr auto kSignalCheckEvery = std::chrono::milliseconds(100);
// At most this many combinations (each keeps its metrics and its sweep.csv row).
constexpr std::uint64_t kMaxCombinations = 10'000'000;

PyObject* gScenarioError = nullptr;

py::object jsonLoads(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

// A refused value as Python writes it: the core writes JSON (true, null, "pendulum").
std::string pythonValue(const std::string& got) {
  try {
    return py::repr(jsonLoads(got)).cast<std::string>();
  } catch (const py::error_already_set&) {
    return got;  // not JSON: "'abc'" as the user wrote it, or a phrase
  }
}

// Python's wording of a core error: "KEY must be RULE, got VALUE" or the message alone,
// without the command line's context ("--set KEY=VALUE: ", "--sweep combination …: ").
void raiseScenarioError(const ScenarioError& e) {
  const std::string got = e.rule().empty() ? e.got() : pythonValue(e.got());
  std::string rule = e.rule();
  for (const KeyRow& row : keyTable())
    if (row.type == ValueType::Boolean && ruleOf(row) == rule) rule = "True or False";  // Python's spelling
  const std::string message = rule.empty() ? e.detail() : e.key() + " must be " + rule + ", got " + got;
  py::object error = py::reinterpret_borrow<py::object>(gScenarioError)(message);
  error.attr("key") = e.key().empty() ? py::object(py::none()) : py::object(py::str(e.key()));
  error.attr("rule") = rule.empty() ? py::object(py::none()) : py::object(py::str(rule));
  error.attr("got") = e.rule().empty() ? py::object(py::none()) : py::object(py::str(got));
  PyErr_SetObject(gScenarioError, error.ptr());
}

// JSON text or a preset's name.
Scenario resolveScenario(const std::string& text) {
  if (findPreset(text)) return presetScenario(text);
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && (text[first] == '{' || text[first] == '[')) return scenarioFromJson(text);
  return presetScenario(text);  // refuses it, naming the valid presets
}

py::object scenarioDict(const Scenario& s) { return jsonLoads(scenarioToJson(s)); }

bool onMainThread() {
  const py::module_ threading = py::module_::import("threading");
  return threading.attr("current_thread")().is(threading.attr("main_thread")());
}

// Looks for Ctrl+C from a computation that runs without the GIL: only the main thread
// handles signals, so other threads never look.
class SignalWatch {
 public:
  SignalWatch() : active_(onMainThread()), next_(Clock::now() + kSignalCheckEvery) {}
  // True when a signal handler raised (the exception is then set); call without the GIL.
  bool interrupted() {
    if (!active_ || Clock::now() < next_) return false;
    next_ = Clock::now() + kSignalCheckEvery;
    py::gil_scoped_acquire gil;
    return PyErr_CheckSignals() != 0;
  }

 private:
  bool active_;
  Clock::time_point next_;
};

py::array_t<double> toNumpy(std::vector<double>&& column) {
  auto* owned = new std::vector<double>(std::move(column));
  py::capsule owner(owned, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  return py::array_t<double>(static_cast<py::ssize_t>(owned->size()), owned->data(), owner);
}

py::object optionalFloat(const std::optional<double>& v) {
  return v ? py::object(py::float_(*v)) : py::object(py::none());
}

py::dict run(const std::string& scenarioText, bool keepTrajectory) {
  const Scenario s = resolveScenario(scenarioText);
  std::array<std::vector<double>, kChannelCount> columns;
  Metrics metrics;
  std::atomic<bool> cancel{false};  // set when Ctrl+C raised KeyboardInterrupt
  {
    SignalWatch signals;
    py::gil_scoped_release nogil;
    if (keepTrajectory)
      for (auto& c : columns) c.reserve(static_cast<std::size_t>(std::min<std::int64_t>(s.cycleCount(), 1 << 20)));
    std::uint64_t rows = 0;
    metrics = runScenario(
        s,
        [&](const Sample& row) {
          if (keepTrajectory)
            for (std::size_t k = 0; k < kChannelCount; ++k) columns[k].push_back(row.values[k]);
          if ((++rows & 0x3fff) == 0 && signals.interrupted()) cancel = true;
        },
        &cancel);
  }
  if (cancel) throw py::error_already_set();

  py::dict trajectory;
  if (keepTrajectory)
    for (std::size_t k = 0; k < kChannelCount; ++k)
      trajectory[py::str(std::string(kChannels[k].csvName))] = toNumpy(std::move(columns[k]));
  py::dict out;
  out["status"] = std::string(toString(metrics.outcome.status));
  out["steps"] = metrics.outcome.steps;
  out["diverged_at_s"] = optionalFloat(metrics.outcome.divergedAt_s);
  out["reason"] = metrics.outcome.status == RunStatus::Diverged ? py::object(py::str(metrics.outcome.reason))
                                                                 : py::object(py::none());
  out["metrics"] = jsonLoads(metricsToJson(metrics));
  out["trajectory"] = std::move(trajectory);
  out["scenario"] = scenarioDict(s);
  return out;
}

std::vector<SweepAxis> toAxes(const std::vector<std::pair<std::string, std::vector<std::string>>>& axes) {
  std::vector<SweepAxis> out;
  for (const auto& [key, values] : axes) out.push_back({key, values});
  return out;
}

SweepPlan plan(const Scenario& base, const std::vector<SweepAxis>& axes) {
  const std::uint64_t count = combinationCount(axes);
  if (count > kMaxCombinations)
    throw ScenarioError("the sweep has " + std::to_string(count) + " combinations; at most " +
                        std::to_string(kMaxCombinations) + " are supported");
  return planSweep(base, axes);
}

// Runs `shard` of the plan on `jobs` threads without the GIL; raises KeyboardInterrupt
// when Ctrl+C stopped it.
SweepResult runPlan(const SweepPlan& p, unsigned jobs, SweepShard shard) {
  SweepResult result;
  std::atomic<bool> cancel{false};  // set when Ctrl+C raised KeyboardInterrupt
  {
    SignalWatch signals;
    const auto caller = std::this_thread::get_id();
    py::gil_scoped_release nogil;
    result = runSweep(
        p, jobs,
        [&](std::size_t, std::size_t) {
          if (std::this_thread::get_id() == caller && signals.interrupted()) cancel = true;
        },
        &cancel, shard);
  }
  if (cancel) throw py::error_already_set();
  return result;
}

// A swept value as the table of keys types it (3, 0.5, True, "PD"); the text where no row knows the key.
py::object sweptValue(const Scenario& base, const std::string& key, const std::string& text) {
  const KeyRow* row = findKey(key, base);
  if (!row)
    for (const KeyRow& r : keyTable())
      if (r.key == key) {
        row = &r;
        break;
      }
  if (row && row->type != ValueType::List) {
    try {
      const KeyValue v = parseValue(*row, text);
      if (const bool* b = std::get_if<bool>(&v)) return py::bool_(*b);
      if (const double* d = std::get_if<double>(&v)) return py::float_(*d);
      if (const auto* u = std::get_if<std::uint64_t>(&v)) return py::int_(*u);
      return py::str(std::get<std::string>(v));
    } catch (const ScenarioError&) {
    }
  }
  return py::str(text);
}

// A number of sweep.csv (17 significant digits: the double itself); None for an empty cell.
py::object numberOrNone(const std::string& cell) {
  if (cell.empty()) return py::none();
  double v = 0;
  std::from_chars(cell.data(), cell.data() + cell.size(), v);
  return py::float_(v);
}

// sweep.csv's rows as dicts: the swept keys typed, the metrics as floats, missing cells None.
py::list rows(const std::string& csv, const Scenario& base, const std::vector<SweepAxis>& axes) {
  py::list out;
  std::size_t begin = csv.find('\n');
  if (begin == std::string::npos) return out;
  std::vector<std::string> names;
  {
    const std::string header = csv.substr(0, begin);
    std::size_t i = 0;
    for (;;) {
      const auto comma = header.find(',', i);
      names.push_back(header.substr(i, comma == std::string::npos ? std::string::npos : comma - i));
      if (comma == std::string::npos) break;
      i = comma + 1;
    }
  }
  const std::size_t n = axes.size();
  for (++begin; begin < csv.size();) {
    const auto end = csv.find('\n', begin);
    const std::vector<std::string> cells =
        sweepCsvCells(std::string_view(csv).substr(begin, end - begin), n);
    begin = end == std::string::npos ? csv.size() : end + 1;
    py::dict row;
    for (std::size_t a = 0; a < n; ++a) row[py::str(names[a])] = sweptValue(base, axes[a].key, cells[a]);
    row[py::str(names[n])] = cells[n];
    row[py::str(names[n + 1])] = numberOrNone(cells[n + 1]);
    std::int64_t steps = 0;
    std::from_chars(cells[n + 2].data(), cells[n + 2].data() + cells[n + 2].size(), steps);
    row[py::str(names[n + 2])] = py::int_(steps);
    for (std::size_t k = n + 3; k < n + 10; ++k) row[py::str(names[k])] = numberOrNone(cells[k]);
    row[py::str(names[n + 10])] = cells[n + 10].empty() ? py::object(py::none()) : py::object(py::str(cells[n + 10]));
    out.append(std::move(row));
  }
  return out;
}

using AxesArg = std::vector<std::pair<std::string, std::vector<std::string>>>;

// The plan, built without the GIL (a large one takes a while).
SweepPlan planWithoutGil(const Scenario& base, const std::vector<SweepAxis>& axes) {
  py::gil_scoped_release nogil;
  return plan(base, axes);
}

py::list sweep(const std::string& scenarioText, const AxesArg& axesArg, unsigned jobs) {
  const Scenario base = resolveScenario(scenarioText);
  const std::vector<SweepAxis> axes = toAxes(axesArg);
  const SweepPlan p = planWithoutGil(base, axes);
  const SweepResult result = runPlan(p, jobs, {});
  return rows(sweepCsv(p, result), base, axes);
}

std::uint64_t checkSweep(const std::string& scenarioText, const AxesArg& axesArg) {
  const std::vector<SweepAxis> axes = toAxes(axesArg);
  planWithoutGil(resolveScenario(scenarioText), axes);
  return combinationCount(axes);
}

std::string sweepPart(const std::string& scenarioText, const AxesArg& axesArg, std::uint64_t index, std::uint64_t count,
                      unsigned jobs) {
  if (count < 1 || index >= count)
    throw py::value_error("a shard is K of N with 0 <= K < N, got " + std::to_string(index) + " of " +
                          std::to_string(count));
  const Scenario base = resolveScenario(scenarioText);
  const std::vector<SweepAxis> axes = toAxes(axesArg);
  const SweepPlan p = planWithoutGil(base, axes);
  const SweepShard shard{index, count};
  const SweepResult result = runPlan(p, jobs, shard);
  return sweepPartCsv(base, axes, p, result, shard);
}

py::list mergeParts(const std::vector<std::string>& texts) {
  MergedSweep merged;
  {
    py::gil_scoped_release nogil;
    std::vector<SweepPart> parts;
    for (std::size_t i = 0; i < texts.size(); ++i) parts.push_back(parseSweepPart(texts[i], "part " + std::to_string(i)));
    merged = mergeSweepParts(parts);
  }
  return rows(merged.csv, merged.base, merged.plan.axes);
}

using RangesArg = std::vector<std::tuple<std::string, std::string, std::string>>;

// A number of tune.csv as Python reads it: a float (inf for +inf).
double csvNumber(const std::string& cell) {
  if (cell == "inf") return std::numeric_limits<double>::infinity();
  double v = 0;
  std::from_chars(cell.data(), cell.data() + cell.size(), v);
  return v;
}

// The tune of core/tune.h: ranges (key, LO, HI as texts), the variants' axes, the objective,
// the budget, worst or mean, threads. Runs without the GIL; Ctrl+C stops it with
// KeyboardInterrupt. Returns tune.json as a dict, tune.csv's columns (texts and floats) and
// best.json as a dict.
py::dict tune(const std::string& scenarioText, const RangesArg& ranges, const AxesArg& over,
              const std::string& objective, std::size_t budget, const std::string& robust, unsigned jobs) {
  const Scenario base = resolveScenario(scenarioText);
  TuneSettings t;
  for (const auto& [key, lo, hi] : ranges) t.axes.push_back(parseTuneAxis(key + "=" + lo + ":" + hi));
  t.over = toAxes(over);
  t.objective = parseTuneObjective(objective);
  t.robust = parseTuneRobust(robust);
  t.budget = budget;
  t.jobs = jobs;
  checkTune(base, t);
  TuneResult result;
  std::atomic<bool> cancel{false};  // set when Ctrl+C raised KeyboardInterrupt
  {
    SignalWatch signals;
    py::gil_scoped_release nogil;
    result = runTune(
        base, t, [&](const TuneResult&) {
          if (signals.interrupted()) cancel = true;
        },
        &cancel);
  }
  if (cancel) throw py::error_already_set();

  // tune.csv's columns, in its order: the texts of the phases, statuses and worst
  // variants, the numbers as floats.
  const std::string csv = tuneCsv(base, t, result);
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> cells;
  std::size_t begin = 0;
  for (bool first = true; begin < csv.size(); first = false) {
    const std::size_t end = csv.find('\n', begin);
    std::vector<std::string> row;
    for (std::size_t at = begin;;) {
      const std::size_t comma = csv.find(',', at);
      if (comma == std::string::npos || comma > end) {
        row.push_back(csv.substr(at, end - at));
        break;
      }
      row.push_back(csv.substr(at, comma - at));
      at = comma + 1;
    }
    if (first) header = std::move(row);
    else cells.push_back(std::move(row));
    begin = end + 1;
  }
  py::dict columns;
  for (std::size_t c = 0; c < header.size(); ++c) {
    const bool text = header[c] == "phase" || header[c] == "worst" || header[c].rfind("status", 0) == 0;
    py::list values;
    for (const auto& row : cells) {
      if (text) values.append(py::str(row[c]));
      else values.append(py::float_(csvNumber(row[c])));
    }
    columns[py::str(header[c])] = std::move(values);
  }
  py::dict out;
  out["summary"] = jsonLoads(tuneJson(base, t, result));
  out["columns"] = std::move(columns);
  out["scenario"] = result.best ? scenarioDict(tunedScenario(base, t, result.evaluations[*result.best].values))
                                : py::object(py::none());
  return out;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "The core of FPI Lab: runs and sweeps of the fixed point iteration-based adaptive controller.";

  gScenarioError = PyErr_NewExceptionWithDoc(
      "fpilab.ScenarioError",
      "A scenario, a key or a value that FPI Lab refuses (a ValueError). Its attributes: key (the dotted key, or "
      "None), rule (what the value must be, or None) and got (the refused value, or None).",
      PyExc_ValueError, nullptr);
  m.attr("ScenarioError") = py::reinterpret_borrow<py::object>(gScenarioError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ScenarioError& e) {
      raiseScenarioError(e);
    } catch (const SweepMergeError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  m.def("run", &run, py::arg("scenario"), py::arg("trajectory"),
        "Runs a scenario (JSON text or a preset's name); returns the fields of fpilab.Result.");
  m.def(
      "presets",
      [] {
        std::vector<std::string> names;
        for (const Preset& p : presets()) names.push_back(p.name);
        return names;
      },
      "The presets' names.");
  m.def(
      "preset_descriptions",
      [] {
        py::dict out;
        for (const Preset& p : presets()) out[py::str(p.name)] = p.description;
        return out;
      },
      "Each preset's one-line description.");
  m.def(
      "scenario", [](const std::string& text) { return scenarioDict(resolveScenario(text)); }, py::arg("scenario"),
      "The whole effective scenario (every key of its kinds) as a dict.");
  m.def(
      "twin", [](const std::string& text) { return scenarioDict(twinOf(resolveScenario(text))); },
      py::arg("scenario"), "The scenario with the other controller, as a dict.");
  m.def("sweep", &sweep, py::arg("scenario"), py::arg("axes"), py::arg("jobs"),
        "Every combination of the axes' values (JSON texts) on `jobs` threads (0: the cores); sweep.csv's rows.");
  m.def("check_sweep", &checkSweep, py::arg("scenario"), py::arg("axes"),
        "Plans the sweep (refusing what the sweep would refuse); returns its number of combinations.");
  m.def("sweep_part", &sweepPart, py::arg("scenario"), py::arg("axes"), py::arg("index"), py::arg("count"),
        py::arg("jobs"), "Runs shard `index` of `count` of the sweep; returns its part (sweep.part-K-of-N.csv's text).");
  m.def("merge_parts", &mergeParts, py::arg("parts"),
        "Joins the parts of one sweep (their texts) into sweep.csv's rows; refuses missing, duplicated or foreign parts.");
  m.def("tune", &tune, py::arg("scenario"), py::arg("ranges"), py::arg("over"), py::arg("objective"), py::arg("budget"),
        py::arg("robust"), py::arg("jobs"),
        "The tune of fpisim --tune: tune.json as a dict, tune.csv's columns and best.json as a dict.");
  std::vector<std::string> columns;
  for (const ChannelInfo& c : kChannels) columns.emplace_back(c.csvName);
  m.attr("columns") = columns;
}
