#include "app/headless.h"

#include <cstdio>
#include <filesystem>
#include <optional>

#include <QCoreApplication>

#include "app/animate.h"
#include "app/compare_export.h"
#include "app/core_messages.h"
#include "app/output_size.h"
#include "app/paper_report.h"
#include "app/progress.h"
#include "app/run_export.h"
#include "app/stop_request.h"
#include "app/sweep_export.h"
#include "app/sweep_shards.h"
#include "app/tune_export.h"
#include "core/presets.h"
#include "core/sweep.h"
#include "core/trajectory_csv.h"
#include "ui/language.h"

namespace fpi::app {
namespace {

namespace fs = std::filesystem;

// lupdate files the tr() of this namespace under "fpi::app", as in cli.cpp.
QString tr(const char* text) { return QCoreApplication::translate("fpi::app", text); }

// A refusal of the command line on stderr.
void say(const QString& message) { std::fprintf(stderr, "fpisim: %s\n", message.toLocal8Bit().constData()); }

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
