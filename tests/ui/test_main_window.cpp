// Offscreen tests of the interactive window (issue 3): what a user sees after a run, a
// slider move, a twin run, a divergence, a bad file, closing mid-run, and a screenshot.
// Every wait is bounded (QTRY_*_WITH_TIMEOUT); CTest adds a TIMEOUT per test on top.

#include "gui_test_support.h"
#include <algorithm>
#include <cmath>
#include <memory>

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSet>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <qcustomplot.h>

#include "core/decimated_recording.h"
#include "core/presets.h"
#include "core/run.h"
#include "core/trajectory_csv.h"
#include "core/splitmix64.h"
#include "ui/figures.h"
#include "ui/gui_main.h"
#include "ui/main_window.h"
#include "ui/metrics_panel.h"
#include "ui/field_table.h"
#include "ui/parameter_panel.h"
#include "ui/parameter_widgets.h"
#include "ui/plot_panel.h"
#include "ui/screenshot.h"

using namespace fpi;
using namespace fpi::ui;

namespace {

constexpr int kRunTimeout_ms = 20000;

// A time graph of `plot` whose points are exactly (keys[i], values[i]) for every row.
QCPGraph* graphHolding(QCustomPlot* plot, const std::vector<double>& keys, const std::vector<double>& values) {
  for (int g = 0; g < plot->graphCount(); ++g) {
    QCPGraph* graph = plot->graph(g);
    const auto data = graph->data();
    if (data->size() != static_cast<int>(keys.size()) || keys.empty()) continue;
    bool same = true;
    int i = 0;
    for (auto it = data->constBegin(); it != data->constEnd() && same; ++it, ++i)
      same = it->key == keys[i] && it->value == values[i];
    if (same) return graph;
  }
  return nullptr;
}

// A parametric curve (phase portrait) whose points are (keys[i], values[i]).
bool curveHolding(QCustomPlot* plot, const std::vector<double>& keys, const std::vector<double>& values) {
  for (int p = 0; p < plot->plottableCount(); ++p) {
    auto* curve = qobject_cast<QCPCurve*>(plot->plottable(p));
    if (!curve || curve->data()->size() != static_cast<int>(keys.size()) || keys.empty()) continue;
    bool same = true;
    int i = 0;
    for (auto it = curve->data()->constBegin(); it != curve->data()->constEnd() && same; ++it, ++i)
      same = it->key == keys[i] && it->value == values[i];
    if (same) return true;
  }
  return false;
}

std::vector<double> trackingError(const Recording& r) {
  std::vector<double> e(r.size());
  for (std::size_t i = 0; i < r.size(); ++i) e[i] = r[Channel::qN][i] - r[Channel::q][i];
  return e;
}

using test::makeWindow;

bool waitForFinishedRun(MainWindow& w, std::uint64_t newerThan = 0) {
  return test::waitForFinishedRun(w, newerThan, kRunTimeout_ms);
}

}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void presetRunCompletesAndCurvesHoldTheRecording();
  void lSliderRestartsWithADifferentTrajectory();
  void twinModeDrawsBothControllersFromOneNoiseSequence();
  void divergingPresetShowsBannerAndKeepsComputedPart();
  void twinOfADivergingRunStaysReadable();
  void invalidScenarioFileShowsErrorAndKeepsPrevious();
  void invalidParameterIsShownInlineWithoutRestart();
  void pauseResumeAndStop();
  void closingDuringARunIsClean();
  void screenshotIsNotBlankAndHasTheWindowSize();
  void sessionIsRememberedBetweenWindows();
  void exportsWriteFiles();
  void plotsZoomPanResetHideCurvesAndReadOut();
  void longRunIsDecimatedKeepsPeaksAndExportsEveryRow();
  void reviewScreenshots();

 private:
  QTemporaryDir settingsDir_;
};

void MainWindowTest::initTestCase() {
  // Never touch the user's settings.
  QVERIFY(fpi::test::isolateSettings(settingsDir_));
}

