#include "app/animate.h"

#include "ui/language.h"

#include <cstdio>
#include <filesystem>

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

#include "app/progress.h"
#include "app/run_export.h"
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
  if (result.stopped) setStopCause(result.metrics.outcome, StopCause::Interrupted);
  plotted.flush();
  result.record.recording = plotted.rows();
  result.record.outcome = result.metrics.outcome;
  return result;
}

// The context of this file's translations.
class Animate {
  Q_DECLARE_TR_FUNCTIONS(Animate)
};

void say(std::FILE* to, const QString& line) {
  std::fprintf(to, "%s\n", line.toLocal8Bit().constData());
  std::fflush(to);
}

}  // namespace

int runAnimate(const Options& o, const std::atomic<bool>* stop) {
  const QString label = QString::fromStdString(controllerLabel(o.scenario));
  const QString drawnLabel = ui::coreText(controllerLabel(o.scenario));  // in the figures' language
  ExportedRun run;
  {
    Progress progress(static_cast<std::uint64_t>(o.scenario.cycleCount()), "cycles");
    const RunHooks hooks{stop, &progress, 0};
    if (!o.outDir.isEmpty()) {
      const std::filesystem::path dir = o.outDir.toStdString();
      makeDirectory(dir);
      Options keep = o;
      keep.keepRows = true;
      run = exportRun(o.scenario, dir, keep, drawnLabel, hooks);
      progress.finish();
      printSummary(o.sourceDescription + " (" + label + ")", run, dir);
    } else {
      run = recordRun(o.scenario, hooks);
    }
  }
  if (run.stopped) {
    say(stderr,
        o.outDir.isEmpty()
            ? Animate::tr("fpisim: interrupted after %1 cycles, before the animation: no animation written")
                  .arg(run.metrics.outcome.steps)
            : Animate::tr("fpisim: interrupted after %1 cycles, before the animation: no animation written (the "
                          "cycles computed are in --out)")
                  .arg(run.metrics.outcome.steps));
    return 1;
  }

  ui::AnimationOutcome made;
  {
    const auto format = ui::animationFormatOf(o.animatePath);
    const int fps = format ? ui::effectiveFps(o.animation, *format) : 1;
    const std::vector<ui::RunView> views{ui::RunView{&run.record, drawnLabel}};
    Progress progress(
        static_cast<std::uint64_t>(ui::animationFrameCount(ui::animationDuration(views), o.animation.speed, fps)),
        "frames", "animation");
    made = ui::exportAnimation(
        views, o.animation, o.animatePath,
        [&](std::int64_t done, std::int64_t) { progress.update(static_cast<std::uint64_t>(done)); }, stop);
  }
  const QString where = QDir::toNativeSeparators(QFileInfo(o.animatePath).absoluteFilePath());
  if (made.stopped) {
    if (made.frames == 0)
      say(stderr, Animate::tr("fpisim: interrupted before the first frame: no animation written"));
    else
      say(stderr, Animate::tr("fpisim: interrupted: the first %1 of %2 frames (t = 0 to %3 s) are written to %4")
                      .arg(made.frames)
                      .arg(made.total)
                      .arg(made.shownUpTo_s, 0, 'g', 6)
                      .arg(where));
    return 1;
  }
  if (!made.ok) {
    say(stderr, QStringLiteral("fpisim: ") + made.error);
    return 1;
  }
  if (o.outDir.isEmpty())
    say(stdout,
        Animate::tr("%1 (%2): %3, %4 cycles")
            .arg(o.sourceDescription, label,
                 run.metrics.outcome.status == RunStatus::Diverged ? Animate::tr("diverged") : Animate::tr("completed"))
            .arg(run.metrics.outcome.steps));
  say(stdout, Animate::tr("animation: %1 frames of %2x%3 at %4 frames/s, speed %5 (%6 s): written to %7")
                  .arg(made.frames)
                  .arg(made.size.width())
                  .arg(made.size.height())
                  .arg(made.fps)
                  .arg(o.animation.speed, 0, 'g', 6)
                  .arg(static_cast<double>(made.frames) / made.fps, 0, 'g', 6)
                  .arg(where));
  return 0;
}

}  // namespace fpi::app
