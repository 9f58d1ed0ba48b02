#pragma once
// Shared set-up of the window tests.

#include <cstdint>
#include <memory>

#include <QElapsedTimer>
#include <QSettings>
#include <QSize>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include "ui/main_window.h"

namespace fpi::test {

// Points QStandardPaths and QSettings at `dir`, so that no test reads or writes the
// user's settings. Returns false when the directory could not be made.
inline bool isolateSettings(const QTemporaryDir& dir) {
  QStandardPaths::setTestModeEnabled(true);
  if (!dir.isValid()) return false;
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir.path());
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir.path());
  return true;
}

// A shown window that neither reads nor writes the session settings.
inline std::unique_ptr<ui::MainWindow> makeWindow(QSize size = QSize(1280, 800)) {
  auto w = std::make_unique<ui::MainWindow>(ui::MainWindow::Options{/*useSettings=*/false});
  w->resize(size);
  w->show();
  return w;
}

// Waits until a run newer than generation `newerThan` has finished and is fully shown.
inline bool waitForFinishedRun(ui::MainWindow& w, std::uint64_t newerThan = 0, int timeout_ms = 30000) {
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < timeout_ms) {
    if (w.liveRun().generation() > newerThan && w.isRunShown()) return true;
    QTest::qWait(10);
  }
  return false;
}

}  // namespace fpi::test
