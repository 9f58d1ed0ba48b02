#include "core/sweep.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <mutex>
#include <optional>
#include <thread>

#include "core/keys.h"
#include "core/lockstep.h"
#include "core/run.h"

namespace fpi {

namespace {

// Metrics in sweep.csv: 17 significant digits, as in trajectory.csv.
std::string formatValue(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17);
  return std::string(buf, res.ptr);
}

// Swept values: the shortest text that reads back to the same double ("0.1", not
// "0.10000000000000001"), so that the column shows the value the run used.
std::string formatSweptValue(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

// An error about the values of one swept key; the command line shows it after "--sweep KEY"
// (or the option that took the axis: "--over KEY").
ScenarioError sweepError(const std::string& option, const std::string& key, const std::string& message) {
  return ScenarioError::about(key, message).within(option + " " + key);
}

double parseNumber(const std::string& option, const std::string& key, const std::string& text, const char* what) {
  double v = 0;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || res.ec != std::errc() || res.ptr != text.data() + text.size() || !std::isfinite(v))
    throw sweepError(option, key, std::string(what) + " must be a finite number, got '" + text + "'");
  return v;
}

// The exponent written after the 'e' at `e` (0 without one), limited to ±100000: a finite
// number that parsed has a larger one only when it is 0 ("0e-99999999999"), and beyond that
// the places it implies change nothing but the time spent on them.
int exponentOf(const std::string& text, std::size_t e) {
  if (e == std::string::npos) return 0;
  const char* first = text.data() + e + 1;
  if (first != text.data() + text.size() && *first == '+') ++first;
  long long exponent = 0;
  const auto res = std::from_chars(first, text.data() + text.size(), exponent);
  if (res.ec == std::errc::result_out_of_range) exponent = *first == '-' ? -100'000 : 100'000;
  return static_cast<int>(std::clamp(exponent, -100'000LL, 100'000LL));
}

// The decimal places a number is written with: "0.30" has 2, "1e-3" 3, "2.5e1" 0.
int decimalPlaces(const std::string& text) {
  const auto e = text.find_first_of("eE");
  const std::string mantissa = text.substr(0, e);
  const int exponent = exponentOf(text, e);
  const auto dot = mantissa.find('.');
  const int fraction = dot == std::string::npos ? 0 : static_cast<int>(mantissa.size() - dot - 1);
  return std::max(0, fraction - exponent);
}

using Wide = std::int64_t;
constexpr Wide kWideLimit = 100'000'000'000'000'000LL;  // 1e17: START + k·STEP up to STOP cannot overflow

// The number written in `text` times 10^places, exactly, when that is an integer of at
// most 1e17 in magnitude (17 digits: all a double holds).
std::optional<Wide> scaledInteger(const std::string& text, int places) {
  const auto e = text.find_first_of("eE");
  const std::string mantissa = text.substr(0, e);
  int shift = places + exponentOf(text, e);
  Wide value = 0;
  bool negative = false;
  for (char ch : mantissa) {
    if (ch == '-') negative = true;
    else if (ch == '.') shift -= static_cast<int>(mantissa.size() - mantissa.find('.') - 1);
    else if (value > kWideLimit) return std::nullopt;
    else value = value * 10 + (ch - '0');
  }
  for (; shift > 0 && value != 0; --shift) {
    if (value > kWideLimit / 10) return std::nullopt;
    value *= 10;
  }
  for (; shift < 0; ++shift) {  // only trailing zeros can go
    if (value % 10 != 0) return std::nullopt;
    value /= 10;
  }
  if (value > kWideLimit) return std::nullopt;
  return negative ? -value : value;
}

// The double nearest to scaled / 10^places, read from its decimal text. Once per swept
// value (up to 10⁶ of them): digits written once into a buffer, no string grown at its front.
double fromScaled(Wide scaled, int places) {
  char digits[24];  // |scaled| ≤ 1e17: at most 18 digits
  const bool negative = scaled < 0;
  const auto written = std::to_chars(digits, digits + sizeof digits, negative ? -scaled : scaled);
  const int count = static_cast<int>(written.ptr - digits);
  // sign, leading zeros (so that there is a digit before the point), the point, the digits
  std::string text;
  text.reserve(static_cast<std::size_t>(std::max(count, places + 1) + 2));
  if (negative) text += '-';
  const int whole = count - places;  // digits before the point (≤ 0: "0." and zeros)
  if (whole <= 0) {
    text += '0';
    if (places > 0) text += '.';
    text.append(static_cast<std::size_t>(-whole), '0');
    text.append(digits, static_cast<std::size_t>(count));
  } else {
    text.append(digits, static_cast<std::size_t>(whole));
    if (places > 0) {
      text += '.';
      text.append(digits + whole, static_cast<std::size_t>(places));
    }
  }
  double v = 0;
  std::from_chars(text.data(), text.data() + text.size(), v);
  return v;
}

}  // namespace

