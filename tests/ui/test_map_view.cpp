// Offscreen tests of the stability map in the window (issue 5): its cells are the core's
// sweep, a click on a cell runs the simulation with that cell's values, bad ranges are shown
// inline, and a long map can be cancelled or abandoned by closing the window. Every wait is
// bounded; CTest adds a TIMEOUT per test on top.

#include "gui_test_support.h"
#include <memory>

#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QRegularExpression>
#include <QTest>

#include <qcustomplot.h>

#include "core/presets.h"
#include "core/sweep.h"
#include "ui/main_window.h"
#include "ui/map_view.h"
#include "ui/metrics_panel.h"
#include "ui/parameter_panel.h"
#include "ui/parameter_widgets.h"

using namespace fpi;
using namespace fpi::ui;

namespace {

constexpr int kTimeout_ms = 30000;

using test::waitForFinishedRun;
std::unique_ptr<MainWindow> makeWindow() { return test::makeWindow(QSize(1600, 900)); }

Scenario shortPreset(const char* name, double duration_s) {
  Scenario s = presetScenario(name);
  s.duration_s = duration_s;
  return s;
}

// The small map of the tests: L = 3…6 × λa = 0.5, 1.0.
void setSmallMap(MapView& map) {
  map.setAxis(0, QStringLiteral("buffer_length"), QStringLiteral("3"), QStringLiteral("6"), QStringLiteral("1"));
  map.setAxis(1, QStringLiteral("controller.lambda_a"), QStringLiteral("0.5"), QStringLiteral("1.0"),
              QStringLiteral("0.5"));
}

bool computeAndWait(MapView& map) {
  QSignalSpy computed(&map, &MapView::computed);
  if (!map.compute()) return false;
  return computed.wait(kTimeout_ms) && !map.isComputing();
}

QCPColorMap* colorMapOf(QCustomPlot* plot) {
  for (int p = 0; p < plot->plottableCount(); ++p)
    if (auto* m = qobject_cast<QCPColorMap*>(plot->plottable(p))) return m;
  return nullptr;
}

QCPGraph* graphNamed(QCustomPlot* plot, const QString& name) {
  for (int g = 0; g < plot->graphCount(); ++g)
    if (plot->graph(g)->name() == name) return plot->graph(g);
  return nullptr;
}

}  // namespace

class MapViewTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void mapCellsEqualTheCoreSweep();
  void clickingACellRunsItsValues();
  void invalidRangesAreShownInline();
  void cancellingALargeMapStopsPromptly();
  void closingDuringAMapComputationIsClean();
  void twinMetricsShowTheirRatio();
  void screenshotOfTheMap();

 private:
  QTemporaryDir settingsDir_;
};

void MapViewTest::initTestCase() {
  QVERIFY(fpi::test::isolateSettings(settingsDir_));
}

