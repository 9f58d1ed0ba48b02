// Offscreen tests of what a class sees on a projector: with one, two or three controllers,
// in English and in Hungarian, the window at 1280 × 800 keeps every plot's data area (its
// axis rect) at least 250 × 150 px, shows at least four plots, and cuts no text; the
// legends list channels, not channels × controllers; presentation mode at ×2 on 1920 × 1080
// with four plots gives every data area 300 px of height; an exported figure of three
// controllers keeps its title and status line inside the image.
//
// With FPI_SCREENSHOT_DIR set, each case also saves the window there, for a person to look at.

#include "gui_test_support.h"

#include <QComboBox>
#include <QApplication>
#include <QHeaderView>
#include <QRegularExpression>
#include <QStyle>
#include <QTableWidget>
#include <QImage>
#include <QTemporaryDir>
#include <QTest>
#include <QToolBar>
#include <QToolButton>

#include <qcustomplot.h>

#include "core/comparison.h"
#include "core/presets.h"
#include "ui/figures.h"
#include "ui/language.h"
#include "ui/metrics_panel.h"
#include "ui/plot_panel.h"
#include "ui/presentation.h"
#include "ui/run_strip.h"

using fpi::ui::Figure;
using fpi::ui::MainWindow;
using fpi::ui::PlotPanel;

namespace {

constexpr int kRunTimeout_ms = 60000;

std::vector<fpi::ControllerChoice> controllers(int n) {
  using CC = fpi::ControllerChoice;
  switch (n) {
    case 1: return {CC::Adaptive};
    case 2: return {CC::Adaptive, CC::NonAdaptive};
    default: return fpi::kThreeControllers;
  }
}

std::vector<QCustomPlot*> visiblePlots(const MainWindow& w) {
  std::vector<QCustomPlot*> plots;
  for (Figure f : fpi::ui::kFigures)
    if (QCustomPlot* p = w.plotPanel()->plot(f); p->isVisible()) plots.push_back(p);
  return plots;
}

// Every text element of the plot's layout (title, status line) drawn inside the plot, and
// no line of it wider than the plot.
QString clippedText(QCustomPlot& plot) {
  for (QCPLayoutElement* e : plot.plotLayout()->elements(true)) {
    auto* t = qobject_cast<QCPTextElement*>(e);
    if (!t || t->text().trimmed().isEmpty()) continue;
    const QFontMetrics metrics(t->font());
    for (const QString& line : t->text().split(QLatin1Char('\n')))
      if (metrics.horizontalAdvance(line) > plot.width() - 4) return QStringLiteral("text '%1'").arg(line);
  }
  // The value axis label along the height of the axes; the key axis label across its width.
  const QFontMetrics yLabel(plot.yAxis->labelFont()), xLabel(plot.xAxis->labelFont());
  if (yLabel.horizontalAdvance(plot.yAxis->label()) > plot.axisRect()->height() + 2)
    return QStringLiteral("value axis label '%1'").arg(plot.yAxis->label());
  if (xLabel.horizontalAdvance(plot.xAxis->label()) > plot.width())
    return QStringLiteral("key axis label '%1'").arg(plot.xAxis->label());
  return {};
}

// Neighbouring tick labels of one axis apart by more than their size.
QString crowdedTicks(QCustomPlot& plot) {
  for (QCPAxis* axis : {plot.xAxis, plot.yAxis}) {
    const QVector<double> ticks = axis->tickVector();
    const QVector<QString> labels = axis->tickVectorLabels();
    const QFontMetrics metrics(axis->tickLabelFont());
    for (qsizetype i = 1; i < ticks.size() && i < labels.size(); ++i) {
      const double apart = std::abs(axis->coordToPixel(ticks[i]) - axis->coordToPixel(ticks[i - 1]));
      const double need = axis->orientation() == Qt::Vertical
                              ? metrics.height()
                              : (metrics.horizontalAdvance(labels[i]) + metrics.horizontalAdvance(labels[i - 1])) / 2.0;
      if (apart < need) return QStringLiteral("ticks %1 and %2 %3 px apart").arg(labels[i - 1], labels[i]).arg(apart);
    }
  }
  return {};
}

// A window at `size` running paper-L5-adaptive's kick preset with `n` controllers, finished.
std::unique_ptr<MainWindow> finishedWindow(int n, QSize size, const char* preset = "beyond-kick") {
  auto w = fpi::test::makeWindow(size);
  w->setControllers(controllers(n));
  if (!w->setScenario(fpi::presetScenario(preset))) return nullptr;
  if (!fpi::test::waitForFinishedRun(*w, w->liveRun().generation() - 1, kRunTimeout_ms)) return nullptr;
  QTest::qWait(100);  // the last resize's queued fitting and replots
  return w;
}

}  // namespace

class LecternTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QVERIFY(fpi::test::isolateSettings(settingsDir_)); }
  void cleanup() { fpi::ui::setLanguage(QStringLiteral("en")); }

  void theWindowAt1280x800KeepsEveryDataAreaReadable_data();
  void theWindowAt1280x800KeepsEveryDataAreaReadable();
  void legendsListChannelsAndTheStripNamesControllersOnce();
  void autoFitsTheWindowAgainOnResizeWithPages();
  void presentationAtTwiceTheScaleGivesEveryPlot300px();
  void anExportOfThreeControllersKeepsItsTextInside_data();
  void anExportOfThreeControllersKeepsItsTextInside();
  void theMetricsOfThreeControllersAreWrittenWhole_data();
  void theMetricsOfThreeControllersAreWrittenWhole();
  void theMetricsTableIsSeenWhole_data();
  void theMetricsTableIsSeenWhole();
  void theRunToolbarKeepsTheKickInSight_data();
  void theRunToolbarKeepsTheKickInSight();

 private:
  QTemporaryDir settingsDir_;
};

void LecternTest::theWindowAt1280x800KeepsEveryDataAreaReadable_data() {
  QTest::addColumn<int>("runs");
  QTest::addColumn<QString>("language");
  for (const char* language : {"en", "hu"})
    for (int runs : {1, 2, 3})
      QTest::addRow("%d controller(s), %s", runs, language) << runs << QString::fromLatin1(language);
}

void LecternTest::theWindowAt1280x800KeepsEveryDataAreaReadable() {
  QFETCH(int, runs);
  QFETCH(QString, language);
  QVERIFY(fpi::ui::setLanguage(language));
  auto w = finishedWindow(runs, QSize(1280, 800));
  QVERIFY(w);
  // A nudge of the window's edge, after the run, keeps the pages (Auto's count holds while
  // it still nearly fits: the plots' tick labels have their final widths now).
  w->resize(1279, 800);
  QTest::qWait(50);
  w->resize(1280, 800);
  // What is wrong with the plots, or nothing: awaited (the fitting after a resize is queued,
  // and a sanitizer on a busy machine can outlast a fixed wait), then checked again.
  const auto wrong = [&w]() -> QString {
    const std::vector<QCustomPlot*> plots = visiblePlots(*w);
    if (plots.size() < 4) return QStringLiteral("%1 plots shown").arg(plots.size());
    for (QCustomPlot* plot : plots) {
      const QString name = plot->objectName();
      const QRect data = plot->axisRect()->rect();
      if (data.height() < 150 || data.width() < 250)
        return QStringLiteral("%1: data area %2 × %3").arg(name).arg(data.width()).arg(data.height());
      for (int i = 0; i < plot->legend->itemCount(); ++i)
        if (QCPAbstractLegendItem* item = plot->legend->item(i);
            item && (item->outerRect().width() > plot->width() || item->outerRect().left() < 0 ||
                     item->outerRect().right() > plot->width()))
          return QStringLiteral("%1: legend entry '%2' %3 px wide")
              .arg(name, fpi::ui::legendEntryText(item))
              .arg(item->outerRect().width());
      if (const QString clipped = clippedText(*plot); !clipped.isEmpty()) return name + QStringLiteral(": ") + clipped;
      if (const QString crowded = crowdedTicks(*plot); !crowded.isEmpty()) return name + QStringLiteral(": ") + crowded;
    }
    return {};
  };
  QTRY_VERIFY2_WITH_TIMEOUT(wrong().isEmpty(), qPrintable(wrong()), 5000);
  QTest::qWait(100);
  fpi::test::saveIfAsked(*w, QStringLiteral("lectern-1280x800-%1-%2").arg(runs).arg(language));
  const QString after = wrong();
  QVERIFY2(after.isEmpty(), qPrintable(after));
  const std::vector<QCustomPlot*> plots = visiblePlots(*w);
  // The strip names the controllers once, above the plots, when there are several.
  fpi::ui::RunStrip* strip = w->plotPanel()->runStrip();
  QCOMPARE(strip->isVisible(), runs > 1);
  QCOMPARE(strip->runCount(), runs);
  for (int i = 0; i < strip->runCount() && runs > 1; ++i) {
    QToolButton* b = strip->button(i);
    QVERIFY(b->isVisible());
    QVERIFY2(b->sizeHint().width() <= b->width() + 1, qPrintable(b->text()));
    QVERIFY(strip->geometry().bottom() < plots.front()->mapTo(w->plotPanel(), QPoint(0, 0)).y());
  }
}