SweepAxis parseSweepAxis(const std::string& spec, const std::string& option) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ScenarioError(option + " expects KEY=START:STOP:STEP or KEY=V1,V2,..., got '" + spec + "'");
  SweepAxis axis;
  axis.key = spec.substr(0, eq);
  const std::string rest = spec.substr(eq + 1);
  // The valid keys listed as --set lists them (of the default kinds: no scenario is known here).
  if (!isScenarioKey(axis.key))
    throw unknownKeyError(axis.key, Scenario{}).withoutContext().within(option + " " + axis.key);
  if (rest.empty()) throw sweepError(option, axis.key, "no values given");
  if (rest.find(':') != std::string::npos) {
    const auto c1 = rest.find(':'), c2 = rest.find(':', c1 + 1);
    if (c2 == std::string::npos || rest.find(':', c2 + 1) != std::string::npos)
      throw sweepError(option, axis.key, "a range is START:STOP:STEP, got '" + rest + "'");
    const double start = parseNumber(option, axis.key, rest.substr(0, c1), "START");
    const double stop = parseNumber(option, axis.key, rest.substr(c1 + 1, c2 - c1 - 1), "STOP");
    const double step = parseNumber(option, axis.key, rest.substr(c2 + 1), "STEP");
    if (step == 0.0) throw sweepError(option, axis.key, "STEP must not be 0");
    const double tolerance = 1e-9 * std::abs(step);
    const bool beyond = step > 0 ? start > stop + tolerance : start < stop - tolerance;
    if (beyond) throw sweepError(option, axis.key, "the range " + rest + " is empty");
    const double count = std::floor((stop - start) / step + 1e-9) + 1;
    if (count > 1e6) throw sweepError(option, axis.key, "the range " + rest + " has more than 1000000 values");
    // START + k·STEP in decimal, exactly, at the most decimal places typed (docs/method.md §7): the
    // values a user wrote (0.3, 0.6, 0.9), not binary round-off (0.8999999999999999).
    const std::string texts[] = {rest.substr(0, c1), rest.substr(c1 + 1, c2 - c1 - 1), rest.substr(c2 + 1)};
    const int places = std::max({decimalPlaces(texts[0]), decimalPlaces(texts[1]), decimalPlaces(texts[2])});
    const auto startI = scaledInteger(texts[0], places), stopI = scaledInteger(texts[1], places),
               stepI = scaledInteger(texts[2], places);
    axis.values.reserve(static_cast<std::size_t>(count) + 1);
    if (startI && stopI && stepI && *stepI != 0) {
      const Wide stepAbs = *stepI < 0 ? -*stepI : *stepI;
      for (Wide v = *startI;; v += *stepI) {
        const Wide beyond = *stepI > 0 ? v - *stopI : *stopI - v;
        if (beyond > stepAbs / 1'000'000'000) break;  // past STOP by more than 1e-9·|STEP| (integers)
        axis.values.push_back(formatSweptValue(fromScaled(v, places)));
      }
    } else {  // more than 17 digits at that precision: binary arithmetic, which is exact enough there
      // A STEP below the values' precision (1e19:1e19:5e-324) leaves start + k·STEP where it
      // was: such a range would never pass STOP, and its values would not be distinct.
      double previous = 0;
      for (std::int64_t k = 0;; ++k) {
        const double v = start + static_cast<double>(k) * step;
        if (step > 0 ? v > stop + tolerance : v < stop - tolerance) break;
        if (k > 0 && v == previous)
          throw sweepError(option, axis.key, "the range " + rest + " has a STEP below the precision of its values");
        axis.values.push_back(formatSweptValue(v));
        previous = v;
      }
    }
  } else {
    std::size_t begin = 0;
    for (;;) {
      const auto comma = rest.find(',', begin);
      std::string item = rest.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
      if (item.empty()) throw sweepError(option, axis.key, "empty value in '" + rest + "'");
      axis.values.push_back(std::move(item));
      if (comma == std::string::npos) break;
      begin = comma + 1;
    }
  }
  return axis;
}

