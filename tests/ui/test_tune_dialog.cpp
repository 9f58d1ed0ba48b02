// Offscreen tests of Tools ▸ Tune… (ui/tune_dialog.h, issue 19): the dialog's tune is core's
// tune of the same settings bit for bit, Cancel keeps the points so far, Apply is one undo
// step, bad input is refused inline, the points are drawn over the stability map when the
// keys are its axes, and closing during a tune is clean. The expected values come from
// core's runTune run here. Every wait is bounded; CTest adds a TIMEOUT per test on top.

#include "gui_test_support.h"

#include <atomic>
#include <memory>

#include <QAction>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <qcustomplot.h>

#include "core/keys.h"
#include "core/presets.h"
#include "core/tune.h"
#include "ui/language.h"
#include "ui/main_window.h"
#include "ui/map_view.h"
#include "ui/parameter_panel.h"
#include "ui/tune_dialog.h"
#include "ui/undo.h"

using namespace fpi;
using namespace fpi::ui;

namespace {

constexpr int kTimeout_ms = 30000;

Scenario shortPreset(const char* name, double duration_s) {
  Scenario s = presetScenario(name);
  s.duration_s = duration_s;
  return s;
}

std::unique_ptr<MainWindow> windowWith(const Scenario& s) {
  auto w = test::makeWindow(QSize(1600, 900));
  if (!w->setScenario(s)) return nullptr;
  return w;
}

// Tools ▸ Tune…, as the user opens it.
TuneDialog* openTune(MainWindow& w) {
  auto* action = w.findChild<QAction*>(QStringLiteral("tuneAction"));
  if (!action) return nullptr;
  action->trigger();
  return w.findChild<TuneDialog*>();
}

bool runAndWait(TuneDialog& d) {
  QSignalSpy finished(&d, &TuneDialog::finished);
  if (!d.run()) return false;
  return finished.wait(kTimeout_ms) && !d.isRunning();
}

// Waits until the dialog shows at least `n` points of the running tune.
bool waitForPoints(TuneDialog& d, std::size_t n) {
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < kTimeout_ms) {
    if (d.result().evaluations.size() >= n) return true;
    QTest::qWait(10);
  }
  return false;
}

// Empty when the dialog's points are core's, in order, bit for bit.
QString difference(const TuneResult& got, const TuneResult& expected) {
  if (got.evaluations.size() != expected.evaluations.size())
    return QStringLiteral("%1 points in the dialog, %2 from core")
        .arg(got.evaluations.size())
        .arg(expected.evaluations.size());
  for (std::size_t k = 0; k < got.evaluations.size(); ++k) {
    const TuneEvaluation& a = got.evaluations[k];
    const TuneEvaluation& b = expected.evaluations[k];
    if (a.values.size() != b.values.size()) return QStringLiteral("point %1: another number of values").arg(k);
    for (std::size_t i = 0; i < a.values.size(); ++i)
      if (!test::sameBits(a.values[i], b.values[i]))
        return QStringLiteral("point %1, value %2: %3 ≠ %4")
            .arg(k)
            .arg(i)
            .arg(a.values[i], 0, 'g', 17)
            .arg(b.values[i], 0, 'g', 17);
    if (!test::sameBits(a.objective, b.objective))
      return QStringLiteral("point %1: objective %2 ≠ %3")
          .arg(k)
          .arg(a.objective, 0, 'g', 17)
          .arg(b.objective, 0, 'g', 17);
    if (a.phase != b.phase || a.worst != b.worst)
      return QStringLiteral("point %1: another phase or worst variant").arg(k);
  }
  if (got.best != expected.best) return QStringLiteral("another best point");
  return {};
}

// The dialog lists (and tunes) the keys in the order of the table of keys: Λ before λa.
TuneSettings lambdaBox(std::size_t budget) {
  TuneSettings t;
  t.axes = {parseTuneAxis("controller.Lambda_per_s=0.5:20"), parseTuneAxis("controller.lambda_a=0.1:1")};
  t.budget = budget;
  return t;
}

void chooseLambdaBox(TuneDialog& d, int budget) {
  d.setRange("controller.lambda_a", 0.1, 1.0);
  d.setRange("controller.Lambda_per_s", 0.5, 20.0);
  d.setBudget(budget);
}

}  // namespace

class TuneDialogTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QVERIFY(test::isolateSettings(settingsDir_)); }
  void theDialogsTuneIsCoresTune();
  void cancelStopsAndKeepsThePointsSoFar();
  void applyIsOneUndoStep();
  void invalidInputIsRefusedInline();
  void thePointsAreDrawnOverAMapOfTheSameKeys();
  void closingDuringATuneIsClean();
  void readableInBothLanguages();

 private:
  QTemporaryDir settingsDir_;
};

void TuneDialogTest::theDialogsTuneIsCoresTune() {
  auto w = windowWith(shortPreset("paper-L5-noise-adaptive", 1.0));
  QVERIFY(w);
  TuneDialog* d = openTune(*w);
  QVERIFY(d && d->isVisible());
  chooseLambdaBox(*d, 24);
  QVERIFY(runAndWait(*d));
  const TuneResult expected = runTune(w->scenario(), lambdaBox(24));
  QVERIFY(expected.best);
  const QString diff = difference(d->result(), expected);
  QVERIFY2(diff.isEmpty(), qPrintable(diff));
  QCOMPARE(d->result().stopReason, expected.stopReason);
  QCOMPARE(d->progressBar()->value(), static_cast<int>(expected.evaluations.size()));
  QCOMPARE(d->progressBar()->maximum(), 24);
  // What the user reads: the best objective and its values.
  const TuneEvaluation& best = expected.evaluations[*expected.best];
  const QString shown = d->bestLabel()->text();
  QVERIFY2(shown.contains(QString::number(best.objective, 'g', 7)), qPrintable(shown));
  QVERIFY2(shown.contains(QString::number(best.values[1], 'g', 6)), qPrintable(shown));
  QVERIFY(d->applyButton()->isEnabled() && d->runButton()->isEnabled() && !d->cancelButton()->isEnabled());
  QVERIFY(d->figure()->plottableCount() > 0);

  // Robust: the mean over two masses, an integer key; the same as core's.
  d->setTuned("controller.Lambda_per_s", false);
  d->setRange("buffer_length", 3, 9);
  d->setVariant(0, "plant.m", QStringLiteral("1.5,3"));
  d->setRobust(TuneRobust::Mean);
  d->setObjective(TuneObjective::Iae);
  d->setBudget(10);
  QVERIFY(runAndWait(*d));
  TuneSettings robust;
  robust.axes = {parseTuneAxis("buffer_length=3:9"), parseTuneAxis("controller.lambda_a=0.1:1")};
  robust.over = {parseSweepAxis("plant.m=1.5,3", "--over")};
  robust.robust = TuneRobust::Mean;
  robust.objective = TuneObjective::Iae;
  robust.budget = 10;
  const TuneResult expectedRobust = runTune(w->scenario(), robust);
  const QString robustDiff = difference(d->result(), expectedRobust);
  QVERIFY2(robustDiff.isEmpty(), qPrintable(robustDiff));
  QCOMPARE(d->result().runs, expectedRobust.runs);
  for (const TuneEvaluation& e : d->result().evaluations) QCOMPARE(e.values[0], std::round(e.values[0]));
}

void TuneDialogTest::cancelStopsAndKeepsThePointsSoFar() {
  auto w = windowWith(shortPreset("paper-L5-noise-adaptive", 20.0));
  QVERIFY(w);
  TuneDialog* d = openTune(*w);
  QVERIFY(d);
  chooseLambdaBox(*d, 100000);  // far more than any machine evaluates before the Cancel
  QSignalSpy finished(d, &TuneDialog::finished);
  QVERIFY(d->run());
  QVERIFY(d->isRunning() && d->cancelButton()->isEnabled() && !d->runButton()->isEnabled());
  QVERIFY(waitForPoints(*d, 3));
  QTest::mouseClick(d->cancelButton(), Qt::LeftButton);
  QVERIFY(finished.wait(kTimeout_ms));
  QVERIFY(!d->isRunning());
  const TuneResult& got = d->result();
  QVERIFY(got.interrupted);
  QCOMPARE(got.stopReason, std::string("interrupted"));
  const std::size_t n = got.evaluations.size();
  QVERIFY(n >= 3 && n < 100000);
  // Core's tune of the same settings, stopped after the same number of points.
  std::atomic<bool> stop{false};
  const TuneResult expected = runTune(
      w->scenario(), lambdaBox(100000),
      [&stop, n](const TuneResult& r) {
        if (r.evaluations.size() == n) stop = true;
      },
      &stop);
  const QString diff = difference(got, expected);
  QVERIFY2(diff.isEmpty(), qPrintable(diff));
  QCOMPARE(d->progressBar()->value(), static_cast<int>(n));
  QVERIFY(d->applyButton()->isEnabled() && d->runButton()->isEnabled());
  QVERIFY2(d->statusLabel()->text().contains(QStringLiteral("cancelled")), qPrintable(d->statusLabel()->text()));
}

