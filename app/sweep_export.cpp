#include "app/sweep_export.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "app/progress.h"
#include "app/run_export.h"
#include "app/sweep_shards.h"
#include "core/output_file.h"
#include "core/sweep_parts.h"
#include "ui/sweep_figure.h"

namespace fpi::app {

namespace fs = std::filesystem;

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

}  // namespace fpi::app