std::uint64_t combinationCount(const std::vector<SweepAxis>& axes) {
  std::uint64_t n = 1;
  for (const auto& a : axes) {
    if (a.values.empty()) return 0;
    if (n > UINT64_MAX / a.values.size()) return UINT64_MAX;
    n *= a.values.size();
  }
  return n;
}

std::vector<std::size_t> SweepPlan::indexOf(std::size_t c) const {
  std::vector<std::size_t> idx(axes.size());
  for (std::size_t a = 0; a < axes.size(); ++a) idx[a] = valueIndex(c, a);
  return idx;
}

Scenario SweepPlan::scenario(std::size_t c) const {
  if (typed_) {
    Scenario s = base_;
    for (std::size_t a = 0; a < axes.size(); ++a) rows_[a]->assign(s, values_[a][valueIndex(c, a)]);
    return s;
  }
  std::vector<Override> overrides;
  for (std::size_t a = 0; a < axes.size(); ++a) overrides.push_back({axes[a].key, axes[a].values[valueIndex(c, a)]});
  return applyOverrides(base_, overrides);
}

namespace {

// Runs drawn ahead of their batch (of another shape than the batch running), per thread.
constexpr std::size_t kWaitingRuns = 16;
// Cycles between two looks at *cancel in a batch (a few hundred microseconds), at most: the
// window's map waits for them when it is computed again (cancelBlockCycles).
constexpr int kLockstepCycles = 1024;

std::string combinationName(const SweepPlan& plan, std::size_t c) {
  std::string where;
  for (std::size_t a = 0; a < plan.axes.size(); ++a)
    where += (where.empty() ? "" : ", ") + plan.axes[a].key + "=" + plan.axes[a].values[plan.valueIndex(c, a)];
  return where;
}

// The keys a scenario has, as rows of the table.
std::vector<const KeyRow*> rowsOf(const Scenario& s) { return keysOf(s); }

}  // namespace

