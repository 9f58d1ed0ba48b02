#include "app/headless.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include <nlohmann/json.hpp>
#include <QCoreApplication>

#include "app/animate.h"
#include "app/core_messages.h"
#include "app/output_size.h"
#include "app/paper_report.h"
#include "app/progress.h"
#include "app/stop_request.h"
#include "app/sweep_shards.h"
#include "app/tune_export.h"
#include "core/comparison.h"
#include "core/decimated_recording.h"
#include "core/output_file.h"
#include "core/presets.h"
#include "core/recording.h"
#include "core/run.h"
#include "core/sweep.h"
#include "core/sweep_parts.h"
#include "core/trajectory_csv.h"
#include "ui/buffer_figure.h"
#include "ui/figures.h"
#include "ui/language.h"
#include "ui/sweep_figure.h"

namespace fpi::app {
namespace {

namespace fs = std::filesystem;

// lupdate files the tr() of this namespace under "fpi::app", as in cli.cpp.
QString tr(const char* text) { return QCoreApplication::translate("fpi::app", text); }

// A refusal of the command line on stderr.
void say(const QString& message) { std::fprintf(stderr, "fpisim: %s\n", message.toLocal8Bit().constData()); }

std::vector<ui::ImageFormat> imageFormats(const OutputFormats& f) {
  std::vector<ui::ImageFormat> out;
  if (f.png) out.push_back(ui::ImageFormat::Png);
  if (f.svg) out.push_back(ui::ImageFormat::Svg);
  if (f.pdf) out.push_back(ui::ImageFormat::Pdf);
  return out;
}

nlohmann::ordered_json metricsObject(const ExportedRun& r) { return nlohmann::ordered_json::parse(metricsJsonOf(r)); }

std::string absoluteText(const fs::path& p) { return fs::absolute(p).lexically_normal().string(); }

// The ratio of each metric, variant ÷ baseline: below 1 where the variant does better.
nlohmann::ordered_json ratios(const Metrics& x, const Metrics& y) {
  nlohmann::ordered_json ratio;
  const std::pair<const char*, std::optional<double> Metrics::*> keys[] = {
      {"rms_error", &Metrics::rmsError}, {"max_abs_error", &Metrics::maxAbsError}, {"iae", &Metrics::iae},
      {"ise", &Metrics::ise},           {"rms_u", &Metrics::rmsU},               {"max_abs_u", &Metrics::maxAbsU},
      {"control_effort", &Metrics::controlEffort}};
  for (const auto& [key, member] : keys) {
    const auto& a = x.*member;
    const auto& b = y.*member;
    if (a && b && *b != 0.0) ratio[key] = *a / *b;
    else ratio[key] = nullptr;
  }
  return ratio;
}

// --compare: the variants of a comparison (core/comparison.h) with one noise sequence (the
// same seed) and the same events, each exported as a single run into DIR/<tag>/, plus
// overlay figures DIR/compare-<plot>.<fmt> and DIR/metrics.json with the ratios to the
// baseline (the non-adaptive controller). A stop request ends the run in hand; the
// others are then not started, and there are no overlays or ratios.
int runCompare(const Options& o, const fs::path& dir, const RunHooks& hooks) {
  const Comparison c = controllerComparison(o.scenario, o.controllers);
  std::vector<ExportedRun> runs;
  RunHooks next = hooks;
  for (const Variant& v : c.variants) {
    makeDirectory(dir / v.tag);
    runs.push_back(exportRun(v.scenario, dir / v.tag, o, ui::coreText(v.label), next));
    next.cyclesBefore += static_cast<std::uint64_t>(v.scenario.cycleCount());
    if (runs.back().stopped) break;
  }
  if (hooks.progress) hooks.progress->finish();
  const bool stopped = runs.back().stopped;
  const bool all = runs.size() == c.variants.size() && !stopped;
  const Variant& base = c.variants[c.baseline];
  if (o.formats.json) {
    nlohmann::ordered_json j;
    if (stopped) {
      j["status"] = "stopped";
      j["reason"] = kInterruptedReason;
    }
    for (std::size_t i = 0; i < runs.size(); ++i) j[c.variants[i].tag] = metricsObject(runs[i]);
    if (all && !o.compareList && runs.size() == 2) {  // the pair, as before --compare took a list
      j["ratio_adaptive_to_nonadaptive"] = ratios(runs[0].metrics, runs[1].metrics);
    } else if (all) {
      j["baseline"] = base.tag;
      nlohmann::ordered_json r = nlohmann::ordered_json::object();
      for (std::size_t i = 0; i < runs.size(); ++i)
        if (i != c.baseline) r[c.variants[i].tag] = ratios(runs[i].metrics, runs[c.baseline].metrics);
      j["ratio_to_" + base.tag] = r;
    }
    writeFileAtomically(dir / "metrics.json", j.dump(2) + "\n");
  }
  if (all) {
    std::vector<ui::RunView> views;
    for (std::size_t i = 0; i < runs.size(); ++i)
      views.push_back(ui::RunView{&runs[i].record, ui::coreText(c.variants[i].label)});
    for (auto format : imageFormats(o.formats))
      for (auto figure : ui::kFigures) {
        const QString path = QString::fromStdString(
            (dir / ("compare-" + std::string(ui::figureName(figure)) + "." + std::string(ui::formatExtension(format))))
                .string());
        QString error;
        if (!ui::saveFigure(figure, views, format, path, o.imageWidth, o.imageHeight, &error))
          throw OutputError(error.toStdString());
      }
  }
  for (std::size_t i = 0; i < runs.size(); ++i)
    printSummary(o.sourceDescription + " (" + QString::fromStdString(c.variants[i].label) + ")", runs[i],
                 dir / c.variants[i].tag);
  if (stopped) {
    std::fprintf(stderr, "fpisim: interrupted: the cycles computed are written to %s%s\n", absoluteText(dir).c_str(),
                 all ? "" : " (the controllers after it were not started)");
    return 1;
  }
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const Metrics& m = runs[i].metrics;
    const Metrics& b = runs[c.baseline].metrics;
    if (i != c.baseline && m.rmsError && b.rmsError && *b.rmsError > 0)
      std::printf("rms_error %s / %s = %.4g\n", c.variants[i].label.c_str(), base.label.c_str(), *m.rmsError / *b.rmsError);
  }
  return 0;
}

// --sweep: every combination, in parallel; sweep.csv keeps the finished rows even when
// interrupted (a stop request starts no new combination and drops the running ones).
int runSweepExport(const Options& o, const fs::path& dir, const SweepPlan& plan, const std::atomic<bool>* stop) {
  const std::uint64_t combinations = combinationCount(o.sweeps);
  const std::size_t total = o.shard ? shardSize(*o.shard, combinations) : combinations;
  const auto started = std::chrono::steady_clock::now();
  Progress progress(total, "runs");
  const SweepResult result = runSweep(plan, static_cast<unsigned>(o.jobs),
                                      [&](std::size_t done, std::size_t) { progress.update(done); }, stop,
                                      o.shard.value_or(SweepShard{}));
  progress.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  if (o.shard) writeSweepPart(o, dir, plan, result);
  else writeSweepOutputs(o, dir, plan, result);
  std::size_t diverged = 0;
  for (std::size_t i = 0; i < result.done.size(); ++i)
    if (result.done[i] && result.metrics[i].outcome.status == RunStatus::Diverged) ++diverged;
  // A part names itself and its file: the merge needs every part, and a rerun must know which.
  const std::string what =
      o.shard ? "sweep part " + std::to_string(o.shard->index) + " of " + std::to_string(o.shard->count) : "sweep";
  const std::string where = o.shard ? absoluteText(dir / sweepPartName(*o.shard)) : absoluteText(dir);
  std::printf("%s: %zu of %zu runs in %.2f s on %u thread(s), %zu diverged\n  written to %s\n", what.c_str(),
              result.completed, total, seconds,
              o.jobs > 0 ? static_cast<unsigned>(o.jobs) : std::max(1u, std::thread::hardware_concurrency()), diverged,
              where.c_str());
  if (result.cancelled) {
    std::fprintf(stderr, "fpisim: sweep interrupted: %zu of %zu runs finished and kept in %s\n", result.completed, total,
                 (dir / (o.shard ? sweepPartName(*o.shard) : "sweep.csv")).string().c_str());
    return 1;
  }
  return 0;
}

// The trajectory CSVs a command would write, from the scenario alone (before any cycle).
CsvEstimate csvEstimateOf(const Options& o) {
  CsvEstimate e;
  auto add = [&e](const Scenario& s, const CsvRowSelection& rows) {
    ++e.files;
    const auto n = static_cast<std::uint64_t>(csvRowCount(rows, s.cycleCount(), s.cycleTime_s));
    e.rows += n;
    e.bytes += csvSizeEstimate(static_cast<std::int64_t>(n));
  };
  if (!o.sweeps.empty() || o.tune) return e;  // no trajectory.csv
  if (o.paperReport) {  // the report writes every preset's CSV, every row (and the twins of those beyond)
    for (const auto& p : presets()) {
      add(scenarioFromJson(p.scenarioJson), {});
      if (p.figures.empty()) add(scenarioFromJson(p.scenarioJson), {});
    }
    return e;
  }
  if (!o.formats.csv) return e;
  const std::size_t runs = o.compare ? o.controllers.size() : 1;  // every controller has as many cycles
  for (std::size_t k = 0; k < runs; ++k) add(o.scenario, o.csvRows);
  return e;
}

}  // namespace

