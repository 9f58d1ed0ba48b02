// Stress of the window (issue 6): with a fixed seed, a thousand random operations while
// runs stream — parameter edits through the panel's widgets (also invalid ones), preset
// switches, run / pause / stop / reset, twin-mode toggles, speed changes, small stability
// maps computed, cancelled and clicked — with a few milliseconds of events between them;
// then the window is closed. It must not crash or hang (CTest's TIMEOUT bounds it), and the
// memory must come back near its level before the stress. Also run under ThreadSanitizer.

#include "gui_test_support.h"
#include <malloc.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include "core/presets.h"
#include "core/splitmix64.h"
#include "ui/main_window.h"
#include "ui/map_view.h"
#include "ui/parameter_panel.h"
#include "ui/parameter_widgets.h"

using namespace fpi;
using namespace fpi::ui;

namespace {

// Under a sanitizer 400 (an operation takes 40-75 ms there, 9 in the plain build): the
// monkey (test_monkey.cpp) walks every action under ASan + UBSan as well.
#if defined(FPI_TEST_ASAN) || defined(FPI_TEST_TSAN)
constexpr int kOperations = 400;
#else
constexpr int kOperations = 1000;
#endif
constexpr std::uint64_t kSeed = 20261214;
// The sanitizers' allocators keep freed memory (shadow pages; ASan's quarantine of 256 MB)
// and malloc_trim cannot return it: there only a gross leak is caught (LSan checks leaks
// exactly under ASan); the plain build holds the real bound.
#if defined(FPI_TEST_ASAN)
constexpr long kAllowedGrowth_kB = 1536 * 1024;  // ~420 MB seen (GCC), ~480 MB (clang)
#elif defined(FPI_TEST_TSAN)
constexpr long kAllowedGrowth_kB = 512 * 1024;  // ~120 MB seen
#else
constexpr long kAllowedGrowth_kB = 50 * 1024;
#endif

// Resident memory after handing freed heap back to the system (glibc keeps it otherwise,
// per thread arena, and that would read as growth).
long residentKiB() {
  malloc_trim(0);
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

// Lets queued work (frames, restarts, map notices) happen, bounded.
void settle(int ms) {
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < ms) QTest::qWait(10);
}

class Stress {
 public:
  Stress(MainWindow& w, std::uint64_t seed) : w_(w), rng_(seed) {}

  int below(int n) { return static_cast<int>(rng_.next() % static_cast<std::uint64_t>(n)); }
  double uniform() { return rng_.uniform(); }

  void sliderOf(const char* key) {
    auto* slider = w_.findChild<QSlider*>(QString::fromLatin1(key) + QStringLiteral("/slider"));
    QVERIFY2(slider, key);
    slider->setValue(slider->minimum() + below(slider->maximum() - slider->minimum() + 1));
  }

  void spinOf(const char* key, double value) {
    auto* spin = w_.findChild<SciSpinBox*>(QString::fromLatin1(key));
    QVERIFY2(spin, key);
    spin->setValue(value);
  }

  // Typed into the spin box as a user would, garbage included.
  void typeInto(const char* key, const char* text) {
    auto* spin = w_.findChild<SciSpinBox*>(QString::fromLatin1(key));
    QVERIFY2(spin, key);
    QTest::keyClick(spin, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(spin, QString::fromLatin1(text));
    QTest::keyClick(spin, Qt::Key_Return);
  }

  void stepCombo(const char* name) {
    auto* combo = w_.findChild<QComboBox*>(QString::fromLatin1(name));
    QVERIFY2(combo, name);
    static const Qt::Key keys[] = {Qt::Key_Down, Qt::Key_Up, Qt::Key_Down, Qt::Key_Home, Qt::Key_End};
    QTest::keyClick(combo, keys[below(5)]);
  }

  void trigger(const QString& text) {
    for (QAction* a : w_.findChildren<QAction*>())
      if (a->text() == text && a->isEnabled()) {
        a->trigger();
        return;
      }
  }

  void one() {
    switch (below(20)) {
      case 0: case 1: sliderOf("buffer_length"); break;
      case 2: spinOf("buffer_length", below(3) == 0 ? 2.0 : 3 + below(40)); break;  // 2 is refused
      case 3: sliderOf("cycle_time_s"); break;
      case 4: spinOf("cycle_time_s", below(2) ? 20.0 : 1e-3); break;  // δt > T is refused
      case 5: sliderOf("noise_amplitude"); break;
      case 6: sliderOf("controller.R"); break;
      case 7: case 8: sliderOf("controller.lambda_a"); break;
      case 9: {
        static const char* const texts[] = {"abc", "1.5", "-0.2", "0.33", "1e-3", "", "0.9"};
        static const char* const keys[] = {"controller.lambda_a", "noise_amplitude", "controller.R", "buffer_length"};
        typeInto(keys[below(4)], texts[below(7)]);
        break;
      }
      case 10: case 11: stepCombo("presetCombo"); break;
      case 12: trigger(below(2) ? QStringLiteral("Pause") : QStringLiteral("Resume")); break;
      case 13: trigger(below(2) ? QStringLiteral("Stop") : QStringLiteral("Run")); break;
      case 14: trigger(QStringLiteral("Reset")); break;
      case 15: stepCombo("modeCombo"); break;
      case 16: stepCombo("speedCombo"); break;
      case 17: {
        MapView* map = w_.mapView();
        map->setAxis(0, QStringLiteral("buffer_length"), QStringLiteral("3"), QString::number(3 + below(3)),
                     QStringLiteral("1"));
        map->setAxis(1, QStringLiteral("controller.lambda_a"), QStringLiteral("0.5"), QStringLiteral("1"),
                     below(4) == 0 ? QStringLiteral("0") : QStringLiteral("0.5"));  // step 0 is refused
        map->compute();
        break;
      }
      case 18:
        if (below(2)) w_.mapView()->cancel();
        else w_.mapView()->chooseCell(below(3), below(2));
        break;
      default: QTest::qWait(15); break;  // let a run stream for a while
    }
  }

 private:
  MainWindow& w_;
  SplitMix64 rng_;
};

}  // namespace

class StressTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void thousandRandomOperations();