SweepPlan planSweep(const Scenario& base, const std::vector<SweepAxis>& axes) {
  SweepPlan plan;
  plan.axes = axes;
  plan.base_ = base;
  const std::uint64_t total = combinationCount(axes);
  if (total >= std::numeric_limits<std::size_t>::max())
    throw ScenarioError("the sweep has more than " + std::to_string(std::numeric_limits<std::size_t>::max()) +
                        " combinations");
  plan.size_ = static_cast<std::size_t>(total);
  plan.strides_.assign(axes.size(), 1);
  for (std::size_t a = axes.size(); a-- > 1;) plan.strides_[a - 1] = plan.strides_[a] * std::max<std::size_t>(axes[a].values.size(), 1);
  if (total == 0) return plan;
  auto refuse = [&](std::size_t c, const ScenarioError& e) -> ScenarioError {
    return e.withoutContext().within("--sweep combination " + combinationName(plan, c));
  };

  // Typed when every axis's key has one row of the base's kinds whatever the values.
  const std::vector<const KeyRow*> baseRows = rowsOf(base);
  bool typed = true;
  std::vector<const KeyRow*> rows;
  std::vector<std::vector<KeyValue>> values(axes.size());
  std::optional<std::size_t> firstBad;  // the first combination holding a refused value
  std::optional<ScenarioError> badError;
  for (std::size_t a = 0; a < axes.size() && typed; ++a) {
    const KeyRow* row = findKey(axes[a].key, base);
    if (!row || row->type == ValueType::List) {
      typed = false;
      break;
    }
    rows.push_back(row);
    for (std::size_t v = 0; v < axes[a].values.size(); ++v) {
      try {
        values[a].push_back(parseValue(*row, axes[a].values[v]));
        Scenario alone = base;
        row->assign(alone, values[a].back());
        if (rowsOf(alone) != baseRows) typed = false;
      } catch (const ScenarioError& e) {
        const std::size_t c = v * plan.strides_[a];
        if (!firstBad || c < *firstBad) {
          firstBad = c;
          badError = e;
        }
        break;
      }
    }
  }
  if (typed && firstBad) throw refuse(*firstBad, *badError);
  plan.typed_ = typed;
  if (typed) {
    plan.rows_ = std::move(rows);
    plan.values_ = std::move(values);
  }

  auto check = [&](std::size_t c) {
    try {
      validate(plan.scenario(c));
    } catch (const ScenarioError& e) {
      throw refuse(c, e);
    }
  };
  if (plan.size_ <= kCheckEveryCombination) {
    for (std::size_t c = 0; c < plan.size_; ++c) check(c);
    return plan;
  }
  // The corners: per axis, the least and greatest value of a numeric key, every value of
  // any other.
  std::vector<std::vector<std::size_t>> corners(axes.size());
  for (std::size_t a = 0; a < axes.size(); ++a) {
    const KeyRow* row = findKey(axes[a].key, base);
    const bool numeric = typed && row && (row->type == ValueType::Number || row->type == ValueType::Integer);
    if (!numeric) {
      for (std::size_t v = 0; v < axes[a].values.size(); ++v) corners[a].push_back(v);
      continue;
    }
    std::size_t least = 0, greatest = 0;
    for (std::size_t v = 1; v < plan.values_[a].size(); ++v) {
      const double x = numberOf(plan.values_[a][v]);
      if (x < numberOf(plan.values_[a][least])) least = v;
      if (x > numberOf(plan.values_[a][greatest])) greatest = v;
    }
    corners[a] = {std::min(least, greatest), std::max(least, greatest)};
    if (least == greatest) corners[a].pop_back();
  }
  std::vector<std::size_t> at(axes.size(), 0);
  for (;;) {
    std::size_t c = 0;
    for (std::size_t a = 0; a < axes.size(); ++a) c += corners[a][at[a]] * plan.strides_[a];
    check(c);
    std::size_t a = axes.size();
    while (a-- > 0) {
      if (++at[a] < corners[a].size()) break;
      at[a] = 0;
    }
    if (a == static_cast<std::size_t>(-1)) break;
  }
  return plan;
}

