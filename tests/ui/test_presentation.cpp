// Offscreen tests of presentation mode (ui/presentation.h): fonts and lines really scaled
// in the plots and the panels, only the chosen plots on screen in the chosen layout, pages,
// a plot registered after the six figures, and the choices remembered between sessions.

#include "gui_test_support.h"

#include <QAction>
#include <QApplication>
#include <QLabel>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QToolBar>

#include <qcustomplot.h>

#include "core/presets.h"
#include "ui/buffer_view.h"
#include "ui/metrics_panel.h"
#include "ui/parameter_panel.h"
#include "ui/plot_panel.h"
#include "ui/presentation.h"

using namespace fpi;
using namespace fpi::ui;

namespace {

constexpr int kRunTimeout_ms = 20000;

QCPTextElement* titleOf(QCustomPlot* plot) {
  for (int i = 0; i < plot->plotLayout()->elementCount(); ++i)
    if (auto* t = qobject_cast<QCPTextElement*>(plot->plotLayout()->elementAt(i)); t && !t->text().trimmed().isEmpty())
      return t;
  return nullptr;
}

PresentationSettings settings(double scale, int perScreen, QStringList plots = {}, int page = 0) {
  return PresentationSettings{scale, perScreen, std::move(plots), page};
}

}  // namespace

class PresentationTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QVERIFY(fpi::test::isolateSettings(settingsDir_)); }
  void fontsAndLinesOfPlotsAndPanelsAreScaled();
  void onlyTheChosenPlotsAreShownInTheirLayoutAndPages();
  void aPlotAddedLaterCanBeChosenAndScaled();
  void theBufferViewMovesFromItsDockIntoACellAndBack();
  void choicesAreRememberedBetweenSessions();
  void f11GoesFullScreenAndBack();

 private:
  QTemporaryDir settingsDir_;
};

void PresentationTest::fontsAndLinesOfPlotsAndPanelsAreScaled() {
  auto w = test::makeWindow(QSize(1600, 1000));
  QVERIFY(w->setScenario(presetScenario("paper-L5-adaptive")));
  QVERIFY(test::waitForFinishedRun(*w, 0, kRunTimeout_ms));
  QCustomPlot* plot = w->plotPanel()->plot(Figure::Trajectory);
  // The figures' own sizes (ui/figures.cpp): 10 pt tick labels, 11 pt axis labels, pen 1.
  const double tickPt = plot->xAxis->tickLabelFont().pointSizeF();
  const double xLabelPt = plot->xAxis->labelFont().pointSizeF();
  const double pen = plot->graph(0)->pen().widthF();
  const double axisPen = std::max(1.0, plot->xAxis->basePen().widthF());
  const int tickHeight = QFontMetrics(plot->xAxis->tickLabelFont()).height();
  const double tickPen = std::max(1.0, plot->xAxis->tickPen().widthF());
  const int tickOut = plot->xAxis->tickLengthOut();
  QCOMPARE(tickPt, 10.0);
  QCOMPARE(pen, kLivePenWidth);
  const double panelPt = w->parameterPanel()->font().pointSizeF();
  const double tablePt = w->metricsPanel()->table()->font().pointSizeF();
  const int rowHeight = w->metricsPanel()->table()->rowHeight(0);
  const double toolBarPt = w->findChild<QToolBar*>()->font().pointSizeF();
  QVERIFY(panelPt > 0 && tablePt > 0 && toolBarPt > 0);

  Presentation* p = w->presentation();
  p->setSettings(settings(2.0, 6));
  p->setOn(true, /*fullScreen=*/false);
  QTest::qWait(50);
  QCOMPARE(plot->xAxis->tickLabelFont().pointSizeF(), 2 * tickPt);
  QCOMPARE(plot->yAxis->tickLabelFont().pointSizeF(), 2 * tickPt);
  QCOMPARE(plot->xAxis->labelFont().pointSizeF(), 2 * xLabelPt);
  QVERIFY(QFontMetrics(plot->xAxis->tickLabelFont()).height() > 1.7 * tickHeight);  // really drawn larger
  QCOMPARE(plot->graph(0)->pen().widthF(), 2 * pen);
  QCOMPARE(plot->xAxis->basePen().widthF(), 2 * axisPen);
  QVERIFY(titleOf(plot)->font().pointSizeF() > 12.0);  // fitted to the plot, from 24 pt down
  QVERIFY(plot->legend->font().pointSizeF() > 10.0);
  // The panels: parameter panel, metrics table (with taller rows), toolbar.
  QCOMPARE(w->parameterPanel()->font().pointSizeF(), 2 * panelPt);
  QCOMPARE(w->metricsPanel()->table()->font().pointSizeF(), 2 * tablePt);
  QVERIFY(w->metricsPanel()->table()->rowHeight(0) > 1.5 * rowHeight);
  QCOMPARE(w->findChild<QToolBar*>()->font().pointSizeF(), 2 * toolBarPt);

  QCOMPARE(plot->xAxis->tickPen().widthF(), 2 * tickPen);
  QCOMPARE(plot->xAxis->tickLengthOut(), 2 * tickOut);

  // Each new run draws the figures anew: still ×2, as are the other plots. (The axes' lines
  // and ticks, which the figure does not set again, doubled at every run: after fifteen
  // runs in presentation mode Qt refused their widths.)
  for (int run = 0; run < 3; ++run) {
    const std::uint64_t before = w->liveRun().generation();
    w->resetRun();
    QVERIFY(test::waitForFinishedRun(*w, before, kRunTimeout_ms));
    QCOMPARE(plot->xAxis->tickLabelFont().pointSizeF(), 2 * tickPt);
    QCOMPARE(plot->graph(0)->pen().widthF(), 2 * pen);
    QCOMPARE(plot->xAxis->basePen().widthF(), 2 * axisPen);
    QCOMPARE(plot->yAxis->tickPen().widthF(), 2 * tickPen);
    QCOMPARE(plot->xAxis->tickLengthOut(), 2 * tickOut);
    QCOMPARE(w->plotPanel()->plot(Figure::Error)->yAxis->tickLabelFont().pointSizeF(), 2 * tickPt);
  }

  p->setScale(1.5);
  QCOMPARE(plot->xAxis->tickLabelFont().pointSizeF(), 1.5 * tickPt);
  QCOMPARE(w->parameterPanel()->font().pointSizeF(), 1.5 * panelPt);

  p->setOn(false);  // the window as it was
  QCOMPARE(plot->xAxis->tickLabelFont().pointSizeF(), tickPt);
  QCOMPARE(plot->graph(0)->pen().widthF(), pen);
  QCOMPARE(std::max(1.0, plot->xAxis->basePen().widthF()), axisPen);
  QCOMPARE(plot->xAxis->tickLengthOut(), tickOut);
  QCOMPARE(w->parameterPanel()->font().pointSizeF(), panelPt);
  QCOMPARE(w->metricsPanel()->table()->rowHeight(0), rowHeight);
}