void MainWindowTest::presetRunCompletesAndCurvesHoldTheRecording() {
  auto w = makeWindow();
  QVERIFY(w->setScenario(presetScenario("paper-L5-adaptive"), "preset paper-L5-adaptive"));
  QVERIFY(waitForFinishedRun(*w));

  const LiveRun& run = w->liveRun();
  QCOMPARE(run.sideCount(), 1);
  const RunRecord& rec = run.record(0);
  QVERIFY(rec.outcome.status == RunStatus::Ok);
  QCOMPARE(rec.outcome.steps, std::int64_t{10000});
  QCOMPARE(rec.recording.size(), std::size_t{10000});

  const Recording& r = rec.recording;
  QVERIFY(graphHolding(w->plotPanel()->plot(Figure::Trajectory), r[Channel::t], r[Channel::q]));
  QVERIFY(graphHolding(w->plotPanel()->plot(Figure::Trajectory), r[Channel::t], r[Channel::qN]));
  QVERIFY(curveHolding(w->plotPanel()->plot(Figure::Phase), r[Channel::q], r[Channel::q_dot]));
  QVERIFY(graphHolding(w->plotPanel()->plot(Figure::Accelerations), r[Channel::t], r[Channel::qdd_def]));
  QVERIFY(graphHolding(w->plotPanel()->plot(Figure::Accelerations), r[Channel::t], r[Channel::qdd_des]));
  QVERIFY(graphHolding(w->plotPanel()->plot(Figure::Accelerations), r[Channel::t], r[Channel::qdd]));
  QVERIFY(graphHolding(w->plotPanel()->plot(Figure::Control), r[Channel::t], r[Channel::u]));
  QVERIFY(graphHolding(w->plotPanel()->plot(Figure::Rotation), r[Channel::t], r[Channel::phi]));
  QVERIFY(graphHolding(w->plotPanel()->plot(Figure::Error), r[Channel::t], trackingError(r)));

  // The time axes span the scenario's duration; the status shows the whole run.
  const QCPRange x = w->plotPanel()->plot(Figure::Trajectory)->xAxis->range();
  QCOMPARE(x.lower, 0.0);
  QCOMPARE(x.upper, 10.0);
  QCOMPARE(w->progressBar()->value(), 1000);
  QCOMPARE(w->metricsPanel()->text(0, 0), QStringLiteral("ok"));
  QCOMPARE(w->metricsPanel()->text(1, 0), QStringLiteral("10000"));
  QCOMPARE(w->metricsPanel()->text(2, 0), QString::number(*run.metrics(0).rmsError, 'g', 4));
  QVERIFY(!w->banner()->isVisible());
  QCOMPARE(w->parameterPanel()->presetName(), QStringLiteral("paper-L5-adaptive"));
}

void MainWindowTest::lSliderRestartsWithADifferentTrajectory() {
  auto w = makeWindow();
  QVERIFY(w->setScenario(presetScenario("paper-L5-adaptive")));
  QVERIFY(waitForFinishedRun(*w));
  const std::uint64_t first = w->liveRun().generation();
  const std::vector<double> q1 = w->liveRun().record(0).recording[Channel::q];

  auto* slider = w->findChild<QSlider*>(QStringLiteral("buffer_length/slider"));
  auto* spin = w->findChild<SciSpinBox*>(QStringLiteral("buffer_length"));
  QVERIFY(slider && spin);
  QCOMPARE(slider->value(), 5);
  slider->setValue(8);  // as a drag or a key press on the slider does
  QCOMPARE(spin->value(), 8.0);
  QVERIFY(waitForFinishedRun(*w, first));

  QCOMPARE(w->scenario().bufferLength, 8);
  const Recording& r = w->liveRun().record(0).recording;
  QCOMPARE(r.size(), q1.size());
  QVERIFY(r[Channel::q] != q1);
  QVERIFY(graphHolding(w->plotPanel()->plot(Figure::Trajectory), r[Channel::t], r[Channel::q]));
  QVERIFY(!graphHolding(w->plotPanel()->plot(Figure::Trajectory), r[Channel::t], q1));
  QCOMPARE(w->parameterPanel()->presetName(), QString());  // no preset has L = 8: "Custom"
}