// The accelerations plot lists q̈ᴺ, q̈ᴰᵉˢ, q̈ᴰᵉᶠ and q̈ whatever the number of controllers;
// a click on a controller in the strip hides its curves in every plot, another shows them.
void LecternTest::legendsListChannelsAndTheStripNamesControllersOnce() {
  std::vector<int> entries;
  for (int runs : {1, 2, 3}) {
    auto w = finishedWindow(runs, QSize(1280, 800));
    QVERIFY(w);
    QCustomPlot* acc = w->plotPanel()->plot(Figure::Accelerations);
    entries.push_back(acc->legend->itemCount());
    QStringList texts;
    for (int i = 0; i < acc->legend->itemCount(); ++i) texts << fpi::ui::legendEntryText(acc->legend->item(i));
    for (const QString& t : texts) QVERIFY2(!t.contains(QLatin1Char('(')), qPrintable(t));  // no controller's name
    if (runs < 3) continue;
    // Colour says which controller: each run's realised q̈ has its own colour.
    QSet<QRgb> colours;
    for (int i = 0; i < acc->plottableCount(); ++i)
      if (fpi::ui::plottableRun(acc->plottable(i)) >= 0 && !fpi::ui::plottableIsNominal(acc->plottable(i)) &&
          acc->plottable(i)->pen().widthF() > 1.5)
        colours.insert(acc->plottable(i)->pen().color().rgb());
    QCOMPARE(colours.size(), 3);
    // Hide the RFPT run (the third) from the strip: gone from every plot, the others stay.
    w->plotPanel()->runStrip()->button(2)->click();
    for (Figure f : fpi::ui::kFigures) {
      QCustomPlot* plot = w->plotPanel()->plot(f);
      for (int i = 0; i < plot->plottableCount(); ++i) {
        QCPAbstractPlottable* p = plot->plottable(i);
        if (fpi::ui::plottableIsNominal(p)) QVERIFY(p->visible());  // the nominal is no controller's
        else QCOMPARE(p->visible(), fpi::ui::plottableRun(p) != 2);
      }
    }
    QVERIFY(w->plotPanel()->isRunHidden(2));
    w->plotPanel()->runStrip()->button(2)->click();
    for (int i = 0; i < acc->plottableCount(); ++i) QVERIFY(acc->plottable(i)->visible());
  }
  QCOMPARE(entries, (std::vector<int>{4, 4, 4}));
}

