// The monkey (issue 20): from a seed, a stream of random actions drawn from everything a
// user can do in the window — its menu and toolbar actions and their shortcuts, sliders
// dragged, spin boxes wheeled, values typed (valid, extreme, invalid, a pasted megabyte),
// combo boxes (the kinds among them), buttons (events and disturbance terms added and
// removed, Kick), undo/redo storms, languages, presentation mode, scale, layout and pages,
// the stability map, the buffer view, clicks on the plots, mutated scenario files, presets,
// exports to a directory that cannot be written, sizes from 400 × 300 to 3840 × 2160,
// closing and reopening the window with its settings — and the dialogs they open, whose
// fields get random values too before they are accepted or closed.
//
// After every action: the event loop answers a queued call in time (except while a dialog
// of the window is modal), Qt warned of nothing (WarningWatch), resident memory stays
// bounded, and whenever the window is at rest
// its run, its plots and its metrics belong to the same comparison of the same scenario.
// At the end the scenario is saved, run headless, and its metrics must equal the window's
// bit for bit (live changes included).
//
// Any failure prints the seed and the action list; FPI_MONKEY_REPLAY=FILE replays such a
// list (one "name argument" per line). FPI_MONKEY_SEED, FPI_MONKEY_ACTIONS and
// FPI_MONKEY_SECONDS choose a run; CTest runs three seeds for a bounded time (and the
// user's, when they are set: see kAnswer_ms).

#include "gui_test_support.h"
#include <malloc.h>

#include <algorithm>
#include <cstdio>
#include <chrono>
#include <ctime>
#include <fstream>
#include <mutex>
#include <functional>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <QAbstractButton>
#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QClipboard>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QLineEdit>
#include <QMenu>
#include <QMetaEnum>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QWheelEvent>

#include <qcustomplot.h>

#include "core/comparison.h"
#include "core/presets.h"
#include "core/splitmix64.h"
#include "ui/buffer_view.h"
#include "ui/language.h"
#include "ui/main_window.h"
#include "ui/map_view.h"
#include "ui/parameter_panel.h"
#include "ui/plot_panel.h"
#include "ui/gui_main.h"
#include "ui/presentation.h"
#include "ui/run_worker.h"
#include "ui/undo.h"

using namespace fpi;
using namespace fpi::ui;

namespace {


// The bounds. Under a sanitizer every allocation is tracked and freed memory is held in
// quarantine (ASan's is 256 MB), and the GUI thread's own work runs two to five times
// slower: the same events are allowed more time and memory there.
// The answer is timed in the GUI thread's own CPU time, which another program on the
// machine does not lengthen (the wall-clock time is printed beside it, and bounded at 30 s).
// FPI_MONKEY_ANSWER_MS sets another bound: CTest's seeds allow twice as much, for machines
// slower than the one these bounds were chosen on.
#if defined(FPI_TEST_ASAN) || defined(FPI_TEST_TSAN)
constexpr qint64 kDefaultAnswer_ms = 1000;
constexpr long kMaxResident_kB = 2048L * 1024;
#else
constexpr qint64 kDefaultAnswer_ms = 250;
constexpr long kMaxResident_kB = 600L * 1024;
#endif
// The monkey's variables are the user's (FPI_MONKEY_SEED, …) before CTest's own
// (FPI_MONKEY_CTEST_SEED, …, which tests/ui/CMakeLists.txt sets), so that
// `FPI_MONKEY_SEED=S FPI_MONKEY_SECONDS=600 ctest -R monkey` runs what it says: seeds S, S + 1
// and S + 2 for 600 s each.
const qint64 kAnswer_ms = [] {
  for (const char* name : {"FPI_MONKEY_ANSWER_MS", "FPI_MONKEY_CTEST_ANSWER_MS"})
    if (qEnvironmentVariableIntValue(name) > 0) return qint64{qEnvironmentVariableIntValue(name)};
  return kDefaultAnswer_ms;
}();

// A click as QTest::mouseClick makes it, but the release goes only to a widget the press
// left alive. A press may run an event loop (a tool button's menu pops up on press) in
// which the window deletes the button; a user's release then goes to whatever is under
// the pointer, QTest's to the deleted widget (found by seed 63: a crash in the test, in
// QWidget::mapToGlobal of the release).
void click(QWidget* widget, QPoint at = QPoint()) {
  QPointer<QWidget> alive(widget);
  QTest::mousePress(widget, Qt::LeftButton, Qt::NoModifier, at);
  if (alive) QTest::mouseRelease(widget, Qt::LeftButton, Qt::NoModifier, at);
}

// The time of `clock` in µs: CLOCK_THREAD_CPUTIME_ID (this thread's CPU time) or
// CLOCK_MONOTONIC (in all).
qint64 clock_us(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return static_cast<qint64>(t.tv_sec) * 1000000 + t.tv_nsec / 1000;
}
qint64 threadCpu_ms() { return clock_us(CLOCK_THREAD_CPUTIME_ID) / 1000; }

// The rows of the window's first run (0 without a window or a run).
std::size_t rowsShown(const MainWindow* w) {
  return w && w->liveRun().sideCount() > 0 ? w->liveRun().record(0).recording.size() : 0;
}

// Tools ▸ Tune… of `w`: the dialog it shows (null when none is).
QDialog* openTuneDialog(MainWindow& w) {
  auto* action = w.findChild<QAction*>(QStringLiteral("tuneAction"));
  if (!action) return nullptr;
  action->trigger();
  QTest::qWait(20);
  QDialog* dialog = nullptr;
  for (QDialog* d : w.findChildren<QDialog*>())
    if (d->isVisible()) dialog = d;
  return dialog;
}

// The monkey's probe of the event loop: a queued call, and the loop run until it is answered
// (at most 30 s). Whether it was.
bool eventLoopAnswers() {
  bool answered = false;
  QMetaObject::invokeMethod(qApp, [&answered] { answered = true; }, Qt::QueuedConnection);
  static_cast<void>(QTest::qWaitFor([&answered] { return answered; }, 30000));
  return answered;
}

QString nameOf(const QObject* o);

// What the GUI thread spent an answer on, for a failure's message: the plots' drawings
// (QCustomPlot's replots), the longest gaps between two events the application delivered
// (the event before a gap is the one that held the loop, or the start of what did), and the
// kinds of event (type and receiver's class) that took the most time in all, with their
// counts: a backlog of small events shows there, where no gap is long. Times are the GUI
// thread's CPU time. Watched from begin() to end() of one check.
class AnswerWatch final : public QObject {
 public:
  static AnswerWatch& instance() {
    static AnswerWatch watch;
    return watch;
  }
  void begin() {
    for (QWidget* top : QApplication::topLevelWidgets())
      for (QCustomPlot* p : top->findChildren<QCustomPlot*>()) {
        if (p->property("fpiMonkeyWatched").toBool()) continue;
        p->setProperty("fpiMonkeyWatched", true);
        connect(p, &QCustomPlot::beforeReplot, this, [this] { replotStart_us_ = threadCpu_us(); });
        connect(p, &QCustomPlot::afterReplot, this, [this, p] {
          if (watching_)
            drawn_.push_back(QStringLiteral("%1 %2 × %3 in %4 ms")
                                 .arg(nameOf(p))
                                 .arg(p->width())
                                 .arg(p->height())
                                 .arg((threadCpu_us() - replotStart_us_) / 1000));
        });
      }
    drawn_.clear();
    gaps_.clear();
    kinds_.clear();
    lastType_ = kStart;
    last_ = nullptr;
    lastClass_ = "";
    events_ = 0;
    longestWait_us_ = 0;
    longestWaitIn_.clear();
    lastAt_us_ = threadCpu_us();
    lastWallAt_us_ = wall_us();
    watching_ = true;
    qApp->installEventFilter(this);
  }
  // What was seen.
  QString end() {
    qApp->removeEventFilter(this);
    watching_ = false;
    note(nullptr, kStart);
    std::sort(gaps_.begin(), gaps_.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    QStringList gaps;
    for (std::size_t k = 0; k < std::min<std::size_t>(3, gaps_.size()); ++k)
      gaps << QStringLiteral("%1 ms after %2").arg(gaps_[k].first / 1000).arg(gaps_[k].second);
    std::vector<std::pair<Kind, Sum>> kinds(kinds_.begin(), kinds_.end());
    std::sort(kinds.begin(), kinds.end(), [](const auto& a, const auto& b) { return a.second.us > b.second.us; });
    QStringList most;
    for (std::size_t k = 0; k < std::min<std::size_t>(3, kinds.size()); ++k)
      most << QStringLiteral("%1 ms in %2 × %3").arg(kinds[k].second.us / 1000).arg(kinds[k].second.count).arg(describe(kinds[k].first.first, nullptr, kinds[k].first.second));
    return QStringLiteral("drawn: %1; %2 events, the longest gaps between them: %3; the most time: %4; the longest "
                          "between two events in all: %5")
        .arg(drawn_.isEmpty() ? QStringLiteral("nothing") : drawn_.join(QStringLiteral(", ")))
        .arg(events_)
        .arg(gaps.isEmpty() ? QStringLiteral("none") : gaps.join(QStringLiteral(", ")))
        .arg(most.join(QStringLiteral(", ")))
        .arg(longestWaitIn_.isEmpty() ? QStringLiteral("none") : longestWaitIn_);
  }

 protected:
  bool eventFilter(QObject* receiver, QEvent* event) override {
    note(receiver, event->type());
    return false;
  }

 private:
  static constexpr int kStart = -1;  // the answer's start, before its first event
  using Kind = std::pair<int, const char*>;  // event type, the receiver's class name (static)
  struct Sum {
    qint64 us = 0;
    int count = 0;
  };

  static qint64 threadCpu_us() { return clock_us(CLOCK_THREAD_CPUTIME_ID); }
  static qint64 wall_us() { return clock_us(CLOCK_MONOTONIC); }
  static QString describe(int type, const QObject* receiver, const char* className) {
    if (type == kStart) return QStringLiteral("the start, before any event");
    const char* typeName = QMetaEnum::fromType<QEvent::Type>().valueToKey(type);
    return QStringLiteral("%1 to %2").arg(typeName ? QString::fromLatin1(typeName) : QString::number(type),
                                          receiver ? nameOf(receiver) : QString::fromLatin1(className));
  }
  // An event to `receiver` begins (none: the answer came); the time since the last one is
  // the last one's. Only a long gap is described (its receiver may be gone by then: its
  // class was kept).
  void note(QObject* receiver, int type) {
    const qint64 now = threadCpu_us();
    const qint64 spent = now - lastAt_us_;
    if (spent >= 2000) gaps_.emplace_back(spent, describe(lastType_, last_, lastClass_));
    // In all: the time the GUI thread waited (a join, a lock) or was not run shows here.
    if (const qint64 waited = wall_us() - lastWallAt_us_; waited > longestWait_us_) {
      longestWait_us_ = waited;
      longestWaitIn_ = QStringLiteral("%1 ms in all (%2 ms of the GUI thread) in %3")
                           .arg(waited / 1000)
                           .arg(spent / 1000)
                           .arg(describe(lastType_, last_, lastClass_));
    }
    Sum& sum = kinds_[Kind(lastType_, lastClass_)];
    sum.us += spent;
    ++sum.count;
    if (receiver) ++events_;
    lastType_ = type;
    last_ = receiver;
    lastClass_ = receiver ? receiver->metaObject()->className() : "";
    lastAt_us_ = threadCpu_us();  // the watch's own time is left out
    lastWallAt_us_ = wall_us();
  }

  bool watching_ = false;
  qint64 replotStart_us_ = 0, lastAt_us_ = 0, lastWallAt_us_ = 0, longestWait_us_ = 0;
  QString longestWaitIn_;
  int lastType_ = kStart, events_ = 0;
  QPointer<QObject> last_;
  const char* lastClass_ = "";
  QStringList drawn_;
  std::vector<std::pair<qint64, QString>> gaps_;
  std::map<Kind, Sum> kinds_;
};

long residentKiB() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

QString text(const std::string& s) { return QString::fromStdString(s); }

// What a user types: valid values, the extremes of a double, and junk.
// A widget by the names of it and its parents ("parameters/plant.m/…"), for the action list.
QString nameOf(const QObject* o) {
  QStringList names;
  for (; o && names.size() < 4; o = o->parent())
    names.prepend(o->objectName().isEmpty() ? QString::fromLatin1(o->metaObject()->className()) : o->objectName());
  return names.join(QLatin1Char('/'));
}

// The monkey's name of `o` for its choices: the names of it and its parents, and its place
// among its parent's children (the order they were made in, whatever is shown or enabled).
QString stableName(const QObject* o) {
  const QObject* parent = o->parent();
  return QStringLiteral("%1#%2").arg(nameOf(o)).arg(parent ? parent->children().indexOf(const_cast<QObject*>(o)) : 0);
}

std::uint64_t fnv1a(const QString& s) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const QChar c : s) {
    h ^= c.unicode();
    h *= 0x100000001b3ull;
  }
  return h;
}

