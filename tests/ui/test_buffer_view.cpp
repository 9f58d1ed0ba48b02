// Offscreen tests of the buffer view (ui/buffer_view.h): it follows a run, a pause or the
// end lets the slider or a click on a time plot choose the cycle, its buffers are the
// core's at that cycle, overlaid runs have a selector, RFPT and the non-adaptive
// controller say why there is no rotation, and the view is readable at the window's
// default size. Every wait is bounded.

#include "gui_test_support.h"

#include <cmath>
#include <memory>
#include <optional>

#include <QComboBox>
#include <QDockWidget>
#include <QFontMetrics>
#include <QImage>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>

#include <qcustomplot.h>

#include "core/buffer_replay.h"
#include "core/presets.h"
#include "core/simulation.h"
#include "ui/buffer_view.h"
#include "ui/figures.h"
#include "ui/main_window.h"
#include "ui/plot_panel.h"

using namespace fpi;
using namespace fpi::ui;

namespace {

// The buffers of cycle k computed by the core alone, stepping a fresh run cycle by cycle.
CycleBuffers steppedTo(const Scenario& s, std::int64_t k) {
  Simulation sim(s);
  Sample row;
  for (std::int64_t i = 0; i <= k; ++i)
    if (!sim.step(row)) break;
  return {sim.buffers(), row};
}

// Empty when the view shows exactly the core's buffers of that cycle.
QString differs(const CycleBuffers& shown, const CycleBuffers& truth) {
  if (shown.buffers.cycle != truth.buffers.cycle)
    return QStringLiteral("cycle %1, expected %2").arg(shown.buffers.cycle).arg(truth.buffers.cycle);
  if (shown.buffers.measured != truth.buffers.measured) return QStringLiteral("W differs");
  if (shown.buffers.fitted != truth.buffers.fitted) return QStringLiteral("F differs");
  if (shown.buffers.desired != truth.buffers.desired) return QStringLiteral("D differs");
  if (shown.buffers.deformed != truth.buffers.deformed) return QStringLiteral("X differs");
  for (std::size_t c = 0; c < kChannelCount; ++c)
    if (!test::sameBits(shown.row.data()[c], truth.row.data()[c])) return QStringLiteral("channel %1 differs").arg(c);
  return {};
}

// The texts the view's figure shows (title, values, messages, plane labels).
QStringList texts(QCustomPlot* plot) {
  QStringList out;
  for (auto* e : plot->findChildren<QCPTextElement*>()) out << e->text();
  for (int i = 0; i < plot->itemCount(); ++i)
    if (auto* t = qobject_cast<QCPItemText*>(plot->item(i))) out << t->text();
  return out;
}

bool anyContains(const QStringList& list, const QString& part) {
  for (const QString& s : list)
    if (s.contains(part)) return true;
  return false;
}

// A graph of the buffer plot holding `values` at the indices 1 … L.
bool holds(QCustomPlot* plot, const std::vector<double>& values) {
  for (int g = 0; g < plot->graphCount(); ++g) {
    const auto data = plot->graph(g)->data();
    if (data->size() != static_cast<int>(values.size())) continue;
    bool same = true;
    int j = 0;
    for (auto it = data->constBegin(); it != data->constEnd() && same; ++it, ++j)
      same = it->key == j + 1 && it->value == values[static_cast<std::size_t>(j)];
    if (same) return true;
  }
  return false;
}

// A left click at time t on a time plot, at mid-height of its axes.
// The time the dashed line of the chosen cycle marks on `plot`; none when it is hidden.
std::optional<double> markedTime(QCustomPlot* plot) {
  for (int i = 0; i < plot->itemCount(); ++i)
    if (auto* line = qobject_cast<QCPItemStraightLine*>(plot->item(i));
        line && line->property("fpiBufferCycle").toBool() && line->visible())
      return line->point1->coords().x();
  return std::nullopt;
}

void clickAtTime(QCustomPlot* plot, double t) {
  QCPAxisRect* rect = plot->axisRect();
  const QPoint at(static_cast<int>(std::lround(rect->axis(QCPAxis::atBottom)->coordToPixel(t))), rect->center().y());
  QTest::mouseClick(plot, Qt::LeftButton, Qt::NoModifier, at);
}

}  // namespace

class BufferViewTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QVERIFY(test::isolateSettings(settingsDir_)); }
  void followsTheRunAndPauseChoosesWithTheSlider();
  void clickOnATimePlotChoosesTheCycle();
  void overlaidRunsHaveASelectorAndSayWhyNoRotation();
  void readableAtTheDefaultSizeAndExportable();

 private:
  QTemporaryDir settingsDir_;
};