// Auto: a smaller window shows fewer plots to a page, with a page selector, and a larger
// one more again; every data area stays readable meanwhile.
void LecternTest::autoFitsTheWindowAgainOnResizeWithPages() {
  auto w = finishedWindow(3, QSize(1920, 1080));
  QVERIFY(w);
  PlotPanel* panel = w->plotPanel();
  QCOMPARE(panel->perScreen(), PlotPanel::kAutoPerScreen);
  const int large = panel->shownPerScreen();
  QCOMPARE(large, 6);
  w->resize(900, 640);
  QTRY_VERIFY_WITH_TIMEOUT(panel->shownPerScreen() < large, 2000);
  QTest::qWait(100);
  fpi::test::saveIfAsked(*w, QStringLiteral("lectern-auto-900x640"));
  QVERIFY(panel->pageCount() > 1);
  auto* pageLabel = w->findChild<QLabel*>(QStringLiteral("pageLabel"));
  QVERIFY(pageLabel && pageLabel->isVisible());
  for (QCustomPlot* plot : visiblePlots(*w)) {
    const QRect data = plot->axisRect()->rect();
    QVERIFY2(data.height() >= 150 && data.width() >= 250,
             qPrintable(QStringLiteral("%1: %2 × %3").arg(plot->objectName()).arg(data.width()).arg(data.height())));
  }
  // Page Down shows the next plots.
  const QStringList first = panel->shownCells();
  QTest::keyClick(w.get(), Qt::Key_PageDown);
  QTRY_VERIFY_WITH_TIMEOUT(panel->shownCells() != first, 2000);
  QVERIFY(!panel->shownCells().contains(first.front()));
  // Closing the parameter dock gives the plots its room: decided again.
  const int before = panel->shownPerScreen();
  w->resize(1920, 1080);
  QTRY_COMPARE_WITH_TIMEOUT(panel->shownPerScreen(), 6, 2000);
  QVERIFY(before < 6);
  QCOMPARE(panel->pageCount(), 1);
  QVERIFY(!pageLabel->isVisible());
  // A count chosen by hand is kept whatever the size.
  w->presentation()->setPlotsPerScreen(2);
  QCOMPARE(panel->shownPerScreen(), 2);
  w->resize(1000, 700);
  QTest::qWait(50);
  QCOMPARE(panel->shownPerScreen(), 2);
}

void LecternTest::presentationAtTwiceTheScaleGivesEveryPlot300px() {
  for (const char* language : {"en", "hu"}) {
    QVERIFY(fpi::ui::setLanguage(QString::fromLatin1(language)));
    auto w = finishedWindow(3, QSize(1920, 1080));
    QVERIFY(w);
    fpi::ui::PresentationSettings s;
    s.scale = 2.0;
    s.perScreen = 4;
    s.plots = {QStringLiteral("trajectory"), QStringLiteral("phase"), QStringLiteral("accelerations"),
               QStringLiteral("control")};
    w->presentation()->setSettings(s);
    w->presentation()->setOn(true, /*fullScreen=*/false);
    // The fitting of fonts and pages is queued after the change: awaited (up to 5 s), not
    // sampled after a fixed wait that a sanitizer on a busy machine can outlast.
    const auto wrong = [&w, language]() -> QString {
      const std::vector<QCustomPlot*> plots = visiblePlots(*w);
      if (plots.size() != 4) return QStringLiteral("%1 plots shown, not 4").arg(plots.size());
      for (QCustomPlot* plot : plots) {
        const QRect data = plot->axisRect()->rect();
        if (data.height() < 300)
          return QStringLiteral("%1 (%2): %3 × %4")
              .arg(plot->objectName(), QLatin1String(language))
              .arg(data.width())
              .arg(data.height());
        const QString clipped = clippedText(*plot);
        if (!clipped.isEmpty()) return plot->objectName() + QStringLiteral(": ") + clipped;
        const QString crowded = crowdedTicks(*plot);
        if (!crowded.isEmpty()) return plot->objectName() + QStringLiteral(": ") + crowded;
      }
      return {};
    };
    QTRY_VERIFY2_WITH_TIMEOUT(wrong().isEmpty(), qPrintable(wrong()), 5000);
    QTest::qWait(200);  // and it stays so once the replots are done
    fpi::test::saveIfAsked(*w, QStringLiteral("lectern-presentation-1920x1080-%1").arg(QLatin1String(language)));
    const QString after = wrong();
    QVERIFY2(after.isEmpty(), qPrintable(after));
  }
}

void LecternTest::anExportOfThreeControllersKeepsItsTextInside_data() {
  QTest::addColumn<QString>("language");
  QTest::addColumn<int>("width");
  for (const char* language : {"en", "hu"})
    for (int width : {800, 480}) QTest::addRow("%s, %d px", language, width) << QString::fromLatin1(language) << width;
}