// One of `candidates` for the draw `key`, by rendezvous hashing: the one whose stable name
// scores highest with the key. A widget that comes or goes meanwhile (a button enabled while
// a run streams, a field of a panel rebuilt) changes the choice only when it is the chosen
// one, where an index into the list would shift for every widget after it: a replayed
// action list meets the widgets its run met, though its timing differs.
template <class T>
T* chosenOf(const std::vector<T*>& candidates, std::uint64_t key) {
  T* best = nullptr;
  std::uint64_t bestScore = 0;
  for (T* c : candidates) {
    const std::uint64_t score = SplitMix64(key ^ fnv1a(stableName(c))).next();
    if (!best || score > bestScore) best = c, bestScore = score;
  }
  return best;
}

const char* const kTyped[] = {"0.5", "3", "1e-3", "20", "1e308", "-0", "5e-324", "abc", "", "1e999", "-1", "nan",
                              "0,5", "  7 ", "1e-320", "inf", "12345678901234567890"};

struct Action {
  std::string name;
  std::uint64_t arg = 0;
};

class Monkey {
 public:
  Monkey(std::uint64_t seed, const QString& workDir, bool withPresentation)
      : seed_(seed), rng_(seed), dialogRng_(seed ^ 0x9E3779B97F4A7C15ull), work_(workDir),
        withPresentation_(withPresentation) {}

  // The window the user is looking at: a language switch or a close-and-reopen replaces it.
  MainWindow* window() {
    if (!w_ || !w_->isVisible()) {
      w_ = nullptr;
      for (QWidget* top : QApplication::topLevelWidgets())
        if (auto* m = qobject_cast<MainWindow*>(top); m && m->isVisible()) w_ = m;
    }
    return w_;
  }

  void open() {
    auto* w = new MainWindow(MainWindow::Options{/*useSettings=*/true});
    w->setAttribute(Qt::WA_DeleteOnClose);
    w->resize(1280, 800);
    w->show();
    if (auto s = w->savedSessionScenario()) w->setScenario(*s);
    else w->setScenario(shortened(presetScenario("paper-L5-noise-adaptive")));
    w_ = w;
  }

  std::uint64_t draw() { return rng_.next(); }

  // The names of every action, for the random choice and for replay.
  static const std::vector<std::string>& names() {
    static const std::vector<std::string> n = {
        "action", "action", "action", "shortcut", "slider", "slider", "wheel", "wheel", "type", "type", "type",
        "paste", "combo", "combo", "combo", "button", "button", "check", "undoStorm", "language", "presentation",
        "presentationLayout", "map", "map", "mapCell", "bufferSlider", "plotClick", "plotClick", "loadMutated",
        "preset", "unwritableExport", "resize", "resize", "reopen", "speed", "kick", "wait", "wait", "wait"};
    return n;
  }