void BufferViewTest::followsTheRunAndPauseChoosesWithTheSlider() {
  auto w = test::makeWindow();
  BufferView* view = w->bufferView();
  QVERIFY(view);
  QVERIFY(w->bufferDock()->isVisible());  // on by default
  w->setSpeed(1.0);  // real time: the 10 s run streams for seconds
  const Scenario s = presetScenario("paper-L5-adaptive");
  QVERIFY(w->setScenario(s));
  QTRY_VERIFY_WITH_TIMEOUT(view->shownCycle() > 20, 5000);
  QVERIFY(view->following());
  QVERIFY(!view->slider()->isEnabled());
  QVERIFY(!markedTime(w->plotPanel()->plot(Figure::Trajectory)));  // no chosen cycle while it follows
  const std::int64_t first = view->shownCycle();
  QTRY_VERIFY_WITH_TIMEOUT(view->shownCycle() > first + 50, 5000);  // it moves with the run
  // What it follows is the core's buffers of that cycle, drawn.
  {
    const CycleBuffers shown = *view->shown();
    QVERIFY2(differs(shown, steppedTo(s, shown.buffers.cycle)).isEmpty(),
             qPrintable(differs(shown, steppedTo(s, shown.buffers.cycle))));
    QVERIFY(holds(view->plot(), shown.buffers.measured));
    QVERIFY(holds(view->plot(), shown.buffers.deformed));
  }
  test::saveIfAsked(*w, QStringLiteral("buffer-following"));

  w->setPaused(true);
  QTRY_VERIFY_WITH_TIMEOUT(!view->following(), 2000);
  QVERIFY(view->slider()->isEnabled());
  QTest::qWait(150);
  const std::int64_t pausedAt = view->shownCycle();
  QVERIFY(pausedAt > first);
  QCOMPARE(static_cast<std::int64_t>(view->slider()->value()), pausedAt);
  QTest::qWait(300);
  QCOMPARE(view->shownCycle(), pausedAt);  // a paused run does not move the view

  // The slider chooses any computed cycle; its buffers are those of the core.
  const int k = static_cast<int>(pausedAt / 3);
  view->slider()->setValue(k);
  QTRY_COMPARE_WITH_TIMEOUT(view->shownCycle(), static_cast<std::int64_t>(k), 5000);  // replayed on a thread
  QVERIFY2(differs(*view->shown(), steppedTo(s, k)).isEmpty(), qPrintable(differs(*view->shown(), steppedTo(s, k))));
  QVERIFY(holds(view->plot(), view->shown()->buffers.fitted));
  QVERIFY(anyContains(texts(view->plot()), QStringLiteral("cycle i = %1,").arg(k)));
  QCOMPARE(markedTime(w->plotPanel()->plot(Figure::Error)).value_or(-1.0), view->shown()->row.t());
  test::saveIfAsked(*w, QStringLiteral("buffer-chosen"));
  view->slider()->setValue(view->slider()->maximum());
  QTRY_VERIFY_WITH_TIMEOUT(view->shownCycle() >= pausedAt, 5000);

  // Resumed, it follows the run again.
  w->setPaused(false);
  QTRY_VERIFY_WITH_TIMEOUT(view->following() && view->shownCycle() > pausedAt + 20, 5000);
  QVERIFY(!markedTime(w->plotPanel()->plot(Figure::Error)));
  QSignalSpy finished(w.get(), &MainWindow::runFinished);
  w->stopRun();
  QVERIFY(finished.wait(5000));
  QTRY_VERIFY_WITH_TIMEOUT(!view->following(), 2000);
  QCOMPARE(view->shownCycle(), w->liveRun().cycles(0) - 1);  // the last computed cycle
}