void MainWindowTest::twinModeDrawsBothControllersFromOneNoiseSequence() {
  auto w = makeWindow();
  w->setControllers(kTwinChoices);
  QVERIFY(w->setScenario(presetScenario("paper-L5-noise-adaptive")));
  QVERIFY(waitForFinishedRun(*w));
  const LiveRun& run = w->liveRun();
  QCOMPARE(run.sideCount(), 2);
  const RunRecord& a = run.record(0);
  const RunRecord& n = run.record(1);
  QVERIFY(a.scenario.controller.adaptive);
  QVERIFY(!n.scenario.controller.adaptive);
  QCOMPARE(a.recording.size(), n.recording.size());

  // Both saw the noise of one SplitMix64 sequence (docs/method.md §4).
  SplitMix64 noise(a.scenario.seed);
  const double amplitude = a.scenario.noiseAmplitude;
  QVERIFY(amplitude > 0);
  double largestNoise = 0;
  for (std::size_t i = 0; i < a.recording.size(); ++i) {
    const double expected = amplitude * 2.0 * (0.5 - noise.uniform());
    const double na = a.recording[Channel::q_meas][i] - a.recording[Channel::q][i];
    const double nn = n.recording[Channel::q_meas][i] - n.recording[Channel::q][i];
    QVERIFY2(std::abs(na - expected) < 1e-12 && std::abs(nn - expected) < 1e-12, qPrintable(QString::number(i)));
    largestNoise = std::max(largestNoise, std::abs(expected));
  }
  QVERIFY(largestNoise > 0.5 * amplitude);

  // The plots draw both controllers' curves, told apart in the legend.
  QVERIFY(a.recording[Channel::q] != n.recording[Channel::q]);
  QCustomPlot* trajectory = w->plotPanel()->plot(Figure::Trajectory);
  QCPGraph* ga = graphHolding(trajectory, a.recording[Channel::t], a.recording[Channel::q]);
  QCPGraph* gn = graphHolding(trajectory, n.recording[Channel::t], n.recording[Channel::q]);
  QVERIFY(ga && gn && ga != gn);
  QVERIFY(ga->name().contains(QStringLiteral("(adaptive)")));
  QVERIFY(gn->name().contains(QStringLiteral("(non-adaptive)")));
  QVERIFY(graphHolding(w->plotPanel()->plot(Figure::Control), n.recording[Channel::t], n.recording[Channel::u]));
  QCOMPARE(w->metricsPanel()->table()->columnCount(), 3);  // adaptive, non-adaptive, their ratio
  QCOMPARE(w->metricsPanel()->text(0, 1), QStringLiteral("ok"));
}

void MainWindowTest::divergingPresetShowsBannerAndKeepsComputedPart() {
  auto w = makeWindow();
  QVERIFY(w->setScenario(presetScenario("paper-L10-adaptive")));
  QVERIFY(waitForFinishedRun(*w));
  const RunRecord& rec = w->liveRun().record(0);
  QVERIFY(rec.outcome.status == RunStatus::Diverged);
  QVERIFY(rec.outcome.steps > 0);
  QVERIFY(rec.outcome.steps < rec.scenario.cycleCount());

  QVERIFY(w->banner()->isVisible());
  const QString text = w->banner()->text();
  QVERIFY2(text.contains(QStringLiteral("diverged at t = %1 s").arg(*rec.outcome.divergedAt_s, 0, 'g', 6)), qPrintable(text));
  QVERIFY2(text.contains(QString::fromStdString(rec.outcome.reason)), qPrintable(text));
  QVERIFY2(text.contains(QString::number(rec.outcome.steps)), qPrintable(text));

  // The plots keep what was computed.
  const Recording& r = rec.recording;
  QCOMPARE(static_cast<std::int64_t>(r.size()), rec.outcome.steps);
  QVERIFY(graphHolding(w->plotPanel()->plot(Figure::Trajectory), r[Channel::t], r[Channel::q]));
  QVERIFY(graphHolding(w->plotPanel()->plot(Figure::Control), r[Channel::t], r[Channel::u]));
  QCOMPARE(w->metricsPanel()->text(0, 0), QStringLiteral("diverged"));

  // A run that completes hides the banner again.
  QVERIFY(w->setScenario(presetScenario("paper-L5-adaptive")));
  QVERIFY(!w->banner()->isVisible());
  QVERIFY(waitForFinishedRun(*w, w->liveRun().generation() - 1));
  QVERIFY(!w->banner()->isVisible());
}

// Twins where the adaptive run diverges (paper-L10-adaptive): the plots fit the twin that
// did not, the nominal is drawn over the whole duration, and alone the diverged run is shown
// up to where it stopped.
void MainWindowTest::twinOfADivergingRunStaysReadable() {
  auto w = makeWindow();
  w->setControllers(kTwinChoices);
  QVERIFY(w->setScenario(presetScenario("paper-L10-adaptive")));
  QVERIFY(waitForFinishedRun(*w));
  const RunRecord& a = w->liveRun().record(0);
  const RunRecord& n = w->liveRun().record(1);
  QVERIFY(a.outcome.status == RunStatus::Diverged);
  QVERIFY(n.outcome.status == RunStatus::Ok);
  QCustomPlot* trajectory = w->plotPanel()->plot(Figure::Trajectory);
  QVERIFY(graphHolding(trajectory, n.recording[Channel::t], n.recording[Channel::qN]));  // the whole nominal
  QCOMPARE(trajectory->xAxis->range().upper, n.scenario.duration_s);
  const QCPRange y = trajectory->yAxis->range();
  QVERIFY2(y.lower > -2 && y.upper < 2, qPrintable(QStringLiteral("%1 … %2").arg(y.lower).arg(y.upper)));  // |qᴺ| ≤ 1
  QCustomPlot* rotation = w->plotPanel()->plot(Figure::Rotation);
  QVERIFY(rotation->yAxis->range().upper > 1e-3);  // the adaptive φ, not the twin's φ ≡ 0

  w->setControllers({ControllerChoice::Adaptive});
  QVERIFY(waitForFinishedRun(*w, w->liveRun().generation() - 1));
  const RunRecord& alone = w->liveRun().record(0);
  QVERIFY(alone.outcome.status == RunStatus::Diverged);
  QVERIFY(trajectory->xAxis->range().upper < 0.1 * alone.scenario.duration_s);
  QVERIFY(trajectory->xAxis->range().upper > *alone.outcome.divergedAt_s);
}

