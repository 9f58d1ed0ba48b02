#include "app/headless.h"

#include <cstdio>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

#include <QDir>

#include <csignal>
#include <mutex>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "app/paper_report.h"
#include "core/decimated_recording.h"
#include "core/output_file.h"
#include "core/sweep.h"
#include "ui/sweep_figure.h"
#include "core/recording.h"
#include "core/run.h"
#include "core/trajectory_csv.h"
#include "ui/figures.h"

namespace fpi::app {
namespace {

namespace fs = std::filesystem;

std::vector<ui::ImageFormat> imageFormats(const OutputFormats& f) {
  std::vector<ui::ImageFormat> out;
  if (f.png) out.push_back(ui::ImageFormat::Png);
  if (f.svg) out.push_back(ui::ImageFormat::Svg);
  if (f.pdf) out.push_back(ui::ImageFormat::Pdf);
  return out;
}

void printSummary(const QString& what, const Metrics& m, const fs::path& dir) {
  std::string line = what.toStdString() + ": " + std::string(toString(m.outcome.status)) + ", " +
                     std::to_string(m.outcome.steps) + " cycles";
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
  std::printf("%s\n  written to %s\n", line.c_str(), fs::absolute(dir).lexically_normal().string().c_str());
}

nlohmann::ordered_json metricsObject(const Metrics& m) { return nlohmann::ordered_json::parse(metricsToJson(m)); }

// --compare: the scenario with the adaptive and with the non-adaptive controller, one
// noise sequence (the same seed), each exported as a single run, plus overlay figures.
void runCompare(const Options& o, const fs::path& dir) {
  Scenario adaptive = o.scenario, plain = o.scenario;
  adaptive.controller.adaptive = true;
  plain.controller.adaptive = false;
  makeDirectory(dir / "adaptive");
  makeDirectory(dir / "nonadaptive");
  const ExportedRun a = exportRun(adaptive, dir / "adaptive", o, "adaptive");
  const ExportedRun b = exportRun(plain, dir / "nonadaptive", o, "non-adaptive");
  for (auto format : imageFormats(o.formats))
    for (auto figure : ui::kFigures) {
      const QString path = QString::fromStdString(
          (dir / ("compare-" + std::string(ui::figureName(figure)) + "." + std::string(ui::formatExtension(format)))).string());
      QString error;
      if (!ui::saveFigure(figure, {ui::RunView{&a.record, "adaptive"}, ui::RunView{&b.record, "non-adaptive"}}, format,
                          path, o.imageWidth, o.imageHeight, &error))
        throw OutputError(error.toStdString());
    }
  if (o.formats.json) {
    nlohmann::ordered_json j;
    j["adaptive"] = metricsObject(a.metrics);
    j["nonadaptive"] = metricsObject(b.metrics);
    // adaptive ÷ non-adaptive: below 1 where the adaptive controller does better.
    nlohmann::ordered_json ratio;
    const std::pair<const char*, std::optional<double> Metrics::*> keys[] = {
        {"rms_error", &Metrics::rmsError}, {"max_abs_error", &Metrics::maxAbsError}, {"iae", &Metrics::iae},
        {"ise", &Metrics::ise},           {"rms_u", &Metrics::rmsU},               {"max_abs_u", &Metrics::maxAbsU},
        {"control_effort", &Metrics::controlEffort}};
    for (const auto& [key, member] : keys) {
      const auto& x = a.metrics.*member;
      const auto& y = b.metrics.*member;
      if (x && y && *y != 0.0) ratio[key] = *x / *y;
      else ratio[key] = nullptr;
    }
    j["ratio_adaptive_to_nonadaptive"] = ratio;
    writeFileAtomically(dir / "metrics.json", j.dump(2) + "\n");
  }
  printSummary(o.sourceDescription + " (adaptive)", a.metrics, dir / "adaptive");
  printSummary(o.sourceDescription + " (non-adaptive)", b.metrics, dir / "nonadaptive");
  if (a.metrics.rmsError && b.metrics.rmsError && *b.metrics.rmsError > 0)
    std::printf("rms_error adaptive / non-adaptive = %.4g\n", *a.metrics.rmsError / *b.metrics.rmsError);
}

std::atomic<bool> gInterrupted{false};
void onInterrupt(int) { gInterrupted.store(true); }

// --sweep: every combination, in parallel; sweep.csv keeps the finished rows even when
// interrupted (Ctrl+C stops taking new combinations; running ones finish).
int runSweepExport(const Options& o, const fs::path& dir, const SweepPlan& plan) {
  const std::size_t total = plan.scenarios.size();
  const bool tty = ::isatty(STDERR_FILENO) == 1;
  std::size_t lastPrinted = 0;
  const auto started = std::chrono::steady_clock::now();
  auto progress = [&](std::size_t done, std::size_t all) {
    if (tty) {
      const int width = 40;
      const int filled = static_cast<int>(width * done / std::max<std::size_t>(all, 1));
      std::fprintf(stderr, "\r[%s%s] %zu/%zu", std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(),
                   done, all);
      if (done == all) std::fputc('\n', stderr);
    } else if (done == all || done * 10 / all > lastPrinted * 10 / all) {
      std::fprintf(stderr, "sweep: %zu of %zu runs done\n", done, all);
      lastPrinted = done;
    }
  };
  gInterrupted.store(false);
  auto previous = std::signal(SIGINT, onInterrupt);
  const SweepResult result = runSweep(plan, static_cast<unsigned>(o.jobs), progress, &gInterrupted);
  std::signal(SIGINT, previous);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (tty && result.cancelled) std::fputc('\n', stderr);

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
  std::size_t diverged = 0;
  for (std::size_t i = 0; i < total; ++i)
    if (result.done[i] && result.metrics[i].outcome.status == RunStatus::Diverged) ++diverged;
  std::printf("sweep: %zu of %zu runs in %.2f s on %u thread(s), %zu diverged\n  written to %s\n", result.completed,
              total, seconds, o.jobs > 0 ? static_cast<unsigned>(o.jobs) : std::max(1u, std::thread::hardware_concurrency()),
              diverged, fs::absolute(dir).lexically_normal().string().c_str());
  if (result.cancelled) {
    std::fprintf(stderr, "fpisim: sweep interrupted: %zu of %zu runs finished and kept in %s\n", result.completed, total,
                 (dir / "sweep.csv").string().c_str());
    return 1;
  }
  return 0;
}

}  // namespace

void makeDirectory(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw OutputError("cannot create output directory '" + dir.string() + "': " + (ec ? ec.message() : "not a directory"));
}

// Runs one scenario into `dir`: trajectory.csv streamed while the run goes, then
// metrics.json, scenario.json and the figures. Throws OutputError.
ExportedRun exportRun(const Scenario& s, const fs::path& dir, const Options& o, const QString& label) {
  ExportedRun result;
  result.record.scenario = s;
  std::unique_ptr<TrajectoryCsvWriter> csv;
  if (o.formats.csv) csv = std::make_unique<TrajectoryCsvWriter>(dir / "trajectory.csv");
  // Figures draw from a bounded recording (every row up to 2^17 cycles, min/max-decimated
  // beyond), so memory stays bounded for any run length; --formats csv,json keeps no rows.
  const bool keepRows = o.formats.anyImage();
  DecimatedRecording plotted;
  result.metrics = runScenario(s, [&](const Sample& row) {
    if (csv) csv->append(row);
    if (keepRows) plotted.append(row);
  });
  plotted.flush();
  result.record.recording = plotted.rows();
  result.record.outcome = result.metrics.outcome;
  if (csv) csv->commit();
  if (o.formats.json) writeFileAtomically(dir / "metrics.json", metricsToJson(result.metrics));
  writeFileAtomically(dir / "scenario.json", scenarioToJson(s));
  for (auto format : imageFormats(o.formats))
    for (auto figure : ui::kFigures) {
      const QString path = QString::fromStdString(
          (dir / (std::string(ui::figureName(figure)) + "." + std::string(ui::formatExtension(format)))).string());
      QString error;
      if (!ui::saveFigure(figure, {ui::RunView{&result.record, label}}, format, path, o.imageWidth, o.imageHeight, &error))
        throw OutputError(error.toStdString());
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
      std::fprintf(stderr, "fpisim: --sweep gives %llu combinations; add --yes to run more than 10000\n",
                   static_cast<unsigned long long>(count));
      return 2;
    }
    if (count > 10'000'000) {
      std::fprintf(stderr, "fpisim: --sweep gives %llu combinations; at most 10000000 are supported\n",
                   static_cast<unsigned long long>(count));
      return 2;
    }
    try {
      plan = planSweep(o.scenario, o.sweeps);
    } catch (const ScenarioError& e) {
      std::fprintf(stderr, "fpisim: %s\n", e.what());
      return 2;
    }
  }
  try {
    if (o.paperReport) return runPaperReport(o);
    makeDirectory(dir);
    if (plan) return runSweepExport(o, dir, *plan);
    if (o.compare) {
      runCompare(o, dir);
      return 0;
    }
    const QString label = o.scenario.controller.adaptive ? "adaptive" : "non-adaptive";
    const ExportedRun run = exportRun(o.scenario, dir, o, label);
    printSummary(o.sourceDescription + " (" + label + ")", run.metrics, dir);
  } catch (const OutputError& e) {
    std::fprintf(stderr, "fpisim: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace fpi::app
