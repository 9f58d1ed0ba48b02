// The window computes what the core computes (issue 6): a run in the window and the same
// scenario run headless give bit-identical channels, for a single run and for twins, and a
// scenario saved from the window reproduces the window's run exactly. Short runs: the window
// keeps every row of runs this short.

#include "gui_test_support.h"
#include <bit>
#include <cstdint>
#include <memory>

#include <QElapsedTimer>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include "core/presets.h"
#include "core/run.h"
#include "core/simulation.h"
#include "ui/main_window.h"

using namespace fpi;
using namespace fpi::ui;
using namespace fpi::test;

namespace {


Scenario noisePreset2s() {
  Scenario s = presetScenario("paper-L5-noise-adaptive");
  s.duration_s = 2.0;
  return s;
}

}  // namespace

class DeterminismTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void windowRunEqualsHeadlessRun();
  void twinRunsEqualHeadlessRuns();
  void savedScenarioReproducesTheRun();

 private:
  QTemporaryDir dir_;
};

void DeterminismTest::initTestCase() {
  QVERIFY(fpi::test::isolateSettings(dir_));
}

void DeterminismTest::windowRunEqualsHeadlessRun() {
  MainWindow w(MainWindow::Options{false});
  w.show();
  const Scenario s = noisePreset2s();
  QVERIFY(w.setScenario(s));
  QVERIFY(waitForFinishedRun(w));
  QVERIFY(w.scenario() == s);
  const RunRecord& rec = w.liveRun().record(0);
  QCOMPARE(rec.recording.size(), std::size_t{2000});
  const Headless h = runHeadless(s);
  const QString diff = difference(rec, h);
  QVERIFY2(diff.isEmpty(), qPrintable(diff));
  QVERIFY(sameMetrics(w.liveRun().metrics(0), h.metrics));

  // Streaming at real-time speed, paused and resumed on the way, changes nothing.
  w.setSpeed(4.0);
  const std::uint64_t before = w.liveRun().generation();
  w.startRun();
  QTest::qWait(150);
  w.setPaused(true);
  QTest::qWait(60);
  w.setPaused(false);
  w.setSpeed(0.0);
  QVERIFY(waitForFinishedRun(w, before));
  const QString diff2 = difference(w.liveRun().record(0), h);
  QVERIFY2(diff2.isEmpty(), qPrintable(diff2));
}

void DeterminismTest::twinRunsEqualHeadlessRuns() {
  MainWindow w(MainWindow::Options{false});
  w.show();
  w.setControllers(kTwinChoices);
  QVERIFY(w.setScenario(noisePreset2s()));
  QVERIFY(waitForFinishedRun(w));
  QCOMPARE(w.liveRun().sideCount(), 2);
  Scenario adaptive = noisePreset2s();
  const Headless ha = runHeadless(adaptive);
  const Headless hn = runHeadless(twinOf(adaptive));
  QVERIFY(!hn.rows.empty() && !sameBits(ha.rows.back().u(), hn.rows.back().u()));  // two different controllers
  for (auto [side, h] : {std::pair{0, &ha}, std::pair{1, &hn}}) {
    const QString diff = difference(w.liveRun().record(side), *h);
    QVERIFY2(diff.isEmpty(), qPrintable(QStringLiteral("side %1: %2").arg(side).arg(diff)));
    QVERIFY(sameMetrics(w.liveRun().metrics(side), h->metrics));
  }
}

void DeterminismTest::savedScenarioReproducesTheRun() {
  MainWindow w(MainWindow::Options{false});
  w.show();
  QVERIFY(w.setScenario(noisePreset2s()));
  QVERIFY(waitForFinishedRun(w));
  // Edited in the window: a value no preset has, so the file must carry it.
  Scenario edited = w.scenario();
  edited.controller.lambda_a = 0.7300000000000001;
  edited.seed = 12345;
  const std::uint64_t before = w.liveRun().generation();
  QVERIFY(w.setScenario(edited));
  QVERIFY(waitForFinishedRun(w, before));

  const QString path = dir_.filePath(QStringLiteral("saved.json"));
  QString error;
  QVERIFY2(w.saveScenarioFile(path, &error), qPrintable(error));
  const Scenario loaded = loadScenarioFile(QFile::encodeName(path).toStdString());
  QVERIFY(loaded == w.scenario());
  QVERIFY(sameBits(loaded.controller.lambda_a, 0.7300000000000001));
  const Headless h = runHeadless(loaded);
  const QString diff = difference(w.liveRun().record(0), h);
  QVERIFY2(diff.isEmpty(), qPrintable(diff));
  QVERIFY(sameMetrics(w.liveRun().metrics(0), h.metrics));
}

QTEST_MAIN(DeterminismTest)
#include "test_determinism.moc"