void MainWindowTest::invalidScenarioFileShowsErrorAndKeepsPrevious() {
  auto w = makeWindow();
  QVERIFY(w->setScenario(presetScenario("paper-L25-adaptive")));
  QVERIFY(waitForFinishedRun(*w));
  const Scenario before = w->scenario();
  const std::uint64_t generation = w->liveRun().generation();

  QTemporaryDir dir;
  const QString bad = dir.filePath(QStringLiteral("bad.json"));
  {
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"buffer_length": 2, "controller": {"lambda_a": 0.5}})");
  }
  QString error;
  QVERIFY(!w->openScenarioFile(bad, &error));
  QVERIFY2(error.contains(QStringLiteral("buffer_length")), qPrintable(error));
  QLabel* shown = w->parameterPanel()->errorLabel();
  QVERIFY(shown->isVisible());
  QVERIFY2(shown->text().contains(QStringLiteral("buffer_length")), qPrintable(shown->text()));

  // The previous scenario stays: its run, its values in the editors.
  QVERIFY(w->scenario() == before);
  QCOMPARE(w->liveRun().generation(), generation);
  QCOMPARE(w->findChild<SciSpinBox*>(QStringLiteral("buffer_length"))->value(), 25.0);
  QCOMPARE(w->findChild<SciSpinBox*>(QStringLiteral("controller.lambda_a"))->value(), 0.9);
  QCOMPARE(w->parameterPanel()->presetName(), QStringLiteral("paper-L25-adaptive"));

  // A file that is not JSON, and one that does not exist, are refused the same way.
  {
    QFile f(dir.filePath(QStringLiteral("broken.json")));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{ \"duration_s\": ");
  }
  QVERIFY(!w->openScenarioFile(dir.filePath(QStringLiteral("broken.json")), &error));
  QVERIFY(shown->isVisible());
  QVERIFY(!w->openScenarioFile(dir.filePath(QStringLiteral("missing.json")), &error));
  QVERIFY2(error.contains(QStringLiteral("missing.json")), qPrintable(error));
  QVERIFY(w->scenario() == before);
  QCOMPARE(w->liveRun().generation(), generation);

  // A valid file then loads and clears the message.
  const QString good = dir.filePath(QStringLiteral("good.json"));
  {
    QFile f(good);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"buffer_length": 7, "duration_s": 2})");
  }
  QVERIFY(w->openScenarioFile(good, &error));
  QVERIFY(!shown->isVisible());
  QCOMPARE(w->scenario().bufferLength, 7);
  QVERIFY(waitForFinishedRun(*w, generation));
  QCOMPARE(w->liveRun().record(0).recording.size(), std::size_t{2000});
}

void MainWindowTest::invalidParameterIsShownInlineWithoutRestart() {
  auto w = makeWindow();
  QVERIFY(w->setScenario(presetScenario("paper-L5-adaptive")));
  QVERIFY(waitForFinishedRun(*w));
  std::uint64_t generation = w->liveRun().generation();

  // The spin boxes take their ranges from the table of keys: m̂ > 0 cannot be typed.
  auto* mass = w->findChild<SciSpinBox*>(QStringLiteral("model.m"));
  QVERIFY(mass);
  QVERIFY(mass->minimum() > 0.0);

  // A pulse disturbance, then an invalid width typed into its cell.
  FieldTable* disturbance = w->parameterPanel()->disturbanceEditor();
  QVERIFY(disturbance);
  disturbance->addEntry(DisturbanceKind::Pulse);
  QVERIFY(waitForFinishedRun(*w, generation));
  QCOMPARE(w->scenario().disturbance.size(), std::size_t{1});
  const std::uint64_t withPulse = w->liveRun().generation();
  const int widthColumn = 1 + 2;  // kind, t_s, amplitude, width_s, …
  disturbance->table()->item(0, widthColumn)->setText(QStringLiteral("0"));
  QLabel* shown = w->parameterPanel()->errorLabel();
  QTRY_VERIFY_WITH_TIMEOUT(shown->isVisible(), 5000);
  QVERIFY2(shown->text().contains(QStringLiteral("disturbance[0].width_s")), qPrintable(shown->text()));
  QTest::qWait(200);
  QCOMPARE(w->liveRun().generation(), withPulse);  // not restarted; the last run stays
  QCOMPARE(w->liveRun().record(0).recording.size(), std::size_t{10000});

  // Back to the value of the last run: the message goes, and that run is still valid.
  disturbance->table()->item(0, widthColumn)->setText(QStringLiteral("0.05"));
  QTRY_VERIFY_WITH_TIMEOUT(!shown->isVisible(), 5000);
  QCOMPARE(w->liveRun().generation(), withPulse);
  generation = withPulse;

  // A valid change restarts.
  mass->setValue(1.2);
  QVERIFY(waitForFinishedRun(*w, generation));
  QCOMPARE(w->scenario().model.m, 1.2);
  const std::uint64_t second = w->liveRun().generation();

  // A cycle time longer than the run is an invalid combination.
  w->findChild<SciSpinBox*>(QStringLiteral("duration_s"))->setValue(0.01);
  w->findChild<SciSpinBox*>(QStringLiteral("cycle_time_s"))->setValue(0.05);
  QTRY_VERIFY_WITH_TIMEOUT(shown->isVisible(), 5000);
  QVERIFY2(shown->text().contains(QStringLiteral("cycle_time_s")), qPrintable(shown->text()));
  QTest::qWait(200);
  QCOMPARE(w->liveRun().generation(), second);

}

