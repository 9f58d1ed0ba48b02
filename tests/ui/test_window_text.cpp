// Offscreen tests of what the window says and shows besides the plots (issue 17): the
// icons of its toolbar and menus are the program's own, the metrics table shows every
// column with three controllers, and a divergence is told in the chosen language in the
// banner, the figures and the metrics table.

#include "gui_test_support.h"

#include <functional>
#include <memory>

#include <QAction>
#include <QScrollArea>
#include <QApplication>
#include <QDir>
#include <QHeaderView>
#include <QImage>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QSvgRenderer>
#include <QTableWidget>
#include <QTest>
#include <QToolBar>
#include <QWidgetAction>

#include <qcustomplot.h>

#include "core/comparison.h"
#include "core/presets.h"
#include "ui/buffer_view.h"
#include "ui/figures.h"
#include "ui/language.h"
#include "ui/main_window.h"
#include "ui/metrics_panel.h"
#include "ui/plot_panel.h"
#include "ui/run_text.h"

using namespace fpi;
using namespace fpi::ui;

namespace {

// Every action of the menu bar's menus (and their submenus) and of the toolbars.
QList<QAction*> menuAndToolBarActions(const MainWindow& w) {
  QList<QAction*> all;
  std::function<void(QMenu*)> walk = [&](QMenu* menu) {
    for (QAction* a : menu->actions()) {
      if (a->isSeparator()) continue;
      if (a->menu()) walk(a->menu());
      else all << a;
    }
  };
  for (QAction* a : w.menuBar()->actions())
    if (a->menu()) walk(a->menu());
  for (QToolBar* bar : w.findChildren<QToolBar*>())
    for (QAction* a : bar->actions())
      if (!a->isSeparator() && !qobject_cast<QWidgetAction*>(a)) all << a;
  return all;
}

int opaquePixels(const QImage& image) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) n += qAlpha(image.pixel(x, y)) > 128;
  return n;
}

QString titleOf(QCustomPlot& plot) {
  QString text;
  for (QCPLayoutElement* e : plot.plotLayout()->elements(true))
    if (auto* t = qobject_cast<QCPTextElement*>(e)) text += t->text() + QLatin1Char('\n');
  return text;
}

RunRecord simulate(const Scenario& s) {
  RunRecord run;
  run.scenario = s;
  Simulation sim(s);
  Sample row;
  while (sim.step(row)) run.recording.append(row);
  run.outcome = sim.outcome();
  return run;
}

// The English texts of the causes a run can stop by (the files' reasons): none of them may
// be left in a Hungarian text. "|q| > 1e6" reads the same in both.
const char* const kEnglishReasons[] = {"buffer norm", "non-finite", "stopped by the user", "interrupted"};

QString englishLeftIn(const QString& text) {
  for (const char* english : kEnglishReasons)
    if (text.contains(QLatin1String(english))) return QLatin1String(english);
  for (const char* english : {"diverged", "completed", "running", "stopped at"})
    if (text.contains(QLatin1String(english))) return QLatin1String(english);
  return {};
}