void BufferViewTest::clickOnATimePlotChoosesTheCycle() {
  auto w = test::makeWindow();
  BufferView* view = w->bufferView();
  const Scenario s = presetScenario("paper-L5-noise-adaptive");
  QVERIFY(w->setScenario(s));
  QVERIFY(test::waitForFinishedRun(*w));
  QTRY_VERIFY_WITH_TIMEOUT(!view->following() && view->shownCycle() == s.cycleCount() - 1, 2000);
  QVERIFY2(differs(*view->shown(), steppedTo(s, s.cycleCount() - 1)).isEmpty(), "last cycle");

  QCustomPlot* trajectory = w->plotPanel()->plot(Figure::Trajectory);
  clickAtTime(trajectory, 2.5);
  // The nearest cycle to the click's time, within the pixel's width of time.
  const double perPixel = s.duration_s / trajectory->axisRect()->width();
  QTRY_VERIFY2_WITH_TIMEOUT(std::abs(view->shownCycle() * s.cycleTime_s - 2.5) <= perPixel + s.cycleTime_s,
                            qPrintable(QString::number(view->shownCycle())), 5000);
  const std::int64_t chosen = view->shownCycle();
  // Every time plot marks the chosen cycle's time.
  for (Figure f : {Figure::Trajectory, Figure::Accelerations, Figure::Control, Figure::Rotation, Figure::Error})
    QCOMPARE(markedTime(w->plotPanel()->plot(f)).value_or(-1.0), view->shown()->row.t());
  QVERIFY2(differs(*view->shown(), steppedTo(s, chosen)).isEmpty(), qPrintable(differs(*view->shown(), steppedTo(s, chosen))));
  QCOMPARE(static_cast<std::int64_t>(view->slider()->value()), chosen);

  // Another time plot, earlier.
  clickAtTime(w->plotPanel()->plot(Figure::Error), 0.8);
  QTRY_VERIFY_WITH_TIMEOUT(std::abs(view->shownCycle() * s.cycleTime_s - 0.8) <= perPixel + s.cycleTime_s, 5000);
  const std::int64_t second = view->shownCycle();
  QVERIFY(second < chosen);
  QVERIFY2(differs(*view->shown(), steppedTo(s, second)).isEmpty(), "second click");

  // A drag pans the plot: it chooses nothing. The phase portrait has no time axis.
  QCPAxisRect* rect = trajectory->axisRect();
  QTest::mousePress(trajectory, Qt::LeftButton, Qt::NoModifier, rect->center());
  QTest::mouseMove(trajectory, rect->center() + QPoint(60, 0));
  QTest::mouseRelease(trajectory, Qt::LeftButton, Qt::NoModifier, rect->center() + QPoint(60, 0));
  QTest::qWait(200);  // time for a replay, had one been asked for
  QCOMPARE(view->shownCycle(), second);
  QTest::mouseClick(w->plotPanel()->plot(Figure::Phase), Qt::LeftButton, Qt::NoModifier,
                    w->plotPanel()->plot(Figure::Phase)->axisRect()->center());
  QTest::qWait(200);
  QCOMPARE(view->shownCycle(), second);

  // The rotation's φ beside the buffers is the recorded φ of that cycle.
  const RotationPlane plane = rotationPlane(view->shown()->buffers);
  QVERIFY(plane.exists);
  QCOMPARE(plane.phi, view->shown()->row.phi());
  QVERIFY(anyContains(texts(view->plot()), QStringLiteral("φ = %1 rad").arg(QString::number(plane.phi, 'g', 4))));
  QVERIFY(anyContains(texts(view->plot()), QStringLiteral("magnified")));  // φ ~ 1e-9 rad: too small to see
}

void BufferViewTest::overlaidRunsHaveASelectorAndSayWhyNoRotation() {
  auto w = test::makeWindow();
  BufferView* view = w->bufferView();
  w->setControllers({ControllerChoice::NonAdaptive, ControllerChoice::AbstractRotation, ControllerChoice::Rfpt});
  QVERIFY(w->setScenario(presetScenario("beyond-rfpt-L5")));
  QVERIFY(test::waitForFinishedRun(*w));
  QTRY_VERIFY_WITH_TIMEOUT(view->shown().has_value() && !view->following(), 2000);
  QVERIFY(view->sideSelector()->isVisible());
  QCOMPARE(view->sideSelector()->count(), 3);
  // The abstract rotation's run is shown first.
  const Scenario& rotation = w->liveRun().record(view->side()).scenario;
  QVERIFY(rotation.controller.adaptive);
  QVERIFY(rotation.controller.deformation == DeformationKind::AbstractRotation);
  QVERIFY(!view->shown()->buffers.deformed.empty());
  const std::int64_t cycle = view->shownCycle();

  for (int i = 0; i < 3; ++i) {
    const Scenario& side = w->liveRun().record(i).scenario;
    view->chooseSide(i);
    QCOMPARE(view->side(), i);
    QTRY_COMPARE_WITH_TIMEOUT(view->shownCycle(), cycle, 5000);  // the same cycle of the other run
    QVERIFY(differs(*view->shown(), steppedTo(side, cycle)).isEmpty());
    const QStringList t = texts(view->plot());
    if (!side.controller.adaptive) {
      QVERIFY(anyContains(t, QStringLiteral("Non-adaptive controller")));
    } else if (side.controller.deformation == DeformationKind::Rfpt) {
      QVERIFY(anyContains(t, QStringLiteral("RFPT: no rotation")));
      QVERIFY(holds(view->plot(), view->shown()->buffers.fitted));
      QVERIFY(view->plot()->findChild<QCPAxisRect*>(QStringLiteral("bufferPlane")) == nullptr);
    } else {
      QVERIFY(view->plot()->findChild<QCPAxisRect*>(QStringLiteral("bufferPlane")) != nullptr);
    }
    QVERIFY(anyContains(t, w->liveRun().label(i)));  // the title names the run
  }
}

