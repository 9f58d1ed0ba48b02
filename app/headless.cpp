#include "app/headless.h"

#include <cstdio>
#include <filesystem>

#include <QDir>

#include "core/output_file.h"
#include "core/recording.h"
#include "core/run.h"
#include "core/trajectory_csv.h"
#include "ui/figures.h"

namespace fpi::app {
namespace {

namespace fs = std::filesystem;

struct ExportedRun {
  RunRecord record;
  Metrics metrics;
};

std::vector<ui::ImageFormat> imageFormats(const OutputFormats& f) {
  std::vector<ui::ImageFormat> out;
  if (f.png) out.push_back(ui::ImageFormat::Png);
  if (f.svg) out.push_back(ui::ImageFormat::Svg);
  if (f.pdf) out.push_back(ui::ImageFormat::Pdf);
  return out;
}

// Runs one scenario into `dir`: trajectory.csv streamed while the run goes, then
// metrics.json, scenario.json and the figures. Throws OutputError.
ExportedRun exportRun(const Scenario& s, const fs::path& dir, const Options& o, const QString& label) {
  ExportedRun result;
  result.record.scenario = s;
  std::unique_ptr<TrajectoryCsvWriter> csv;
  if (o.formats.csv) csv = std::make_unique<TrajectoryCsvWriter>(dir / "trajectory.csv");
  const bool keepRows = o.formats.anyImage();
  if (keepRows) result.record.recording.reserve(static_cast<std::size_t>(std::min<std::int64_t>(s.cycleCount(), 1 << 22)));
  result.metrics = runScenario(s, [&](const Sample& row) {
    if (csv) csv->append(row);
    if (keepRows) result.record.recording.append(row);
  });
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

}  // namespace

int runHeadless(const Options& o) {
  const fs::path dir = o.outDir.toStdString();
  try {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir)) throw OutputError("cannot create output directory '" + dir.string() + "': " + ec.message());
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