  // Performs one action on the window; returns false when it could not be performed (no
  // window). `arg` drives every random choice inside it, so a listed action replays.
  bool perform(const Action& a) {
    detail_.clear();
    lastAction_ = QString::fromStdString(a.name);
    if (!withPresentation_ && (a.name == "presentation" || a.name == "presentationLayout")) return true;
    MainWindow* w = window();
    if (!w) return false;
    SplitMix64 r(a.arg);
    auto below = [&r](std::size_t n) { return n == 0 ? std::size_t{0} : static_cast<std::size_t>(r.next() % n); };
    auto pick = [&r](const auto& candidates) { return chosenOf(candidates, r.next()); };
    dialogRng_ = SplitMix64(a.arg ^ 0x9E3779B97F4A7C15ull);  // a dialog the action opens is tended alike
    dialogSteps_ = 0;
    if (a.name == "action") {
      auto actions = usableActions(*w, withPresentation_);
      if (!actions.empty()) {
        QAction* act = pick(actions);
        detail_ = act->text();
        act->trigger();
      }
    } else if (a.name == "shortcut") {
      std::vector<QAction*> withKeys;
      for (QAction* act : usableActions(*w, withPresentation_))
        if (!act->shortcut().isEmpty()) withKeys.push_back(act);
      if (!withKeys.empty()) {
        QAction* act = pick(withKeys);
        detail_ = act->shortcut().toString();
        QTest::keySequence(w, act->shortcut());
      }
    } else if (a.name == "slider") {
      auto sliders = visible<QSlider>(*w);
      if (!sliders.empty()) {
        QPointer<QSlider> s = pick(sliders);  // a step may rebuild the panel
        const int steps = 1 + static_cast<int>(below(6));
        s->setSliderDown(true);  // a drag: pressed, moved a few times, released
        for (int i = 0; i < steps && s; ++i)
          s->setValue(s->minimum() + static_cast<int>(below(static_cast<std::size_t>(s->maximum() - s->minimum()) + 1)));
        if (s) s->setSliderDown(false);
      }
    } else if (a.name == "wheel") {
      auto spins = visible<QAbstractSpinBox>(*w);
      if (!spins.empty()) {
        QAbstractSpinBox* s = pick(spins);
        const int clicks = static_cast<int>(below(7)) - 3;
        const QPoint at = s->rect().center();
        QWheelEvent wheel(at, s->mapToGlobal(at), QPoint(), QPoint(0, 120 * (clicks == 0 ? 1 : clicks)), Qt::NoButton,
                          Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(s, &wheel);
      }
    } else if (a.name == "type") {
      auto edits = visible<QLineEdit>(*w);
      if (!edits.empty()) {
        QPointer<QLineEdit> e = pick(edits);
        const char* typed = kTyped[below(std::size(kTyped))];
        detail_ = QStringLiteral("\"%1\" into %2").arg(QString::fromLatin1(typed), nameOf(e));
        e->setFocus();
        QTest::keyClick(e, Qt::Key_A, Qt::ControlModifier);
        if (e) QTest::keyClicks(e, QString::fromLatin1(typed));
        if (e) QTest::keyClick(e, below(4) == 0 ? Qt::Key_Tab : Qt::Key_Return);
      }
    } else if (a.name == "paste") {  // a megabyte put in at once, as a paste does
      auto edits = visible<QLineEdit>(*w);
      if (!edits.empty()) {
        QPointer<QLineEdit> e = pick(edits);
        detail_ = QStringLiteral("into %1").arg(nameOf(e));
        QGuiApplication::clipboard()->setText(QString(1 << 20, below(2) ? QLatin1Char('9') : QLatin1Char('x')));
        e->setFocus();
        QTest::keyClick(e, Qt::Key_A, Qt::ControlModifier);
        if (e) QTest::keyClick(e, Qt::Key_V, Qt::ControlModifier);
        if (e) QTest::keyClick(e, Qt::Key_Return);
      }
    } else if (a.name == "combo") {
      auto combos = visible<QComboBox>(*w);
      if (!combos.empty()) {
        QComboBox* c = pick(combos);
        static const Qt::Key keys[] = {Qt::Key_Down, Qt::Key_Up, Qt::Key_Home, Qt::Key_End, Qt::Key_PageDown};
        detail_ = nameOf(c);
        c->setFocus();
        QTest::keyClick(c, keys[below(std::size(keys))]);
      }
    } else if (a.name == "button" || a.name == "check") {
      std::vector<QAbstractButton*> buttons;
      for (QAbstractButton* b : visible<QAbstractButton>(*w))
        if (b->isCheckable() == (a.name == "check")) buttons.push_back(b);
      if (!buttons.empty()) {
        QAbstractButton* b = pick(buttons);
        detail_ = QStringLiteral("%1 \"%2\"%3").arg(nameOf(b), b->text(), b->isChecked() ? QStringLiteral(", checked") : QString());
        click(b);
      }
    } else if (a.name == "undoStorm") {
      ParameterHistory* h = w->history();
      const int n = 1 + static_cast<int>(below(25));
      for (int i = 0; i < n && window() == w; ++i) {
        QAction* act = below(3) ? h->undoAction() : h->redoAction();
        if (act->isEnabled()) act->trigger();
        if (below(3) == 0) QTest::qWait(1);
      }
    } else if (a.name == "language") {
      const QStringList codes = languages();
      const QString code = codes[static_cast<int>(below(static_cast<std::size_t>(codes.size())))];
      if (QAction* act = w->findChild<QAction*>(QStringLiteral("language-%1").arg(code))) act->trigger();
    } else if (a.name == "presentation") {
      Presentation* p = w->presentation();
      p->setOn(!p->isOn(), /*fullScreen=*/below(4) == 0);
    } else if (a.name == "presentationLayout") {
      Presentation* p = w->presentation();
      switch (below(4)) {
        case 0: p->setScale(kPresentationScales[below(std::size(kPresentationScales))]); break;
        case 1: p->setPlotsPerScreen(kPlotsPerScreen[below(std::size(kPlotsPerScreen))]); break;
        case 2: p->setPage(static_cast<int>(below(4)) - 1); break;
        default: below(2) ? p->nextPage() : p->previousPage(); break;
      }
    } else if (a.name == "map") {
      MapView* map = w->mapView();
      w->mapDock()->show();
      switch (below(4)) {
        case 0: map->cancel(); break;
        default: {
          static const char* const keys[] = {"buffer_length", "controller.lambda_a", "controller.R", "noise_amplitude",
                                             "cycle_time_s"};
          static const char* const values[][3] = {{"3", "6", "1"}, {"0.2", "1", "0.4"}, {"-1", "1", "1"},
                                                  {"0", "0.001", "0.0005"}, {"0.001", "0.002", "0.0005"}};
          for (int axis = 0; axis < 2; ++axis) {
            const std::size_t k = below(std::size(keys));
            const bool bad = below(6) == 0;  // a refused range: step 0, or low above high
            map->setAxis(axis, QString::fromLatin1(keys[k]), QString::fromLatin1(values[k][bad ? 1 : 0]),
                         QString::fromLatin1(values[k][bad ? 0 : 1]), QString::fromLatin1(values[k][2]));
          }
          map->compute();
          break;
        }
      }
    } else if (a.name == "mapCell") {
      w->mapView()->chooseCell(static_cast<int>(below(4)), static_cast<int>(below(4)));
    } else if (a.name == "bufferSlider") {
      w->bufferDock()->show();
      QSlider* s = w->bufferView()->slider();
      if (s->isEnabled()) s->setValue(s->minimum() + static_cast<int>(below(static_cast<std::size_t>(s->maximum() - s->minimum()) + 1)));
      if (below(3) == 0) w->bufferView()->chooseSide(static_cast<int>(below(4)) - 1);
    } else if (a.name == "plotClick") {
      auto plots = visible<QCustomPlot>(*w);
      if (!plots.empty()) {
        QCustomPlot* p = pick(plots);
        const QPoint at(static_cast<int>(below(static_cast<std::size_t>(std::max(1, p->width())))),
                        static_cast<int>(below(static_cast<std::size_t>(std::max(1, p->height())))));
        switch (below(3)) {
          case 0: click(p, at); break;
          case 1: QTest::mouseDClick(p, Qt::LeftButton, Qt::NoModifier, at); break;
          default: {
            QWheelEvent wheel(at, p->mapToGlobal(at), QPoint(), QPoint(0, below(2) ? 120 : -120), Qt::NoButton,
                              Qt::NoModifier, Qt::NoScrollPhase, false);
            QApplication::sendEvent(p, &wheel);
          }
        }
      }
    } else if (a.name == "loadMutated") {
      loadMutated(*w, r);
    } else if (a.name == "preset") {
      const auto& all = presets();
      const std::string& name = all[below(all.size())].name;
      w->setScenario(below(2) ? shortened(presetScenario(name)) : presetScenario(name), text("preset " + name));
    } else if (a.name == "unwritableExport") {
      const QString dir = QStringLiteral("/proc/fpi-monkey-cannot-write");
      QString error;
      bool wrote = true;
      switch (below(3)) {
        case 0: wrote = w->exportData(dir + QStringLiteral("/run.csv"), &error); break;
        case 1: wrote = w->exportFigures(std::nullopt, ImageFormat::Png, dir, 640, 480, &error); break;
        default: wrote = w->saveScenarioFile(dir + QStringLiteral("/run.json"), &error); break;
      }
      if (wrote || error.isEmpty()) failure_ = QStringLiteral("an export into %1 claimed success or gave no reason").arg(dir);
    } else if (a.name == "resize") {
      w->showNormal();
      w->resize(400 + static_cast<int>(below(3841 - 400)), 300 + static_cast<int>(below(2161 - 300)));
    } else if (a.name == "reopen") {
      w->close();  // saves the session; the window deletes itself
      QTest::qWait(1);
      open();
    } else if (a.name == "speed") {
      static const double speeds[] = {0.0, 0.25, 1.0, 4.0};
      w->setSpeed(speeds[below(std::size(speeds))]);
      if (below(2)) w->startRun();
    } else if (a.name == "kick") {
      w->setSpeed(1.0);
      if (!w->isRunActive()) w->startRun();
      QTest::qWait(static_cast<int>(below(40)));
      if (window() == w) w->kick(static_cast<double>(below(200)) - 100.0, 0.001 * static_cast<double>(1 + below(50)));
    } else if (a.name == "wait") {
      QTest::qWait(static_cast<int>(below(60)));
    } else {
      failure_ = text("unknown action " + a.name);
    }
    return true;
  }

  // The checks after an action. Empty when they hold.
  QString check() {
    if (!failure_.isEmpty()) return failure_;
    // The event loop answers: a queued call's round trip. A modal dialog of the window runs
    // its own loop (the call is answered there as well, but the dialog is what the user sees).
    const bool modal = QApplication::activeModalWidget() != nullptr;
    QElapsedTimer clock;
    clock.start();
    AnswerWatch::instance().begin();
    const qint64 cpu0 = threadCpu_ms();
    const bool answered = eventLoopAnswers();
    const qint64 took = threadCpu_ms() - cpu0, wall = clock.elapsed();
    const QString spent = AnswerWatch::instance().end();
    if (!modal) {
      // After which action, the window then, and what the answer was spent on.
      const QString where = QStringLiteral("after %1%2 (%3 ms of the GUI thread, %4 ms in all), %5; %6")
                                .arg(lastAction_, detail_.isEmpty() ? QString() : QStringLiteral(" \"%1\"").arg(detail_))
                                .arg(took)
                                .arg(wall)
                                .arg(windowState())
                                .arg(spent);
      if (took > maxAnswer_ms_ || maxAnswerAt_.isEmpty()) maxAnswerAt_ = where;
      if (wall > maxAnswerWall_ms_ || maxAnswerWallAt_.isEmpty()) maxAnswerWallAt_ = where;
      maxAnswer_ms_ = std::max(maxAnswer_ms_, took);
      maxAnswerWall_ms_ = std::max(maxAnswerWall_ms_, wall);
    }
    if (!answered) return QStringLiteral("the event loop did not answer within 30 s");
    if (!modal && took > kAnswer_ms)
      return QStringLiteral("the event loop answered after %1 ms of the GUI thread's time, %2 ms in all (at most %3 ms); "
                            "%4; %5")
          .arg(took)
          .arg(wall)
          .arg(kAnswer_ms)
          .arg(windowState())
          .arg(spent);
    const long rss = residentKiB();
    if (rss > maxResident_kB_) {
      const MainWindow* w = window();
      // What the allocator holds for the program, and what it holds free (freed memory that
      // the allocator has not handed back to the system counts as resident too).
      // (A sanitizer's allocator is not glibc's: it says nothing there.)
      const struct mallinfo2 heap = mallinfo2();
      maxResidentAt_ = QStringLiteral("after %1 (action %2), %3, L = %4")
                           .arg(lastAction_)
                           .arg(checks_)
                           .arg(windowState())
                           .arg(w ? w->scenario().bufferLength : 0);
      if (heap.uordblks + heap.fordblks > 0)
        maxResidentAt_ += QStringLiteral("; the heap %1 MB in use, %2 MB free in it, %3 MB mapped apart")
                              .arg(static_cast<qulonglong>(heap.uordblks >> 20))
                              .arg(static_cast<qulonglong>(heap.fordblks >> 20))
                              .arg(static_cast<qulonglong>(heap.hblkhd >> 20));
      maxResident_kB_ = rss;
    }
    if (rss > kMaxResident_kB) return QStringLiteral("resident memory %1 kB (at most %2 kB)").arg(rss).arg(kMaxResident_kB);
    ++checks_;
    if (MainWindow* w = window(); w && !modal) {
      if (QString why = atRest(*w); !why.isEmpty()) return why;
    }
    return {};
  }

  // The run, the plots and the metrics describe the same comparison: as many sides as
  // controllers, each side run with its controller and the window's plant and model. (Its
  // events may differ: a live change grows the run's scenario while it runs.)
  QString atRest(MainWindow& w) {
    if (!w.isRunShown()) return {};  // streaming, or a restart is on its way
    const LiveRun& run = w.liveRun();
    const Comparison& c = w.comparison();
    if (static_cast<std::size_t>(run.sideCount()) != c.variants.size() || c.variants.size() != w.controllers().size())
      return QStringLiteral("%1 sides in the run, %2 in the comparison, %3 controllers")
          .arg(run.sideCount())
          .arg(c.variants.size())
          .arg(w.controllers().size());
    const Comparison expected = comparisonOf(w.scenario(), w.controllers());
    for (int i = 0; i < run.sideCount(); ++i) {
      const Scenario& ran = run.record(i).scenario;
      const Scenario& variant = c.variants[static_cast<std::size_t>(i)].scenario;
      const Scenario& wanted = expected.variants[static_cast<std::size_t>(i)].scenario;
      if (!(ran.controller == variant.controller) || !(variant.controller == wanted.controller))
        return QStringLiteral("side %1 ran another controller than the window shows").arg(i);
      if (!(ran.plant == wanted.plant) || !(ran.model == wanted.model))
        return QStringLiteral("side %1 ran another plant or model than the window's scenario").arg(i);
    }
    ++restChecks_;
    return {};
  }

  // At the end: the window's scenario saved, run headless, gives the window's metrics.
  QString finish() {
    while (QApplication::activeModalWidget()) {
      QApplication::activeModalWidget()->close();
      QTest::qWait(5);
    }
    MainWindow* w = window();
    if (!w) return QStringLiteral("no window is left");
    if (w->presentation()->isOn()) w->presentation()->setOn(false);
    w->setSpeed(0.0);
    w->setPaused(false);
    if (w->scenario().duration_s > 5.0 || costly(w->scenario()) || !w->isRunShown()) {  // a short run the window keeps whole
      Scenario s = w->scenario();
      if (s.duration_s > 5.0 || costly(s)) s = shortened(s);
      if (!w->setScenario(s, QStringLiteral("the monkey's last scenario"))) return QStringLiteral("the last scenario was refused");
    }
    if (!fpi::test::waitForFinishedRun(*w, 0, 120000)) return QStringLiteral("the last run did not finish");
    const QString path = work_ + QStringLiteral("/last.json");
    QString error;
    if (!w->saveScenarioFile(path, &error)) return QStringLiteral("saving the scenario failed: ") + error;
    const Scenario saved = loadScenarioFile(path.toStdString());
    const Comparison c = comparisonOf(saved, w->controllers());
    for (std::size_t i = 0; i < c.variants.size(); ++i) {
      const Metrics headless = runScenario(c.variants[i].scenario, [](const Sample&) {});
      if (!fpi::test::sameMetrics(headless, w->liveRun().metrics(static_cast<int>(i))))
        return QStringLiteral("side %1: the saved scenario run headless gives other metrics than the window shows "
                              "(rms error %2 headless, %3 in the window)")
            .arg(i)
            .arg(headless.rmsError.value_or(qQNaN()), 0, 'g', 17)
            .arg(w->liveRun().metrics(static_cast<int>(i)).rmsError.value_or(qQNaN()), 0, 'g', 17);
    }
    comparedSides_ = static_cast<int>(c.variants.size());
    return {};
  }

  // Dialogs the actions open: a few fields get random values, then the dialog is accepted
  // or closed. A file dialog is always closed (nothing is written where it would point).
  void tendDialogs() {
    if (QWidget* popup = QApplication::activePopupWidget()) popup->close();
    QWidget* modal = QApplication::activeModalWidget();
    if (!modal) return;
    auto* dialog = qobject_cast<QDialog*>(modal);
    if (!dialog || qobject_cast<QFileDialog*>(modal) || dialogSteps_ > 6 || dialogRng_.next() % 3 == 0) {
      modal->close();
      dialogSteps_ = 0;
      return;
    }
    ++dialogSteps_;
    SplitMix64 r(dialogRng_.next());
    auto below = [&r](std::size_t n) { return n == 0 ? std::size_t{0} : static_cast<std::size_t>(r.next() % n); };
    auto pick = [&r](const auto& candidates) { return chosenOf(candidates, r.next()); };
    auto edits = visible<QLineEdit>(*dialog);
    auto spins = visible<QAbstractSpinBox>(*dialog);
    switch (below(4)) {
      case 0:
        if (!edits.empty()) {
          QLineEdit* e = pick(edits);
          e->selectAll();
          e->insert(QString::fromLatin1(kTyped[below(std::size(kTyped))]));
        }
        break;
      case 1:
        if (!spins.empty()) pick(spins)->stepBy(static_cast<int>(below(11)) - 5);
        break;
      case 2:
        if (auto combos = visible<QComboBox>(*dialog); !combos.empty()) {
          QComboBox* c = pick(combos);
          if (c->count() > 0) c->setCurrentIndex(static_cast<int>(below(static_cast<std::size_t>(c->count()))));
        }
        break;
      default:
        // Accepting an export dialog writes into the working directory of the test (the
        // build tree's), under names the dialog proposes: allowed, it is a temporary place.
        if (auto* box = dialog->findChild<QDialogButtonBox*>()) {
          if (QPushButton* ok = box->button(QDialogButtonBox::Ok); ok && ok->isEnabled() && below(2)) ok->click();
          else dialog->reject();
        } else {
          dialog->reject();
        }
        dialogSteps_ = 0;
        break;
    }
  }

  std::uint64_t seed() const { return seed_; }
  const QString& detail() const { return detail_; }  // what the last action chose (an action's text)
  qint64 maxAnswer_ms() const { return maxAnswer_ms_; }
  qint64 maxAnswerWall_ms() const { return maxAnswerWall_ms_; }
  const QString& maxAnswerWallAt() const { return maxAnswerWallAt_; }
  const QString& maxAnswerAt() const { return maxAnswerAt_; }
  // The window now, for the messages: its size, presentation mode, controllers and rows.
  QString windowState() {
    const MainWindow* w = window();
    if (!w) return QStringLiteral("no window");
    return QStringLiteral("the window %1 × %2, presentation %3, %4 controller(s), %5 rows")
        .arg(w->width())
        .arg(w->height())
        .arg(w->presentation()->isOn() ? QStringLiteral("on") : QStringLiteral("off"))
        .arg(w->controllers().size())
        .arg(rowsShown(w));
  }
  long maxResident_kB() const { return maxResident_kB_; }
  const QString& maxResidentAt() const { return maxResidentAt_; }
  int checks() const { return checks_; }
  int restChecks() const { return restChecks_; }
  int comparedSides() const { return comparedSides_; }

 private:
  template <typename T>
  static std::vector<T*> visible(QWidget& root) {
    std::vector<T*> out;
    for (T* widget : root.findChildren<T*>())
      if (widget->isVisible() && widget->isEnabled()) out.push_back(widget);
    return out;
  }

  // Every enabled action of the window but Quit (the monkey closes the window itself,
  // and reopens it).
  static std::vector<QAction*> usableActions(MainWindow& w, bool withPresentation) {
    std::vector<QAction*> out;
    for (QAction* a : w.findChildren<QAction*>())
      if (a->isEnabled() && !a->isSeparator() && !a->menu() && a->objectName() != QLatin1String("quit") &&
          (withPresentation || !isPresentationAction(w, a)))
        out.push_back(a);
    return out;
  }

  // An action of presentation mode: its toggle, its settings' menu and the window's layout menu.
  static bool isPresentationAction(MainWindow& w, QAction* a) {
    Presentation* p = w.presentation();
    if (a == p->toggleAction()) return true;
    for (QObject* o = a; o; o = o->parent())
      if (o == p || o == p->menu() || o == p->windowMenu()) return true;
    for (QObject* o : a->associatedObjects())
      for (QObject* m = o; m; m = m->parent())
        if (m == p->menu() || m == p->windowMenu()) return true;
    return false;
  }

  // A run whose cycles × L is large (L up to 100 000 can be typed in): under ASan 5 s of
  // them take a minute, twice (in the window and headless).
  static constexpr double kEndWork = 2e6;
  static bool costly(const Scenario& s) {
    return static_cast<double>(s.cycleCount()) * (s.bufferLength + 32) > kEndWork;
  }
  static Scenario shortened(Scenario s) {
    s.duration_s = std::min(s.duration_s, 1.0);
    if (costly(s)) s.duration_s = std::max(20.0, kEndWork / (s.bufferLength + 32)) * s.cycleTime_s;
    s.metricsFrom_s = std::min(s.metricsFrom_s, 0.5 * s.duration_s);
    return s;
  }

  // A file of the fuzzing corpus, some bytes changed, loaded as a user would open it: it
  // runs, or it is refused and the window keeps its scenario.
  void loadMutated(MainWindow& w, SplitMix64& r) {
    QDir corpus(QStringLiteral(FPI_FUZZ_CORPUS_DIR));
    const QStringList files = corpus.entryList(QDir::Files);
    if (files.isEmpty()) return;
    QFile in(corpus.filePath(files[static_cast<int>(r.next() % static_cast<std::uint64_t>(files.size()))]));
    if (!in.open(QIODevice::ReadOnly)) return;
    QByteArray bytes = in.readAll().mid(1);  // the corpus' first byte chooses the fuzz target's parser
    const int edits = static_cast<int>(r.next() % 4);
    for (int i = 0; i < edits && !bytes.isEmpty(); ++i) {
      const auto at = static_cast<qsizetype>(r.next() % static_cast<std::uint64_t>(bytes.size()));
      static const char replacements[] = "0123456789.-e{}[]\",:x ";
      bytes[at] = replacements[r.next() % (sizeof replacements - 1)];
    }
    const QString path = work_ + QStringLiteral("/mutated.json");
    QFile out(path);
    if (!out.open(QIODevice::WriteOnly | QIODevice::Truncate)) return;
    out.write(bytes);
    out.close();
    const Scenario before = w.scenario();
    QString error;
    if (!w.openScenarioFile(path, &error)) {
      if (error.isEmpty()) failure_ = QStringLiteral("a refused scenario file gave no reason");
      else if (!(w.scenario() == before)) failure_ = QStringLiteral("a refused scenario file changed the scenario");
    }
  }

  std::uint64_t seed_;
  SplitMix64 rng_;
  // The dialogs' choices: a generator of their own, so that the stream of actions is the
  // seed's whatever the timer that tends them does.
  SplitMix64 dialogRng_;
  QString work_;
  QPointer<MainWindow> w_;
  QString failure_;
  QString detail_;
  bool withPresentation_ = true;
  int dialogSteps_ = 0;
  qint64 maxAnswer_ms_ = 0, maxAnswerWall_ms_ = 0;
  QString maxAnswerWallAt_;  // where the longest answer in all (wall-clock time) came
  QString maxAnswerAt_;  // where the longest answer came, and what it was spent on
  QString lastAction_;   // the name of the action performed last
  long maxResident_kB_ = 0;
  QString maxResidentAt_;  // where the most resident memory was seen
  int checks_ = 0, restChecks_ = 0, comparedSides_ = 0;
};

std::uint64_t envNumber(const char* name, std::uint64_t fallback) {
  const QByteArray v = qgetenv(name);
  bool ok = false;
  const qulonglong n = v.toULongLong(&ok);
  return ok ? n : fallback;
}

// The run's seed: the user's (CTest's n-th seed runs the user's + n − 1), else CTest's, else 1.
std::uint64_t monkeySeed() {
  const std::uint64_t ctest = envNumber("FPI_MONKEY_CTEST_SEED", 0);
  if (qEnvironmentVariableIsSet("FPI_MONKEY_SEED")) return envNumber("FPI_MONKEY_SEED", 1) + (ctest > 0 ? ctest - 1 : 0);
  return ctest > 0 ? ctest : 1;
}
// How long it runs: the user's, else CTest's, else 30 s.
std::uint64_t monkeySeconds() { return envNumber("FPI_MONKEY_SECONDS", envNumber("FPI_MONKEY_CTEST_SECONDS", 30)); }

// Qt's warnings while the monkey acts. Each is taken for a fault found, but the offscreen
// platform's "This plugin does not support …": a flood of "QPen::setWidthF: Setting a pen
// width that is out of range" went unseen in the long runs' logs while the axes' pens
// doubled at every run in presentation mode.
class WarningWatch {
 public:
  WarningWatch() {
    take();
    previous_ = qInstallMessageHandler(&WarningWatch::handle);
  }
  ~WarningWatch() { qInstallMessageHandler(previous_); }
  WarningWatch(const WarningWatch&) = delete;
  WarningWatch& operator=(const WarningWatch&) = delete;
  // The first warning since the last call (empty for none).
  static QString take() {
    const std::lock_guard<std::mutex> lock(mutex_);
    const QString first = first_;
    first_.clear();
    return first;
  }

