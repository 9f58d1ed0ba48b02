// The window beyond the paper (docs/method.md §9, offscreen): a plant kind rebuilds the panel
// with its keys; values the table accepts are never clamped by an editor; a change during
// a paced run becomes an event at the cycle it took effect and the run goes on; Kick adds
// a pulse; the scenario saved afterwards computes the shown run bit for bit; three
// controllers overlaid share their noise and divide their metrics by the non-adaptive one's.

#include <QComboBox>
#include <QScrollArea>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QGroupBox>
#include <QTest>
#include <QToolButton>

#include <qcustomplot.h>

#include "core/keys.h"
#include "core/nominal_kinds.h"
#include "core/presets.h"
#include "gui_test_support.h"
#include "ui/event_markers.h"
#include "ui/events_editor.h"
#include "ui/field_table.h"
#include "ui/kick_control.h"
#include "ui/metrics_panel.h"
#include "ui/parameter_panel.h"
#include "ui/parameter_widgets.h"
#include "ui/plot_panel.h"

using namespace fpi;
using namespace fpi::ui;
using namespace fpi::test;

namespace {

double number(const Scenario& s, const char* key) { return numberOf(getKey(s, key)); }

// Chooses `value` in the combo box as a user would (activated is what the panel listens to).
void choose(QComboBox* combo, const QString& value) {
  const int index = combo->findData(value);
  QVERIFY2(index >= 0, qPrintable(value));
  combo->setCurrentIndex(index);
  emit combo->activated(index);
}

// Waits until the paced run has computed more than `rows` rows.
bool waitForRows(MainWindow& w, std::size_t rows, int timeout_ms = 20000) {
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < timeout_ms) {
    if (w.liveRun().sideCount() > 0 && w.liveRun().record(0).recording.size() > rows) return true;
    QTest::qWait(10);
  }
  return false;
}

// With FPI_SCREENSHOT_DIR set, saves the window there as NAME.png, its events list in view.
void grabIfAsked(MainWindow& w, const QString& name) {
  if (qEnvironmentVariable("FPI_SCREENSHOT_DIR").isEmpty()) return;
  if (auto* scroll = w.parameterPanel()->findChild<QScrollArea*>(QStringLiteral("parameterScroll")))
    if (auto* events = w.parameterPanel()->eventsEditor()) scroll->ensureWidgetVisible(events);
  w.plotPanel()->replot(true);
  test::saveIfAsked(w, name);
}

}  // namespace

class BeyondWindowTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QVERIFY(isolateSettings(dir_)); }

  void kindSwitchRebuildsThePanel() {
    auto w = makeWindow(QSize(1600, 1000));
    QVERIFY(w->setScenario(presetScenario("paper-L5-adaptive")));
    QVERIFY(waitForFinishedRun(*w));
    QVERIFY(w->findChild<SciSpinBox*>(QStringLiteral("plant.a")));
    QVERIFY(!w->findChild<SciSpinBox*>(QStringLiteral("plant.k3")));

    const std::uint64_t before = w->liveRun().generation();
    choose(w->findChild<QComboBox*>(QStringLiteral("plant.kind")), QStringLiteral("duffing"));
    QVERIFY(waitForFinishedRun(*w, before));
    // The Duffing oscillator's keys with their defaults (docs/method.md §9.1), in plant and model.
    auto* k3 = w->findChild<SciSpinBox*>(QStringLiteral("plant.k3"));
    QVERIFY(k3);
    QCOMPARE(k3->value(), 50.0);
    QCOMPARE(w->findChild<SciSpinBox*>(QStringLiteral("model.k3"))->value(), 30.0);
    QVERIFY(!w->findChild<SciSpinBox*>(QStringLiteral("plant.a")));
    QVERIFY(k3->toolTip().contains(QStringLiteral("N/m³")));
    QCOMPARE(std::get<std::string>(getKey(w->scenario(), "plant.kind")), std::string("duffing"));
    QCOMPARE(number(w->liveRun().record(0).scenario, "plant.k3"), 50.0);

    // A model of another kind, and a multisine nominal with its terms editor.
    choose(w->findChild<QComboBox*>(QStringLiteral("model.kind")), QStringLiteral("mass-spring-damper"));
    QTRY_VERIFY(!w->findChild<SciSpinBox*>(QStringLiteral("model.k3")));
    QCOMPARE(std::get<std::string>(getKey(w->parameterPanel()->scenario(), "plant.kind")), std::string("duffing"));
    choose(w->findChild<QComboBox*>(QStringLiteral("nominal.kind")), QStringLiteral("multisine"));
    QTRY_VERIFY(w->parameterPanel()->termsEditor() != nullptr);
    QVERIFY(!w->findChild<SciSpinBox*>(QStringLiteral("nominal.amplitude")));
    QCOMPARE(w->parameterPanel()->termsEditor()->rowCount(), 1);
    QTRY_VERIFY(w->scenario().nominal.kind == findNominalKind("multisine"));
    QVERIFY(waitForFinishedRun(*w, w->liveRun().generation() - 1));
    QCOMPARE(w->scenario().nominal.terms.size(), std::size_t{1});
    grabIfAsked(*w, QStringLiteral("kinds-duffing-msd-model-multisine"));
  }

  // Values far outside the sliders' ranges, loaded from a file, survive an edit of another key.
  void loadedValuesAreNotClampedByTheEditors() {
    auto w = makeWindow();
    Scenario s = presetScenario("paper-L5-adaptive");
    s.duration_s = 1.0;
    s.controller.R = 1e16;
    s.controller.Lambda_per_s = 1e-7;
    setKey(s, "plant.k", 5e12);
    QVERIFY(w->setScenario(s));
    QVERIFY(waitForFinishedRun(*w));
    const std::uint64_t before = w->liveRun().generation();
    w->findChild<SciSpinBox*>(QStringLiteral("controller.lambda_a"))->setValue(0.5);
    QVERIFY(waitForFinishedRun(*w, before));
    const Scenario& now = w->scenario();
    QCOMPARE(now.controller.lambda_a, 0.5);
    QVERIFY(sameBits(now.controller.R, 1e16));
    QVERIFY(sameBits(now.controller.Lambda_per_s, 1e-7));
    QVERIFY(sameBits(number(now, "plant.k"), 5e12));
  }

  // A change during a paced run is an event from the worker's next cycle on; the run goes
  // on; saved and run headless, the scenario gives the rows the window shows.
  void liveChangeBecomesAnEventAndTheSavedScenarioReproducesTheRun() {
    auto w = makeWindow(QSize(1600, 1000));
    w->setSpeed(2.0);
    Scenario s = presetScenario("paper-L5-noise-adaptive");
    s.duration_s = 6.0;  // 3 s of wall time: the live change lands before the end on a loaded machine too
    QVERIFY(w->setScenario(s));
    const std::uint64_t generation = w->liveRun().generation();
    QVERIFY(waitForRows(*w, 300));
    w->findChild<SciSpinBox*>(QStringLiteral("controller.lambda_a"))->setValue(0.5);
    QTRY_VERIFY_WITH_TIMEOUT(w->scenario().events.size() == 1, 5000);
    QCOMPARE(w->liveRun().generation(), generation);  // not restarted
    QVERIFY(w->isRunActive());
    const Event& e = w->scenario().events[0];
    QCOMPARE(e.set.size(), std::size_t{1});
    QCOMPARE(e.set[0].key, std::string("controller.lambda_a"));
    QCOMPARE(std::get<double>(e.set[0].value), 0.5);
    const double t = e.t_s;
    QVERIFY2(t > 0.3 && t < s.duration_s, qPrintable(QString::number(t)));
    const auto cycle = static_cast<std::int64_t>(std::llround(t / s.cycleTime_s));
    QVERIFY(sameBits(t, static_cast<double>(cycle) * s.cycleTime_s));  // a cycle's own time
    QCOMPARE(w->scenario().controller.lambda_a, 0.9);                   // as at t = 0
    QCOMPARE(w->parameterPanel()->eventsEditor()->events().size(), std::size_t{1});

    // A kick, too.
    w->kickControl()->setAmplitude(300.0);
    w->kickControl()->setWidth(0.02);
    QTest::mouseClick(w->kickControl()->button(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(w->scenario().disturbance.size() == 1, 5000);
    const Disturbance& kick = w->scenario().disturbance[0];
    QVERIFY(kick.kind == DisturbanceKind::Pulse);
    QCOMPARE(kick.amplitude, 300.0);
    QCOMPARE(kick.width_s, 0.02);
    QVERIFY(kick.t_s >= t);
    QCOMPARE(w->liveRun().generation(), generation);
    QTest::qWait(300);  // a few frames of the run going on after the kick
    grabIfAsked(*w, QStringLiteral("live-change-and-kick"));

    w->setSpeed(0.0);  // the rest at once
    QVERIFY(waitForFinishedRun(*w, generation - 1));
    QCOMPARE(w->liveRun().generation(), generation);

    // The figures mark both.
    int marks = 0;
    QCustomPlot* plot = w->plotPanel()->plot(Figure::Trajectory);
    for (int i = 0; i < plot->itemCount(); ++i)
      if (const QString text = plot->item(i)->property(kEventLabelProp).toString(); !text.isEmpty())
        marks += text.contains(QStringLiteral("λₐ = 0.5")) + text.contains(QStringLiteral("kick 300 N"));
    QCOMPARE(marks, 2);
    grabIfAsked(*w, QStringLiteral("live-change-and-kick-finished"));

    const QString path = dir_.filePath(QStringLiteral("live.json"));
    QString error;
    QVERIFY2(w->saveScenarioFile(path, &error), qPrintable(error));
    const Scenario saved = loadScenarioFile(QFile::encodeName(path).toStdString());
    QCOMPARE(saved.events.size(), std::size_t{1});
    QCOMPARE(saved.disturbance.size(), std::size_t{1});
    const Headless h = runHeadless(saved);
    const QString diff = difference(w->liveRun().record(0), h);
    QVERIFY2(diff.isEmpty(), qPrintable(diff));
    QVERIFY(sameMetrics(w->liveRun().metrics(0), h.metrics));
    // Without the change the run differs: the test would notice an event that did nothing.
    Scenario unchanged = saved;
    unchanged.events.clear();
    unchanged.disturbance.clear();
    QVERIFY(!difference(w->liveRun().record(0), runHeadless(unchanged)).isEmpty());
  }

  // While the run goes as fast as possible (not paced), an edit restarts it as before.
  void aChangeOfAnUnpacedOrFinishedRunRestartsIt() {
    auto w = makeWindow();
    QVERIFY(w->setScenario(presetScenario("paper-L5-adaptive")));
    QVERIFY(waitForFinishedRun(*w));
    const std::uint64_t before = w->liveRun().generation();
    w->findChild<SciSpinBox*>(QStringLiteral("controller.lambda_a"))->setValue(0.5);
    QVERIFY(waitForFinishedRun(*w, before));
    QVERIFY(w->scenario().events.empty());
    QCOMPARE(w->scenario().controller.lambda_a, 0.5);
    QVERIFY(!w->kick(100.0, 0.01));  // nothing in progress to kick
  }

  void threeControllersShareNoiseAndDivideByTheNonAdaptive() {
    auto w = makeWindow(QSize(1600, 1000));
    w->setControllers(kThreeControllers);
    Scenario s = presetScenario("beyond-kick");
    s.duration_s = 4.0;
    s.noiseAmplitude = 0.005;
    QVERIFY(w->setScenario(s));
    QVERIFY(waitForFinishedRun(*w));
    QCOMPARE(w->liveRun().sideCount(), 3);
    QCOMPARE(w->liveRun().label(0), QStringLiteral("non-adaptive"));
    QCOMPARE(w->liveRun().label(1), QStringLiteral("abstract rotation"));
    QCOMPARE(w->liveRun().label(2), QStringLiteral("RFPT"));
    const Comparison expected = controllerComparison(w->scenario(), kThreeControllers);
    for (int v = 0; v < 3; ++v) {
      const Headless h = runHeadless(expected.variants[static_cast<std::size_t>(v)].scenario);
      const QString diff = difference(w->liveRun().record(v), h);
      QVERIFY2(diff.isEmpty(), qPrintable(QStringLiteral("variant %1: %2").arg(v).arg(diff)));
    }
    // One noise sequence: q̃ − q is the same in every variant.
    for (std::size_t i = 0; i < 4000; i += 97) {
      const double n0 = w->liveRun().record(0).recording[Channel::q_meas][i] - w->liveRun().record(0).recording[Channel::q][i];
      for (int v = 1; v < 3; ++v) {
        const RunRecord& r = w->liveRun().record(v);
        QVERIFY(std::abs((r.recording[Channel::q_meas][i] - r.recording[Channel::q][i]) - n0) < 1e-15);
      }
    }
    // One column each; the ratios of rotation and RFPT to the non-adaptive controller stand
    // under their values.
    MetricsPanel* m = w->metricsPanel();
    QCOMPARE(m->table()->columnCount(), 3);
    const int rmsRow = 2;
    for (int v : {1, 2}) {
      const double want = *w->liveRun().metrics(v).rmsError / *w->liveRun().metrics(0).rmsError;
      QVERIFY(m->ratio(rmsRow, v).has_value());
      QCOMPARE(*m->ratio(rmsRow, v), want);
    }
    // The rotation tracks far better; RFPT with its default K suffers from the noise (docs/method.md §9.2).
    QVERIFY(*m->ratio(rmsRow, 1) < 0.5);
    QVERIFY(!m->ratio(rmsRow, 0).has_value());
    // The parameter panel shows RFPT's keys in this comparison.
    // In their box, titled from RFPT's own header (core/rfpt_deformation.h).
    auto* k = w->findChild<SciSpinBox*>(QStringLiteral("controller.rfpt.K"));
    QVERIFY(k);
    auto* box = w->findChild<QGroupBox*>(QStringLiteral("group/RFPT deformation"));
    QVERIFY(box);
    QVERIFY(box->isAncestorOf(k));
    QCOMPARE(box->toolTip(), QStringLiteral("The Robust Fixed Point Transformation (docs/method.md §9.2)"));
    auto* sigmoid = box->findChild<QComboBox*>(QStringLiteral("controller.rfpt.sigmoid"));
    QVERIFY(sigmoid);
    QCOMPARE(sigmoid->count(), 2);
    // Every plot has a curve of each controller.
    grabIfAsked(*w, QStringLiteral("three-controllers"));
    QCustomPlot* u = w->plotPanel()->plot(Figure::Control);
    QCOMPARE(u->graphCount(), 3);
    for (int g = 0; g < 3; ++g) QVERIFY(u->graph(g)->dataCount() > 100);
  }

 private:
  QTemporaryDir dir_;
};

QTEST_MAIN(BeyondWindowTest)
#include "test_beyond_window.moc"