void PresentationTest::onlyTheChosenPlotsAreShownInTheirLayoutAndPages() {
  auto w = test::makeWindow(QSize(1600, 1000));
  PlotPanel* panel = w->plotPanel();
  // The six figures, then the buffer view: a dock outside presentation mode, not a cell shown.
  QCOMPARE(panel->cellNames(),
           (QStringList{"trajectory", "phase", "accelerations", "control", "rotation", "error", "buffer"}));
  // The window's Auto: all six fit at this size, once the docks have their widths.
  QTRY_COMPARE_WITH_TIMEOUT(panel->shownCells().size(), 6, 2000);

  Presentation* p = w->presentation();
  p->setSettings(settings(1.5, 2, {"error", "phase", "control"}));
  p->setOn(true, /*fullScreen=*/false);
  QTest::qWait(50);
  // In the panel's order, two to a screen, side by side.
  QCOMPARE(panel->shownCells(), (QStringList{"phase", "control"}));
  QCOMPARE(p->pageCount(), 2);
  QVERIFY(!panel->plot(Figure::Trajectory)->isVisible());
  QVERIFY(!panel->plot(Figure::Error)->isVisible());
  QWidget* phase = panel->plot(Figure::Phase);
  QWidget* control = panel->plot(Figure::Control);
  QVERIFY(phase->isVisible() && control->isVisible());
  QCOMPARE(phase->y(), control->y());
  QVERIFY(control->x() >= phase->x() + phase->width());
  QVERIFY(phase->width() > panel->width() / 3 && phase->height() > panel->height() * 3 / 4);
  auto* pageLabel = w->findChild<QLabel*>(QStringLiteral("pageLabel"));
  QVERIFY(pageLabel && pageLabel->isVisible());
  QCOMPARE(pageLabel->text(), QStringLiteral("Page 1 of 2"));

  // Page Down: the rest, the same size as before.
  const QSize cell = phase->size();
  QTest::keyClick(w.get(), Qt::Key_PageDown);
  QTest::qWait(50);
  QCOMPARE(panel->shownCells(), QStringList{"error"});
  QCOMPARE(panel->plot(Figure::Error)->width(), cell.width());
  QVERIFY(std::abs(panel->plot(Figure::Error)->height() - cell.height()) <= 16);  // the status bar may differ
  QCOMPARE(pageLabel->text(), QStringLiteral("Page 2 of 2"));
  p->nextPage();  // past the last page: stays
  QCOMPARE(p->settings().page, 1);
  QTest::keyClick(w.get(), Qt::Key_PageUp);
  QCOMPARE(panel->shownCells(), (QStringList{"phase", "control"}));

  // Four to a screen: 2 × 2; one: the whole panel.
  p->setPlots({});
  p->setPlotsPerScreen(4);
  QTest::qWait(50);
  QCOMPARE(panel->shownCells(), (QStringList{"trajectory", "phase", "accelerations", "control"}));
  QCOMPARE(panel->plot(Figure::Trajectory)->y(), panel->plot(Figure::Phase)->y());
  QCOMPARE(panel->plot(Figure::Trajectory)->x(), panel->plot(Figure::Accelerations)->x());
  QVERIFY(panel->plot(Figure::Accelerations)->y() > panel->plot(Figure::Trajectory)->y());
  p->setPlotsPerScreen(1);
  p->setPage(5);
  QTest::qWait(50);
  QCOMPARE(panel->shownCells(), QStringList{"error"});
  QCOMPARE(p->pageCount(), 7);  // the six figures and the buffer view
  QCOMPARE(panel->plot(Figure::Error)->size(), panel->size());
  p->setPlotsPerScreen(6);
  QCOMPARE(p->pageCount(), 2);
  p->setPlots({"trajectory", "phase", "accelerations", "control", "rotation", "error"});
  QCOMPARE(p->pageCount(), 1);
  QVERIFY(!pageLabel->isVisible());  // one page: no selector
  QCOMPARE(panel->shownCells().size(), 6);

  p->setPlots({"rotation"});
  p->setOn(false);  // every plot again, in the window's own choice (Auto: all six fit here)
  QTest::qWait(50);
  QTRY_COMPARE_WITH_TIMEOUT(panel->shownCells().size(), 6, 2000);
  QCOMPARE(panel->plot(Figure::Trajectory)->y(), panel->plot(Figure::Phase)->y());
  QVERIFY(panel->plot(Figure::Accelerations)->y() > panel->plot(Figure::Trajectory)->y());
}