// The title band and status line of each exported figure: no text touches the image's left
// or right edge (a line cut at both ends would), and the status line names every controller.
void LecternTest::anExportOfThreeControllersKeepsItsTextInside() {
  QFETCH(QString, language);
  QFETCH(int, width);
  QVERIFY(fpi::ui::setLanguage(language));
  const fpi::Scenario base = fpi::presetScenario("beyond-kick");
  const fpi::Comparison comparison = fpi::comparisonOf(base, controllers(3));
  std::vector<fpi::RunRecord> records;
  for (const auto& variant : comparison.variants) {
    fpi::RunRecord r;
    r.scenario = variant.scenario;
    fpi::Metrics m = fpi::runScenario(variant.scenario, [&r](const fpi::Sample& row) { r.recording.append(row); });
    r.outcome = m.outcome;
    records.push_back(std::move(r));
  }
  std::vector<fpi::ui::RunView> views;
  for (std::size_t i = 0; i < records.size(); ++i)
    views.push_back({&records[i], QString::fromStdString(comparison.variants[i].label)});
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  for (Figure f : fpi::ui::kFigures) {
    const QString name = QString::fromUtf8(fpi::ui::figureName(f).data());
    const QString path = dir.filePath(name + QStringLiteral(".png"));
    // As saveFigure draws it, kept to read its layout.
    QCustomPlot probe;
    probe.resize(width, 500);
    std::vector<QString> labels;
    for (const auto& v : views) labels.push_back(v.label);
    fpi::ui::setupFigure(probe, f, labels, fpi::ui::kExportPenWidth);
    for (std::size_t i = 0; i < records.size(); ++i) fpi::ui::setFigureData(probe, f, static_cast<int>(i), records[i]);
    QString error;
    QVERIFY2(fpi::ui::savePlot(probe, fpi::ui::ImageFormat::Png, path, width, 500, &error), qPrintable(error));
    const QImage image(path);
    QCOMPARE(image.width(), width);
    if (qEnvironmentVariableIsSet("FPI_SCREENSHOT_DIR"))
      image.save(qEnvironmentVariable("FPI_SCREENSHOT_DIR") +
                 QStringLiteral("/lectern-export-%1-%2-%3.png").arg(language).arg(width).arg(name));
    // The band above the axes: the title, the status line and the legend.
    probe.replot();
    const int band = probe.axisRect()->outerRect().top();
    QVERIFY(band > 20);
    for (int y = 0; y < band; ++y)
      for (int x : {0, 1, 2, width - 3, width - 2, width - 1})
        QVERIFY2(image.pixelColor(x, y) == QColor(Qt::white),
                 qPrintable(QStringLiteral("%1: ink at the edge (%2, %3)").arg(name).arg(x).arg(y)));
    // The status line names each controller (in its full length, or cut after a word).
    QString status;
    for (QCPLayoutElement* e : probe.plotLayout()->elements(true))
      if (auto* t = qobject_cast<QCPTextElement*>(e); t && t->objectName() == QLatin1String("fpi-figure-status"))
        status = t->text();
    for (const auto& v : views) QVERIFY2(status.contains(v.label + QStringLiteral(" — ")), qPrintable(status));
  }
}

void LecternTest::theMetricsOfThreeControllersAreWrittenWhole_data() {
  QTest::addColumn<QString>("language");
  QTest::addColumn<bool>("longRun");
  for (bool longRun : {false, true}) {
    QTest::addRow("%s, %s", longRun ? "1000 s of beyond-kick" : "diverged RFPT", "en") << QStringLiteral("en") << longRun;
    QTest::addRow("%s, %s", longRun ? "1000 s of beyond-kick" : "diverged RFPT", "hu") << QStringLiteral("hu") << longRun;
  }
}

namespace {

// The first line of a cell of `table` wider than its column, as a message; empty when every
// line fits. `exponents` counts the lines written with an exponent.
QString cutCell(const QTableWidget& table, int* exponents = nullptr) {
  const int margin = 2 * (table.style()->pixelMetric(QStyle::PM_FocusFrameHMargin, nullptr, &table) + 1);
  for (int r = 0; r < table.rowCount(); ++r)
    for (int c = 0; c < table.columnCount(); ++c) {
      const QTableWidgetItem* item = table.item(r, c);
      if (!item) continue;
      const QFontMetrics fm(item->font());
      for (const QString& line : item->text().split(QLatin1Char('\n'))) {
        if (exponents) *exponents += line.contains(QRegularExpression(QStringLiteral("\\de")));
        if (fm.horizontalAdvance(line) > table.columnWidth(c) - margin)
          return QStringLiteral("row %1, column %2: '%3' is %4 px in a column of %5")
              .arg(r)
              .arg(c)
              .arg(line)
              .arg(fm.horizontalAdvance(line))
              .arg(table.columnWidth(c));
      }
    }
  return {};
}

// The metrics a screenshot of beyond-kick run for 1000 s showed at 1280 × 800, where the ISE
// ratio "×0.000230" was elided to "×0.0002…"; the third side's ratios are smaller still.
fpi::Metrics longRunMetrics(double scale) {
  fpi::Metrics m;
  m.outcome.status = fpi::RunStatus::Ok;
  m.outcome.steps = 1000000;
  m.rmsError = 0.602 * scale, m.maxAbsError = 1.42 * scale, m.iae = 542 * scale, m.ise = 363 * scale * scale;
  m.rmsU = 20.6, m.maxAbsU = 154, m.controlEffort = 4.24e5;
  return m;
}

}  // namespace

