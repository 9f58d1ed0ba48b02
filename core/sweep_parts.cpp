#include "core/sweep_parts.h"

#include <algorithm>
#include <charconv>
#include <map>
#include <optional>

#include <nlohmann/json.hpp>

namespace fpi {

namespace {

using Json = nlohmann::ordered_json;

constexpr std::string_view kPartMark = "# fpisim sweep part ";

[[noreturn]] void refuse(const std::string& message) { throw SweepMergeError(message); }

std::optional<double> optionalNumber(const std::string& cell, const std::string& where) {
  if (cell.empty()) return std::nullopt;
  double v = 0;
  const auto res = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (res.ec != std::errc() || res.ptr != cell.data() + cell.size()) refuse(where + ": '" + cell + "' is not a number");
  return v;
}

std::vector<std::string> lines(std::string_view text) {
  std::vector<std::string> out;
  while (!text.empty()) {
    const auto nl = text.find('\n');
    out.emplace_back(text.substr(0, nl));
    if (nl == std::string_view::npos) break;
    text.remove_prefix(nl + 1);
  }
  return out;
}

}  // namespace

std::string sweepPartName(SweepShard shard) {
  return "sweep.part-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".csv";
}

std::uint64_t shardSize(SweepShard shard, std::uint64_t combinations) {
  if (shard.count == 0 || shard.index >= combinations) return 0;
  return (combinations - 1 - shard.index) / shard.count + 1;
}

std::string sweepPartCsv(const Scenario& base, const std::vector<SweepAxis>& axes, const SweepPlan& plan,
                         const SweepResult& result, SweepShard shard) {
  Json meta;
  meta["shard"] = {shard.index, shard.count};
  meta["combinations"] = combinationCount(axes);
  Json jsonAxes = Json::array();
  for (const auto& a : axes) jsonAxes.push_back({{"key", a.key}, {"values", a.values}});
  meta["axes"] = std::move(jsonAxes);
  meta["scenario"] = Json::parse(scenarioToJson(base));
  return std::string(kPartMark) + meta.dump() + "\n" + sweepCsv(plan, result);
}

SweepPart parseSweepPart(std::string_view text, std::string name) {
  SweepPart part;
  part.name = std::move(name);
  const std::string& n = part.name;
  std::vector<std::string> all = lines(text);
  if (all.empty() || !all[0].starts_with(kPartMark))
    refuse(n + " is not a sweep part (its first line is not '" + std::string(kPartMark) + "{...}')");
  if (all.size() < 2) refuse(n + " has no header line");
  try {
    const Json meta = Json::parse(std::string_view(all[0]).substr(kPartMark.size()));
    const Json& shard = meta.at("shard");
    part.shard = {shard.at(0).get<std::uint64_t>(), shard.at(1).get<std::uint64_t>()};
    part.combinations = meta.at("combinations").get<std::uint64_t>();
    for (const Json& a : meta.at("axes"))
      part.axes.push_back({a.at("key").get<std::string>(), a.at("values").get<std::vector<std::string>>()});
    part.base = scenarioFromJson(meta.at("scenario").dump());
  } catch (const Json::exception& e) {
    refuse(n + ": its first line does not describe a sweep part (" + e.what() + ")");
  } catch (const ScenarioError& e) {
    refuse(n + ": its scenario is not valid: " + e.what());
  }
  if (part.shard.count == 0 || part.shard.index >= part.shard.count)
    refuse(n + " says it is part " + std::to_string(part.shard.index) + " of " + std::to_string(part.shard.count));
  if (part.axes.empty() || combinationCount(part.axes) != part.combinations)
    refuse(n + ": its swept values do not give its " + std::to_string(part.combinations) + " combinations");
  part.header = std::move(all[1]);
  part.rows.assign(std::make_move_iterator(all.begin() + 2), std::make_move_iterator(all.end()));
  return part;
}

std::vector<std::string> sweepCsvCells(std::string_view line, std::size_t axisCount) {
  // The swept values (RFC 4180 quoted where they hold a comma or a quote), then ten cells
  // without quotes, then the reason: the rest of the line.
  std::vector<std::string> cells;
  std::size_t i = 0;
  const std::size_t fixed = axisCount + 10;
  while (cells.size() < fixed) {
    std::string cell;
    if (i < line.size() && line[i] == '"') {
      for (++i;; ++i) {
        if (i >= line.size()) throw SweepMergeError("unterminated quote");
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            cell += '"';
            ++i;
          } else {
            ++i;
            break;
          }
        } else {
          cell += line[i];
        }
      }
    } else {
      const auto comma = line.find(',', i);
      cell = std::string(line.substr(i, comma == std::string_view::npos ? std::string_view::npos : comma - i));
      i = comma == std::string_view::npos ? line.size() : comma;
    }
    if (i >= line.size() || line[i] != ',')
      throw SweepMergeError("a row has " + std::to_string(cells.size() + 1) + " cells; sweep.csv has " +
                            std::to_string(fixed + 1));
    ++i;
    cells.push_back(std::move(cell));
  }
  cells.emplace_back(line.substr(i));
  return cells;
}

