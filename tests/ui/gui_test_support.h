#pragma once
// Shared set-up of the window tests.

#include <bit>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <QElapsedTimer>
#include <QSettings>
#include <QSize>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include "core/run.h"
#include "ui/main_window.h"

// FPI_TEST_ASAN or FPI_TEST_TSAN under a sanitizer, whose allocator keeps freed memory
// and whose checks slow the GUI thread (GCC names the sanitizers by macros, clang by
// __has_feature).
#if defined(__SANITIZE_ADDRESS__)
#define FPI_TEST_ASAN 1
#elif defined(__SANITIZE_THREAD__)
#define FPI_TEST_TSAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FPI_TEST_ASAN 1
#elif __has_feature(thread_sanitizer)
#define FPI_TEST_TSAN 1
#endif
#endif

namespace fpi::test {

// Points QStandardPaths and QSettings at `dir`, so that no test reads or writes the
// user's settings. Returns false when the directory could not be made.
// With FPI_SCREENSHOT_DIR set, saves `w` there as NAME.png (for looking at, not checked).
inline void saveIfAsked(QWidget& w, const QString& name) {
  const QString dir = qEnvironmentVariable("FPI_SCREENSHOT_DIR");
  if (!dir.isEmpty()) w.grab().save(dir + QLatin1Char('/') + name + QStringLiteral(".png"));
}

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

// A run computed by the core alone, to compare with what the window shows.
struct Headless {
  std::vector<Sample> rows;
  Metrics metrics;
};

inline Headless runHeadless(const Scenario& s) {
  Headless h;
  h.metrics = runScenario(s, [&h](const Sample& row) { h.rows.push_back(row); });
  return h;
}

inline bool sameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

inline bool sameBits(const std::optional<double>& a, const std::optional<double>& b) {
  return a.has_value() == b.has_value() && (!a || sameBits(*a, *b));
}

// Empty when every row and channel of the window's record equals the headless run bit for bit.
inline QString difference(const RunRecord& window, const Headless& headless) {
  if (window.recording.size() != headless.rows.size())
    return QStringLiteral("%1 rows in the window, %2 headless").arg(window.recording.size()).arg(headless.rows.size());
  for (std::size_t c = 0; c < kChannelCount; ++c) {
    const std::vector<double>& column = window.recording[static_cast<Channel>(c)];
    for (std::size_t i = 0; i < headless.rows.size(); ++i)
      if (!sameBits(column[i], headless.rows[i].data()[c]))
        return QStringLiteral("channel %1 row %2: %3 vs %4")
            .arg(QString::fromUtf8(kChannels[c].csvName.data(), static_cast<qsizetype>(kChannels[c].csvName.size())))
            .arg(i)
            .arg(column[i], 0, 'g', 17)
            .arg(headless.rows[i].data()[c], 0, 'g', 17);
  }
  const Metrics& m = headless.metrics;
  if (window.outcome.status != m.outcome.status || window.outcome.steps != m.outcome.steps)
    return QStringLiteral("outcomes differ");
  return {};
}

inline bool sameMetrics(const Metrics& a, const Metrics& b) {
  return a.outcome.status == b.outcome.status && a.outcome.steps == b.outcome.steps && sameBits(a.rmsError, b.rmsError) &&
         sameBits(a.maxAbsError, b.maxAbsError) && sameBits(a.iae, b.iae) && sameBits(a.ise, b.ise) &&
         sameBits(a.rmsU, b.rmsU) && sameBits(a.maxAbsU, b.maxAbsU) && sameBits(a.controlEffort, b.controlEffort);
}

}  // namespace fpi::test