// Seen at 1280 × 800: RFPT diverges in paper-L5-noise-adaptive, its metrics reach 1e15 and
// its ratios 1e5, and the narrow columns of three controllers elided "×1.45e+05" to
// "×1.45e…". Every line of every cell fits its column (the exponents are written short).
void LecternTest::theMetricsOfThreeControllersAreWrittenWhole() {
  QFETCH(QString, language);
  QFETCH(bool, longRun);
  QVERIFY(fpi::ui::setLanguage(language));
  auto w = finishedWindow(3, QSize(1280, 800), "paper-L5-noise-adaptive");
  QVERIFY(w);
  if (longRun) {
    w->metricsPanel()->setMetrics(0, longRunMetrics(1.0), false, false);
    w->metricsPanel()->setMetrics(1, longRunMetrics(0.0152), false, false);    // ISE ratio 2.31e-4
    w->metricsPanel()->setMetrics(2, longRunMetrics(0.000483), false, false);  // ISE ratio 2.33e-7
    const QTableWidgetItem* ise = w->metricsPanel()->table()->item(5, 1);
    QVERIFY(ise);
    QCOMPARE(ise->text().section(QLatin1Char('\n'), 1), QStringLiteral("×2.31e-4"));  // not "×0.000231"
  }
  QTableWidget* table = w->metricsPanel()->table();
  QVERIFY(table->isVisible());
  int exponents = 0;
  const QString cut = cutCell(*table, &exponents);
  QVERIFY2(cut.isEmpty(), qPrintable(cut));
  QVERIFY2(exponents > 5, qPrintable(QStringLiteral("%1 values with an exponent").arg(exponents)));  // the case of the finding
}

void LecternTest::theMetricsTableIsSeenWhole_data() {
  QTest::addColumn<int>("runs");
  QTest::addColumn<QString>("language");
  for (const char* language : {"en", "hu"})
    for (int runs : {1, 2, 3}) QTest::addRow("%d controller(s), %s", runs, language) << runs << QString::fromLatin1(language);
}

// Seen at 1280 × 800 in Hungarian with one controller: the long row heads ("beavatkozási
// energia (N²·s)") made the table wider than its dock, which cut its values at the window's
// edge ("rendber", "5.129e+0"). The table is seen whole, and every cell fits its column.
void LecternTest::theMetricsTableIsSeenWhole() {
  QFETCH(int, runs);
  QFETCH(QString, language);
  QVERIFY(fpi::ui::setLanguage(language));
  auto w = finishedWindow(runs, QSize(1280, 800), "beyond-multisine");
  QVERIFY(w);
  QTableWidget* table = w->metricsPanel()->table();
  QVERIFY(table->isVisible());
  const QRect seen = table->visibleRegion().boundingRect();
  QVERIFY2(seen.width() >= table->width() && seen.height() >= table->height(),
           qPrintable(QStringLiteral("%1 × %2 of the table's %3 × %4 px are seen")
                          .arg(seen.width())
                          .arg(seen.height())
                          .arg(table->width())
                          .arg(table->height())));
  for (int r = 0; r < table->rowCount(); ++r) {
    const QTableWidgetItem* head = table->verticalHeaderItem(r);
    QVERIFY(head);
    const QFontMetrics headFm(table->verticalHeader()->font());
    for (const QString& line : head->text().split(QLatin1Char('\n')))
      QVERIFY2(headFm.horizontalAdvance(line) <= table->verticalHeader()->width(),
               qPrintable(QStringLiteral("row head '%1' in %2 px").arg(line).arg(table->verticalHeader()->width())));
  }
  const QString cut = cutCell(*table);
  QVERIFY2(cut.isEmpty(), qPrintable(cut));
}

