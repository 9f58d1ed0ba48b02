// GUI-side figures (issue 4): headless export of a default run, replot time of the six
// plots by points per plot, the time from a parameter change in the window to the fully
// re-plotted new run, and the longest event-loop gap while the window streams long runs.
// Offscreen; these print figures and are not pass/fail tests.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <QApplication>
#include <QElapsedTimer>
#include <QSlider>
#include <QTemporaryDir>
#include <QTimer>

#include <qcustomplot.h>

#include "app/cli.h"
#include "app/run_export.h"
#include "core/presets.h"
#include "core/recording.h"
#include "core/run.h"
#include "ui/figures.h"
#include "ui/main_window.h"
#include "ui/parameter_panel.h"

namespace {

using namespace fpi;

// Lets the event loop run until `done` holds or `timeout_ms` passed.
template <typename Done>
bool spinUntil(Done done, int timeout_ms = 120000) {
  QElapsedTimer clock;
  clock.start();
  while (!done()) {
    if (clock.elapsed() > timeout_ms) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
  }
  return true;
}

// The longest interval between two ticks of a 1 ms timer: how long the GUI thread kept
// the event loop from running.
class GapMeter {
 public:
  GapMeter() {
    timer_.setInterval(1);
    timer_.setTimerType(Qt::PreciseTimer);
    QObject::connect(&timer_, &QTimer::timeout, [this] {
      const qint64 now = clock_.nsecsElapsed();
      if (last_ >= 0) {
        max_ns_ = std::max(max_ns_, now - last_);
        gaps_.push_back(now - last_);
      }
      last_ = now;
    });
  }
  void start() {
    gaps_.clear();
    max_ns_ = 0;
    last_ = -1;
    clock_.start();
    timer_.start();
  }
  double stop_ms() {
    timer_.stop();
    return max_ns_ / 1e6;
  }
  // The q-quantile of the gaps (ms), and how many exceeded `ms`.
  double quantile_ms(double q) {
    if (gaps_.empty()) return 0;
    std::vector<qint64> g = gaps_;
    const auto k = static_cast<std::size_t>(q * static_cast<double>(g.size() - 1));
    std::nth_element(g.begin(), g.begin() + static_cast<std::ptrdiff_t>(k), g.end());
    return g[k] / 1e6;
  }
  int over(double ms) const {
    return static_cast<int>(std::count_if(gaps_.begin(), gaps_.end(), [&](qint64 g) { return g > ms * 1e6; }));
  }

