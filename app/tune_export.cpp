#include "app/tune_export.h"

#include <chrono>
#include <cstdio>
#include <thread>

#include "app/progress.h"
#include "app/run_export.h"
#include "core/output_file.h"
#include "core/rules.h"
#include "core/tune.h"
#include "ui/tune_figure.h"

namespace fpi::app {

namespace fs = std::filesystem;

namespace {

std::string shortNumber(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace

int runTuneExport(const Options& o, const fs::path& dir, const std::atomic<bool>* stop) {
  TuneSettings settings = *o.tune;
  settings.jobs = static_cast<unsigned>(o.jobs);
  const std::string metric(toString(settings.objective));
  const auto started = std::chrono::steady_clock::now();
  Progress progress(settings.budget, "points");
  const TuneResult result = runTune(
      o.scenario, settings,
      [&](const TuneResult& r) {
        if (r.best) progress.setNote(", best " + metric + " " + shortNumber(r.evaluations[*r.best].objective));
        progress.update(r.evaluations.size());
      },
      stop);
  progress.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  // The scenario at the best point first: it is what the tune was for.
  if (o.formats.json && result.best)
    writeFileAtomically(dir / "best.json",
                        scenarioToJson(tunedScenario(o.scenario, settings, result.evaluations[*result.best].values)));
  if (o.formats.json) writeFileAtomically(dir / "tune.json", tuneJson(o.scenario, settings, result));
  if (o.formats.csv) writeFileAtomically(dir / "tune.csv", tuneCsv(o.scenario, settings, result));
  for (auto format : imageFormats(o.formats)) {
    const QString path = QString::fromStdString((dir / ("tune." + std::string(ui::formatExtension(format)))).string());
    QString error;
    if (!ui::saveTuneFigure(settings, result, format, path, o.imageWidth, o.imageHeight, &error))
      throw OutputError(error.toStdString());
  }

  const unsigned threads =
      o.jobs > 0 ? static_cast<unsigned>(o.jobs) : std::max(1u, std::thread::hardware_concurrency());
  std::printf("tune: %zu points (%zu runs, %zu repeated points) in %.2f s on %u thread(s), stop: %s\n",
              result.evaluations.size(), result.runs, result.repeats, seconds, threads, result.stopReason.c_str());
  if (result.best) {
    const TuneEvaluation& best = result.evaluations[*result.best];
    std::string at;
    for (std::size_t k = 0; k < settings.axes.size(); ++k)
      at += (at.empty() ? "" : " ") + settings.axes[k].key + "=" + formatNumber(best.values[k]);
    std::printf("  best %s%s %s at %s (evaluation %zu)\n",
                settings.over.empty()                  ? ""
                : settings.robust == TuneRobust::Worst ? "worst-variant "
                                                       : "mean ",
                metric.c_str(), shortNumber(best.objective).c_str(), at.c_str(), *result.best + 1);
    if (!settings.over.empty())
      std::printf("  worst variant there: %s\n", variantName(tuneVariants(o.scenario, settings), best.worst).c_str());
  }
  if (!result.best && !result.evaluations.empty())
    std::printf("  no point ran without diverging: no best point, and no best.json\n");
  std::printf("  written to %s\n", fs::absolute(dir).lexically_normal().string().c_str());
  if (result.interrupted) {
    std::fprintf(stderr, "fpisim: tune interrupted after %zu points: what was found is written to %s\n",
                 result.evaluations.size(), fs::absolute(dir).lexically_normal().string().c_str());
    return 1;
  }
  return 0;
}

}  // namespace fpi::app
