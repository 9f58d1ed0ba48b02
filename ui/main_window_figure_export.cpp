// The window's figure and animation exports (MainWindow, ui/main_window.h): File → Export
// figures (ui/figure_export_dialog.h) and File → Export animation (ui/animation_dialog.h).
#include "ui/main_window.h"

#include <QDir>
#include <QFileInfo>
#include <QStatusBar>

#include "ui/animation_dialog.h"
#include "ui/figure_export_dialog.h"

namespace fpi::ui {

bool MainWindow::exportFigures(std::optional<Figure> figure, ImageFormat format, const QString& path, int width,
                               int height, QString* error) {
  if (live_.sideCount() == 0) {
    if (error) *error = tr("there is no run to export yet");
    return false;
  }
  std::vector<RunView> runs;
  for (int i = 0; i < live_.sideCount(); ++i) runs.push_back({&live_.record(i), live_.label(i)});
  const QString ext = QString::fromLatin1(formatExtension(format).data());
  if (figure) {
    if (!saveFigure(*figure, runs, format, path, width, height, error)) return false;
    lastDir_ = QFileInfo(path).absolutePath();
    statusBar()->showMessage(tr("Figure written to %1").arg(QDir::toNativeSeparators(path)), 8000);
    return true;
  }
  const QDir dir(path);
  if (!dir.exists()) {
    if (error) *error = tr("cannot write figures into '%1': the directory does not exist").arg(QDir::toNativeSeparators(path));
    return false;
  }
  for (Figure f : kFigures) {
    const QString file = dir.filePath(QString::fromLatin1(figureName(f).data()) + QLatin1Char('.') + ext);
    if (!saveFigure(f, runs, format, file, width, height, error)) return false;
  }
  lastDir_ = dir.absolutePath();
  statusBar()->showMessage(tr("Six figures written to %1").arg(QDir::toNativeSeparators(dir.absolutePath())), 8000);
  return true;
}

bool MainWindow::exportAnimation(const AnimationSettings& settings, const QString& path, QString* error) {
  if (live_.sideCount() == 0) {
    if (error) *error = tr("there is no run to export yet");
    return false;
  }
  if (isRunActive() && !isPaused()) {
    if (error) *error = tr("the run is still going: wait until it ends, or pause or stop it");
    return false;
  }
  // Copies: the window's records may grow while the progress dialog lets events through.
  std::vector<RunRecord> records;
  for (int i = 0; i < live_.sideCount(); ++i) records.push_back(live_.record(i));
  std::vector<RunView> runs;
  for (int i = 0; i < live_.sideCount(); ++i) runs.push_back({&records[static_cast<std::size_t>(i)], live_.label(i)});
  const AnimationOutcome made = exportAnimationWithProgress(this, runs, settings, path);
  if (!made.ok) {
    if (error) *error = made.stopped ? tr("stopped before the first frame: no animation written") : made.error;
    return false;
  }
  lastDir_ = QFileInfo(path).absolutePath();
  statusBar()->showMessage(made.stopped ? tr("Stopped: the first %1 of %2 frames written to %3")
                                              .arg(made.frames)
                                              .arg(made.total)
                                              .arg(QDir::toNativeSeparators(path))
                                        : tr("Animation of %1 frames written to %2").arg(made.frames).arg(QDir::toNativeSeparators(path)),
                           8000);
  return true;
}

void MainWindow::exportAnimationDialog() {
  const QString dir = lastDir_.isEmpty() ? QDir::homePath() : lastDir_;
  AnimationDialog dialog([this](const AnimationSettings& s, const QString& path,
                                QString* error) { return exportAnimation(s, path, error); },
                         QDir(dir).filePath(QStringLiteral("animation.gif")), this);
  dialog.exec();
}

void MainWindow::exportFiguresDialog(std::optional<Figure> preselected) {
  runFigureExportDialog(this, lastDir_.isEmpty() ? QDir::homePath() : lastDir_, preselected,
                        [this](std::optional<Figure> figure, ImageFormat format, const QString& path, int width,
                               int height, QString* error) {
                          return exportFigures(figure, format, path, width, height, error);
                        });
}

}  // namespace fpi::ui