 private:
  static void handle(QtMsgType type, const QMessageLogContext& context, const QString& message) {
    if (type != QtDebugMsg && type != QtInfoMsg && !message.startsWith(QLatin1String("This plugin does not support"))) {
      const std::lock_guard<std::mutex> lock(mutex_);  // a warning may come from another thread
      if (first_.isEmpty()) first_ = message;
    }
    if (previous_) previous_(type, context, message);
  }
  static inline QtMessageHandler previous_ = nullptr;
  static inline std::mutex mutex_;
  static inline QString first_;
};

std::vector<Action> readReplay(const QString& path) {
  std::vector<Action> list;
  std::ifstream in(path.toStdString());
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    Action a;
    if (fields >> a.name >> a.arg) list.push_back(a);
  }
  return list;
}

}  // namespace

class MonkeyTest : public QObject {
  Q_OBJECT

 public:
  // Qt Test ends a test function after 5 minutes unless told otherwise: a longer monkey
  // gets its seconds and 5 minutes more (for the end: the last run, saved and run again). A
  // replay takes as long as the run it replays, which its list does not say: an hour.
  MonkeyTest() {
    const std::uint64_t seconds =
        qEnvironmentVariableIsSet("FPI_MONKEY_REPLAY") ? 3300 : monkeySeconds();
    if (!qEnvironmentVariableIsSet("QTEST_FUNCTION_TIMEOUT") && seconds > 200)
      qputenv("QTEST_FUNCTION_TIMEOUT", QByteArray::number(static_cast<qulonglong>((seconds + 300) * 1000)));
  }