void MapViewTest::mapCellsEqualTheCoreSweep() {
  auto w = makeWindow();
  QVERIFY(w->setScenario(shortPreset("paper-L5-adaptive", 1.0)));
  QVERIFY(waitForFinishedRun(*w));
  w->mapDock()->show();
  MapView* map = w->mapView();
  // The defaults the issue asks for.
  QCOMPARE(map->findChild<QComboBox*>(QStringLiteral("map/x/key"))->currentText(), QStringLiteral("buffer_length"));
  QCOMPARE(map->findChild<QComboBox*>(QStringLiteral("map/y/key"))->currentText(),
           QStringLiteral("controller.lambda_a"));
  QVERIFY(MapView::numericKeys().contains(QStringLiteral("plant.tau_s")));
  QVERIFY(!MapView::numericKeys().contains(QStringLiteral("plant.integrator")));

  setSmallMap(*map);
  QVERIFY(computeAndWait(*map));
  QVERIFY(!map->errorLabel()->isVisible());

  const SweepPlan expectedPlan = planSweep(w->scenario(), {parseSweepAxis("buffer_length=3:6:1"),
                                                           parseSweepAxis("controller.lambda_a=0.5:1.0:0.5")});
  const SweepResult expected = runSweep(expectedPlan, 1, nullptr);
  QCOMPARE(map->plan().size(), std::size_t{8});
  for (std::size_t c = 0; c < expectedPlan.size(); ++c) QVERIFY(map->plan().scenario(c) == expectedPlan.scenario(c));
  const SweepResult& got = map->result();
  QVERIFY(!got.cancelled);
  QCOMPARE(got.completed, std::size_t{8});
  QCOMPARE(map->progressBar()->value(), 8);
  QCOMPARE(map->progressBar()->maximum(), 8);

  // Each cell: the same metrics bit for bit, and the heat map shows its rms error.
  QCPColorMap* heat = colorMapOf(map->plot());
  QVERIFY(heat);
  int diverged = 0;
  for (std::size_t c = 0; c < expected.metrics.size(); ++c) {
    const Metrics& a = got.metrics[c];
    const Metrics& b = expected.metrics[c];
    QVERIFY(got.done[c]);
    QVERIFY(a.outcome.status == b.outcome.status);
    QCOMPARE(a.outcome.steps, b.outcome.steps);
    QVERIFY(a.rmsError == b.rmsError && a.maxAbsError == b.maxAbsError && a.iae == b.iae && a.ise == b.ise &&
            a.rmsU == b.rmsU && a.maxAbsU == b.maxAbsU && a.controlEffort == b.controlEffort);
    const int i = static_cast<int>(expectedPlan.valueIndex(c, 0)), j = static_cast<int>(expectedPlan.valueIndex(c, 1));
    if (b.outcome.status == RunStatus::Diverged) ++diverged;
    else QCOMPARE(heat->data()->cell(i, j), *b.rmsError);
  }
  if (diverged > 0) QVERIFY(graphNamed(map->plot(), QStringLiteral("diverged (%1)").arg(diverged)));
  // The current scenario (L = 5, λa = 0.9) is marked between λa = 0.5 and 1.0.
  QCPGraph* here = graphNamed(map->plot(), QStringLiteral("current scenario"));
  QVERIFY(here && here->data()->size() == 1);
  QCOMPARE(here->data()->constBegin()->key, 2.0);
  QVERIFY(std::abs(here->data()->constBegin()->value - 0.8) < 1e-12);
}