void MainWindowTest::pauseResumeAndStop() {
  auto w = makeWindow();
  w->setSpeed(1.0);  // real time: a 10 s run takes 10 s
  QVERIFY(w->setScenario(presetScenario("paper-L5-adaptive")));
  QTRY_VERIFY_WITH_TIMEOUT(w->liveRun().record(0).recording.size() > 50, 5000);
  QVERIFY(w->isRunActive());

  w->setPaused(true);
  QVERIFY(w->isPaused());
  QTest::qWait(150);  // rows in flight arrive
  const std::size_t paused = w->liveRun().record(0).recording.size();
  QTest::qWait(300);
  QCOMPARE(w->liveRun().record(0).recording.size(), paused);

  w->setPaused(false);
  QTRY_VERIFY_WITH_TIMEOUT(w->liveRun().record(0).recording.size() > paused + 50, 5000);

  // Space pauses and resumes, as the toolbar does.
  w->activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(w.get(), 5000));
  QTest::keyClick(w.get(), Qt::Key_Space);
  QVERIFY(w->isPaused());
  QTest::keyClick(w.get(), Qt::Key_Space);
  QVERIFY(!w->isPaused());
  QVERIFY(w->isRunActive());

  QSignalSpy finished(w.get(), &MainWindow::runFinished);
  w->stopRun();
  QVERIFY(finished.wait(5000));
  QVERIFY(w->liveRun().stopped());
  const std::size_t rows = w->liveRun().record(0).recording.size();
  QVERIFY(rows > paused && rows < 10000);
  const Recording& r = w->liveRun().record(0).recording;
  QVERIFY(graphHolding(w->plotPanel()->plot(Figure::Trajectory), r[Channel::t], r[Channel::q]));
  QCOMPARE(w->metricsPanel()->text(0, 0), QStringLiteral("stopped"));
  QVERIFY(w->progressBar()->value() < 1000);
  // What an export of the stopped run says in its title.
  const QString status = statusText(w->liveRun().record(0));
  QVERIFY2(status.startsWith(QStringLiteral("stopped at t = ")) && status.endsWith(QStringLiteral("(stopped by the user)")),
           qPrintable(status));
}

void MainWindowTest::closingDuringARunIsClean() {
  auto* w = new MainWindow(MainWindow::Options{false});
  w->resize(1280, 800);
  w->show();
  w->setSpeed(0.1);  // the default run would last 100 s
  QVERIFY(w->setScenario(Scenario{}));
  QTRY_VERIFY_WITH_TIMEOUT(w->liveRun().record(0).recording.size() > 5, 5000);
  QVERIFY(w->isRunActive());

  QElapsedTimer clock;
  clock.start();
  QVERIFY(w->close());
  delete w;
  QVERIFY2(clock.elapsed() < 2000, qPrintable(QString::number(clock.elapsed())));

  // The same with a fast, long run that keeps the worker busy and the hand-over full.
  w = new MainWindow(MainWindow::Options{false});
  w->show();
  Scenario longRun;
  longRun.duration_s = 390;  // 390 000 cycles, near the window's limit
  QVERIFY(w->setScenario(longRun));
  QTRY_VERIFY_WITH_TIMEOUT(w->liveRun().record(0).recording.size() > 0, 5000);
  clock.restart();
  w->close();
  delete w;
  QVERIFY2(clock.elapsed() < 2000, qPrintable(QString::number(clock.elapsed())));
}