 private slots:
  void initTestCase();
  void randomActionsKeepTheWindowWhole();
  void presentationModeWithEveryDockAnswersInTime();
  void presentationModeAnswersAtEverySizeScaleAndLayout();
  void waitingPlotsAreDrawnOnePerPassOfTheEventLoop();
  void everyFieldTakesEveryTypedValueWithoutThrowing();
  void aLanguageSwitchAfterReopeningInPresentationModeKeepsTheWindow();
  void anEventDialogOpenWhileItsPanelIsRebuiltGoesCleanly();
  void aPastedMegabyteKeepsTheWindowsWidth();
  void aWindowWithAFloatingPanelAndATypedValueGoesCleanly();
  void aWindowWithItsTuneDialogOpenAndATypedValueGoesCleanly();
  void aRunOfTheLongestBufferHandsOverAfterAFewCycles();
  void presentationModeRunAfterRunKeepsTheAxesPens();
  void aPastedMegabyteInTheTuneDialogIsRefusedInTime();
  void aMapOfManyCellsShowsItsCountAtTheDrawingPace();
  void aResizeWhileThePlotsAreLaidOutWaitsForTheirLayout();

 private:
  void monkeyRun(const std::vector<Action>& replay);

  QTemporaryDir settingsDir_;
  QTemporaryDir workDir_;
};

void MonkeyTest::initTestCase() {
  QVERIFY(fpi::test::isolateSettings(settingsDir_));
  QVERIFY(workDir_.isValid());
}

void MonkeyTest::randomActionsKeepTheWindowWhole() {
  const QString replayPath = qEnvironmentVariable("FPI_MONKEY_REPLAY");
  const std::vector<Action> replay = replayPath.isEmpty() ? std::vector<Action>{} : readReplay(replayPath);
  if (!replayPath.isEmpty()) QVERIFY2(!replay.empty(), qPrintable(QStringLiteral("nothing to replay in ") + replayPath));
  monkeyRun(replay);
}

// Found by the monkey (seed 61, its 73 actions reduced to these 6): presentation mode, then
// an undo storm that starts run after run. The axes' lines and ticks doubled at every run
// until Qt refused their widths ("QPen::setWidthF: Setting a pen width that is out of
// range"), after stroking lines hundreds of pixels wide. The replay fails in the 6 actions
// without the fix (ui/plot_panel.cpp, beginRun), every time it was tried.
void MonkeyTest::presentationModeRunAfterRunKeepsTheAxesPens() {
  monkeyRun({{"presentationLayout", 8303338632334228372ULL}, {"preset", 27049276977905448ULL},
             {"type", 5674754052975208355ULL}, {"presentation", 5300409288433888681ULL},
             {"paste", 685390213783622089ULL}, {"undoStorm", 6740820351308743921ULL}});
}

// The monkey: from the seed, or the actions of `replay` when it is not empty.
void MonkeyTest::monkeyRun(const std::vector<Action>& replay) {
  const std::uint64_t seed = monkeySeed();
  const std::uint64_t maxActions = envNumber("FPI_MONKEY_ACTIONS", 100000);
  const std::uint64_t seconds = monkeySeconds();
  const bool trace = qEnvironmentVariableIsSet("FPI_MONKEY_TRACE");  // each action and its times on stderr

  setLanguage(QStringLiteral("en"));
  // FPI_MONKEY_PRESENTATION=0 leaves presentation mode alone (to look for something else).
  const bool withPresentation = envNumber("FPI_MONKEY_PRESENTATION", 1) != 0;
  const WarningWatch warnings;
  Monkey monkey(seed, workDir_.path(), withPresentation);
  monkey.open();
  // Dialogs opened by an action run their own event loop inside it: this timer tends them.
  QTimer dialogs;
  dialogs.setInterval(15);
  QObject::connect(&dialogs, &QTimer::timeout, [&monkey] { monkey.tendDialogs(); });
  dialogs.start();

  std::vector<Action> done;
  auto report = [&](const QString& why) {
    QString list;
    for (const Action& a : done) list += QStringLiteral("%1 %2\n").arg(text(a.name)).arg(a.arg);
    const QString file = workDir_.path() + QStringLiteral("/../fpi-monkey-seed-%1.actions").arg(seed);
    QFile out(file);
    if (out.open(QIODevice::WriteOnly | QIODevice::Truncate)) out.write(list.toUtf8());
    std::fprintf(stderr, "monkey: seed %llu failed after %zu actions: %s\nmonkey: replay with FPI_MONKEY_REPLAY=%s\n"
                 "monkey: the actions:\n%s",
                 static_cast<unsigned long long>(seed), done.size(), qPrintable(why), qPrintable(file),
                 qPrintable(list));
    workDir_.setAutoRemove(false);
    return why;
  };

  QElapsedTimer clock;
  clock.start();
  const auto& names = Monkey::names();
  for (std::size_t i = 0;; ++i) {
    Action a;
    if (!replay.empty()) {
      if (i >= replay.size()) break;
      a = replay[i];
    } else {
      if (i >= maxActions || clock.elapsed() >= static_cast<qint64>(seconds) * 1000) break;
      a.name = names[monkey.draw() % names.size()];
      a.arg = monkey.draw();
    }
    done.push_back(a);
    QElapsedTimer took;
    took.start();
    try {
      if (!monkey.perform(a)) QFAIL(qPrintable(report(QStringLiteral("no window is left"))));
    } catch (const std::exception& e) {  // an exception that reached the window's caller
      QFAIL(qPrintable(report(QStringLiteral("%1 threw %2").arg(text(a.name), QString::fromUtf8(e.what())))));
    }
    const qint64 perform_ms = took.elapsed();
    QString why = monkey.check();
    if (const QString warned = WarningWatch::take(); why.isEmpty() && !warned.isEmpty())
      why = QStringLiteral("Qt warned: ") + warned;
    if (trace) {
      MainWindow* w = monkey.window();
      std::fprintf(stderr, "monkey: %zu %s %llu %lld ms, then %lld ms; %s %dx%d, presentation %d, %zu controllers, %zu rows\n",
                   i, a.name.c_str(), static_cast<unsigned long long>(a.arg), static_cast<long long>(perform_ms),
                   static_cast<long long>(took.elapsed() - perform_ms), qPrintable(monkey.detail()), w ? w->width() : 0,
                   w ? w->height() : 0, w && w->presentation()->isOn() ? 1 : 0, w ? w->controllers().size() : 0,
                   rowsShown(w));
    }
    if (!why.isEmpty())
      QFAIL(qPrintable(report(monkey.detail().isEmpty() ? why : why + QStringLiteral(" (after %1 \"%2\")").arg(text(a.name), monkey.detail()))));
  }
  dialogs.stop();
  QString end = monkey.finish();
  if (const QString warned = WarningWatch::take(); end.isEmpty() && !warned.isEmpty())
    end = QStringLiteral("Qt warned at the end: ") + warned;
  if (!end.isEmpty()) QFAIL(qPrintable(report(end)));
  std::printf("monkey: seed %llu%s: %zu actions in %lld ms; %d checks after them (%d at rest), the longest answer "
              "of the event loop %lld ms of the GUI thread's time (at most %lld; %lld ms in all), the most resident "
              "memory %ld kB (at most %ld); at the end the saved scenario run headless gave the window's metrics on "
              "%d side(s)\n",
              static_cast<unsigned long long>(seed), withPresentation ? "" : " (without presentation mode)",
              done.size(), static_cast<long long>(clock.elapsed()), monkey.checks(), monkey.restChecks(),
              static_cast<long long>(monkey.maxAnswer_ms()), static_cast<long long>(kAnswer_ms),
              static_cast<long long>(monkey.maxAnswerWall_ms()), monkey.maxResident_kB(), kMaxResident_kB,
              monkey.comparedSides());
  std::printf("monkey: the longest answer came %s\n", qPrintable(monkey.maxAnswerAt()));
  std::printf("monkey: the longest answer in all came %s\n", qPrintable(monkey.maxAnswerWallAt()));
  std::printf("monkey: the most resident memory came %s\n", qPrintable(monkey.maxResidentAt()));
  std::fflush(stdout);
  QVERIFY(monkey.checks() > 0);
  if (replay.empty() && seconds >= 10) QVERIFY(monkey.restChecks() > 0);  // the window was at rest, and checked
  if (MainWindow* w = monkey.window()) w->close();
  QTest::qWait(10);
}

