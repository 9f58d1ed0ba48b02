#include "app/run_export.h"

#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "app/progress.h"
#include "core/buffer_replay.h"
#include "core/decimated_recording.h"
#include "core/output_file.h"
#include "core/run.h"
#include "core/trajectory_csv.h"
#include "ui/buffer_figure.h"

namespace fpi::app {

namespace fs = std::filesystem;

std::vector<ui::ImageFormat> imageFormats(const OutputFormats& f) {
  std::vector<ui::ImageFormat> out;
  if (f.png) out.push_back(ui::ImageFormat::Png);
  if (f.svg) out.push_back(ui::ImageFormat::Svg);
  if (f.pdf) out.push_back(ui::ImageFormat::Pdf);
  return out;
}

std::string absoluteText(const fs::path& p) { return fs::absolute(p).lexically_normal().string(); }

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

}  // namespace fpi::app