SweepResult runSweep(const SweepPlan& plan, unsigned jobs, const std::function<void(std::size_t, std::size_t)>& progress,
                     const std::atomic<bool>* cancel, SweepShard shard,
                     const std::function<void(std::size_t, const Metrics&)>& finished) {
  const std::size_t total = plan.size();
  std::vector<std::size_t> todo;  // the shard's combinations, in order
  for (std::size_t i = 0; i < total; ++i)
    if (shard.contains(i)) todo.push_back(i);
  SweepResult result;
  result.metrics.resize(total);
  result.done.assign(total, false);
  if (jobs == 0) jobs = std::max(1u, std::thread::hardware_concurrency());
  jobs = static_cast<unsigned>(std::min<std::size_t>(jobs, std::max<std::size_t>(todo.size(), 1)));

  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::vector<char> done(total, 0);
  auto record = [&](std::size_t i, Metrics m) {
    std::lock_guard lock(mutex);
    result.metrics[i] = std::move(m);
    done[i] = 1;
    ++result.completed;
    if (finished) finished(i, result.metrics[i]);
    if (progress) progress(result.completed, todo.size());
  };
  const lockstep::Path path = lockstep::chosenPath();
  auto worker = [&] {
    // Runs in lockstep where the kernel covers them (core/lockstep.h), the others singly.
    std::optional<lockstep::Runner> batch;
    if (path != lockstep::Path::Off) batch.emplace(path);
    int batchCycles = kLockstepCycles;  // of the batch's shape (its runs share L and substeps)
    std::deque<std::pair<std::size_t, Scenario>> waiting;  // drawn, for a batch of their shape
    bool drawnAll = false;
    for (;;) {
      if (cancel && cancel->load()) return;
      while (batch && !batch->full()) {
        const auto fits = std::find_if(waiting.begin(), waiting.end(), [&](const auto& w) { return batch->accepts(w.second); });
        if (fits != waiting.end()) {
          if (batch->running() == 0)
            batchCycles = static_cast<int>(cancelBlockCycles(kLockstepCycles, cycleWork(fits->second)));
          batch->add(fits->first, fits->second);
          waiting.erase(fits);
          continue;
        }
        if (drawnAll || waiting.size() >= kWaitingRuns) break;
        const std::size_t k = next.fetch_add(1);
        if (k >= todo.size()) {
          drawnAll = true;
          break;
        }
        const std::size_t i = todo[k];
        Scenario s = plan.scenario(i);
        if (lockstep::eligible(s)) {
          waiting.emplace_back(i, std::move(s));
          continue;
        }
        Metrics m = runScenario(s, [](const Sample&) {}, cancel);
        if (m.outcome.status == RunStatus::Running) return;  // cut short by *cancel: no result
        record(i, std::move(m));
        if (cancel && cancel->load()) return;
      }
      if (batch && batch->running() > 0) {
        batch->advance(batchCycles, record);
        continue;
      }
      if (batch) {
        if (waiting.empty() && drawnAll) return;
        continue;
      }
      const std::size_t k = next.fetch_add(1);
      if (k >= todo.size()) return;
      const std::size_t i = todo[k];
      Metrics m = runScenario(plan.scenario(i), [](const Sample&) {}, cancel);
      if (m.outcome.status == RunStatus::Running) return;  // cut short by *cancel: no result
      record(i, std::move(m));
    }
  };
  std::vector<std::thread> threads;
  for (unsigned t = 1; t < jobs; ++t) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  for (std::size_t i = 0; i < total; ++i) result.done[i] = done[i] != 0;
  result.cancelled = result.completed < todo.size();
  return result;
}

std::string sweepCsv(const SweepPlan& plan, const SweepResult& result) {
  std::string out;
  for (const auto& a : plan.axes) out += a.key + ",";
  out += "status,diverged_at_s,steps,rms_error,max_abs_error,iae,ise,rms_u,max_abs_u,control_effort,reason\n";
  auto cell = [&out](const std::optional<double>& v) {
    if (v) out += formatValue(*v);
    out += ',';
  };
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (!result.done[i]) continue;
    for (std::size_t a = 0; a < plan.axes.size(); ++a) {
      std::string v = plan.axes[a].values[plan.valueIndex(i, a)];
      if (v.find_first_of(",\"") != std::string::npos) {  // RFC 4180 quoting
        std::string q = "\"";
        for (char ch : v) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
        v = q + "\"";
      }
      out += v + ",";
    }
    const Metrics& m = result.metrics[i];
    out += std::string(toString(m.outcome.status)) + ",";
    cell(m.outcome.divergedAt_s);
    out += std::to_string(m.outcome.steps) + ",";
    for (const auto* v : {&m.rmsError, &m.maxAbsError, &m.iae, &m.ise, &m.rmsU, &m.maxAbsU, &m.controlEffort}) cell(*v);
    out += m.outcome.reason + "\n";
  }
  return out;
}

}  // namespace fpi