// The metrics table of a window with three controllers at 1280 × 800: every head fits its
// section and every column lies inside the viewport.
// With twins: the adaptive and non-adaptive columns and their ratio's.
QString metricsTableProblem(MainWindow& w, bool twins = false) {
  QTableWidget* table = w.metricsPanel()->table();
  // A column per controller; the ratios stand under the values ("0.05791" over "×0.0893").
  if (table->columnCount() != 3) return QStringLiteral("%1 columns, not 3").arg(table->columnCount());
  if (!twins && !table->item(2, 1)->text().contains(QStringLiteral("\n×0.")))
    return QStringLiteral("no ratio under the rotation's rms error: '%1'").arg(table->item(2, 1)->text());
  if (twins && !table->item(2, 2)->text().startsWith(QStringLiteral("0.")))
    return QStringLiteral("no ratio of the rms errors: '%1'").arg(table->item(2, 2)->text());
  // What the user sees of the table: the part of it inside the window and its dock.
  const QRect seen = table->visibleRegion().boundingRect();
  if (seen.width() < table->width() || seen.height() < table->height())
    return QStringLiteral("the dock shows %1 × %2 px of the table's %3 × %4")
        .arg(seen.width()).arg(seen.height()).arg(table->width()).arg(table->height());
  QHeaderView* header = table->horizontalHeader();
  const QFontMetrics fm(header->font());
  const int viewport = table->viewport()->width();
  for (int c = 0; c < table->columnCount(); ++c) {
    const QString head = table->horizontalHeaderItem(c)->text();
    int needed = 0;  // its widest line ("non-" over "adaptive") and the section's own margins
    for (const QString& line : head.split(QLatin1Char('\n'))) needed = std::max(needed, fm.horizontalAdvance(line) + 8);
    if (header->sectionSize(c) < needed)
      return QStringLiteral("head '%1' needs %2 px, its section has %3").arg(head).arg(needed).arg(header->sectionSize(c));
    const int right = header->sectionViewportPosition(c) + header->sectionSize(c);
    if (header->sectionViewportPosition(c) < 0 || right > viewport)
      return QStringLiteral("column '%1' ends at %2 px of a viewport of %3").arg(head).arg(right).arg(viewport);
    if (table->horizontalHeaderItem(c)->toolTip().isEmpty()) return QStringLiteral("head '%1' has no tooltip").arg(head);
  }
  // The values fit their cells too ("9.565e+04").
  const QFontMetrics cells(table->font());
  for (int r = 0; r < table->rowCount(); ++r)
    for (int c = 0; c < table->columnCount(); ++c) {
      for (const QString& text : table->item(r, c)->text().split(QLatin1Char('\n')))
      if (cells.horizontalAdvance(text) + 6 > header->sectionSize(c))
        return QStringLiteral("value '%1' in row %2 is wider than column %3").arg(text).arg(r).arg(c);
    }
  // The row heads too.
  QHeaderView* rows = table->verticalHeader();
  for (int r = 0; r < table->rowCount(); ++r) {
    for (const QString& head : table->verticalHeaderItem(r)->text().split(QLatin1Char('\n')))
    if (QFontMetrics(rows->font()).horizontalAdvance(head) + 8 > rows->width())
      return QStringLiteral("row head '%1' is wider than its header (%2 px)").arg(head).arg(rows->width());
  }
  return {};
}

// A window at a projector's 1280 × 800 after a finished run of `preset` with `controllers`
// (null when the run did not finish), laid out after its last values.
std::unique_ptr<MainWindow> finishedWindow(const char* controllers, const char* preset) {
  auto w = test::makeWindow(QSize(1280, 800));
  w->setControllers(parseControllerList(controllers));
  if (!w->setScenario(presetScenario(preset)) || !test::waitForFinishedRun(*w)) return nullptr;
  QTest::qWait(50);
  return w;
}

}  // namespace

class WindowTextTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(test::isolateSettings(settingsDir_));
    QVERIFY(setLanguage(QStringLiteral("en")));
  }

  // Every icon of the menus and the toolbar is drawn from the program's resources: no
  // icon theme, no style's stand-in; each renders opaque pixels at the toolbar's size.
  void iconsAreTheProgramsOwnAndRender() {
    const QStringList files = QDir(QStringLiteral(":/fpisim/icons")).entryList({QStringLiteral("*.svg")});
    QVERIFY2(files.size() >= 15, qPrintable(files.join(',')));
    for (const QString& f : files) {
      QSvgRenderer svg(QStringLiteral(":/fpisim/icons/") + f);
      QVERIFY2(svg.isValid(), qPrintable(f));
      QCOMPARE(svg.viewBox(), QRect(0, 0, 24, 24));
    }

    auto w = test::makeWindow();
    const QList<QAction*> actions = menuAndToolBarActions(*w);
    QSet<QString> withIcon;
    for (QAction* a : actions) {
      if (a->icon().isNull()) continue;
      const QString name = a->text().remove(QLatin1Char('&'));
      withIcon << name;
      QVERIFY2(a->icon().name().isEmpty(), qPrintable(name + ": a theme icon " + a->icon().name()));
      const QImage image = a->icon().pixmap(24, 24).toImage();
      QVERIFY2(!image.isNull(), qPrintable(name));
      QVERIFY2(opaquePixels(image) > 20, qPrintable(QStringLiteral("%1: %2 opaque pixels").arg(name).arg(opaquePixels(image))));
      QVERIFY2(opaquePixels(image) < 24 * 24 - 20, qPrintable(name + ": a filled square"));
    }
    // The actions a user looks for by their picture.
    for (const char* name : {"Run", "Pause", "Stop", "Reset", "Help", "Open scenario…", "Save scenario…",
                             "Export data (CSV)…", "Export figures…", "Export animation…", "Presentation mode",
                             "Stability map…", "Buffer view", "Undo", "Redo"})
      QVERIFY2(withIcon.contains(QString::fromUtf8(name)),
               qPrintable(QStringLiteral("%1 has no icon (icons: %2)").arg(name, QStringList(withIcon.values()).join(", "))));
    // Two actions with the same picture would not tell the user which is which.
    QHash<QString, QString> seen;
    for (QAction* a : actions) {
      if (a->icon().isNull()) continue;
      const QImage image = a->icon().pixmap(24, 24).toImage();
      const QString digest = QString::number(qHashBits(image.constBits(), image.sizeInBytes()));
      const QString name = a->text().remove(QLatin1Char('&'));
      QVERIFY2(!seen.contains(digest) || seen[digest] == name,
               qPrintable(QStringLiteral("%1 and %2 share an icon").arg(seen.value(digest), name)));
      seen[digest] = name;
    }
  }

  void metricsTableShowsEveryColumnWithThreeControllers() { threeControllersTable(QStringLiteral("en")); }
  void metricsTableShowsEveryColumnWithThreeControllersInHungarian() { threeControllersTable(QStringLiteral("hu")); }
  // At 1280 × 800 with three controllers, in either language, the side docks cut nothing:
  // the parameter panel's editors are as wide as its viewport at most (no sideways
  // scrolling), and every text of the buffer view, its x axis label too, has the room it
  // needs (it breaks at words rather than run off the dock).
  void sideDocksCutNothing() {
    for (const QString& language : {QStringLiteral("en"), QStringLiteral("hu")}) {
      QVERIFY(setLanguage(language));
      auto w = finishedWindow("nonadaptive,abstract-rotation,rfpt", "beyond-kick");
      QVERIFY(w);
      auto* scroll = w->findChild<QScrollArea*>(QStringLiteral("parameterScroll"));
      QVERIFY(scroll && scroll->widget());
      QVERIFY2(scroll->widget()->minimumSizeHint().width() <= scroll->viewport()->width(),
               qPrintable(QStringLiteral("%1: the parameters need %2 px of a viewport of %3")
                              .arg(language)
                              .arg(scroll->widget()->minimumSizeHint().width())
                              .arg(scroll->viewport()->width())));
      QCustomPlot* plot = w->bufferView()->plot();
      plot->replot(QCustomPlot::rpImmediateRefresh);
      for (auto* e : plot->findChildren<QCPTextElement*>()) {
        if (e->text().isEmpty()) continue;
        const QSize need =
            QFontMetrics(e->font()).boundingRect(0, 0, 0, 0, Qt::TextDontClip | e->textFlags(), e->text()).size();
        QVERIFY2(e->rect().width() >= need.width() - 1 && plot->rect().contains(e->outerRect()),
                 qPrintable(QStringLiteral("%1: '%2' needs %3 px, has %4").arg(language, e->text()).arg(need.width()).arg(e->rect().width())));
      }
      const int labelNeed = QFontMetrics(plot->xAxis->labelFont())
                                .boundingRect(0, 0, 0, 0, Qt::TextDontClip, plot->xAxis->label()).width();
      QVERIFY2(labelNeed <= plot->xAxis->axisRect()->width(),
               qPrintable(QStringLiteral("%1: '%2' needs %3 px of an axis of %4")
                              .arg(language, plot->xAxis->label()).arg(labelNeed).arg(plot->xAxis->axisRect()->width())));
      test::saveIfAsked(*w, QStringLiteral("side-docks-") + language);
    }
    QVERIFY(setLanguage(QStringLiteral("en")));
  }

  void metricsTableShowsEveryColumnOfTwins() {
    for (const QString& language : {QStringLiteral("en"), QStringLiteral("hu")}) {
      QVERIFY(setLanguage(language));
      auto w = finishedWindow("adaptive,nonadaptive", "paper-L5-noise-adaptive");
      QVERIFY(w);
      const QString problem = metricsTableProblem(*w, true);
      QVERIFY2(problem.isEmpty(), qPrintable(language + ": " + problem));
    }
    QVERIFY(setLanguage(QStringLiteral("en")));
  }

  // paper-L10-adaptive diverges (buffer norm ≥ R): in Hungarian the banner, the metrics
  // table's tooltip and an exported figure's status line say so in Hungarian.
  void divergenceIsToldInTheChosenLanguage() {
    QVERIFY(setLanguage(QStringLiteral("hu")));
    {
      auto w = test::makeWindow();
      QVERIFY(w->setScenario(presetScenario("paper-L10-adaptive")));
      QVERIFY(test::waitForFinishedRun(*w));
      const RunRecord& rec = w->liveRun().record(0);
      QCOMPARE(rec.outcome.cause, StopCause::BufferNorm);
      QVERIFY(w->banner()->isVisible());
      const QString banner = w->banner()->text();
      QVERIFY2(banner.contains(QStringLiteral("puffernorma ≥ R")), qPrintable(banner));
      QVERIFY2(englishLeftIn(banner).isEmpty(), qPrintable(banner));
      const QString tip = w->metricsPanel()->table()->item(0, 0)->toolTip();
      QVERIFY2(tip.contains(QStringLiteral("puffernorma ≥ R")) && englishLeftIn(tip).isEmpty(), qPrintable(tip));
      test::saveIfAsked(*w, QStringLiteral("diverged-hu"));
    }
    // A headless figure (the export's): every status line of a run.
    const RunRecord diverged = simulate(applyOverrides(presetScenario("paper-L10-adaptive"), {}));
    QCustomPlot plot;
    setupFigure(plot, Figure::Error, {QStringLiteral("adaptív")});
    setFigureData(plot, Figure::Error, 0, diverged);
    const QString title = titleOf(plot);
    QVERIFY2(title.contains(QStringLiteral("puffernorma ≥ R")) && englishLeftIn(title).isEmpty(), qPrintable(title));
    RunRecord stopped = simulate(applyOverrides(presetScenario("paper-L5-adaptive"), {{"duration_s", "0.5"}}));
    stopped.outcome.status = RunStatus::Running;
    for (StopCause cause : {StopCause::StoppedByUser, StopCause::Interrupted}) {
      setStopCause(stopped.outcome, cause);
      const QString status = statusText(stopped);
      QVERIFY2(englishLeftIn(status).isEmpty() && status.contains(reasonText(cause)), qPrintable(status));
    }
    // Every cause has its own Hungarian text (the channel of a non-finite value named).
    QSet<QString> texts;
    for (StopCause cause : {StopCause::QLimit, StopCause::BufferNorm, StopCause::NonFinite, StopCause::StoppedByUser,
                            StopCause::Interrupted})
      texts << reasonText(cause, 10);
    QCOMPARE(texts.size(), 5);
    for (const QString& t : texts) QVERIFY2(englishLeftIn(t).isEmpty() && !t.isEmpty(), qPrintable(t));
    QVERIFY(reasonText(StopCause::NonFinite, 10).contains(QStringLiteral("q̈ᴰᵉᶠ")));
    QVERIFY(setLanguage(QStringLiteral("en")));
    QCOMPARE(reasonText(diverged.outcome), QStringLiteral("buffer norm ≥ R"));
  }

 private:
  void threeControllersTable(const QString& language) {
    QVERIFY(setLanguage(language));
    {
      auto w = finishedWindow("nonadaptive,abstract-rotation,rfpt", "beyond-kick");
      QVERIFY(w);
      const QString problem = metricsTableProblem(*w);
      QVERIFY2(problem.isEmpty(), qPrintable(language + ": " + problem));
      test::saveIfAsked(*w, QStringLiteral("metrics-three-") + language);
    }
    QVERIFY(setLanguage(QStringLiteral("en")));
  }

  QTemporaryDir settingsDir_;
};

QTEST_MAIN(WindowTextTest)
#include "test_window_text.moc"
