#pragma once
// Shared set-up of the window tests.

#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>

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

}  // namespace fpi::test