// Found by the monkey (seed 1): presentation mode switched on with three controllers left
// the event loop without an answer for 0.4–2 s: each plot redrew at once at every resize
// while the layout settled (23 redraws of thick curves). Now each redraws once per pass.
void MonkeyTest::presentationModeWithEveryDockAnswersInTime() {
  auto w = fpi::test::makeWindow();
  w->setControllers(kThreeControllers);
  QVERIFY(w->setScenario(presetScenario("paper-L5-noise-adaptive")));
  QVERIFY(fpi::test::waitForFinishedRun(*w));
  w->helpDock()->show();
  w->mapDock()->show();
  w->bufferDock()->show();
  QTest::qWait(50);
  int redraws = 0;
  for (QCustomPlot* p : w->plotPanel()->findChildren<QCustomPlot*>())
    connect(p, &QCustomPlot::afterReplot, this, [&redraws] { ++redraws; });
  for (int round = 0; round < 4; ++round) {
    redraws = 0;
    const qint64 cpu0 = threadCpu_ms();  // the GUI thread's time, as the monkey's checks count it
    w->presentation()->setOn(!w->presentation()->isOn(), /*fullScreen=*/false);
    const qint64 switched = threadCpu_ms() - cpu0;
    QVERIFY(eventLoopAnswers());
    const qint64 answer = threadCpu_ms() - cpu0 - switched;
    std::printf("presentation %s: %lld ms to switch, then %lld ms to answer, %d redraws of the plots\n",
                w->presentation()->isOn() ? "on" : "off", static_cast<long long>(switched),
                static_cast<long long>(answer), redraws);
    QVERIFY2(answer <= kAnswer_ms, qPrintable(QStringLiteral("%1 ms").arg(answer)));
    QVERIFY2(redraws <= 12, qPrintable(QStringLiteral("%1 redraws of 6 plots").arg(redraws)));  // 23 before
  }
}

// Found by the monkey (seeds 81-83): a resize or a layout change of a large window with
// three controllers kept the event loop from answering for 250-320 ms of the GUI thread,
// the time to draw all six plots (QCustomPlot's queued replot, a zero timer per plot, drew
// them all in one pass); seed 74 met the same after the buffer view's cycle marker moved on
// the time plots. The plots that wait are now drawn one per pass: a queued call posted
// again at each of its turns sees at most one drawing between two of its turns (six
// before). Counted, not timed.
void MonkeyTest::waitingPlotsAreDrawnOnePerPassOfTheEventLoop() {
  auto w = fpi::test::makeWindow();
  w->setControllers(kThreeControllers);
  QVERIFY(w->setScenario(presetScenario("paper-L5-noise-adaptive")));
  QVERIFY(fpi::test::waitForFinishedRun(*w));
  QTest::qWait(50);
  int redraws = 0;
  for (QCustomPlot* p : w->findChildren<QCustomPlot*>())
    connect(p, &QCustomPlot::afterReplot, this, [&redraws] { ++redraws; });
  // The drawings after `change`, and the most between two turns of the event loop.
  auto count = [&](const QString& what, const std::function<void()>& change) {
    redraws = 0;
    int seen = 0, most = 0;
    bool stop = false;
    std::function<void()> turn = [&] {
      most = std::max(most, redraws - seen);
      seen = redraws;
      if (!stop) QMetaObject::invokeMethod(qApp, turn, Qt::QueuedConnection);
    };
    QMetaObject::invokeMethod(qApp, turn, Qt::QueuedConnection);
    change();
    QTest::qWait(400);
    stop = true;
    QTest::qWait(20);
    std::printf("%s: %d redraws, at most %d between two turns of the event loop\n", qPrintable(what), redraws, most);
    return std::pair{redraws, most};
  };
  for (const QSize size : {QSize(1920, 1080), QSize(1280, 800), QSize(3840, 2160)}) {
    for (const bool presentation : {false, true}) {
      const auto [drawn, most] = count(QStringLiteral("%1 x %2, presentation %3")
                                           .arg(size.width())
                                           .arg(size.height())
                                           .arg(presentation ? QStringLiteral("on") : QStringLiteral("off")),
                                       [&] {
                                         w->resize(size);
                                         if (presentation) w->presentation()->setOn(true, /*fullScreen=*/false);
                                       });
      if (presentation) {
        w->presentation()->setOn(false);
        QTest::qWait(400);
      }
      QVERIFY2(drawn >= 3, qPrintable(QStringLiteral("%1 redraws").arg(drawn)));  // the plots were drawn
      QVERIFY2(most <= 1, qPrintable(QStringLiteral("%1 drawings in one pass").arg(most)));
    }
  }
  // Seed 74: the buffer view's cycle marker is drawn on the five time plots, and a cycle
  // chosen with its slider redrew them all in one pass.
  w->bufferDock()->show();
  QTest::qWait(200);
  QSlider* slider = w->bufferView()->slider();
  QVERIFY(slider->maximum() > 10);
  for (const int value : {slider->maximum() / 3, slider->maximum() / 2, 10}) {
    const auto [drawn, most] = count(QStringLiteral("the buffer view's cycle %1").arg(value), [&] { slider->setValue(value); });
    QVERIFY2(drawn >= 5, qPrintable(QStringLiteral("%1 redraws").arg(drawn)));  // the view and the time plots
    QVERIFY2(most <= 1, qPrintable(QStringLiteral("%1 drawings in one pass").arg(most)));
  }
}

// Found by the monkey (seed 3): presentation mode switched on with three controllers and a
// finished run of 10 000 rows, in a window of 1280 × 800, left the GUI thread busy for about
// a second. Every size the monkey uses, every scale and every number of plots to a page.
void MonkeyTest::presentationModeAnswersAtEverySizeScaleAndLayout() {
  auto w = fpi::test::makeWindow();
  w->setControllers(kThreeControllers);
  QVERIFY(w->setScenario(presetScenario("paper-L5-noise-adaptive")));
  QVERIFY(fpi::test::waitForFinishedRun(*w));
  auto answer = [] {
    const qint64 cpu0 = threadCpu_ms();
    return eventLoopAnswers() ? threadCpu_ms() - cpu0 : qint64{30000};
  };
  qint64 worst = 0;
  QString worstAt;
#if defined(FPI_TEST_ASAN) || defined(FPI_TEST_TSAN)
  // Under a sanitizer the drawing is Qt's (not instrumented) and the answers are bound loosely:
  // the smallest and the largest size walk every path.
  const QSize sizes[] = {{400, 300}, {3840, 2160}};
#else
  const QSize sizes[] = {{1280, 800}, {894, 800}, {1920, 1080}, {400, 300}, {3812, 1047}, {3840, 2160}};
#endif
  for (const QSize& size : sizes) {
    w->resize(size);
    static_cast<void>(answer());
    for (double scale : fpi::ui::kPresentationScales) {
      for (int n : fpi::ui::kPlotsPerScreen) {
        w->presentation()->setScale(scale);
        w->presentation()->setPlotsPerScreen(n);
        const qint64 cpu0 = threadCpu_ms();
        w->presentation()->setOn(true, /*fullScreen=*/false);
        const qint64 on = threadCpu_ms() - cpu0 + answer();
        const qint64 cpu1 = threadCpu_ms();
        w->presentation()->setOn(false);
        const qint64 off = threadCpu_ms() - cpu1 + answer();
        const QString at = QStringLiteral("%1 x %2, scale %3, %4 plot(s)").arg(size.width()).arg(size.height()).arg(scale).arg(n);
        std::printf("presentation at %s: on %lld ms, off %lld ms of the GUI thread\n", qPrintable(at),
                    static_cast<long long>(on), static_cast<long long>(off));
        if (std::max(on, off) > worst) {
          worst = std::max(on, off);
          worstAt = at;
        }
      }
    }
  }
  std::fflush(stdout);
  QVERIFY2(worst <= kAnswer_ms, qPrintable(QStringLiteral("%1 ms at %2").arg(worst).arg(worstAt)));
}