void MainWindowTest::screenshotIsNotBlankAndHasTheWindowSize() {
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("shot.png"));
  GuiOptions options;
  options.screenshotPath = path;
  options.sourceDescription = QStringLiteral("preset paper-L5-adaptive");
  options.scenarioGiven = true;
  QCOMPARE(runGui(*qApp, presetScenario("paper-L5-adaptive"), options), 0);

  QImage image(path);
  QVERIFY(!image.isNull());
  const qreal dpr = qApp->primaryScreen() ? qApp->primaryScreen()->devicePixelRatio() : 1.0;
  QCOMPARE(image.size(), kScreenshotSize * dpr);
  // Not blank: many colours, and the plot area is not one flat colour.
  QSet<QRgb> colours;
  for (int y = 0; y < image.height(); y += 7)
    for (int x = 0; x < image.width(); x += 7) colours.insert(image.pixel(x, y));
  QVERIFY2(colours.size() > 50, qPrintable(QString::number(colours.size())));
  // No temporary files are left next to it.
  QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{QStringLiteral("shot.png")});

  // An unwritable path fails with status 1.
  options.screenshotPath = dir.filePath(QStringLiteral("no/such/dir/shot.png"));
  QCOMPARE(runGui(*qApp, presetScenario("paper-L5-adaptive"), options), 1);
}

void MainWindowTest::sessionIsRememberedBetweenWindows() {
  Scenario s = presetScenario("paper-L10-noise-adaptive");
  s.duration_s = 3;
  {
    MainWindow w;  // with settings (redirected to a temporary directory above)
    w.resize(1300, 820);
    w.show();
    QVERIFY(w.setScenario(s));
    QVERIFY(waitForFinishedRun(w));
    w.close();
  }
  MainWindow again;
  const auto saved = again.savedSessionScenario();
  QVERIFY(saved.has_value());
  QVERIFY(*saved == s);
  QCOMPARE(again.size(), QSize(1300, 820));
  QSettings(QStringLiteral("FPI Lab"), QStringLiteral("fpisim")).clear();
}

void MainWindowTest::exportsWriteFiles() {
  auto w = makeWindow();
  w->setControllers(kTwinChoices);
  Scenario s = presetScenario("paper-L5-adaptive");
  s.duration_s = 1;
  QVERIFY(w->setScenario(s));
  QVERIFY(waitForFinishedRun(*w));
  QTemporaryDir dir;
  QString error;
  QVERIFY2(w->exportData(dir.filePath(QStringLiteral("run.csv")), &error), qPrintable(error));
  QFile csv(dir.filePath(QStringLiteral("run-nonadaptive.csv")));
  QVERIFY(csv.open(QIODevice::ReadOnly));
  QCOMPARE(csv.readLine().trimmed(), QByteArray(csvHeader().data(), static_cast<qsizetype>(csvHeader().size())));
  QVERIFY(QFile::exists(dir.filePath(QStringLiteral("run-adaptive.csv"))));
  QVERIFY2(w->exportFigures(Figure::Phase, ImageFormat::Svg, dir.filePath(QStringLiteral("phase.svg")), 800, 600, &error),
           qPrintable(error));
  QVERIFY(QFileInfo(dir.filePath(QStringLiteral("phase.svg"))).size() > 0);
  QVERIFY2(w->exportFigures(std::nullopt, ImageFormat::Png, dir.path(), 600, 400, &error), qPrintable(error));
  for (Figure f : kFigures)
    QVERIFY(QImage(dir.filePath(QString::fromLatin1(figureName(f).data()) + QStringLiteral(".png"))).width() == 600);
  QVERIFY(w->saveScenarioFile(dir.filePath(QStringLiteral("scenario.json")), &error));
  QVERIFY(loadScenarioFile(dir.filePath(QStringLiteral("scenario.json")).toStdString()) == w->scenario());
}