// Seen in `--screenshot … --presentation 2 --lang hu` at 1920 × 1080: the run toolbar's
// labelled buttons pushed the kick (a lecture's demonstration) behind the bar's » menu. The
// buttons now drop their text where the bar does not fit the window with it.
void LecternTest::theRunToolbarKeepsTheKickInSight_data() {
  QTest::addColumn<QString>("language");
  QTest::addColumn<QSize>("size");
  QTest::addColumn<double>("scale");  // 1: no presentation mode
  for (const char* language : {"en", "hu"}) {
    QTest::addRow("1280 x 800, %s", language) << QString::fromLatin1(language) << QSize(1280, 800) << 1.0;
    QTest::addRow("1920 x 1080, presentation 2, %s", language) << QString::fromLatin1(language) << QSize(1920, 1080)
                                                                << 2.0;
  }
}

void LecternTest::theRunToolbarKeepsTheKickInSight() {
  QFETCH(QString, language);
  QFETCH(QSize, size);
  QFETCH(double, scale);
  QVERIFY(fpi::ui::setLanguage(language));
  auto w = finishedWindow(3, size);
  QVERIFY(w);
  if (scale != 1.0) {
    fpi::ui::PresentationSettings s;
    s.scale = scale;
    w->presentation()->setSettings(s);
    w->presentation()->setOn(true, /*fullScreen=*/false);
    QTest::qWait(200);
  }
  auto* bar = w->findChild<QToolBar*>(QStringLiteral("runToolBar"));
  QVERIFY(bar);
  // What is wrong with the bar, or nothing. The bar's fitting is queued after a change of
  // font (and its layout after that), so the state is awaited rather than sampled once: under
  // a sanitizer on a busy machine the presentation's first replots can outlast a fixed wait.
  const auto wrong = [bar]() -> QString {
    for (const char* name : {"kick", "kick/amplitude", "kick/width", "speedCombo", "modeCombo"}) {
      auto* widget = bar->findChild<QWidget*>(QString::fromLatin1(name));
      if (!widget) return QStringLiteral("no %1").arg(QString::fromLatin1(name));
      const QRect inBar(widget->mapTo(bar, QPoint(0, 0)), widget->size());
      if (!widget->isVisible() || !bar->rect().contains(inBar))
        return QStringLiteral("%1 at %2, %3 (%4 × %5) in a bar of %6 px, %7")
            .arg(QString::fromLatin1(name))
            .arg(inBar.x())
            .arg(inBar.y())
            .arg(inBar.width())
            .arg(inBar.height())
            .arg(bar->width())
            .arg(widget->isVisible() ? QStringLiteral("shown") : QStringLiteral("hidden"));
    }
    // The choice boxes show their entries whole: the bar squeezes a box below its width when
    // the bar is short of room (the controller box's entry that listed every controller by
    // name did so in Hungarian, and the window's own screenshot put the kick behind the »
    // menu).
    for (const char* name : {"speedCombo", "modeCombo"}) {
      auto* box = bar->findChild<QComboBox*>(QString::fromLatin1(name));
      if (!box || box->width() < box->sizeHint().width())
        return QStringLiteral("%1: %2 px of %3")
            .arg(QString::fromLatin1(name))
            .arg(box ? box->width() : 0)
            .arg(box ? box->sizeHint().width() : 0);
    }
    // Every action of the bar has a button in it (none behind the » menu).
    for (QAction* a : bar->actions())
      if (!a->isSeparator())
        if (QWidget* button = bar->widgetForAction(a); button && !button->isVisible())
          return QStringLiteral("'%1' behind the » menu").arg(a->text());
    return {};
  };
  QTRY_VERIFY2_WITH_TIMEOUT(wrong().isEmpty(), qPrintable(wrong()), 5000);
  // And it stays so: the fitting does not flip back once the replots are done.
  QTest::qWait(300);
  const QString after = wrong();
  QVERIFY2(after.isEmpty(), qPrintable(after));
}

QTEST_MAIN(LecternTest)
#include "test_lectern.moc"