void TuneDialogTest::applyIsOneUndoStep() {
  auto w = windowWith(shortPreset("paper-L5-noise-adaptive", 1.0));
  QVERIFY(w);
  QVERIFY(test::waitForFinishedRun(*w));
  TuneDialog* d = openTune(*w);
  QVERIFY(d);
  chooseLambdaBox(*d, 12);
  QVERIFY(runAndWait(*d));
  const TuneResult expected = runTune(w->scenario(), lambdaBox(12));
  QVERIFY(expected.best);
  const std::vector<double>& best = expected.evaluations[*expected.best].values;

  const Scenario before = w->parameterPanel()->scenario();
  QUndoStack* stack = w->history()->stack();
  const int steps = stack->count();
  QTest::mouseClick(d->applyButton(), Qt::LeftButton);
  QCOMPARE(stack->count(), steps + 1);
  const Scenario after = w->parameterPanel()->scenario();
  QVERIFY(test::sameBits(after.controller.Lambda_per_s, best[0]));
  QVERIFY(test::sameBits(after.controller.lambda_a, best[1]));
  QVERIFY(test::sameBits(w->scenario().controller.lambda_a, best[1]));  // the run restarted with them
  Scenario expectedAfter = before;
  expectedAfter.controller.Lambda_per_s = best[0];
  expectedAfter.controller.lambda_a = best[1];
  QVERIFY(after == expectedAfter);  // nothing else changed
  const QString name = QStringLiteral("Tune: Λ = %1, λₐ = %2").arg(best[0], 0, 'g', 6).arg(best[1], 0, 'g', 6);
  QCOMPARE(stack->text(stack->count() - 1), name);
  QCOMPARE(w->history()->undoAction()->text(), QStringLiteral("Undo ") + name);

  w->history()->undoAction()->trigger();
  QCOMPARE(stack->count(), steps + 1);
  QCOMPARE(stack->index(), steps);
  QVERIFY(w->parameterPanel()->scenario() == before);
  QVERIFY(test::sameBits(w->scenario().controller.lambda_a, before.controller.lambda_a));
  w->history()->redoAction()->trigger();
  QVERIFY(w->parameterPanel()->scenario() == expectedAfter);
}