// A run longer than the decimation's capacity (300 000 cycles: δt = 0.1 ms, T = 30 s):
// the window keeps at most `capacity` rows, the plots still reach the run's true extremes,
// and the CSV export, which computes the run again, has every row.
void MainWindowTest::longRunIsDecimatedKeepsPeaksAndExportsEveryRow() {
  Scenario s = presetScenario("paper-L5-adaptive");
  s.cycleTime_s = 1e-4;
  s.duration_s = 30;
  QVERIFY(s.cycleCount() > static_cast<std::int64_t>(LiveRun::kDefaultCapacity));
  double maxU = -INFINITY, minU = INFINITY, maxQ = -INFINITY, minQ = INFINITY;
  std::int64_t rows = 0;
  const Metrics truth = runScenario(s, [&](const Sample& r) {
    maxU = std::max(maxU, r.u()), minU = std::min(minU, r.u());
    maxQ = std::max(maxQ, r.q()), minQ = std::min(minQ, r.q());
    ++rows;
  });
  QVERIFY(rows > static_cast<std::int64_t>(LiveRun::kDefaultCapacity));

  auto w = makeWindow();
  QVERIFY(w->setScenario(s));
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < 50000 && !w->isRunShown()) QTest::qWait(10);
  QVERIFY(w->isRunShown());

  const LiveRun& live = w->liveRun();
  QVERIFY(live.record(0).outcome.status == truth.outcome.status);
  QCOMPARE(live.record(0).outcome.steps, rows);
  QCOMPARE(live.cycles(0), rows);
  QVERIFY(live.decimated(0));
  const std::size_t kept = live.record(0).recording.size();
  QVERIFY2(kept <= live.capacity() && kept > 1000, qPrintable(QString::number(kept)));
  QVERIFY(live.metrics(0).maxAbsU == truth.maxAbsU);  // the metrics saw every row

  // The curves hold the kept rows, and their extremes are the run's.
  auto extremes = [](QCustomPlot* plot, int graph) {
    const auto data = plot->graph(graph)->data();
    double lo = INFINITY, hi = -INFINITY;
    for (auto it = data->constBegin(); it != data->constEnd(); ++it) lo = std::min(lo, it->value), hi = std::max(hi, it->value);
    return std::pair{lo, hi};
  };
  QCustomPlot* control = w->plotPanel()->plot(Figure::Control);
  QCOMPARE(control->graph(0)->data()->size(), static_cast<int>(kept));
  const auto [uLo, uHi] = extremes(control, 0);
  QCOMPARE(uHi, maxU);
  QCOMPARE(uLo, minU);
  QCOMPARE(std::max(std::abs(uLo), std::abs(uHi)), *truth.maxAbsU);
  QVERIFY(control->yAxis->range().contains(maxU) && control->yAxis->range().contains(minU));
  const auto [qLo, qHi] = extremes(w->plotPanel()->plot(Figure::Trajectory), 0);  // graph 0: realised q
  QCOMPARE(qHi, maxQ);
  QCOMPARE(qLo, minQ);

  // The exported CSV has every row, and its rows are the run's.
  QTemporaryDir dir;
  QString error;
  QVERIFY2(w->exportData(dir.filePath(QStringLiteral("long.csv")), &error), qPrintable(error));
  QFile csv(dir.filePath(QStringLiteral("long.csv")));
  QVERIFY(csv.open(QIODevice::ReadOnly));
  QCOMPARE(csv.readLine().trimmed(), QByteArray(csvHeader().data(), static_cast<qsizetype>(csvHeader().size())));
  std::int64_t lines = 0;
  QByteArray last;
  while (!csv.atEnd()) {
    last = csv.readLine();
    ++lines;
  }
  QCOMPARE(lines, rows);
  QVERIFY2(std::abs(last.left(last.indexOf(',')).toDouble() - static_cast<double>(rows - 1) * s.cycleTime_s) < 1e-9,
           last.constData());

  // Cancel in the progress dialog: the computation stops, no file is left, the message says
  // so. (The click comes with the dialog's first event, long before a million rows are done.)
  bool clicked = false;
  QTimer::singleShot(0, w.get(), [&] {
    if (auto* progress = w->findChild<QDialog*>(QStringLiteral("dataExportProgress")))
      if (auto* button = progress->findChild<QPushButton*>(QStringLiteral("stop"))) {
        button->click();
        clicked = true;
      }
  });
  const QString cancelled = dir.filePath(QStringLiteral("cancelled.csv"));
  QVERIFY(!w->exportData(cancelled, &error));
  QVERIFY(clicked);
  QCOMPARE(error, QStringLiteral("the export was cancelled"));
  QVERIFY(!QFileInfo::exists(cancelled));
  QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{QStringLiteral("long.csv")});
  // The window goes on: the same export again writes every row.
  QVERIFY2(w->exportData(cancelled, &error), qPrintable(error));
  QCOMPARE(QFileInfo(cancelled).size(), QFileInfo(dir.filePath(QStringLiteral("long.csv"))).size());
}