void MapViewTest::clickingACellRunsItsValues() {
  auto w = makeWindow();
  QVERIFY(w->setScenario(shortPreset("paper-L5-adaptive", 1.0)));
  QVERIFY(waitForFinishedRun(*w));
  w->mapDock()->show();
  MapView* map = w->mapView();
  setSmallMap(*map);
  QVERIFY(computeAndWait(*map));
  QCustomPlot* plot = map->plot();
  plot->replot();  // lay the axes out for pixel coordinates
  QTest::qWait(20);

  // A mouse click at the centre of the cell L = 4, λa = 0.5 (value indices 1, 0).
  QSignalSpy computed(map, &MapView::computed);
  QSignalSpy chosen(map, &MapView::cellChosen);
  const std::uint64_t before = w->liveRun().generation();
  const QPoint at(static_cast<int>(plot->xAxis->coordToPixel(1.0)), static_cast<int>(plot->yAxis->coordToPixel(0.0)));
  QTest::mouseClick(plot, Qt::LeftButton, {}, at);
  QCOMPARE(chosen.count(), 1);
  QCOMPARE(chosen.at(0).at(0).toString(), QStringLiteral("buffer_length"));
  QCOMPARE(chosen.at(0).at(1).toString(), QStringLiteral("4"));
  QCOMPARE(chosen.at(0).at(3).toString(), QStringLiteral("0.5"));

  // The panel shows the values and the main run restarts with them.
  QCOMPARE(w->findChild<SciSpinBox*>(QStringLiteral("buffer_length"))->value(), 4.0);
  QCOMPARE(w->findChild<SciSpinBox*>(QStringLiteral("controller.lambda_a"))->value(), 0.5);
  QVERIFY(waitForFinishedRun(*w, before));
  QCOMPARE(w->scenario().bufferLength, 4);
  QCOMPARE(w->scenario().controller.lambda_a, 0.5);
  QCOMPARE(w->liveRun().record(0).scenario.bufferLength, 4);
  // That run is the map's cell (1, 0): the same metrics.
  const std::size_t cell = 1 * 2 + 0;  // the last axis varies fastest
  QVERIFY(map->plan().scenario(cell) == w->scenario());
  QVERIFY(w->liveRun().metrics(0).rmsError == map->result().metrics[cell].rmsError);

  // The map was not recomputed, and its marker moved to the cell.
  QCOMPARE(computed.count(), 0);
  QVERIFY(!map->isComputing());
  QCPGraph* here = graphNamed(plot, QStringLiteral("current scenario"));
  QVERIFY(here && here->data()->size() == 1);
  QCOMPARE(here->data()->constBegin()->key, 1.0);
  QCOMPARE(here->data()->constBegin()->value, 0.0);

  // The public slot does the same; outside the map it does nothing.
  const std::uint64_t second = w->liveRun().generation();
  QVERIFY(map->chooseCell(3, 1));
  QVERIFY(waitForFinishedRun(*w, second));
  QCOMPARE(w->scenario().bufferLength, 6);
  QCOMPARE(w->scenario().controller.lambda_a, 1.0);
  QVERIFY(!map->chooseCell(4, 0));
  QVERIFY(!map->chooseCell(0, -1));
}

void MapViewTest::invalidRangesAreShownInline() {
  auto w = makeWindow();
  QVERIFY(w->setScenario(shortPreset("paper-L5-adaptive", 1.0)));
  QVERIFY(waitForFinishedRun(*w));
  w->mapDock()->show();
  MapView* map = w->mapView();
  setSmallMap(*map);
  QVERIFY(computeAndWait(*map));
  const std::size_t shown = map->plan().size();

  struct Case {
    const char* what;
    int axis;
    const char *key, *start, *stop, *step;
    const char* expected;  // in the message
  };
  const Case cases[] = {
      {"empty range", 0, "buffer_length", "9", "3", "1", "Not computed: buffer_length: the range 9:3:1 is empty"},
      {"zero step", 1, "controller.lambda_a", "0.1", "1", "0", "Not computed: controller.lambda_a: STEP must not be 0"},
      {"not a number", 0, "buffer_length", "three", "6", "1",
       "Not computed: buffer_length: START must be a finite number, got 'three'"},
      {"too many cells", 0, "buffer_length", "3", "2000", "1", "at most 2500"},
      {"refused value", 1, "controller.lambda_a", "0.5", "1.5", "0.5",
       "Not computed: controller.lambda_a must be a number from 0 to 1, got 1.5"},
      {"refused integer", 0, "buffer_length", "2", "4", "1", "Not computed: buffer_length must be an integer >= 3, got 2"},
      {"same key twice", 1, "buffer_length", "3", "6", "1", "two different parameters"},
  };
  for (const Case& c : cases) {
    setSmallMap(*map);
    map->setAxis(c.axis, QString::fromLatin1(c.key), QString::fromLatin1(c.start), QString::fromLatin1(c.stop),
                 QString::fromLatin1(c.step));
    QVERIFY2(!map->compute(), c.what);
    QVERIFY2(map->errorLabel()->isVisible(), c.what);
    QVERIFY2(map->errorLabel()->text().contains(QString::fromLatin1(c.expected)),
             qPrintable(QStringLiteral("%1: %2").arg(QString::fromLatin1(c.what), map->errorLabel()->text())));
    // Worded for the window: no command-line flags, no "--sweep combination …" context.
    QVERIFY2(!map->errorLabel()->text().contains(QLatin1String("--")) &&
                 !map->errorLabel()->text().contains(QLatin1String("combination")),
             qPrintable(map->errorLabel()->text()));
    QVERIFY(!map->isComputing());
    QCOMPARE(map->plan().size(), shown);  // the last map stays
  }
  // A good range clears the message.
  setSmallMap(*map);
  QVERIFY(computeAndWait(*map));
  QVERIFY(!map->errorLabel()->isVisible());
}