void BufferViewTest::readableAtTheDefaultSizeAndExportable() {
  auto w = test::makeWindow();  // the window's default size, 1280 × 800
  BufferView* view = w->bufferView();
  QVERIFY(w->setScenario(presetScenario("paper-L5-noise-adaptive")));
  QVERIFY(test::waitForFinishedRun(*w));
  QTRY_VERIFY_WITH_TIMEOUT(view->shown().has_value() && !view->following(), 2000);
  QTest::qWait(50);
  QCustomPlot* plot = view->plot();
  plot->replot(QCustomPlot::rpImmediateRefresh);
  // Its dock leaves the plots two columns at this size (MainWindow::showEvent): narrower
  // than it was, with its text fitted to it.
  QVERIFY2(plot->width() >= 240 && plot->height() >= 320,
           qPrintable(QStringLiteral("%1 × %2").arg(plot->width()).arg(plot->height())));
  // Every text has the room it needs inside the plot (nothing is clipped), and the
  // buffers and the plane have room to draw.
  const QRect all = plot->rect();
  for (auto* e : plot->findChildren<QCPTextElement*>()) {
    if (e->text().isEmpty()) continue;
    // The room QCPTextElement asks its layout for (its minimum size hint, without margins).
    const QSize need = QFontMetrics(e->font()).boundingRect(0, 0, 0, 0, Qt::TextDontClip | e->textFlags(), e->text()).size();
    const QString what = QStringLiteral("%1: %2×%3 in %4×%5")
                             .arg(e->text())
                             .arg(need.width())
                             .arg(need.height())
                             .arg(e->rect().width())
                             .arg(e->rect().height());
    QVERIFY2(all.contains(e->outerRect()), qPrintable(what));
    // (QCPLayoutGrid rounds the rows' heights down: a pixel less is the layout's rounding.)
    QVERIFY2(e->rect().width() >= need.width() - 1 && e->rect().height() >= need.height() - 1, qPrintable(what));
  }
  QVERIFY(all.contains(plot->legend->outerRect()));
  QVERIFY(plot->legend->itemCount() == 4);  // W, F, D, X
  QVERIFY(plot->axisRect()->width() > 150 && plot->axisRect()->height() > 100);
  auto* plane = plot->findChild<QCPAxisRect*>(QStringLiteral("bufferPlane"));
  QVERIFY(plane && plane->width() > 100 && plane->height() > 80);
  QVERIFY(plot->yAxis->label().contains(QStringLiteral("(m)")));

  // Larger text for presentations: the same view, larger fonts.
  const double before = plot->xAxis->labelFont().pointSizeF();
  const double sliderPt = view->slider()->font().pointSizeF();
  view->setScale(1.5);
  // ×1.5, or less where the dock is too narrow for the text at ×1.5 (it shrinks to fit).
  QVERIFY(plot->xAxis->labelFont().pointSizeF() > before);
  QVERIFY(plot->xAxis->labelFont().pointSizeF() <= 1.5 * before + 1e-9);
  QCOMPARE(view->slider()->font().pointSizeF(), 1.5 * sliderPt);  // the caption and time too
  view->setScale(1.0);

  // The export of the plot writes the figure of the cycle shown.
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  for (ImageFormat f : {ImageFormat::Png, ImageFormat::Svg, ImageFormat::Pdf}) {
    const QString path = dir.filePath(QStringLiteral("buffer.") + QString::fromLatin1(formatExtension(f).data()));
    QString error;
    QVERIFY2(view->exportTo(f, path, 1200, 800, &error), qPrintable(error));
    QVERIFY(QFileInfo(path).size() > 1000);
  }
  const QImage image(dir.filePath(QStringLiteral("buffer.png")));
  QCOMPARE(image.size(), QSize(1200, 800));
  QString error;
  QVERIFY(!view->exportTo(ImageFormat::Png, dir.filePath(QStringLiteral("no/such/dir/buffer.png")), 1200, 800, &error));
  QVERIFY(error.contains(QStringLiteral("does not exist")));
}

QTEST_MAIN(BufferViewTest)
#include "test_buffer_view.moc"
