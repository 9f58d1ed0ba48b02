// File → Export animation… in the window, offscreen: the menu entry opens the dialog,
// the test fills it through its setters (no modal dialog waits for a user), Save writes
// the run's animation, and bad values are shown in the dialog without writing anything.
// The export runs as an AnimationJob (ui/animation_job.h): the window answers while it
// runs, Stop ends it with the frames so far, and the file has the bytes of exportAnimation.

#include "gui_test_support.h"

#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QProgressBar>
#include <QPushButton>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include "core/presets.h"
#include "core/run.h"
#include "gif_reader.h"
#include "ui/animation_dialog.h"
#include "ui/animation_job.h"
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

// The longest a queued call may wait while an animation is exported (the monkey's bound;
// a sanitizer slows the drawing of a frame several times).
#if defined(FPI_TEST_ASAN) || defined(FPI_TEST_TSAN)
constexpr qint64 kAnswerWithin_ms = 1000;
#else
constexpr qint64 kAnswerWithin_ms = 250;
#endif

// A window with the twins of `duration_s` s, finished.
std::unique_ptr<MainWindow> twinWindow(double duration_s) {
  auto w = test::makeWindow();
  w->setControllers({ControllerChoice::Adaptive, ControllerChoice::NonAdaptive});
  Scenario s = scenarioFromJson(presetJson("paper-L5-adaptive"));
  s.duration_s = duration_s;
  if (!w->setScenario(s) || !test::waitForFinishedRun(*w)) return nullptr;
  return w;
}

// 100 frames of three plots: long enough to act while it is exported.
AnimationSettings longAnimation() {
  AnimationSettings a;
  a.plots = {Figure::Trajectory, Figure::Control, Figure::Error};
  a.fps = 25;
  a.speed = 0.25;
  a.maxWidth = 400;
  a.maxHeight = 300;
  return a;
}

QDialog* progressDialogOf(MainWindow& w) { return w.findChild<QDialog*>(QStringLiteral("animationProgress")); }

// The paper's adaptive run, cut to `duration_s`, with every row recorded.
RunRecord paperRun(double duration_s) {
  RunRecord r;
  r.scenario = scenarioFromJson(presetJson("paper-L5-adaptive"));
  r.scenario.duration_s = duration_s;
  r.outcome = runScenario(r.scenario, [&](const Sample& row) { r.recording.append(row); }).outcome;
  return r;
}

QByteArray bytesOf(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// Runs `job` until it emits finished(); its outcome.
std::optional<AnimationOutcome> waitForEnd(AnimationJob& job, int timeout_ms = 30000) {
  std::optional<AnimationOutcome> made;
  const auto connection =
      QObject::connect(&job, &AnimationJob::finished, &job, [&made](const AnimationOutcome& o) { made = o; });
  QElapsedTimer clock;
  clock.start();
  while (!made && clock.elapsed() < timeout_ms) QTest::qWait(5);
  QObject::disconnect(connection);
  return made;
}

}  // namespace

class AnimationWindowTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QVERIFY(test::isolateSettings(settingsDir_)); }
  void exportAnimationWritesTheTwinRunAsItUnfolds();
  void badValuesAreShownInTheDialog();
  void theWindowAnswersWhileAnAnimationIsExported();
  void stopEndsTheExportWithTheFramesSoFar();
  void theJobWritesTheBytesOfExportAnimation();
  void aJobStoppedBeforeItsFirstFrameLeavesTheEarlierFile();
  void aJobDestroyedWhileItRunsLeavesNoFile();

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

// While the frames are drawn and encoded, queued calls and timers are delivered: a call
// posted to the event loop runs within kAnswerWithin_ms all through the export, while the
// progress dialog keeps input from the other windows.
void AnimationWindowTest::theWindowAnswersWhileAnAnimationIsExported() {
  auto w = twinWindow(1.0);
  QVERIFY(w);
  QAction* action = fileMenuAction(*w, QStringLiteral("Export &animation…"));
  QVERIFY(action);
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("answering.gif"));
  int answeredDuring = 0;  // queued calls delivered while the progress dialog was there
  int modal = 0;           // of them, while the progress dialog blocked the other windows
  qint64 longest = 0;      // the longest wait of one of them
  QElapsedTimer posted;
  std::function<void()> ask = [&] {
    posted.start();
    QMetaObject::invokeMethod(
        w.get(),
        [&] {
          if (!progressDialogOf(*w)) return;  // the export is over
          ++answeredDuring;
          modal += QApplication::activeModalWidget() == progressDialogOf(*w);
          longest = std::max(longest, posted.elapsed());
          QTimer::singleShot(5, w.get(), ask);
        },
        Qt::QueuedConnection);
  };
  bool saved = false;
  QVERIFY(withDialog(action, [&](AnimationDialog& d) {
    d.setSettings(longAnimation());
    d.setPath(path);
    QTimer::singleShot(0, w.get(), ask);  // the first, once the export has begun
    saved = d.save();
    QVERIFY2(saved, qPrintable(d.errorText()));
  }));
  QVERIFY(saved);
  qInfo("%d queued calls answered during the export, the longest after %lld ms", answeredDuring,
        static_cast<long long>(longest));
  QVERIFY2(answeredDuring >= 10, qPrintable(QString::number(answeredDuring)));
  QCOMPARE(modal, answeredDuring);  // the Export animation dialog takes no second Save meanwhile
  QVERIFY2(longest < kAnswerWithin_ms, qPrintable(QStringLiteral("a queued call waited %1 ms").arg(longest)));
  const auto gif = test::readGif(path.toStdString());
  QVERIFY2(gif.ok, gif.error.c_str());
  QCOMPARE(gif.frames.size(), std::size_t{100});
}