void PresentationTest::aPlotAddedLaterCanBeChosenAndScaled() {
  auto w = test::makeWindow();
  double scaleSeen = 0;
  auto* extra = new QLabel(QStringLiteral("extra plot"));
  w->plotPanel()->addCell(QStringLiteral("extra"), QStringLiteral("Extra plot"), extra,
                          [&scaleSeen](double s) { scaleSeen = s; });
  QCOMPARE(scaleSeen, 1.0);
  QCOMPARE(w->plotPanel()->cellNames().size(), 8);  // the six figures, the buffer view, this one
  QCOMPARE(w->plotPanel()->cellTitle(QStringLiteral("extra")), QStringLiteral("Extra plot"));
  // The window's own choice of plots may take it (seven plots are more than Auto puts on
  // one page at this size).
  w->presentation()->setPlots({QStringLiteral("trajectory"), QStringLiteral("extra")});
  QTRY_VERIFY_WITH_TIMEOUT(extra->isVisible(), 2000);
  QCOMPARE(w->presentation()->windowLayout().plots, (QStringList{"trajectory", "extra"}));
  w->presentation()->setSettings(settings(2.0, 2, {"extra", "trajectory"}));
  w->presentation()->setOn(true, false);
  QCOMPARE(w->plotPanel()->shownCells(), (QStringList{"trajectory", "extra"}));
  QCOMPARE(scaleSeen, 2.0);
  w->presentation()->setOn(false);
  QCOMPARE(scaleSeen, 1.0);
}