 private:
  QTimer timer_;
  QElapsedTimer clock_;
  qint64 last_ = -1, max_ns_ = 0;
  std::vector<qint64> gaps_;
};

// (a) fpisim --headless of the default run: trajectory.csv, metrics.json, scenario.json
// and the six PNGs.
void BM_HeadlessExportDefaultRun(benchmark::State& state) {
  QTemporaryDir dir;
  app::Options o;
  o.mode = app::Mode::Headless;
  o.formats = {};
  o.formats.csv = o.formats.json = o.formats.png = true;
  const Scenario s;
  for (auto _ : state) {
    auto run = app::exportRun(s, dir.path().toStdString(), o, QStringLiteral("adaptive"));
    benchmark::DoNotOptimize(run);
  }
  state.SetLabel("csv + json + 6 png, 10 000 cycles");
}
BENCHMARK(BM_HeadlessExportDefaultRun)->Unit(benchmark::kMillisecond)->UseRealTime();

// A real run of `cycles` cycles of the default scenario (δt = 1 ms).
const RunRecord& realRun(std::int64_t cycles) {
  static std::map<std::int64_t, std::unique_ptr<RunRecord>> cache;
  auto& slot = cache[cycles];
  if (!slot) {
    slot = std::make_unique<RunRecord>();
    slot->scenario.duration_s = static_cast<double>(cycles) * slot->scenario.cycleTime_s;
    slot->recording.reserve(static_cast<std::size_t>(cycles));
    const Metrics m = runScenario(slot->scenario, [&](const Sample& r) { slot->recording.append(r); });
    slot->outcome = m.outcome;
  }
  return *slot;
}

// (b) One full replot of the six plots (as the window's live plots: pen width 1, each
// plot 620 × 240 px, the size it has in a 1280 × 800 window), every plot holding `points`
// rows of a real run.
void BM_ReplotSixPlots(benchmark::State& state) {
  const RunRecord& run = realRun(state.range(0));
  std::vector<std::unique_ptr<QCustomPlot>> plots;
  for (ui::Figure f : ui::kFigures) {
    auto plot = std::make_unique<QCustomPlot>();
    plot->setAttribute(Qt::WA_DontShowOnScreen);
    plot->resize(620, 240);
    plot->show();
    ui::setupFigure(*plot, f, {QStringLiteral("adaptive")});
    ui::setFigureData(*plot, f, 0, run);
    plot->replot(QCustomPlot::rpImmediateRefresh);
    plots.push_back(std::move(plot));
  }
  QCoreApplication::processEvents();
  std::vector<double> perPlot(plots.size(), 0.0);
  for (auto _ : state) {
    for (std::size_t i = 0; i < plots.size(); ++i) {
      QElapsedTimer t;
      t.start();
      plots[i]->replot(QCustomPlot::rpImmediateRefresh);
      perPlot[i] += t.nsecsElapsed() / 1e6;
    }
  }
  for (std::size_t i = 0; i < plots.size(); ++i)
    state.counters[std::string(ui::figureName(ui::kFigures[i]))] =
        benchmark::Counter(perPlot[i] / static_cast<double>(state.iterations()));  // ms per replot
  state.SetLabel(std::to_string(state.range(0)) + " points per plot; counters: ms per plot");
}
BENCHMARK(BM_ReplotSixPlots)->ArgName("points")->Arg(10'000)->Arg(100'000)->Arg(1'000'000)
    ->Unit(benchmark::kMillisecond)->UseRealTime();

struct WindowRun {
  std::unique_ptr<ui::MainWindow> window;
  explicit WindowRun(QSize size = QSize(1280, 800)) {
    window = std::make_unique<ui::MainWindow>(ui::MainWindow::Options{/*useSettings=*/false});
    window->setAttribute(Qt::WA_DontShowOnScreen);
    window->resize(size);
    window->show();
    QCoreApplication::processEvents();
  }
};

// (c) From a parameter change (the L slider moved programmatically) to the new run of
// the default preset fully re-plotted (runFinished). The time measured starts when the
// debounced change starts the run (runStarted); the debounce is reported apart.
void BM_ParameterChangeToReplot(benchmark::State& state) {
  WindowRun w;
  auto& win = *w.window;
  win.setScenario(presetScenario("paper-L5-adaptive"));
  if (!spinUntil([&] { return win.isRunShown(); })) state.SkipWithError("the first run did not finish");
  auto* slider = win.findChild<QSlider*>(QStringLiteral("buffer_length/slider"));
  if (!slider) {
    state.SkipWithError("no L slider");
    return;
  }
  QElapsedTimer clock;
  qint64 started_ns = 0, finished_ns = 0;
  QObject::connect(&win, &ui::MainWindow::runStarted, [&] { started_ns = clock.nsecsElapsed(); });
  QObject::connect(&win, &ui::MainWindow::runFinished, [&] { finished_ns = clock.nsecsElapsed(); });
  double debounce_ms = 0, total_ms = 0;
  int value = slider->value();
  for (auto _ : state) {
    value = value == 5 ? 6 : 5;
    started_ns = finished_ns = 0;
    clock.start();
    slider->setValue(value);
    if (!spinUntil([&] { return finished_ns > 0 && win.isRunShown(); })) {
      state.SkipWithError("the run did not finish");
      break;
    }
    const double run_ms = (finished_ns - started_ns) / 1e6;
    state.SetIterationTime(run_ms / 1e3);
    debounce_ms += started_ns / 1e6;
    total_ms += finished_ns / 1e6;
  }
  const double n = static_cast<double>(std::max<benchmark::IterationCount>(state.iterations(), 1));
  state.counters["debounce_ms"] = debounce_ms / n;
  state.counters["change_to_shown_ms"] = total_ms / n;
  state.SetLabel("time: runStarted -> runFinished (10 000 cycles, δt = 1 ms)");
}
BENCHMARK(BM_ParameterChangeToReplot)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(20);

// The longest event-loop gap while the window streams a long run as fast as possible to
// its end, and the wall time to the fully shown run. Arguments: cycle time in µs,
// duration in s, twin ("both") mode.
void BM_WindowStreamingGap(benchmark::State& state) {
  WindowRun w;
  auto& win = *w.window;
  Scenario s = presetScenario("paper-L5-adaptive");
  s.cycleTime_s = static_cast<double>(state.range(0)) * 1e-6;
  s.duration_s = static_cast<double>(state.range(1));
  if (state.range(2)) win.setControllers(kTwinChoices);
  GapMeter gaps;
  double worst_ms = 0, streaming_ms = 0, p99_ms = 0;
  int over50 = 0;
  std::size_t kept = 0;
  for (auto _ : state) {
    QElapsedTimer clock;
    clock.start();
    gaps.start();
    const std::uint64_t before = win.liveRun().generation();
    if (!win.setScenario(s)) {
      state.SkipWithError("the window refused the scenario");
      break;
    }
    if (!spinUntil([&] { return win.liveRun().generation() > before && win.isRunShown(); }, 600000)) {
      state.SkipWithError("the run did not finish");
      break;
    }
    worst_ms = std::max(worst_ms, gaps.stop_ms());
    p99_ms = std::max(p99_ms, gaps.quantile_ms(0.99));
    over50 += gaps.over(50);
    streaming_ms += clock.nsecsElapsed() / 1e6;
    kept = win.liveRun().record(0).recording.size();
  }
  state.counters["max_gap_ms"] = worst_ms;
  state.counters["p99_gap_ms"] = p99_ms;
  state.counters["gaps_over_50ms"] = over50;
  state.counters["kept_rows"] = static_cast<double>(kept);
  state.SetLabel(std::to_string(s.cycleCount()) + " cycles per side" + (state.range(2) ? ", both" : ""));
}
BENCHMARK(BM_WindowStreamingGap)->ArgNames({"dt_us", "T_s", "both"})
    ->Args({100, 60, 1})->Args({1000, 3600, 0})
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace

// With FPI_BENCH_SLOW_EVENTS=ms set, every event the GUI thread took longer than that to
// handle is printed (type and receiver): where an event-loop gap comes from.
class TimingApplication : public QApplication {
 public:
  using QApplication::QApplication;
  bool notify(QObject* receiver, QEvent* event) override {
    if (threshold_ms_ <= 0 || depth_ > 0) return QApplication::notify(receiver, event);
    ++depth_;
    QElapsedTimer t;
    t.start();
    const int type = event->type();
    const char* className = receiver->metaObject()->className();  // the receiver may be gone after
    const QString name = receiver->objectName();
    const bool result = QApplication::notify(receiver, event);
    const qint64 ms = t.elapsed();
    --depth_;
    if (ms >= threshold_ms_)
      std::fprintf(stderr, "slow event: %lld ms, type %d, receiver %s '%s'\n", static_cast<long long>(ms), type,
                   className, qPrintable(name));
    return result;
  }
  int threshold_ms_ = qEnvironmentVariableIntValue("FPI_BENCH_SLOW_EVENTS");
  int depth_ = 0;
};

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  TimingApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