void MapViewTest::cancellingALargeMapStopsPromptly() {
  auto w = makeWindow();
  QVERIFY(w->setScenario(presetScenario("paper-L5-adaptive")));  // 10 s: 10 000 cycles per cell
  QVERIFY(waitForFinishedRun(*w));
  w->mapDock()->show();
  MapView* map = w->mapView();
  map->setAxis(0, QStringLiteral("buffer_length"), QStringLiteral("3"), QStringLiteral("52"), QStringLiteral("1"));
  map->setAxis(1, QStringLiteral("controller.lambda_a"), QStringLiteral("0.02"), QStringLiteral("1"),
               QStringLiteral("0.02"));
  QSignalSpy computed(map, &MapView::computed);
  QVERIFY(map->compute());
  QVERIFY(map->isComputing());
  QCOMPARE(map->progressBar()->maximum(), 2500);
  QTRY_VERIFY_WITH_TIMEOUT(map->progressBar()->value() > 0, kTimeout_ms);  // progress arrives while it runs
  QVERIFY(map->cancelButton()->isEnabled());
  // The cells finished so far are drawn while the map is computed (a cell is handed over
  // before its progress is reported; the timer may have drawn it already).
  map->drawFinishedCells();
  QVERIFY(map->progressiveDraws() > 0);
  const SweepResult drawn = map->partialResult();
  QVERIFY(drawn.completed > 0);
  QCPColorMap* heat = colorMapOf(map->plot());
  QVERIFY(heat);
  QTest::mouseClick(map->cancelButton(), Qt::LeftButton);
  QVERIFY(computed.wait(5000));  // each running cell stops within 1024 cycles
  QVERIFY(!map->isComputing());
  QVERIFY(map->result().cancelled);
  QVERIFY(map->result().completed < 2500);
  QVERIFY(!map->cancelButton()->isEnabled());
  QVERIFY2(map->statusLabel()->text().contains(QStringLiteral("Cancelled")), qPrintable(map->statusLabel()->text()));
  // Cells not run are not marked done; the done ones hold whole runs.
  std::size_t done = 0;
  for (std::size_t c = 0; c < map->result().done.size(); ++c)
    if (map->result().done[c]) {
      ++done;
      QVERIFY(map->result().metrics[c].outcome.status != RunStatus::Running);
    }
  QCOMPARE(done, map->result().completed);
  // What was drawn while computing is what the map holds.
  for (std::size_t c = 0; c < drawn.done.size(); ++c)
    if (drawn.done[c]) {
      QVERIFY(map->result().done[c]);
      QVERIFY(map->result().metrics[c].rmsError == drawn.metrics[c].rmsError);
    }
}

void MapViewTest::closingDuringAMapComputationIsClean() {
  auto w = makeWindow();
  QVERIFY(w->setScenario(presetScenario("paper-L5-adaptive")));
  w->mapDock()->show();
  MapView* map = w->mapView();
  map->setAxis(0, QStringLiteral("buffer_length"), QStringLiteral("3"), QStringLiteral("52"), QStringLiteral("1"));
  map->setAxis(1, QStringLiteral("controller.lambda_a"), QStringLiteral("0.02"), QStringLiteral("1"),
               QStringLiteral("0.02"));
  QVERIFY(map->compute());
  QTest::qWait(50);
  QVERIFY(map->isComputing());
  QElapsedTimer clock;
  clock.start();
  w->close();
  w.reset();  // joins the map's thread
  QVERIFY2(clock.elapsed() < 10000, qPrintable(QString::number(clock.elapsed())));
  QTest::qWait(20);  // late notices of the thread go nowhere
}