// Stop in the progress dialog: the export ends soon, with the frames written so far as a
// valid, shorter GIF under the name asked for, no temporary left, and the status bar says so.
void AnimationWindowTest::stopEndsTheExportWithTheFramesSoFar() {
  auto w = twinWindow(1.0);
  QVERIFY(w);
  QAction* action = fileMenuAction(*w, QStringLiteral("Export &animation…"));
  QVERIFY(action);
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("stopped.gif"));
  bool clicked = false, saved = false;
  QElapsedTimer sinceStop;
  QTimer watch;  // clicks Stop once the export has written a few frames
  watch.setInterval(5);
  QObject::connect(&watch, &QTimer::timeout, w.get(), [&] {
    QDialog* progress = progressDialogOf(*w);
    if (!progress || clicked) return;
    auto* stop = progress->findChild<QPushButton*>(QStringLiteral("stop"));
    auto* bar = progress->findChild<QProgressBar*>();
    if (!stop || !bar || bar->value() < 3) return;  // frames written
    clicked = true;
    sinceStop.start();
    stop->click();
  });
  QVERIFY(withDialog(action, [&](AnimationDialog& d) {
    d.setSettings(longAnimation());
    d.setPath(path);
    watch.start();
    saved = d.save();
    QVERIFY2(saved, qPrintable(d.errorText()));
  }));
  watch.stop();
  QVERIFY(clicked);
  QVERIFY(saved);
  QVERIFY2(sinceStop.elapsed() < 5000, qPrintable(QString::number(sinceStop.elapsed())));
  const auto gif = test::readGif(path.toStdString());
  QVERIFY2(gif.ok, gif.error.c_str());
  QVERIFY2(gif.frames.size() >= 1 && gif.frames.size() < 100, qPrintable(QString::number(gif.frames.size())));
  QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{QStringLiteral("stopped.gif")});
  QVERIFY2(w->statusBar()->currentMessage().startsWith(QStringLiteral("Stopped: the first %1 of 100 frames")
                                                           .arg(gif.frames.size())),
           qPrintable(w->statusBar()->currentMessage()));
}

// The job draws the frames on the GUI thread and encodes them on another: the same bytes
// as exportAnimation, which does both in turn, for a GIF and (when built with FFmpeg) an MP4.
void AnimationWindowTest::theJobWritesTheBytesOfExportAnimation() {
  const RunRecord a = paperRun(1.0);
  RunRecord b = paperRun(1.0);
  const std::vector<RunView> runs{RunView{&a, QStringLiteral("adaptive")}, RunView{&b, QStringLiteral("twin")}};
  AnimationSettings s = longAnimation();
  s.speed = 1.0;
  QTemporaryDir dir;
  QStringList files{QStringLiteral("a.gif")};
  if (mp4Available()) files << QStringLiteral("a.mp4");
  for (const QString& file : files) {
    const QString direct = dir.filePath(QStringLiteral("direct-") + file), viaJob = dir.filePath(QStringLiteral("job-") + file);
    const AnimationOutcome once = exportAnimation(runs, s, direct);
    QVERIFY2(once.ok, qPrintable(once.error));
    AnimationJob job;
    job.start(runs, s, viaJob);
    b.recording = Recording{};  // the job keeps its own copy of the records
    const auto made = waitForEnd(job);
    b = paperRun(1.0);
    QVERIFY(made);
    QVERIFY2(made->ok, qPrintable(made->error));
    QVERIFY(!made->stopped);
    QCOMPARE(made->frames, once.frames);
    QCOMPARE(made->total, once.total);
    QCOMPARE(made->size, once.size);
    QCOMPARE(made->shownUpTo_s, once.shownUpTo_s);
    const QByteArray expected = bytesOf(direct);
    QVERIFY(!expected.isEmpty());
    QVERIFY2(bytesOf(viaJob) == expected, qPrintable(file));
  }
}

// A stop before the first frame: nothing written, and a file of that name stays as it was.
void AnimationWindowTest::aJobStoppedBeforeItsFirstFrameLeavesTheEarlierFile() {
  const RunRecord run = paperRun(1.0);
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("kept.gif"));
  {
    QFile earlier(path);
    QVERIFY(earlier.open(QIODevice::WriteOnly));
    earlier.write("earlier");
  }
  AnimationJob job;
  job.start({RunView{&run, {}}}, longAnimation(), path);
  job.stop();
  const auto made = waitForEnd(job);
  QVERIFY(made);
  QVERIFY(!made->ok);
  QVERIFY(made->stopped);
  QCOMPARE(made->frames, std::int64_t{0});
  QCOMPARE(bytesOf(path), QByteArray("earlier"));
  QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{QStringLiteral("kept.gif")});
}

// The job deleted while it draws and writes (its window closed): the temporary goes, the
// file asked for is not written, and no end comes.
void AnimationWindowTest::aJobDestroyedWhileItRunsLeavesNoFile() {
  const RunRecord run = paperRun(1.0);
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("gone.gif"));
  bool ended = false;
  {
    AnimationJob job;
    QObject::connect(&job, &AnimationJob::finished, [&ended] { ended = true; });
    job.start({RunView{&run, {}}}, longAnimation(), path);
    QElapsedTimer clock;
    clock.start();
    while (job.framesWritten() < 3 && clock.elapsed() < 30000) QTest::qWait(5);
    QVERIFY(job.framesWritten() >= 3);
    QVERIFY(job.running());
  }
  QTest::qWait(50);  // an end posted before the job went is not delivered
  QVERIFY(!ended);
  QVERIFY(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).isEmpty());
}

QTEST_MAIN(AnimationWindowTest)
#include "test_animation_window.moc"