// Found by the monkey (seeds 3 and 21): a value typed into one of the window's fields threw
// std::bad_alloc out of the window's code. Every field the monkey reaches (the panel, the
// map, the buffer view, the help) takes every value it types, and no exception leaves.
void MonkeyTest::everyFieldTakesEveryTypedValueWithoutThrowing() {
  auto w = fpi::test::makeWindow();
  QVERIFY(w->setScenario(presetScenario("beyond-mass-jump")));  // with an event: its editor has a row
  QVERIFY(fpi::test::waitForFinishedRun(*w));
  w->mapDock()->show();
  w->bufferDock()->show();
  w->helpDock()->show();
  QAction* tune = w->findChild<QAction*>(QStringLiteral("tuneAction"));
  QVERIFY(tune);
  tune->trigger();  // Tools ▸ Tune…: its boxes as well
  QTest::qWait(20);
  auto fields = [&w] {
    QStringList names;
    for (QLineEdit* e : w->findChildren<QLineEdit*>())
      if (e->isVisible() && e->isEnabled()) names.push_back(nameOf(e));
    names.removeDuplicates();
    return names;
  };
  const QStringList names = fields();
  QVERIFY(names.size() >= 10);
  int typed = 0;
  for (const QString& name : names) {
    for (const char* value : kTyped) {
      QLineEdit* edit = nullptr;
      for (QLineEdit* e : w->findChildren<QLineEdit*>())
        if (e->isVisible() && e->isEnabled() && nameOf(e) == name) edit = e;
      if (!edit) continue;  // gone with a rebuilt panel: the next value finds the new one
      QPointer<QLineEdit> e = edit;
      if (qEnvironmentVariableIsSet("FPI_MONKEY_TRACE")) std::fprintf(stderr, "typing \"%s\" into %s\n", value, qPrintable(name));
      try {
        e->setFocus();
        QTest::keyClick(e, Qt::Key_A, Qt::ControlModifier);
        if (e) QTest::keyClicks(e, QString::fromLatin1(value));
        if (e) QTest::keyClick(e, Qt::Key_Return);
        QTest::qWait(1);
      } catch (const std::exception& x) {
        QFAIL(qPrintable(QStringLiteral("\"%1\" typed into %2 threw %3").arg(QString::fromLatin1(value), name,
                                                                              QString::fromUtf8(x.what()))));
      }
      ++typed;
    }
  }
  std::printf("%d values typed into %lld fields\n", typed, static_cast<long long>(names.size()));
  QVERIFY(typed >= 10 * static_cast<int>(std::size(kTyped)));
}

// Found by the monkey (seeds 13 and 21, five-minute runs; the same under ASan): a window
// opened again in full-screen presentation mode with floating docks, then switched to the
// other language, crashed in Qt's layout when the new window was shown (it took the old
// window's geometry and state on top of its settings). The crash needs more of the monkey's
// history than this test replays; the test walks the path, with and without settings.
void MonkeyTest::aLanguageSwitchAfterReopeningInPresentationModeKeepsTheWindow() {
  {
    auto w = fpi::test::makeWindow();  // without settings: the state is carried over
    QVERIFY(w->setScenario(presetScenario("paper-L5-adaptive")));
    QVERIFY(fpi::test::waitForFinishedRun(*w));
    for (QDockWidget* d : w->findChildren<QDockWidget*>()) d->setFloating(true);
    w->presentation()->setOn(true, /*fullScreen=*/true);
    QTest::qWait(20);
    MainWindow* fresh = fpi::ui::switchLanguage(w.get(), QStringLiteral("hu"));  // closes w (not deleted: no WA_DeleteOnClose)
    QVERIFY(fresh && fresh != w.get());
    QVERIFY(fresh->presentation()->isOn());
    QVERIFY(fresh->presentation()->isFullScreen());
    QTest::qWait(20);
    delete fresh;
    w.reset();
    setLanguage(QStringLiteral("en"));
  }
  setLanguage(QStringLiteral("en"));
  auto open = [] {
    auto* w = new MainWindow(MainWindow::Options{/*useSettings=*/true});
    w->setAttribute(Qt::WA_DeleteOnClose);
    w->resize(1280, 800);
    w->show();
    if (auto s = w->savedSessionScenario()) w->setScenario(*s);
    else w->setScenario(presetScenario("paper-L5-noise-adaptive"));
    return w;
  };
  QPointer<MainWindow> w = open();
  QVERIFY(fpi::test::waitForFinishedRun(*w));
  w->mapDock()->show();
  for (QDockWidget* d : w->findChildren<QDockWidget*>()) d->setFloating(true);
  w->presentation()->setOn(true, /*fullScreen=*/true);
  QTest::qWait(50);
  w->close();  // saves the session, presentation mode on
  QTest::qWait(10);
  QVERIFY(!w);
  w = open();
  QVERIFY(fpi::test::waitForFinishedRun(*w));
  QTest::qWait(50);
  QAction* hungarian = w->findChild<QAction*>(QStringLiteral("language-hu"));
  QVERIFY(hungarian);
  hungarian->trigger();
  QTest::qWait(50);
  MainWindow* fresh = nullptr;
  for (QWidget* top : QApplication::topLevelWidgets())
    if (auto* m = qobject_cast<MainWindow*>(top); m && m->isVisible()) fresh = m;
  QVERIFY(fresh);
  QVERIFY(fresh->width() > 0);
  fresh->close();
  QTest::qWait(10);
  setLanguage(QStringLiteral("en"));
}

// Found by the monkey (seed 51): the event editor's dialog ran its own event loop, the
// parameter panel was rebuilt meanwhile (another kind of plant) and went with deleteLater,
// which that loop carried out; the editor deleted its dialog, which lived on the stack of
// editInDialog and was deleted again there (free(): invalid pointer).
void MonkeyTest::anEventDialogOpenWhileItsPanelIsRebuiltGoesCleanly() {
  auto w = fpi::test::makeWindow();
  QVERIFY(w->setScenario(presetScenario("beyond-mass-jump")));
  QVERIFY(fpi::test::waitForFinishedRun(*w));
  auto* add = w->findChild<QToolButton*>(QStringLiteral("addEvent"));
  QVERIFY(add && add->isVisible());
  QPointer<QWidget> editor = add->parentWidget();
  bool rebuilt = false;
  QTimer::singleShot(50, w.get(), [&] {  // inside the dialog's event loop
    QVERIFY(QApplication::activeModalWidget() != nullptr);
    rebuilt = w->setScenario(presetScenario("beyond-duffing"));  // another plant kind: a new panel
    QTimer::singleShot(100, [] {
      if (QWidget* modal = QApplication::activeModalWidget()) modal->close();
    });
  });
  add->click();  // returns when the dialog's loop ends
  QVERIFY(rebuilt);
  QTest::qWait(20);
  QVERIFY(!editor);  // the old panel, and the editor in it, went
  QVERIFY(w->findChild<QToolButton*>(QStringLiteral("addEvent")) == nullptr ||
          w->findChild<QToolButton*>(QStringLiteral("addEvent")) != add);
}