void writeSweepOutputs(const Options& o, const fs::path& dir, const SweepPlan& plan, const SweepResult& result) {
  writeFileAtomically(dir / "sweep.csv", sweepCsv(plan, result));
  const auto noFigure = ui::sweepFigureUnavailable(plan);
  if (noFigure && o.formats.anyImage())
    std::fprintf(stderr, "fpisim: no sweep figure written: %s\n", noFigure->toLocal8Bit().constData());
  for (auto format : noFigure ? std::vector<ui::ImageFormat>{} : imageFormats(o.formats)) {
    const QString path = QString::fromStdString((dir / ("sweep." + std::string(ui::formatExtension(format)))).string());
    QString error;
    if (!ui::saveSweepFigure(plan, result, format, path, o.imageWidth, o.imageHeight, &error))
      throw OutputError(error.toStdString());
  }
}

std::string metricsJsonOf(const ExportedRun& r) {
  if (!r.stopped) return metricsToJson(r.metrics);
  const auto computed = nlohmann::ordered_json::parse(metricsToJson(r.metrics));
  nlohmann::ordered_json j;
  j["status"] = "stopped";
  j["steps"] = r.metrics.outcome.steps;
  j["reason"] = kInterruptedReason;
  for (auto it = computed.begin(); it != computed.end(); ++it)
    if (!j.contains(it.key())) j[it.key()] = it.value();
  return j.dump(2) + "\n";
}

