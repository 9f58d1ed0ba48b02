#include "core/sweep.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <optional>
#include <thread>

#include "core/keys.h"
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

// An error about the values of one swept key; the command line shows it after "--sweep KEY".
ScenarioError sweepError(const std::string& key, const std::string& message) {
  return ScenarioError::about(key, message).within("--sweep " + key);
}

double parseNumber(const std::string& key, const std::string& text, const char* what) {
  double v = 0;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || res.ec != std::errc() || res.ptr != text.data() + text.size() || !std::isfinite(v))
    throw sweepError(key, std::string(what) + " must be a finite number, got '" + text + "'");
  return v;
}

// The decimal places a number is written with: "0.30" has 2, "1e-3" 3, "2.5e1" 0.
int decimalPlaces(const std::string& text) {
  const auto e = text.find_first_of("eE");
  const std::string mantissa = text.substr(0, e);
  const int exponent = e == std::string::npos ? 0 : std::stoi(text.substr(e + 1));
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
  int shift = places + (e == std::string::npos ? 0 : std::stoi(text.substr(e + 1)));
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

// The double nearest to scaled / 10^places, read from its decimal text.
double fromScaled(Wide scaled, int places) {
  const bool negative = scaled < 0;
  if (negative) scaled = -scaled;
  std::string digits;
  do {
    digits.insert(digits.begin(), static_cast<char>('0' + static_cast<int>(scaled % 10)));
    scaled /= 10;
  } while (scaled != 0);
  if (static_cast<int>(digits.size()) <= places) digits.insert(0, places + 1 - digits.size(), '0');
  if (places > 0) digits.insert(digits.size() - places, 1, '.');
  if (negative) digits.insert(digits.begin(), '-');
  double v = 0;
  std::from_chars(digits.data(), digits.data() + digits.size(), v);
  return v;
}

}  // namespace

SweepAxis parseSweepAxis(const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ScenarioError("--sweep expects KEY=START:STOP:STEP or KEY=V1,V2,..., got '" + spec + "'");
  SweepAxis axis;
  axis.key = spec.substr(0, eq);
  const std::string rest = spec.substr(eq + 1);
  if (!isScenarioKey(axis.key)) throw sweepError(axis.key, "unknown key '" + axis.key + "'");
  if (rest.empty()) throw sweepError(axis.key, "no values given");
  if (rest.find(':') != std::string::npos) {
    const auto c1 = rest.find(':'), c2 = rest.find(':', c1 + 1);
    if (c2 == std::string::npos || rest.find(':', c2 + 1) != std::string::npos)
      throw sweepError(axis.key, "a range is START:STOP:STEP, got '" + rest + "'");
    const double start = parseNumber(axis.key, rest.substr(0, c1), "START");
    const double stop = parseNumber(axis.key, rest.substr(c1 + 1, c2 - c1 - 1), "STOP");
    const double step = parseNumber(axis.key, rest.substr(c2 + 1), "STEP");
    if (step == 0.0) throw sweepError(axis.key, "STEP must not be 0");
    const double tolerance = 1e-9 * std::abs(step);
    const bool beyond = step > 0 ? start > stop + tolerance : start < stop - tolerance;
    if (beyond) throw sweepError(axis.key, "the range " + rest + " is empty");
    const double count = std::floor((stop - start) / step + 1e-9) + 1;
    if (count > 1e6) throw sweepError(axis.key, "the range " + rest + " has more than 1000000 values");
    // START + k·STEP in decimal, exactly, at the most decimal places typed (SPEC.md §7): the
    // values a user wrote (0.3, 0.6, 0.9), not binary round-off (0.8999999999999999).
    const std::string texts[] = {rest.substr(0, c1), rest.substr(c1 + 1, c2 - c1 - 1), rest.substr(c2 + 1)};
    const int places = std::max({decimalPlaces(texts[0]), decimalPlaces(texts[1]), decimalPlaces(texts[2])});
    const auto startI = scaledInteger(texts[0], places), stopI = scaledInteger(texts[1], places),
               stepI = scaledInteger(texts[2], places);
    if (startI && stopI && stepI && *stepI != 0) {
      const Wide stepAbs = *stepI < 0 ? -*stepI : *stepI;
      for (Wide v = *startI;; v += *stepI) {
        const Wide beyond = *stepI > 0 ? v - *stopI : *stopI - v;
        if (beyond > stepAbs / 1'000'000'000) break;  // past STOP by more than 1e-9·|STEP| (integers)
        axis.values.push_back(formatSweptValue(fromScaled(v, places)));
      }
    } else {  // more than 17 digits at that precision: binary arithmetic, which is exact enough there
      for (std::int64_t k = 0;; ++k) {
        const double v = start + static_cast<double>(k) * step;
        if (step > 0 ? v > stop + tolerance : v < stop - tolerance) break;
        axis.values.push_back(formatSweptValue(v));
      }
    }
  } else {
    std::size_t begin = 0;
    for (;;) {
      const auto comma = rest.find(',', begin);
      std::string item = rest.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
      if (item.empty()) throw sweepError(axis.key, "empty value in '" + rest + "'");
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

SweepPlan planSweep(const Scenario& base, const std::vector<SweepAxis>& axes) {
  SweepPlan plan;
  plan.axes = axes;
  const std::uint64_t total = combinationCount(axes);
  std::vector<std::size_t> idx(axes.size(), 0);
  for (std::uint64_t c = 0; c < total; ++c) {
    std::vector<Override> overrides;
    std::string where;
    for (std::size_t a = 0; a < axes.size(); ++a) {
      overrides.push_back({axes[a].key, axes[a].values[idx[a]]});
      where += (where.empty() ? "" : ", ") + axes[a].key + "=" + axes[a].values[idx[a]];
    }
    try {
      plan.scenarios.push_back(applyOverrides(base, overrides));
    } catch (const ScenarioError& e) {
      throw e.withoutContext().within("--sweep combination " + where);
    }
    plan.index.push_back(idx);
    for (std::size_t a = axes.size(); a-- > 0;) {  // the last axis varies fastest
      if (++idx[a] < axes[a].values.size()) break;
      idx[a] = 0;
    }
  }
  return plan;
}

SweepResult runSweep(const SweepPlan& plan, unsigned jobs, const std::function<void(std::size_t, std::size_t)>& progress,
                     const std::atomic<bool>* cancel, SweepShard shard) {
  const std::size_t total = plan.scenarios.size();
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
  auto worker = [&] {
    for (;;) {
      if (cancel && cancel->load()) return;
      const std::size_t k = next.fetch_add(1);
      if (k >= todo.size()) return;
      const std::size_t i = todo[k];
      Metrics m = runScenario(plan.scenarios[i], [](const Sample&) {}, cancel);
      if (m.outcome.status == RunStatus::Running) return;  // cut short by *cancel: no result
      std::lock_guard lock(mutex);
      result.metrics[i] = std::move(m);
      done[i] = 1;
      ++result.completed;
      if (progress) progress(result.completed, todo.size());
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
  for (std::size_t i = 0; i < plan.scenarios.size(); ++i) {
    if (!result.done[i]) continue;
    for (std::size_t a = 0; a < plan.axes.size(); ++a) {
      std::string v = plan.axes[a].values[plan.index[i][a]];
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