void TuneDialogTest::invalidInputIsRefusedInline() {
  auto w = windowWith(shortPreset("paper-L5-noise-adaptive", 1.0));
  QVERIFY(w);
  TuneDialog* d = openTune(*w);
  QVERIFY(d);
  // At first no key is chosen.
  QVERIFY(d->errorLabel()->isVisible() && !d->runButton()->isEnabled());
  // Integer keys have integer boxes around the current value, within the key's rule.
  auto* lo = d->findChild<QSpinBox*>(QStringLiteral("tune/buffer_length/lo"));
  auto* hi = d->findChild<QSpinBox*>(QStringLiteral("tune/buffer_length/hi"));
  QVERIFY(lo && hi);
  QVERIFY(lo->value() >= 3 && lo->value() < 5 && hi->value() > 5);
  QVERIFY(!d->findChild<QWidget*>(QStringLiteral("tune/seed/lo")));  // the seed is varied, not tuned

  auto expectRefused = [&](const QString& part) {
    QVERIFY2(d->errorLabel()->isVisible(), qPrintable(part));
    QVERIFY2(d->errorLabel()->text().contains(part), qPrintable(d->errorLabel()->text() + " lacks " + part));
    QVERIFY(!d->runButton()->isEnabled());
    QVERIFY(!d->run());
    QVERIFY(!d->isRunning());
  };
  chooseLambdaBox(*d, 10);
  QVERIFY2(!d->errorLabel()->isVisible(), qPrintable(d->errorLabel()->text()));
  QVERIFY(d->runButton()->isEnabled());

  d->setRange("controller.lambda_a", 0.5, 2.0);  // λa is at most 1
  expectRefused(QStringLiteral("λₐ: 2 is outside"));
  test::saveIfAsked(*d, QStringLiteral("tune-dialog-refused"));
  d->setRange("controller.lambda_a", 0.6, 0.5);
  expectRefused(QStringLiteral("LO 0.6 must be below HI 0.5"));
  d->setRange("controller.lambda_a", 0.5, 0.5);
  expectRefused(QStringLiteral("LO 0.5 must be below HI 0.5"));
  d->setRange("controller.lambda_a", 0.1, 1.0);
  d->setRange("buffer_length", 1, 8);  // L is at least 3
  expectRefused(QStringLiteral("L: 1 is outside"));
  d->setTuned("buffer_length", false);
  d->setBudget(0);
  expectRefused(QStringLiteral("at least 1 point, not 0"));
  d->setBudget(10);
  d->setVariant(0, "plant.m", QStringLiteral("1.5,,x"));
  expectRefused(QStringLiteral("plant.m: '1.5,,x'"));
  d->setVariant(0, "plant.m", QStringLiteral("-1,2"));  // a mass must be > 0
  expectRefused(QStringLiteral("plant.m"));
  d->setVariant(0, "controller.lambda_a", QStringLiteral("0.5,1"));  // tuned and varied
  expectRefused(QStringLiteral("tuned or varied"));
  d->setVariant(0, "", QString());
  QVERIFY2(!d->errorLabel()->isVisible(), qPrintable(d->errorLabel()->text()));
  QVERIFY(runAndWait(*d));
  QCOMPARE(d->result().evaluations.size(), std::size_t{10});
}

void TuneDialogTest::thePointsAreDrawnOverAMapOfTheSameKeys() {
  auto w = windowWith(shortPreset("paper-L5-adaptive", 1.0));
  QVERIFY(w);
  w->mapDock()->show();
  MapView* map = w->mapView();
  map->setAxis(0, QStringLiteral("buffer_length"), QStringLiteral("3"), QStringLiteral("6"), QStringLiteral("1"));
  map->setAxis(1, QStringLiteral("controller.lambda_a"), QStringLiteral("0.5"), QStringLiteral("1.0"),
               QStringLiteral("0.5"));
  QSignalSpy computed(map, &MapView::computed);
  QVERIFY(map->compute());
  QVERIFY(computed.wait(kTimeout_ms));

  TuneDialog* d = openTune(*w);
  QVERIFY(d);
  d->setRange("controller.lambda_a", 0.5, 1.0);  // the keys in the other order than the map's
  d->setRange("buffer_length", 3, 6);
  d->setBudget(8);
  QVERIFY(runAndWait(*d));
  QVERIFY(map->overlayShown());
  const std::size_t n = d->result().evaluations.size();
  QCPGraph* points = nullptr;
  QCPGraph* best = nullptr;
  for (int g = 0; g < map->plot()->graphCount(); ++g) {
    if (map->plot()->graph(g)->name() == QStringLiteral("tuned points (%1)").arg(n)) points = map->plot()->graph(g);
    if (map->plot()->graph(g)->name() == QStringLiteral("best of the tune")) best = map->plot()->graph(g);
  }
  QVERIFY(points && best);
  QCOMPARE(points->data()->size(), static_cast<int>(n));
  QCOMPARE(best->data()->size(), 1);
  // The best point at its cell: L on x (index L − 3), λa on y (0.5 → 0, 1.0 → 1).
  QCOMPARE(d->settings().axes[0].key, std::string("buffer_length"));  // the table's order
  const TuneEvaluation& b = d->result().evaluations[*d->result().best];
  QCOMPARE(best->data()->begin()->key, b.values[0] - 3);
  QCOMPARE(best->data()->begin()->value, (b.values[1] - 0.5) / 0.5);
  QVERIFY2(d->statusLabel()->text().contains(QStringLiteral("stability map")), qPrintable(d->statusLabel()->text()));
  map->plot()->replot();
  QVERIFY(map->plot()->legend->hasItemWithPlottable(points) && map->plot()->legend->hasItemWithPlottable(best));
  test::saveIfAsked(*map, QStringLiteral("tune-over-map"));
  // A recomputed map of the same keys keeps the points.
  QVERIFY(map->compute());
  QVERIFY(computed.wait(kTimeout_ms));
  QVERIFY(map->overlayShown());

  // Other keys than the map's: no points on the map; the tune's figure shows them.
  d->setTuned("buffer_length", false);
  d->setRange("controller.Lambda_per_s", 1, 4);
  QVERIFY(runAndWait(*d));
  QVERIFY(!map->overlayShown());
  for (int g = 0; g < map->plot()->graphCount(); ++g)
    QVERIFY(!map->plot()->graph(g)->name().startsWith(QStringLiteral("tuned points")));
  QVERIFY(d->figure()->plottableCount() > 0);
}