void printSummary(const QString& what, const ExportedRun& run, const fs::path& dir) {
  const Metrics& m = run.metrics;
  std::string line = what.toStdString() + ": ";
  if (run.stopped) {
    line += "stopped after " + std::to_string(m.outcome.steps) + " of " + std::to_string(run.record.scenario.cycleCount()) +
            " cycles (" + kInterruptedReason + ")";
  } else {
    line += std::string(toString(m.outcome.status)) + ", " + std::to_string(m.outcome.steps) + " cycles";
  }
  if (m.outcome.status == RunStatus::Diverged) {
    char buf[128];
    std::snprintf(buf, sizeof buf, " (diverged at t = %.6g s: %s)", m.outcome.divergedAt_s.value_or(0.0),
                  m.outcome.reason.c_str());
    line += buf;
  }
  if (m.rmsError) {
    char buf[96];
    std::snprintf(buf, sizeof buf, ", rms_error %.4g, rms_u %.4g", *m.rmsError, m.rmsU.value_or(0.0));
    line += buf;
  }
  std::printf("%s\n  written to %s\n", line.c_str(), absoluteText(dir).c_str());
}

void makeDirectory(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw OutputError("cannot create output directory '" + dir.string() + "': " + (ec ? ec.message() : "not a directory"));
}

