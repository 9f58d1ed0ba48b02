#include "app/animate.h"

#include <cstdio>
#include <filesystem>

#include <QDir>
#include <QFileInfo>

#include "app/headless.h"
#include "app/progress.h"
#include "core/decimated_recording.h"
#include "core/output_file.h"
#include "core/run.h"
#include "ui/animation.h"

namespace fpi::app {
namespace {

// The run without output files: its rows (bounded as for the figures) and metrics.
ExportedRun recordRun(const Scenario& s, const RunHooks& hooks) {
  ExportedRun result;
  result.record.scenario = s;
  DecimatedRecording plotted;
  std::uint64_t cycles = 0;
  result.metrics = runScenario(
      s,
      [&](const Sample& row) {
        plotted.append(row);
        if (hooks.progress && (++cycles & 1023) == 0) hooks.progress->update(cycles);
      },
      hooks.stop);
  result.stopped = result.metrics.outcome.status == RunStatus::Running;
  if (hooks.progress) hooks.progress->update(result.stopped ? cycles : static_cast<std::uint64_t>(s.cycleCount()));
  if (result.stopped) result.metrics.outcome.reason = kInterruptedReason;
  plotted.flush();
  result.record.recording = plotted.rows();
  result.record.outcome = result.metrics.outcome;
  return result;
}

std::string native(const QString& path) {
  return QDir::toNativeSeparators(QFileInfo(path).absoluteFilePath()).toLocal8Bit().toStdString();
}

}  // namespace

int runAnimate(const Options& o, const std::atomic<bool>* stop) {
  const QString label = QString::fromStdString(controllerLabel(o.scenario));
  ExportedRun run;
  {
    Progress progress(static_cast<std::uint64_t>(o.scenario.cycleCount()), "cycles");
    const RunHooks hooks{stop, &progress, 0};
    if (!o.outDir.isEmpty()) {
      const std::filesystem::path dir = o.outDir.toStdString();
      makeDirectory(dir);
      Options keep = o;
      keep.keepRows = true;
      run = exportRun(o.scenario, dir, keep, label, hooks);
      progress.finish();
      printSummary(o.sourceDescription + " (" + label + ")", run, dir);
    } else {
      run = recordRun(o.scenario, hooks);
    }
  }
  if (run.stopped) {
    std::fprintf(stderr, "fpisim: interrupted after %lld cycles, before the animation: no animation written%s\n",
                 static_cast<long long>(run.metrics.outcome.steps),
                 o.outDir.isEmpty() ? "" : " (the cycles computed are in --out)");
    return 1;
  }

  ui::AnimationOutcome made;
  {
    const auto format = ui::animationFormatOf(o.animatePath);
    const int fps = format ? ui::effectiveFps(o.animation, *format) : 1;
    const std::vector<ui::RunView> views{ui::RunView{&run.record, label}};
    Progress progress(
        static_cast<std::uint64_t>(ui::animationFrameCount(ui::animationDuration(views), o.animation.speed, fps)),
        "frames", "animation");
    made = ui::exportAnimation(views, o.animation, o.animatePath,
                               [&](std::int64_t done, std::int64_t) { progress.update(static_cast<std::uint64_t>(done)); },
                               stop);
  }
  if (made.stopped) {
    if (made.frames == 0)
      std::fprintf(stderr, "fpisim: interrupted before the first frame: no animation written\n");
    else
      std::fprintf(stderr, "fpisim: interrupted: the first %lld of %lld frames (t = 0 to %g s) are written to %s\n",
                   static_cast<long long>(made.frames), static_cast<long long>(made.total), made.shownUpTo_s,
                   native(o.animatePath).c_str());
    return 1;
  }
  if (!made.ok) {
    std::fprintf(stderr, "fpisim: %s\n", made.error.toLocal8Bit().constData());
    return 1;
  }
  if (o.outDir.isEmpty())
    std::printf("%s (%s): %s, %lld cycles\n", o.sourceDescription.toLocal8Bit().constData(),
                label.toLocal8Bit().constData(),
                run.metrics.outcome.status == RunStatus::Diverged ? "diverged" : "completed",
                static_cast<long long>(run.metrics.outcome.steps));
  std::printf("animation: %lld frames of %dx%d at %d frames/s, speed %g (%g s): written to %s\n",
              static_cast<long long>(made.frames), made.size.width(), made.size.height(), made.fps,
              o.animation.speed, static_cast<double>(made.frames) / made.fps, native(o.animatePath).c_str());
  return 0;
}

}  // namespace fpi::app