void TuneDialogTest::closingDuringATuneIsClean() {
  {  // the dialog closed: the tune stops, its points stay
    auto w = windowWith(shortPreset("paper-L5-noise-adaptive", 20.0));
    QVERIFY(w);
    TuneDialog* d = openTune(*w);
    QVERIFY(d);
    chooseLambdaBox(*d, 100000);
    QVERIFY(d->run());
    QVERIFY(waitForPoints(*d, 1));
    d->close();
    QVERIFY(!d->isRunning() && !d->isVisible());
    QVERIFY(d->result().interrupted && !d->result().evaluations.empty());
    QVERIFY(d->applyButton()->isEnabled());
  }
  {  // the window closed and destroyed during a tune
    auto w = windowWith(shortPreset("paper-L5-noise-adaptive", 20.0));
    QVERIFY(w);
    w->mapDock()->show();
    TuneDialog* d = openTune(*w);
    QVERIFY(d);
    chooseLambdaBox(*d, 100000);
    QVERIFY(d->run());
    QVERIFY(waitForPoints(*d, 1));
    QElapsedTimer clock;
    clock.start();
    w->close();
    QVERIFY(!d->isRunning());
    w.reset();  // the dialog and its joined job go with the window
    QVERIFY2(clock.elapsed() < 10000, qPrintable(QString::number(clock.elapsed())));
    QTest::qWait(20);  // late notices of the thread go nowhere
  }
  {  // destroyed while running, without a close first
    auto w = windowWith(shortPreset("paper-L5-noise-adaptive", 20.0));
    QVERIFY(w);
    TuneDialog* d = openTune(*w);
    QVERIFY(d);
    chooseLambdaBox(*d, 100000);
    QVERIFY(d->run());
    w.reset();
    QTest::qWait(20);
  }
}

void TuneDialogTest::readableInBothLanguages() {
  for (const QString& language : {QStringLiteral("en"), QStringLiteral("hu")}) {
    QVERIFY(setLanguage(language));
    auto w = windowWith(shortPreset("paper-L5-noise-adaptive", 1.0));
    QVERIFY(w);
    TuneDialog* d = openTune(*w);
    QVERIFY(d);
    chooseLambdaBox(*d, 20);
    d->setVariant(0, "plant.m", QStringLiteral("1.5,3,6"));
    QVERIFY(runAndWait(*d));
    QCOMPARE(d->windowTitle(), language == QStringLiteral("hu") ? QStringLiteral("Hangolás") : QStringLiteral("Tune"));
    QCOMPARE(d->size(), QSize(1120, 700));  // its size when first shown
    QTest::qWait(50);
    // Every button shows its whole text; the figure's title and legend fit its width.
    for (QPushButton* b : d->findChildren<QPushButton*>())
      QVERIFY2(b->width() >= b->sizeHint().width(), qPrintable(b->text()));
    QCustomPlot* figure = d->figure();
    figure->replot();
    for (QCPLayoutElement* e : figure->plotLayout()->elements(true)) {
      auto* text = qobject_cast<QCPTextElement*>(e);
      if (!text && !qobject_cast<QCPLegend*>(e)) continue;
      const int need = e->minimumOuterSizeHint().width();
      QVERIFY2(need <= figure->width(), qPrintable(QStringLiteral("%1 needs %2 px of %3")
                                                       .arg(text ? text->text() : QStringLiteral("the legend"))
                                                       .arg(need)
                                                       .arg(figure->width())));
    }
    test::saveIfAsked(*d, QStringLiteral("tune-dialog-") + language);
    d->close();
  }
  QVERIFY(setLanguage(QStringLiteral("en")));
}

QTEST_MAIN(TuneDialogTest)
#include "test_tune_dialog.moc"