MergedSweep mergeSweepParts(const std::vector<SweepPart>& parts) {
  if (parts.empty()) refuse("no sweep parts given");
  const SweepPart& first = parts.front();
  const std::uint64_t n = first.shard.count;
  std::map<std::uint64_t, const SweepPart*> byIndex;
  for (const SweepPart& p : parts) {
    if (p.shard.count != n)
      refuse(p.name + " is one of " + std::to_string(p.shard.count) + " parts, " + first.name + " one of " +
             std::to_string(n));
    if (!(p.base == first.base)) refuse(p.name + " is a part of another sweep than " + first.name + " (its scenario differs)");
    bool sameAxes = p.axes.size() == first.axes.size();
    for (std::size_t a = 0; sameAxes && a < p.axes.size(); ++a)
      sameAxes = p.axes[a].key == first.axes[a].key && p.axes[a].values == first.axes[a].values;
    if (!sameAxes)
      refuse(p.name + " is a part of another sweep than " + first.name + " (its swept keys or values differ)");
    const auto [it, fresh] = byIndex.emplace(p.shard.index, &p);
    if (!fresh) refuse(sweepPartName(p.shard) + " is given twice: " + it->second->name + " and " + p.name);
  }
  std::string missing;
  std::size_t missingCount = 0;
  for (std::uint64_t k = 0; k < n; ++k)
    if (!byIndex.count(k)) {
      missing += (missing.empty() ? "" : ", ") + sweepPartName({k, n});
      ++missingCount;
    }
  if (missingCount > 0)
    refuse("missing " + std::to_string(missingCount) + " of the " + std::to_string(n) + " parts: " + missing);
  const std::uint64_t total = first.combinations;
  for (const auto& [k, p] : byIndex) {
    const std::uint64_t expected = shardSize(p->shard, total);
    if (p->rows.size() != expected)
      refuse(p->name + " has " + std::to_string(p->rows.size()) + " of the " + std::to_string(expected) +
             " rows of its shard (was its run interrupted?)");
    if (p->header != first.header) refuse(p->name + " has another header line than " + first.name);
  }

  MergedSweep m;
  m.base = first.base;
  try {
    m.plan = planSweep(m.base, first.axes);
  } catch (const ScenarioError& e) {
    refuse(first.name + ": its sweep cannot be planned: " + e.what());
  }
  m.result.metrics.resize(total);
  m.result.done.assign(total, true);
  m.result.completed = total;
  m.csv = first.header + "\n";
  const std::size_t axisCount = first.axes.size();
  for (std::uint64_t c = 0; c < total; ++c) {
    const SweepPart& p = *byIndex.at(c % n);
    const std::string& line = p.rows[c / n];
    const std::string where = p.name + ", row " + std::to_string(c / n + 1);
    std::vector<std::string> cells;
    try {
      cells = sweepCsvCells(line, axisCount);
    } catch (const SweepMergeError& e) {
      refuse(where + ": " + e.what());
    }
    Metrics& metrics = m.result.metrics[c];
    const std::string& status = cells[axisCount];
    if (status == "ok") metrics.outcome.status = RunStatus::Ok;
    else if (status == "diverged") metrics.outcome.status = RunStatus::Diverged;
    else refuse(where + ": unknown status '" + status + "'");
    metrics.outcome.divergedAt_s = optionalNumber(cells[axisCount + 1], where);
    const std::string& steps = cells[axisCount + 2];
    const auto res = std::from_chars(steps.data(), steps.data() + steps.size(), metrics.outcome.steps);
    if (steps.empty() || res.ec != std::errc() || res.ptr != steps.data() + steps.size())
      refuse(where + ": steps '" + steps + "' is not a whole number");
    std::optional<double>* values[] = {&metrics.rmsError, &metrics.maxAbsError, &metrics.iae,   &metrics.ise,
                                       &metrics.rmsU,     &metrics.maxAbsU,     &metrics.controlEffort};
    for (std::size_t k = 0; k < 7; ++k) *values[k] = optionalNumber(cells[axisCount + 3 + k], where);
    metrics.outcome.reason = cells[axisCount + 10];
    metrics.outcome.cause = stopCauseOf(metrics.outcome.reason, &metrics.outcome.channel);
    m.csv += line + "\n";
  }
  // The rows must be this program's sweep rows of their combinations (their swept values
  // among them), so that the figures drawn from the result show what sweep.csv says.
  const std::string regenerated = sweepCsv(m.plan, m.result);
  if (regenerated != m.csv) {
    const std::vector<std::string> want = lines(regenerated), got = lines(m.csv);
    std::size_t i = 0;
    while (i < want.size() && i < got.size() && want[i] == got[i]) ++i;
    if (i == 0) refuse(first.name + ": its header line is not this sweep's ('" + want[0] + "')");
    const std::uint64_t c = i - 1;
    refuse(byIndex.at(c % n)->name + ", row " + std::to_string(c / n + 1) + ": not the row of combination " +
           std::to_string(c) + " of this sweep (its swept values or numbers differ from what this program writes)");
  }
  return m;
}

}  // namespace fpi
