// Offscreen tests of the Hungarian translation (issue 11): the window switches between
// English and Hungarian from its Language menu (menu titles, plot titles and the
// parameter panel's labels follow), and every text of core that the window shows has a
// Hungarian translation in the compiled translations.

#include "gui_test_support.h"

#include <QApplication>
#include <QLabel>
#include <QMenuBar>
#include <QRegularExpression>
#include <QSet>
#include <QTest>
#include <QToolTip>
#include <QTranslator>

#include <qcustomplot.h>

#include "core/channels.h"
#include "core/comparison.h"
#include "core/keys.h"
#include "core/plant_kinds.h"
#include "core/presets.h"
#include "core/rules.h"
#include "ui/gui_main.h"
#include "ui/help_panel.h"
#include "ui/screenshot.h"
#include "ui/language.h"
#include "ui/language_menu.h"
#include "ui/main_window.h"
#include "ui/parameter_panel.h"
#include "ui/plot_panel.h"

using fpi::ui::MainWindow;

namespace {

QStringList menuTitles(const MainWindow& w) {
  QStringList titles;
  for (QAction* a : w.menuBar()->actions()) titles << a->text();
  return titles;
}

QStringList plotTitles(const MainWindow& w) {
  QStringList titles;
  for (QCustomPlot* plot : w.plotPanel()->findChildren<QCustomPlot*>())
    if (auto* title = plot->findChild<QCPTextElement*>(QStringLiteral("fpi-figure-title"))) titles << title->text();
  return titles;
}

bool panelHasLabel(const MainWindow& w, const QString& text) {
  for (QLabel* label : w.parameterPanel()->findChildren<QLabel*>())
    if (label->text().contains(text)) return true;
  return false;
}

QAction* languageAction(const MainWindow& w, const QString& code) {
  return w.findChild<QAction*>(QStringLiteral("language-%1").arg(code));
}

// The window that replaced `old` (the one visible top-level MainWindow other than it).
MainWindow* replacement(const MainWindow* old) {
  for (QWidget* top : QApplication::topLevelWidgets())
    if (auto* w = qobject_cast<MainWindow*>(top); w && w != old && w->isVisible()) return w;
  return nullptr;
}

}  // namespace

class LanguageTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(fpi::test::isolateSettings(settingsDir_));
    QVERIFY(fpi::ui::setLanguage(QStringLiteral("en")));
  }

  // Texts from the table of keys and the other tables of core, looked up in the compiled
  // Hungarian translation itself: a text without a translation gives an empty string.
  void everyTextOfCoreHasAHungarianTranslation() {
    QTranslator hu;
    QVERIFY(hu.load(QStringLiteral(":/fpisim/i18n/fpilab_hu.qm")));
    QStringList missing;
    auto check = [&](const std::string& text) {
      if (text.empty()) return;
      if (hu.translate(fpi::ui::kCoreContext, text.c_str()).isEmpty()) missing << QString::fromStdString(text);
    };
    int checked = 0;
    for (const fpi::KeyRow& r : fpi::keyTable()) {
      check(r.label);
      check(r.help);
      check(r.unit);
      for (const auto& c : r.choices) check(c);
      ++checked;
    }
    for (const auto* fields : {&fpi::disturbanceFields(), &fpi::multisineFields()})
      for (const fpi::FieldRow& f : *fields) {
        check(f.label);
        check(f.help);
        check(f.unit);
      }
    for (fpi::ControllerChoice c : {fpi::ControllerChoice::NonAdaptive, fpi::ControllerChoice::Adaptive,
                                    fpi::ControllerChoice::AbstractRotation, fpi::ControllerChoice::Rfpt}) {
      check(std::string(fpi::choiceLabel(c)));
      check(fpi::controllerLabel(fpi::withController(fpi::Scenario{}, c)));
    }
    for (int k = 0; k < fpi::plantKindCount(); ++k) check(fpi::plantKind(k).title);
    for (const fpi::ChannelInfo& c : fpi::kChannels) check(std::string(c.description));
    for (const fpi::Preset& p : fpi::presets()) check(p.description);
    check(fpi::ruleText(fpi::Rule::Positive));
    QVERIFY(checked > 40);
    QVERIFY2(missing.isEmpty(), qPrintable(QStringLiteral("no Hungarian for: ") + missing.join(QStringLiteral(" | "))));
    // Spot checks of the words a control engineer expects.
    QCOMPARE(hu.translate(fpi::ui::kCoreContext, "Buffer length L"), QStringLiteral("Pufferhossz L"));
    QCOMPARE(hu.translate(fpi::ui::kCoreContext, "Cycle time δt"), QStringLiteral("Ciklusidő δt"));
    QCOMPARE(hu.translate("fpi::ui::Figures", "Phase portrait"), QStringLiteral("Fázisportré"));
  }

  void unknownLanguageIsRefused() {
    QVERIFY(!fpi::ui::setLanguage(QStringLiteral("de")));
    QCOMPARE(fpi::ui::currentLanguage(), QStringLiteral("en"));
    QVERIFY(fpi::ui::isLanguage(QStringLiteral("hu")));
    QVERIFY(!fpi::ui::isLanguage(QStringLiteral("")));
  }

  // The menu switches the window to Hungarian and back: the menu titles, the plots'
  // titles and the panel's labels follow, and the scenario carries over.
  void menuSwitchesTheWindowToHungarianAndBack() {
    auto english = fpi::test::makeWindow();
    QVERIFY(english->setScenario(fpi::scenarioFromJson(fpi::presetJson("paper-L5-adaptive")),
                                 QStringLiteral("preset paper-L5-adaptive")));
    QVERIFY(fpi::test::waitForFinishedRun(*english));
    QVERIFY(menuTitles(*english).contains(QStringLiteral("&View")));
    QVERIFY(plotTitles(*english).contains(QStringLiteral("Phase portrait")));
    QVERIFY(panelHasLabel(*english, QStringLiteral("Buffer length L")));
    QVERIFY(english->helpPanel()->toPlainText().contains(QStringLiteral("The method")));

    QAction* toHungarian = languageAction(*english, QStringLiteral("hu"));
    QVERIFY(toHungarian);
    toHungarian->trigger();
    MainWindow* hungarian = replacement(english.get());
    QVERIFY(hungarian);
    QVERIFY(!english->isVisible());
    QCOMPARE(fpi::ui::currentLanguage(), QStringLiteral("hu"));
    QVERIFY2(menuTitles(*hungarian).contains(QStringLiteral("&Nézet")), qPrintable(menuTitles(*hungarian).join(',')));
    QVERIFY(!menuTitles(*hungarian).contains(QStringLiteral("&View")));
    QVERIFY2(plotTitles(*hungarian).contains(QStringLiteral("Fázisportré")),
             qPrintable(plotTitles(*hungarian).join(',')));
    QVERIFY(plotTitles(*hungarian).contains(QStringLiteral("Követési hiba")));
    QVERIFY(panelHasLabel(*hungarian, QStringLiteral("Pufferhossz L")));
    QVERIFY(!panelHasLabel(*hungarian, QStringLiteral("Buffer length L")));
    QVERIFY(hungarian->helpPanel()->toPlainText().contains(QStringLiteral("A módszer")));
    QCOMPARE(hungarian->scenario().bufferLength, english->scenario().bufferLength);
    QCOMPARE(hungarian->sourceDescription(), QStringLiteral("preset paper-L5-adaptive"));
    QVERIFY(fpi::test::waitForFinishedRun(*hungarian));
    QVERIFY(languageAction(*hungarian, QStringLiteral("hu"))->isChecked());

    QAction* toEnglish = languageAction(*hungarian, QStringLiteral("en"));
    QVERIFY(toEnglish);
    toEnglish->trigger();
    MainWindow* back = replacement(hungarian);
    QVERIFY(back);
    QCOMPARE(fpi::ui::currentLanguage(), QStringLiteral("en"));
    QVERIFY(menuTitles(*back).contains(QStringLiteral("&View")));
    QVERIFY(plotTitles(*back).contains(QStringLiteral("Phase portrait")));
    QVERIFY(panelHasLabel(*back, QStringLiteral("Buffer length L")));
    QVERIFY(fpi::test::waitForFinishedRun(*back));
    back->close();  // deleted on close, as the replaced Hungarian one was
    QTest::qWait(0);
  }

  // setLanguage alone (what --lang does before the window opens) gives a Hungarian window.
  void languageSetBeforeTheWindowOpens() {
    QVERIFY(fpi::ui::setLanguage(QStringLiteral("hu")));
    {
      auto w = fpi::test::makeWindow();
      QVERIFY(menuTitles(*w).contains(QStringLiteral("&Fájl")));
      QVERIFY(plotTitles(*w).contains(QStringLiteral("Vezérlő erő")));
      QVERIFY(panelHasLabel(*w, QStringLiteral("Ciklusidő δt")));
    }
    QVERIFY(fpi::ui::setLanguage(QStringLiteral("en")));
    auto w = fpi::test::makeWindow();
    QVERIFY(menuTitles(*w).contains(QStringLiteral("&File")));
    QVERIFY(plotTitles(*w).contains(QStringLiteral("Control force")));
  }

  // help_hu.html keeps in step with help.html: the same sections, anchors and generated
  // tables (the keys, channels and plant kinds, filled in from core's tables).
  void helpPagesHaveTheSameSectionsInBothLanguages() {
    auto w = fpi::test::makeWindow();  // registers the window's resources
    auto anchors = [](const QString& page) {
      QStringList names;
      static const QRegularExpression anchor(QStringLiteral("<a name=\"([^\"]+)\""));
      for (auto it = anchor.globalMatch(page); it.hasNext();) names << it.next().captured(1);
      return names;
    };
    QVERIFY(fpi::ui::setLanguage(QStringLiteral("en")));
    const QString english = fpi::ui::HelpPanel::html();
    QVERIFY(fpi::ui::setLanguage(QStringLiteral("hu")));
    const QString hungarian = fpi::ui::HelpPanel::html();
    QVERIFY(fpi::ui::setLanguage(QStringLiteral("en")));
    QVERIFY(english.contains(QStringLiteral("The method")));
    QVERIFY(hungarian.contains(QStringLiteral("A módszer")));
    QVERIFY(anchors(english).size() >= 8);
    QCOMPARE(anchors(hungarian), anchors(english));
    QCOMPARE(hungarian.count(QStringLiteral("<h2>")), english.count(QStringLiteral("<h2>")));
    QCOMPARE(hungarian.count(QStringLiteral("<tr>")), english.count(QStringLiteral("<tr>")));
    QVERIFY(!hungarian.contains(QStringLiteral("<!--KEYS-->")));
    QVERIFY(hungarian.contains(QStringLiteral("Pufferhossz")) || hungarian.contains(QStringLiteral("pufferhossz")));
  }

  // Pictures of the Hungarian window for a reader to look at (help, stability map, a
  // tooltip), written only when FPI_REVIEW_SCREENSHOTS names a directory.
  void reviewScreenshotsInHungarian() {
    const QString dir = qEnvironmentVariable("FPI_REVIEW_SCREENSHOTS");
    if (dir.isEmpty()) QSKIP("set FPI_REVIEW_SCREENSHOTS=DIR to write review screenshots");
    QDir().mkpath(dir);
    QVERIFY(fpi::ui::setLanguage(QStringLiteral("hu")));
    auto w = fpi::test::makeWindow();
    QVERIFY(w->setScenario(fpi::scenarioFromJson(fpi::presetJson("paper-L5-adaptive"))));
    QVERIFY(fpi::test::waitForFinishedRun(*w));
    QString error;
    w->helpDock()->show();
    QTest::qWait(100);
    QVERIFY2(fpi::ui::grabToPng(*w, dir + QStringLiteral("/hu-help.png"), &error), qPrintable(error));
    w->helpDock()->hide();
    w->mapDock()->show();
    QTest::qWait(100);
    QVERIFY2(fpi::ui::grabToPng(*w, dir + QStringLiteral("/hu-map.png"), &error), qPrintable(error));
    QLabel* label = nullptr;
    for (QLabel* l : w->parameterPanel()->findChildren<QLabel*>())
      if (l->text().contains(QStringLiteral("Pufferhossz"))) label = l;
    QVERIFY(label);
    QToolTip::showText(label->mapToGlobal(QPoint(4, 4)), label->toolTip(), label);
    QTest::qWait(100);
    for (QWidget* top : QApplication::topLevelWidgets())
      if (top->inherits("QTipLabel") && top->isVisible())
        QVERIFY(top->grab().save(dir + QStringLiteral("/hu-tooltip.png")));
    QVERIFY(fpi::ui::setLanguage(QStringLiteral("en")));
  }

 private:
  QTemporaryDir settingsDir_;
};

QTEST_MAIN(LanguageTest)
#include "test_language.moc"
