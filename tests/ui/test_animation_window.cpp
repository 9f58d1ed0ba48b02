// File → Export animation… in the window, offscreen: the menu entry opens the dialog,
// the test fills it through its setters (no modal dialog waits for a user), Save writes
// the run's animation, and bad values are shown in the dialog without writing anything.

#include "gui_test_support.h"

#include <QAction>
#include <QApplication>
#include <QMenu>
#include <QMenuBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include "core/presets.h"
#include "gif_reader.h"
#include "ui/animation_dialog.h"
#include "ui/main_window.h"

using namespace fpi;
using namespace fpi::ui;

namespace {

QAction* fileMenuAction(MainWindow& w, const QString& text) {
  for (QAction* menu : w.menuBar()->actions())
    if (menu->menu() && menu->text() == QStringLiteral("&File"))
      for (QAction* a : menu->menu()->actions())
        if (a->text() == text) return a;
  return nullptr;
}

// Triggers `action` and, once its dialog is up, hands it to `fill` (which must close it).
bool withDialog(QAction* action, const std::function<void(AnimationDialog&)>& fill) {
  bool seen = false;
  QTimer::singleShot(0, [&] {
    auto* dialog = qobject_cast<AnimationDialog*>(QApplication::activeModalWidget());
    if (!dialog) return;
    seen = true;
    fill(*dialog);
    if (dialog->isVisible()) dialog->reject();
  });
  action->trigger();  // returns when the dialog closes
  return seen;
}

}  // namespace

class AnimationWindowTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QVERIFY(test::isolateSettings(settingsDir_)); }
  void exportAnimationWritesTheTwinRunAsItUnfolds();
  void badValuesAreShownInTheDialog();

 private:
  QTemporaryDir settingsDir_;
};

// The twins of 1 s at 10 frames/s and speed 0.5: 20 frames, each one more of both runs.
void AnimationWindowTest::exportAnimationWritesTheTwinRunAsItUnfolds() {
  auto w = test::makeWindow();
  w->setControllers({ControllerChoice::Adaptive, ControllerChoice::NonAdaptive});
  Scenario s = scenarioFromJson(presetJson("paper-L5-adaptive"));
  s.duration_s = 1;
  QVERIFY(w->setScenario(s));
  QVERIFY(test::waitForFinishedRun(*w));
  QAction* action = fileMenuAction(*w, QStringLiteral("Export &animation…"));
  QVERIFY(action);
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("twins.gif"));
  bool saved = false;
  QVERIFY(withDialog(action, [&](AnimationDialog& d) {
    AnimationSettings a;
    a.plots = {Figure::Trajectory, Figure::Control, Figure::Error};
    a.fps = 10;
    a.speed = 0.5;
    a.maxWidth = 400;
    a.maxHeight = 300;
    d.setSettings(a);
    d.setPath(path);
    QCOMPARE(d.settings().plots, a.plots);
    saved = d.save();
    QVERIFY2(saved, qPrintable(d.errorText()));
  }));
  QVERIFY(saved);
  const auto gif = test::readGif(path.toStdString());
  QVERIFY2(gif.ok, gif.error.c_str());
  QCOMPARE(gif.width, 400);
  QCOMPARE(gif.height, 300);
  QCOMPARE(gif.frames.size(), std::size_t{20});
  for (std::size_t k = 0; k + 1 < gif.frames.size(); ++k)
    QVERIFY2(gif.frames[k] != gif.frames[k + 1], qPrintable(QString::number(k)));
  // Both runs are drawn: the non-adaptive twin in its warm family (vermillion, orange,
  // reddish purple: red well above blue), the adaptive one in blues and green (red below
  // blue); black, greys and white have red ≈ blue.
  const QImage& last = gif.frames.back();
  int warm = 0, cool = 0;
  for (int y = 0; y < last.height(); ++y)
    for (int x = 0; x < last.width(); ++x) {
      const QRgb p = last.pixel(x, y);
      warm += qRed(p) - qBlue(p) > 80;
      cool += qBlue(p) - qRed(p) > 80;
    }
  QVERIFY2(warm > 100 && cool > 100, qPrintable(QStringLiteral("%1 warm, %2 cool pixels").arg(warm).arg(cool)));
}

void AnimationWindowTest::badValuesAreShownInTheDialog() {
  auto w = test::makeWindow();
  Scenario s = scenarioFromJson(presetJson("paper-L5-adaptive"));
  s.duration_s = 0.5;
  QVERIFY(w->setScenario(s));
  QVERIFY(test::waitForFinishedRun(*w));
  QAction* action = fileMenuAction(*w, QStringLiteral("Export &animation…"));
  QVERIFY(action);
  QTemporaryDir dir;
  QVERIFY(withDialog(action, [&](AnimationDialog& d) {
    AnimationSettings a;
    a.fps = 60;  // above what a GIF's centisecond delays can show
    d.setSettings(a);
    d.setPath(dir.filePath(QStringLiteral("fast.gif")));
    QVERIFY(!d.save());
    QVERIFY2(d.errorText().contains(QStringLiteral("50")), qPrintable(d.errorText()));
    QVERIFY(d.isVisible());  // the dialog stays open with the message
    a.fps = 10;
    a.plots.clear();
    d.setSettings(a);
    QVERIFY(!d.save());
    QVERIFY2(d.errorText().contains(QStringLiteral("no plot")), qPrintable(d.errorText()));
    d.setSettings(AnimationSettings{});
    d.setPath(dir.filePath(QStringLiteral("slide.png")));
    QVERIFY(!d.save());
    QVERIFY2(d.errorText().contains(QStringLiteral(".gif")), qPrintable(d.errorText()));
  }));
  QVERIFY(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).isEmpty());
}

QTEST_MAIN(AnimationWindowTest)
#include "test_animation_window.moc"