void MainWindowTest::plotsZoomPanResetHideCurvesAndReadOut() {
  auto w = makeWindow();
  QVERIFY(w->setScenario(presetScenario("paper-L5-adaptive")));
  QVERIFY(waitForFinishedRun(*w));
  QCustomPlot* plot = w->plotPanel()->plot(Figure::Control);
  const QCPRange x0 = plot->xAxis->range();
  const QPoint centre = plot->axisRect()->rect().center();

  // Wheel over the axes zooms in.
  QWheelEvent wheel(centre, plot->mapToGlobal(centre), QPoint(), QPoint(0, 240), Qt::NoButton, Qt::NoModifier,
                    Qt::NoScrollPhase, false);
  QApplication::sendEvent(plot, &wheel);
  QVERIFY(plot->xAxis->range().size() < x0.size());
  QVERIFY(w->plotPanel()->userView(Figure::Control));

  // A new run (here: another L) keeps the zoomed view.
  const QCPRange zoomed = plot->xAxis->range();
  w->findChild<QSlider*>(QStringLiteral("buffer_length/slider"))->setValue(6);
  QVERIFY(waitForFinishedRun(*w, w->liveRun().generation()));
  QCOMPARE(plot->xAxis->range(), zoomed);

  // Double-click resets the view to the whole run.
  QTest::mouseDClick(plot, Qt::LeftButton, Qt::NoModifier, centre);
  QVERIFY(!w->plotPanel()->userView(Figure::Control));
  QCOMPARE(plot->xAxis->range(), x0);

  // A click on a legend entry hides its curve; another click shows it again.
  QCustomPlot* trajectory = w->plotPanel()->plot(Figure::Trajectory);
  const Recording& r = w->liveRun().record(0).recording;
  QCPGraph* q = graphHolding(trajectory, r[Channel::t], r[Channel::q]);
  QVERIFY(q && q->visible());
  QCPPlottableLegendItem* entry = trajectory->legend->itemWithPlottable(q);
  QVERIFY(entry);
  emit trajectory->legendClick(trajectory->legend, entry, nullptr);
  QVERIFY(!q->visible());
  emit trajectory->legendClick(trajectory->legend, entry, nullptr);
  QVERIFY(q->visible());

  // The status bar reads out the values under the cursor.
  auto* readout = w->findChild<QLabel*>(QStringLiteral("readout"));
  QVERIFY(readout);
  QTest::mouseMove(plot, centre);
  QTRY_VERIFY_WITH_TIMEOUT(readout->text().contains(QStringLiteral("t = ")), 2000);
  QVERIFY2(readout->text().contains(QStringLiteral("u = ")), qPrintable(readout->text()));
}

// Not a check: with FPI_REVIEW_SCREENSHOTS=DIR set, writes the screenshots used to review
// the layout (three presets and a twin run, at 1280×800 and 1920×1080).
void MainWindowTest::reviewScreenshots() {
  const QString dir = qEnvironmentVariable("FPI_REVIEW_SCREENSHOTS");
  if (dir.isEmpty()) QSKIP("set FPI_REVIEW_SCREENSHOTS=DIR to write review screenshots");
  QDir().mkpath(dir);
  struct Shot {
    const char* preset;
    bool twins;
  };
  for (const Shot& shot : {Shot{"paper-L5-adaptive", false}, Shot{"paper-L5-nonadaptive", false},
                           Shot{"paper-L10-adaptive", false}, Shot{"paper-L10-noise-adaptive", true}})
    for (QSize size : {QSize(1280, 800), QSize(1920, 1080)}) {
      const QString name = QStringLiteral("%1/%2%3-%4x%5.png")
                               .arg(dir, QString::fromLatin1(shot.preset), shot.twins ? QStringLiteral("-twins") : QString())
                               .arg(size.width())
                               .arg(size.height());
      MainWindow w(MainWindow::Options{false});
      w.resize(size);
      w.show();
      if (shot.twins) w.setControllers(kTwinChoices);
      QVERIFY(w.setScenario(presetScenario(shot.preset), QStringLiteral("preset ") + QString::fromLatin1(shot.preset)));
      QVERIFY(waitForFinishedRun(w));
      QTest::qWait(50);
      w.plotPanel()->replot(true);
      QString error;
      QVERIFY2(grabToPng(w, name, &error), qPrintable(error));
    }

  // A run streaming in at real time, and the help panel.
  MainWindow w(MainWindow::Options{false});
  w.resize(1280, 800);
  w.show();
  w.setSpeed(1.0);
  QVERIFY(w.setScenario(presetScenario("paper-L5-noise-adaptive")));
  QTest::qWait(2500);
  QString error;
  QVERIFY2(grabToPng(w, dir + QStringLiteral("/streaming-1280x800.png"), &error), qPrintable(error));
  w.stopRun();
  w.helpDock()->show();
  QTest::qWait(100);
  QVERIFY2(grabToPng(w, dir + QStringLiteral("/help-1280x800.png"), &error), qPrintable(error));
}

QTEST_MAIN(MainWindowTest)
#include "test_main_window.moc"