// "buffer" of --plots: in presentation mode the buffer view leaves its dock for a cell of
// the plot panel, scaled with the plots, and returns to the dock (shown as before) after.
void PresentationTest::theBufferViewMovesFromItsDockIntoACellAndBack() {
  auto w = test::makeWindow();
  QTest::qWait(20);
  QVERIFY(w->bufferDock()->isVisible());
  QVERIFY(w->bufferDock()->isAncestorOf(w->bufferView()));
  QVERIFY(!w->plotPanel()->shownCells().contains(QStringLiteral("buffer")));  // a dock, not a cell
  w->presentation()->setSettings(settings(2.0, 2, {"trajectory", "buffer"}));
  w->presentation()->setOn(true, false);
  QTest::qWait(20);
  QCOMPARE(w->plotPanel()->shownCells(), (QStringList{"trajectory", "buffer"}));
  QVERIFY(w->plotPanel()->isAncestorOf(w->bufferView()));
  QVERIFY(w->bufferView()->isVisible());
  QVERIFY(!w->bufferDock()->isVisible());
  QCOMPARE(w->bufferView()->scale(), 2.0);
  w->presentation()->setPlots({"phase"});  // the buffer not chosen: back to its dock, hidden
  QTest::qWait(20);
  QVERIFY(w->bufferDock()->isAncestorOf(w->bufferView()));
  QVERIFY(!w->bufferDock()->isVisible());
  w->presentation()->setOn(false);
  QTest::qWait(20);
  QVERIFY(w->bufferDock()->isVisible());
  QVERIFY(w->bufferDock()->isAncestorOf(w->bufferView()));
  QCOMPARE(w->bufferView()->scale(), 1.0);
}

void PresentationTest::choicesAreRememberedBetweenSessions() {
  {
    MainWindow w(MainWindow::Options{/*useSettings=*/true});
    w.show();
    w.presentation()->setSettings(settings(2.0, 2, {"phase", "error", "control"}, 1));
    w.presentation()->setOn(true);
    QVERIFY(w.close());  // saves the settings
  }
  {
    MainWindow w(MainWindow::Options{/*useSettings=*/true});
    w.show();
    QTest::qWait(20);
    QVERIFY(w.presentation()->isOn());
    QCOMPARE(w.presentation()->settings().scale, 2.0);
    QCOMPARE(w.presentation()->settings().perScreen, 2);
    QCOMPARE(w.presentation()->settings().plots, (QStringList{"phase", "error", "control"}));
    QCOMPARE(w.presentation()->settings().page, 1);
    QCOMPARE(w.plotPanel()->shownCells(), QStringList{"error"});
    QCOMPARE(w.plotPanel()->plot(Figure::Error)->xAxis->tickLabelFont().pointSizeF(), 20.0);
    w.presentation()->setOn(false);
    QVERIFY(w.close());
  }
  {
    MainWindow w(MainWindow::Options{/*useSettings=*/true});
    QVERIFY(!w.presentation()->isOn());  // left off: starts off, with the choices kept
    QCOMPARE(w.presentation()->settings().perScreen, 2);
  }
  // A damaged setting falls back to the default rather than failing.
  {
    QSettings s(QStringLiteral("FPI Lab"), QStringLiteral("fpisim"));
    s.setValue(QStringLiteral("presentation/scale"), QStringLiteral("huge"));
    s.setValue(QStringLiteral("presentation/perScreen"), 5);
    s.setValue(QStringLiteral("presentation/plots"), QStringLiteral("nonsense"));
  }
  MainWindow w(MainWindow::Options{/*useSettings=*/true});
  QCOMPARE(w.presentation()->settings().scale, PresentationSettings{}.scale);
  QCOMPARE(w.presentation()->settings().perScreen, PresentationSettings{}.perScreen);
  QVERIFY(w.presentation()->settings().plots.isEmpty());
}

void PresentationTest::f11GoesFullScreenAndBack() {
  auto w = test::makeWindow();
  QAction* toggle = w->presentation()->toggleAction();
  QCOMPARE(toggle->shortcut(), QKeySequence(Qt::Key_F11));
  toggle->trigger();
  QVERIFY(w->presentation()->isOn());
  QTRY_VERIFY_WITH_TIMEOUT(w->windowState() & Qt::WindowFullScreen, 2000);
  w->activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(w.get()));
  QTest::keyClick(w.get(), Qt::Key_Escape);
  QVERIFY(!w->presentation()->isOn());
  QTRY_VERIFY_WITH_TIMEOUT(!(w->windowState() & Qt::WindowFullScreen), 2000);
  QVERIFY(!toggle->isChecked());
}

QTEST_MAIN(PresentationTest)
#include "test_presentation.moc"