void MapViewTest::twinMetricsShowTheirRatio() {
  auto w = makeWindow();
  w->setControllers(kTwinChoices);
  QVERIFY(w->setScenario(shortPreset("paper-L5-noise-adaptive", 2.0)));
  QVERIFY(waitForFinishedRun(*w));
  MetricsPanel* m = w->metricsPanel();
  QCOMPARE(m->table()->columnCount(), 3);
  QCOMPARE(m->table()->horizontalHeaderItem(2)->text(), QStringLiteral("ratio"));
  QVERIFY(m->table()->horizontalHeaderItem(2)->toolTip().contains(QStringLiteral("adaptive ÷ non-adaptive")));
  const Metrics a = w->liveRun().metrics(0), n = w->liveRun().metrics(1);
  const std::optional<double> Metrics::*fields[] = {&Metrics::rmsError, &Metrics::maxAbsError, &Metrics::iae,
                                                    &Metrics::ise,      &Metrics::rmsU,        &Metrics::maxAbsU,
                                                    &Metrics::controlEffort};
  for (int k = 0; k < 7; ++k) {
    const int row = 2 + k;
    const double expected = *(a.*fields[k]) / *(n.*fields[k]);
    QVERIFY(m->ratio(row).has_value());
    QCOMPARE(*m->ratio(row), expected);
    // Three columns in a side dock: three significant digits, the exponent without its +
    // and leading zeros ("7.13e3", "2.5e-6").
    const auto narrow = [](double v) {
      QString t = QString::number(v, 'g', 3);
      t.replace(QRegularExpression(QStringLiteral("e\\+0*(\\d)")), QStringLiteral("e\\1"));
      t.replace(QRegularExpression(QStringLiteral("e-0*(\\d)")), QStringLiteral("e-\\1"));
      return t;
    };
    QCOMPARE(m->text(row, 2), narrow(expected));
    QCOMPARE(m->text(row, 0), narrow(*(a.*fields[k])));
    QCOMPARE(m->text(row, 1), narrow(*(n.*fields[k])));
  }
  QCOMPARE(m->text(0, 2), QStringLiteral("—"));  // no ratio of a status
  QCOMPARE(m->text(9, 0), QStringLiteral("—"));  // diverged at: neither diverged
  // One side: no ratio column.
  const std::uint64_t twins = w->liveRun().generation();
  w->setControllers({ControllerChoice::Adaptive});
  QVERIFY(waitForFinishedRun(*w, twins));
  QCOMPARE(m->table()->columnCount(), 1);
  QVERIFY(!m->ratio(2).has_value());
}

void MapViewTest::screenshotOfTheMap() {
  const QString dir = qEnvironmentVariable("FPI_MAP_SCREENSHOT_DIR");
  if (dir.isEmpty()) QSKIP("set FPI_MAP_SCREENSHOT_DIR to write the screenshot");
  MainWindow w(MainWindow::Options{false});
  w.resize(1600, 900);
  w.show();
  w.setControllers(kTwinChoices);
  QVERIFY(w.setScenario(presetScenario("paper-L5-adaptive")));
  QVERIFY(waitForFinishedRun(w));
  w.mapDock()->show();
  QVERIFY(computeAndWait(*w.mapView()));
  QTest::qWait(100);
  QDir().mkpath(dir);
  QVERIFY(w.grab().save(dir + QStringLiteral("/map-window-1600x900.png")));
  QVERIFY(w.mapView()->grab().save(dir + QStringLiteral("/map-view.png")));
}

QTEST_MAIN(MapViewTest)
#include "test_map_view.moc"