 private:
  QTemporaryDir settingsDir_;
};

void StressTest::initTestCase() {
  QVERIFY(fpi::test::isolateSettings(settingsDir_));
}

void StressTest::thousandRandomOperations() {
  // A first window warms Qt's caches (fonts, glyphs, styles), so that they do not count
  // as growth.
  {
    MainWindow warm(MainWindow::Options{false});
    warm.show();
    QVERIFY(warm.setScenario(presetScenario("paper-L5-noise-adaptive")));
    QTRY_VERIFY_WITH_TIMEOUT(warm.isRunShown(), 60000);
    warm.mapDock()->show();
    settle(100);
    warm.close();
  }
  settle(200);
  const long before_kB = residentKiB();

  auto w = std::make_unique<MainWindow>(MainWindow::Options{false});
  w->resize(1280, 800);
  w->show();
  w->mapDock()->show();
  QVERIFY(w->setScenario(presetScenario("paper-L5-adaptive")));

  QSignalSpy runs(w.get(), &MainWindow::runStarted);
  QSignalSpy maps(w->mapView(), &MapView::computed);
  Stress stress(*w, kSeed);
  QElapsedTimer clock;
  clock.start();
  // FPI_STRESS_OPERATIONS=N soaks longer (locally); CI runs the fixed thousand.
  const int operations = qEnvironmentVariableIntValue("FPI_STRESS_OPERATIONS") > 0
                             ? qEnvironmentVariableIntValue("FPI_STRESS_OPERATIONS")
                             : kOperations;
  int done = 0;
  for (; done < operations; ++done) {
    stress.one();
    if (QTest::currentTestFailed()) return;
    QTest::qWait(1 + stress.below(4));  // 1…4 ms of events between operations
  }
  const qint64 stress_ms = clock.elapsed();
  const qsizetype runsStarted = runs.count(), mapsDrawn = maps.count();
  const long during_kB = residentKiB();

  // The window still works: a valid scenario runs to its end.
  w->setSpeed(0.0);
  QVERIFY(w->setScenario(presetScenario("paper-L5-adaptive")));
  QTRY_VERIFY_WITH_TIMEOUT(w->isRunShown(), 60000);
  QCOMPARE(w->liveRun().record(0).outcome.steps, std::int64_t{10000});

  w->close();
  w.reset();
  settle(300);
  const long after_kB = residentKiB();
  std::printf("stress: %d operations in %lld ms (%lld runs started, %lld maps drawn); VmRSS before %ld kB, at the end of the stress %ld kB, after "
              "closing %ld kB (growth %ld kB, allowed %ld kB)\n",
              done, static_cast<long long>(stress_ms), static_cast<long long>(runsStarted),
              static_cast<long long>(mapsDrawn), before_kB, during_kB, after_kB, after_kB - before_kB,
              kAllowedGrowth_kB);
  std::fflush(stdout);
  QCOMPARE(done, operations);
  QVERIFY(runsStarted > operations / 20);  // the operations did restart runs (~180 in 1000)
  QVERIFY(mapsDrawn > 0);
  QVERIFY(before_kB > 0 && after_kB > 0);
  QVERIFY2(after_kB - before_kB < kAllowedGrowth_kB,
           qPrintable(QStringLiteral("VmRSS grew from %1 kB to %2 kB").arg(before_kB).arg(after_kB)));
}

QTEST_MAIN(StressTest)
#include "test_stress.moc"