ExportedRun exportRun(const Scenario& s, const fs::path& dir, const Options& o, const QString& label,
                      const RunHooks& hooks) {
  ExportedRun result;
  result.record.scenario = s;
  std::unique_ptr<TrajectoryCsvWriter> csv;
  if (o.formats.csv) csv = std::make_unique<TrajectoryCsvWriter>(dir / "trajectory.csv", o.csvRows, s.cycleTime_s);
  // Figures draw from a bounded recording (every row up to 2^17 cycles, min/max-decimated
  // beyond), so memory stays bounded for any run length; --formats csv,json keeps no rows.
  const bool keepRows = o.formats.anyImage() || o.keepRows;
  DecimatedRecording plotted;
  std::uint64_t cycles = 0;
  result.metrics = runScenario(
      s,
      [&](const Sample& row) {
        if (csv) csv->append(row);
        if (keepRows) plotted.append(row);
        if (hooks.progress && (++cycles & 1023) == 0) hooks.progress->update(hooks.cyclesBefore + cycles);
      },
      hooks.stop);
  result.stopped = result.metrics.outcome.status == RunStatus::Running;
  // A run that ended (also by diverging) has done its share of the job.
  if (hooks.progress)
    hooks.progress->update(hooks.cyclesBefore + (result.stopped ? cycles : static_cast<std::uint64_t>(s.cycleCount())));
  // The figures then say "stopped at t = … of … (interrupted)".
  if (result.stopped) setStopCause(result.metrics.outcome, StopCause::Interrupted);
  plotted.flush();
  result.record.recording = plotted.rows();
  result.record.outcome = result.metrics.outcome;
  // What ran and what it gave first: small files that fit where the larger ones may not, so
  // that an export that fails on a full disk still says what ran.
  if (o.formats.json) writeFileAtomically(dir / "metrics.json", metricsJsonOf(result));
  writeFileAtomically(dir / "scenario.json", scenarioToJson(s));
  if (csv) csv->commit();
  for (auto format : imageFormats(o.formats))
    for (auto figure : ui::kFigures) {
      const QString path = QString::fromStdString(
          (dir / (std::string(ui::figureName(figure)) + "." + std::string(ui::formatExtension(format)))).string());
      QString error;
      if (!ui::saveFigure(figure, {ui::RunView{&result.record, label}}, format, path, o.imageWidth, o.imageHeight, &error))
        throw OutputError(error.toStdString());
    }
  // The buffer figure of the last computed cycle: the run replayed to it (a diverged run's
  // last cycle is the one before the divergence). Not for a run cut short by a stop
  // request: replaying it would make the user wait as long again.
  if (!imageFormats(o.formats).empty() && !result.stopped) {
    const std::optional<CycleBuffers> last =
        result.metrics.outcome.steps > 0 ? BufferReplay().at(s, result.metrics.outcome.steps - 1) : std::nullopt;
    ui::BufferFigureInput in{last ? &*last : nullptr, s.cycleTime_s, s.plant.kind, label, {}};
    for (auto format : imageFormats(o.formats)) {
      const QString path = QString::fromStdString(
          (dir / (std::string(ui::kBufferFigureName) + "." + std::string(ui::formatExtension(format)))).string());
      QString error;
      if (!ui::saveBufferFigure(in, format, path, o.imageWidth, o.imageHeight, &error))
        throw OutputError(error.toStdString());
    }
  }
  return result;
}

int runHeadless(const Options& o) {
  const fs::path dir = o.outDir.toStdString();
  // Bad sweep specifications are bad input: refuse them before anything is written.
  std::optional<SweepPlan> plan;
  if (!o.sweeps.empty()) {
    const std::uint64_t count = combinationCount(o.sweeps);
    if (count > 10000 && !o.yes) {
      say(tr("--sweep gives %1 combinations; add --yes to run more than 10000").arg(count));
      return 2;
    }
    if (count > 10'000'000) {
      say(tr("--sweep gives %1 combinations; at most 10000000 are supported").arg(count));
      return 2;
    }
    try {
      plan = planSweep(o.scenario, o.sweeps);
    } catch (const ScenarioError& e) {
      say(coreMessage(e.what()));
      return 2;
    }
  }
  // So is a trajectory CSV that would fill the disk, or is larger than anyone reads.
  // (--animate without --out writes no CSV.)
  if (const auto refusal = o.outDir.isEmpty() ? std::optional<std::string>{}
                                              : csvSizeRefusal(csvEstimateOf(o), o.yes, freeBytesFor(dir), dir)) {
    say(QString::fromStdString(*refusal));
    return 2;
  }

  // From here SIGINT and SIGTERM stop the job after the cycle in hand; what was computed
  // is written, atomically as always.
  StopRequest stop;
  try {
    if (o.paperReport) return runPaperReport(o, stop.flag());
    if (!o.mergeDirs.isEmpty()) return runMergeSweep(o);
    if (!o.animatePath.isEmpty()) return runAnimate(o, stop.flag());
    makeDirectory(dir);
    if (plan) return runSweepExport(o, dir, *plan, stop.flag());
    if (o.tune) return runTuneExport(o, dir, stop.flag());
    const auto cycles = static_cast<std::uint64_t>(o.scenario.cycleCount());
    Progress progress(o.compare ? o.controllers.size() * cycles : cycles, "cycles");
    const RunHooks hooks{stop.flag(), &progress, 0};
    if (o.compare) return runCompare(o, dir, hooks);
    const QString label = QString::fromStdString(controllerLabel(o.scenario));
    // The figures name the controller in their language; the summary line stays as it prints.
    const ExportedRun run = exportRun(o.scenario, dir, o, ui::coreText(label.toStdString()), hooks);
    progress.finish();
    printSummary(o.sourceDescription + " (" + label + ")", run, dir);
    if (run.stopped) {
      std::fprintf(stderr, "fpisim: interrupted: the %lld cycles computed are written to %s\n",
                   static_cast<long long>(run.metrics.outcome.steps), absoluteText(dir).c_str());
      return 1;
    }
  } catch (const OutputError& e) {
    std::fprintf(stderr, "fpisim: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace fpi::app
