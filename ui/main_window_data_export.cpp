// The window's data export (MainWindow, ui/main_window.h): File → Export data, the
// trajectory CSV of docs/method.md §7, one file per side; a decimated side is computed again
// off the GUI thread (ui/data_export.h).
#include "ui/main_window.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QStatusBar>

#include "core/trajectory_csv.h"
#include "ui/data_export.h"

namespace fpi::ui {

namespace {

QString utf8(const std::string& s) { return QString::fromStdString(s); }

}  // namespace

bool MainWindow::exportData(const QString& path, QString* error) {
  if (live_.sideCount() == 0) {
    if (error) *error = tr("there is no run to export yet");
    return false;
  }
  const QFileInfo info(path);
  QStringList written;
  std::vector<Recompute> recompute;  // the decimated sides: computed again below
  try {
    for (int i = 0; i < live_.sideCount(); ++i) {
      QString target = path;
      if (live_.sideCount() > 1) {
        const QString suffix = info.suffix().isEmpty() ? QStringLiteral("csv") : info.suffix();
        const QString tag = utf8(comparison_.variants[static_cast<std::size_t>(i)].tag);
        target = info.dir().filePath(QStringLiteral("%1-%2.%3").arg(info.completeBaseName(), tag, suffix));
      }
      written << QDir::toNativeSeparators(target);
      if (live_.decimated(i)) {
        recompute.push_back({live_.record(i).scenario, live_.cycles(i), QFile::encodeName(target).toStdString()});
        continue;
      }
      TrajectoryCsvWriter writer(QFile::encodeName(target).toStdString());
      const Recording& rec = live_.record(i).recording;
      for (std::size_t r = 0; r < rec.size(); ++r) writer.append(rec.row(r));
      writer.commit();
    }
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
  if (!recompute.empty()) {
    // The progress dialog runs a nested event loop: no frame may take rows and no edit
    // may restart the run while it exports (both resume afterwards).
    const bool framing = frameTimer_.isActive();
    frameTimer_.stop();
    exporting_ = true;
    const QString why = writeRecomputed(this, recompute);
    exporting_ = false;
    if (framing) frameTimer_.start();
    if (debounce_.isActive() || pendingEdit_) debounce_.start();
    pendingEdit_ = false;
    if (!why.isEmpty()) {
      if (error) *error = why;
      return false;
    }
  }
  lastDir_ = info.absolutePath();
  statusBar()->showMessage(tr("Data written to %1").arg(written.join(QStringLiteral(", "))), 8000);
  return true;
}

void MainWindow::exportDataDialog() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Export data"), QDir(lastDir_).filePath(QStringLiteral("trajectory.csv")),
                                                    tr("CSV (*.csv)"));
  if (path.isEmpty()) return;
  QString error;
  if (!exportData(path, &error)) QMessageBox::warning(this, tr("Export data"), error);
}

}  // namespace fpi::ui