// Found by the monkey (seed 2): a megabyte pasted into a field of the stability map was
// refused with a message that named it whole, and its label made the window 232 946 px wide.
void MonkeyTest::aPastedMegabyteKeepsTheWindowsWidth() {
  auto w = fpi::test::makeWindow();
  QVERIFY(w->setScenario(presetScenario("paper-L5-adaptive")));
  QVERIFY(fpi::test::waitForFinishedRun(*w));
  w->mapDock()->show();
  QTest::qWait(20);
  QLineEdit* edit = nullptr;
  for (QLineEdit* e : w->mapView()->findChildren<QLineEdit*>())
    if (e->isVisible()) edit = e;
  QVERIFY(edit);
  QGuiApplication::clipboard()->setText(QString(1 << 20, QLatin1Char('9')));
  edit->setFocus();
  QTest::keyClick(edit, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClick(edit, Qt::Key_V, Qt::ControlModifier);
  QVERIFY(edit->text().size() >= 32767);  // a line edit keeps 32767 characters at most
  QTest::keyClick(edit, Qt::Key_Return);  // computes the map: refused, naming the value
  QTest::qWait(50);
  QCOMPARE(w->width(), 1280);
  QVERIFY2(w->minimumSizeHint().width() < 1280, qPrintable(QString::number(w->minimumSizeHint().width())));
}

// Found by the monkey (seed 3): a window deleted with its parameter panel floating and a
// value typed but not yet entered: the closing dock hid the spin box, which reported the
// value to the window's debounce timer, already destroyed (std::bad_alloc here; a
// use-after-free under ASan).
void MonkeyTest::aWindowWithAFloatingPanelAndATypedValueGoesCleanly() {
  auto w = fpi::test::makeWindow();
  QVERIFY(w->setScenario(presetScenario("paper-L5-adaptive")));
  QVERIFY(fpi::test::waitForFinishedRun(*w));
  auto* dock = w->findChild<QDockWidget*>(QStringLiteral("parameterDock"));
  QVERIFY(dock);
  dock->setFloating(true);
  QTest::qWait(20);
  auto* spin = w->findChild<QAbstractSpinBox*>(QStringLiteral("controller.lambda_a"));
  QVERIFY(spin);
  auto* edit = spin->findChild<QLineEdit*>();
  QVERIFY(edit);
  edit->setFocus();
  QTest::keyClick(edit, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(edit, QStringLiteral("0.7"));  // typed, not entered
  QPointer<QAbstractSpinBox> alive(spin);
  w.reset();
  QVERIFY(!alive);
  QTest::qWait(10);
}

// Found by the monkey (seed 22, a 10-minute run): the same with Tools ▸ Tune… open and a
// value typed into one of its boxes: ~QDialog hid the box after the dialog's members were
// gone, and the box's report reached the dialog (std::bad_alloc there; under UBSan, where
// .ci/run runs this test, it fails at once without the fix: a member called on a dead object).
void MonkeyTest::aWindowWithItsTuneDialogOpenAndATypedValueGoesCleanly() {
  auto w = fpi::test::makeWindow();
  QVERIFY(w->setScenario(presetScenario("paper-L5-adaptive")));
  QVERIFY(fpi::test::waitForFinishedRun(*w));
  QDialog* dialog = openTuneDialog(*w);
  QVERIFY(dialog);
  QLineEdit* edit = nullptr;
  for (QAbstractSpinBox* spin : dialog->findChildren<QAbstractSpinBox*>())
    if (spin->isVisible() && spin->isEnabled()) {
      edit = spin->findChild<QLineEdit*>();
      break;
    }
  QVERIFY(edit);
  edit->setFocus();
  QTest::keyClick(edit, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(edit, QStringLiteral("0.75"));  // typed, not entered
  QPointer<QDialog> alive(dialog);
  w.reset();
  QVERIFY(!alive);
  QTest::qWait(10);
}

// Found by the monkey (seed 76): a megabyte pasted into the values of a variant row of the
// Tune dialog (a line edit keeps 32 767 of its characters), then a key chosen for the row:
// the refusal named the value whole, and laying out its word-wrapped label took the GUI
// thread 2-3 s. The refusal now shortens long words, as the window's other messages do.
void MonkeyTest::aPastedMegabyteInTheTuneDialogIsRefusedInTime() {
  auto w = fpi::test::makeWindow(QSize(2177, 869));
  QVERIFY(w->setScenario(presetScenario("paper-L5-adaptive")));
  QVERIFY(fpi::test::waitForFinishedRun(*w));
  QVERIFY(openTuneDialog(*w));
  auto* values = w->findChild<QLineEdit*>(QStringLiteral("tune/over/0/values"));
  auto* key = w->findChild<QComboBox*>(QStringLiteral("tune/over/0/key"));
  auto* error = w->findChild<QLabel*>(QStringLiteral("tune/error"));
  QVERIFY(values && key && error);
  QCheckBox* use = nullptr;  // a parameter to tune, so that the variants are checked
  for (QCheckBox* c : values->window()->findChildren<QCheckBox*>())
    if (c->isVisible() && !use) use = c;
  QVERIFY(use);
  if (!use->isChecked()) use->click();
  QGuiApplication::clipboard()->setText(QString(1 << 20, QLatin1Char('9')));
  values->setFocus();
  QTest::keyClick(values, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClick(values, Qt::Key_V, Qt::ControlModifier);
  QVERIFY(values->text().size() >= 32767);
  QTest::qWait(20);
  const qint64 cpu0 = threadCpu_ms();
  key->setFocus();
  // A key for the row that is not tuned (the fourth): the variants are checked, and refused
  // (the value is no number).
  for (int d = 0; d < 4; ++d) QTest::keyClick(key, Qt::Key_Down);
  QVERIFY(eventLoopAnswers());
  const qint64 took = threadCpu_ms() - cpu0;
  QVERIFY(error->isVisible());
  QVERIFY2(error->text().contains(QStringLiteral("999…999")), qPrintable(error->text().left(200)));
  QVERIFY2(error->text().size() < 1000, qPrintable(QString::number(error->text().size())));
  // The monkey's bound (CTest's: 500 ms, 2 s under a sanitizer); the refusal costs a few ms.
  QVERIFY2(took <= kAnswer_ms, qPrintable(QStringLiteral("%1 ms").arg(took)));
}

// Found by the monkey (seed 1, under ASan + UBSan): the largest buffer length typed in
// (L = 100 000), then a close, which waited 23 s for the worker's chunk of 4096 cycles to
// end. A chunk's work is now bounded: its rows are handed over after a few cycles, and a
// cancel or a close is answered as soon. (Without the fix the first hand-over holds 4096 rows.)
void MonkeyTest::aRunOfTheLongestBufferHandsOverAfterAFewCycles() {
  Scenario s = presetScenario("paper-L5-adaptive");
  s.bufferLength = kMaxBufferLength;
  RunWorker worker;
  const std::uint64_t generation = worker.start({s}, 0.0);
  std::size_t first = 0;
  QElapsedTimer clock;
  clock.start();
  while (first == 0 && clock.elapsed() < 120000) {
    const RunBatch batch = worker.take();
    if (batch.generation == generation && !batch.rows.empty()) first = batch.rows[0].size();
    if (first == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  worker.cancel();
  std::printf("the first hand-over of a run with L = %d: %zu rows\n", s.bufferLength, first);
  QVERIFY(first > 0);
  QVERIFY2(first < 4096, qPrintable(QStringLiteral("%1 rows in the first hand-over").arg(first)));
}

// Found by the monkey (seed 112, 258 ms of the GUI thread, in a window 3563 px wide): each
// cell of a stability map being computed reported its progress with a queued call that
// repainted the map's bar, and cells that end in a few hundred cycles come faster than the
// GUI thread repaints: 1907 repaints of the bar (214 ms) came before the event loop's answer.
// The bar now shows the count the job keeps, read at each drawing of the finished cells
// (every 33 ms at most): it changes no more often than that timer fires. (Before: once a
// cell, 2500 changes.)
void MonkeyTest::aMapOfManyCellsShowsItsCountAtTheDrawingPace() {
  auto w = fpi::test::makeWindow(QSize(1600, 900));
  // Up to 10 000 cycles a cell (a large λa or L diverges within a few hundred): the timer
  // fires while the map is computed.
  QVERIFY(w->setScenario(presetScenario("paper-L5-adaptive")));
  QVERIFY(fpi::test::waitForFinishedRun(*w));
  w->mapDock()->show();
  MapView* map = w->mapView();
  map->setAxis(0, QStringLiteral("buffer_length"), QStringLiteral("3"), QStringLiteral("52"), QStringLiteral("1"));
  map->setAxis(1, QStringLiteral("controller.lambda_a"), QStringLiteral("0.02"), QStringLiteral("1"),
               QStringLiteral("0.02"));
  QTimer* drawing = nullptr;  // the map's one timer of its own: the drawing of finished cells
  for (QTimer* t : map->findChildren<QTimer*>(Qt::FindDirectChildrenOnly))
    if (t->interval() == kProgressiveDrawMs) drawing = t;
  QVERIFY(drawing);
  int ticks = 0, changes = 0;
  connect(drawing, &QTimer::timeout, map, [&ticks] { ++ticks; });
  connect(map->progressBar(), &QProgressBar::valueChanged, map, [&changes] { ++changes; });
  QSignalSpy computed(map, &MapView::computed);
  QVERIFY(map->compute());
  QCOMPARE(map->progressBar()->maximum(), 2500);
  QVERIFY(computed.wait(120000));
  QCOMPARE(map->result().completed, std::size_t{2500});
  QCOMPARE(map->progressBar()->value(), 2500);
  std::printf("a map of 2500 cells of up to 10 000 cycles: the bar changed %d times, the drawing timer fired %d times\n", changes,
              ticks);
  // One change a tick at most, and the last count when the map is done.
  QVERIFY2(changes <= ticks + 1, qPrintable(QStringLiteral("%1 changes, %2 ticks").arg(changes).arg(ticks)));
}

// Found by the monkey (seeds 115 and 117, two at a time: a crash in QGridLayout::addWidget
// from PlotPanel::relayout, after presentation mode's page or layout changed). Showing a
// cell activates the layouts above it; when that resized the plots' grid, Auto decided
// again inside the relayout under way, deleted the layout it was filling and hid the cells
// it was placing, and the outer relayout went on with the deleted layout. Here the panel is
// resized whenever a plot is shown, as such an activation can do: the decision then waits
// for the relayout's end, and the cells shown are the ones the last decision laid out.
void MonkeyTest::aResizeWhileThePlotsAreLaidOutWaitsForTheirLayout() {
  auto w = fpi::test::makeWindow(QSize(1600, 1000));
  PlotPanel* panel = w->plotPanel();
  QVERIFY(panel->perScreen() == PlotPanel::kAutoPerScreen);
  w->presentation()->setPlotsPerScreen(1);
  QTest::qWait(20);
  QCOMPARE(panel->shownCells().size(), qsizetype{1});

  // While a plot is being shown, the panel takes another size (within a resize's own
  // handling, which a layout's activation does). Each shown plot alternates the size.
  class Squeeze final : public QObject {
   public:
    explicit Squeeze(PlotPanel* panel) : panel_(panel) {}
    int resizes = 0;
   protected:
    bool eventFilter(QObject*, QEvent* event) override {
      if (event->type() == QEvent::Show && resizes < 20) {
        ++resizes;
        panel_->resize(resizes % 2 ? QSize(560, 420) : QSize(1500, 900));
      }
      return false;
    }
   private:
    PlotPanel* panel_;
  } squeeze(panel);
  for (const QString& name : panel->cellNames())
    if (QWidget* cell = panel->cell(name)) cell->installEventFilter(&squeeze);
  w->presentation()->setPlotsPerScreen(PlotPanel::kAutoPerScreen);  // all six may show again
  QVERIFY(eventLoopAnswers());
  QTest::qWait(50);
  for (const QString& name : panel->cellNames())
    if (QWidget* cell = panel->cell(name)) cell->removeEventFilter(&squeeze);
  QVERIFY2(squeeze.resizes > 0, "no plot was shown");
  std::printf("the panel was resized %d times while its plots were shown\n", squeeze.resizes);

  // Every cell on screen is in the grid's layout, and as many as the page holds.
  const QStringList shown = panel->shownCells();
  QVERIFY(!shown.isEmpty());
  QVERIFY2(shown.size() <= panel->shownPerScreen(),
           qPrintable(QStringLiteral("%1 cells shown, %2 a page").arg(shown.size()).arg(panel->shownPerScreen())));
  for (const QString& name : shown) {
    QWidget* cell = panel->cell(name);
    QLayout* grid = cell->parentWidget() ? cell->parentWidget()->layout() : nullptr;
    QVERIFY2(grid && grid->indexOf(cell) >= 0, qPrintable(name + QStringLiteral(" is shown outside the layout")));
  }
  // And Auto's choice holds for the size the panel has now: deciding again changes nothing.
  const int n = panel->shownPerScreen();
  const QStringList before = shown;
  w->resize(w->size() + QSize(1, 0));
  w->resize(w->size() - QSize(1, 0));
  QVERIFY(eventLoopAnswers());
  QCOMPARE(panel->shownPerScreen(), n);
  QCOMPARE(panel->shownCells(), before);
}

QTEST_MAIN(MonkeyTest)
#include "test_monkey.moc"
