#include "ui/main_window.h"

#include <algorithm>
#include <chrono>

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QGroupBox>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QScreen>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QVBoxLayout>
#include <QWindow>

#include <qcustomplot.h>

#include "core/presets.h"
#include "core/simulation.h"
#include "ui/buffer_view.h"
#include "ui/gui_main.h"
#include "ui/help_panel.h"
#include "ui/icons.h"
#include "ui/kick_control.h"
#include "ui/language.h"
#include "ui/language_menu.h"
#include "ui/map_view.h"
#include "ui/metrics_panel.h"
#include "ui/parameter_panel.h"
#include "ui/parameter_widgets.h"
#include "ui/plot_panel.h"
#include "ui/presentation.h"
#include "ui/preset_match.h"
#include "ui/run_text.h"
#include "ui/run_worker.h"
#include "ui/tune_dialog.h"
#include "ui/undo.h"

// Resources of a static library must be registered by hand (outside any namespace).
static void initFpisimResources() { Q_INIT_RESOURCE(fpisim); }

namespace fpi::ui {

namespace {

constexpr int kFrameInterval_ms = 33;   // ~30 replots per second at most
constexpr int kDebounce_ms = 80;        // a slider drag restarts once it rests
// Time per frame for taking rows into the LiveRun (decimation, metrics): the rest of a
// large batch waits for the next frame, so the event loop keeps running.
constexpr auto kAppendBudget = std::chrono::milliseconds(8);
// Early looks at the worker after a start: a short run (the default one takes ~3 ms)
// is shown without waiting for the first frame.
constexpr int kEarlyFrames_ms[] = {3, 8, 16};

QString utf8(const std::string& s) { return QString::fromStdString(s); }

QString capitalised(QString s) {
  if (!s.isEmpty()) s[0] = s[0].toUpper();
  return s;
}

QString seconds(double t) { return QString::number(t, 'g', 6); }

}  // namespace

QString controllersName(const std::vector<ControllerChoice>& controllers) {
  QStringList names;
  for (ControllerChoice c : controllers) names << coreText(choiceLabel(c));
  return names.join(QStringLiteral(", "));
}

MainWindow::MainWindow(const Options& options, QWidget* parent)
    : QMainWindow(parent), options_(options), worker_(std::make_unique<RunWorker>()) {
  initFpisimResources();
  setObjectName(QStringLiteral("mainWindow"));
  setWindowIcon(QIcon(QStringLiteral(":/fpisim/fpisim.svg")));
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);

  // Central area: the divergence banner above the plots.
  auto* central = new QWidget(this);
  auto* column = new QVBoxLayout(central);
  column->setContentsMargins(4, 4, 4, 0);
  column->setSpacing(4);
  banner_ = new QLabel(central);
  banner_->setObjectName(QStringLiteral("banner"));
  banner_->setWordWrap(true);
  banner_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  banner_->setStyleSheet(QStringLiteral(
      "QLabel { background: #b00020; color: white; font-weight: bold; padding: 6px 10px; border-radius: 3px; }"));
  banner_->setVisible(false);
  column->addWidget(banner_);
  plots_ = new PlotPanel(central);
  column->addWidget(plots_, 1);
  setCentralWidget(central);

  buildActions();
  buildToolBar();
  buildDocks();
  presentation_ = new Presentation(this, plots_);
  attachToPresentation(buffer_, bufferDock_, plots_, presentation_);  // "buffer" among the plots
  history_ = new ParameterHistory(params_, {[this](const Scenario& s) {
                                              params_->setScenario(s);
                                              applyParameters();
                                            },
                                            [this](const Scenario& s, const QString& source) { setScenario(s, source); }},
                                  this);
  addAction(history_->undoAction());  // shortcuts work while the menu bar is hidden too
  addAction(history_->redoAction());
  buildMenus();

  // Status bar: cursor readout, state, progress of simulated time.
  readoutLabel_ = new QLabel(this);
  readoutLabel_->setObjectName(QStringLiteral("readout"));
  readoutLabel_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  readoutLabel_->setToolTip(tr("Values under the mouse cursor"));
  stateLabel_ = new QLabel(this);
  stateLabel_->setObjectName(QStringLiteral("runState"));
  progress_ = new QProgressBar(this);
  progress_->setObjectName(QStringLiteral("progress"));
  progress_->setRange(0, 1000);
  progress_->setFixedWidth(240);
  progress_->setTextVisible(true);
  progress_->setToolTip(tr("Simulated time of the run so far, of its duration T"));
  statusBar()->addWidget(readoutLabel_, 1);
  statusBar()->addPermanentWidget(presentation_->pageSelector());
  statusBar()->addPermanentWidget(stateLabel_);
  statusBar()->addPermanentWidget(progress_);
  presentation_->addFixedWidth(progress_);

  frameTimer_.setInterval(kFrameInterval_ms);
  connect(&frameTimer_, &QTimer::timeout, this, &MainWindow::onFrame);
  debounce_.setSingleShot(true);
  debounce_.setInterval(kDebounce_ms);
  connect(&debounce_, &QTimer::timeout, this, &MainWindow::applyParameters);

  connect(params_, &ParameterPanel::edited, this, &MainWindow::onParametersEdited);
  connect(params_, &ParameterPanel::presetChosen, this, &MainWindow::onPresetChosen);
  connect(plots_, &PlotPanel::readout, readoutLabel_, &QLabel::setText);
  connect(plots_, &PlotPanel::exportRequested, this, [this](Figure f) { exportFiguresDialog(f); });

  resize(1280, 800);
  if (options_.useSettings) restoreSettings();
  params_->setScenario(current_);
  history_->sync(current_);
  updatePresetSelection();
  updateTitle();
  updateStatus();
  updateActions();
}

MainWindow::~MainWindow() {
  frameTimer_.stop();
  worker_.reset();  // cancels the run and joins the thread before the widgets go
  // The widgets are deleted by ~QWidget, after this window's members: what they signal
  // while they go (a floating dock is closed, and a spin box hidden with a value typed
  // into it reports that value) must not reach slots of this window any more.
  disconnectDescendants(this, this);
}

// ---- construction --------------------------------------------------------------------

void MainWindow::buildActions() {
  auto make = [this](const QString& text, const QKeySequence& key, const QString& tip, auto slot) {
    auto* a = new QAction(text, this);
    if (!key.isEmpty()) a->setShortcut(key);
    a->setToolTip(key.isEmpty() ? tip : QStringLiteral("%1 (%2)").arg(tip, key.toString(QKeySequence::NativeText)));
    a->setStatusTip(tip);
    connect(a, &QAction::triggered, this, slot);
    addAction(a);  // shortcuts work while the menu bar is hidden too
    return a;
  };
  actOpen_ = make(tr("&Open scenario…"), QKeySequence::Open, tr("Load a scenario file (JSON, docs/method.md §6)"),
                  [this] { openScenarioDialog(); });
  actSave_ = make(tr("&Save scenario…"), QKeySequence::Save, tr("Save the current scenario as JSON"),
                  [this] { saveScenarioDialog(); });
  actExportData_ = make(tr("&Export data (CSV)…"), QKeySequence(Qt::CTRL | Qt::Key_E),
                        tr("Write the recorded channels of the run as trajectory CSV (docs/method.md §7)"),
                        [this] { exportDataDialog(); });
  actExportFigures_ = make(tr("Export &figures…"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E),
                           tr("Save one plot or all six as PNG, SVG or PDF"), [this] { exportFiguresDialog(); });
  actExportAnimation_ = make(tr("Export &animation…"), {},
                             tr("Write the run as it unfolds as an animated GIF or a video"),
                             [this] { exportAnimationDialog(); });
  actQuit_ = make(tr("&Quit"), QKeySequence::Quit, tr("Close the window"), [this] { close(); });
  actQuit_->setObjectName(QStringLiteral("quit"));
  actOpen_->setIcon(programIcon("open"));
  actSave_->setIcon(programIcon("save"));
  actExportData_->setIcon(programIcon("export-data"));
  actExportFigures_->setIcon(programIcon("export-figures"));
  actExportAnimation_->setIcon(programIcon("export-animation"));
  actQuit_->setIcon(programIcon("quit"));

  actRun_ = make(tr("Run"), {}, tr("Start the run from t = 0, or resume a paused run"), [this] {
    if (isPaused()) setPaused(false);
    else if (!isRunActive()) startRun();
  });
  actRun_->setIcon(programIcon("run"));
  actPause_ = make(tr("Pause"), {}, tr("Pause or resume the run"), [this](bool on) { setPaused(on); });
  actPause_->setCheckable(true);
  actPause_->setIcon(programIcon("pause"));
  actRunPause_ = make(tr("Run / pause"), QKeySequence(Qt::Key_Space), tr("Pause a running run, otherwise run"), [this] {
    if (isRunActive()) setPaused(!isPaused());
    else startRun();
  });
  actStop_ = make(tr("Stop"), {}, tr("End the run here; the plots keep what was computed"), [this] { stopRun(); });
  actStop_->setIcon(programIcon("stop"));
  actReset_ = make(tr("Reset"), QKeySequence(Qt::CTRL | Qt::Key_R),
                   tr("Restart the run from t = 0 and reset the plot views"), [this] { resetRun(); });
  actReset_->setIcon(programIcon("reset"));
  actResetViews_ = make(tr("Reset plot &views"), QKeySequence(Qt::CTRL | Qt::Key_0),
                        tr("Undo zoom and pan in every plot"), [this] { plots_->resetViews(); });
  actResetViews_->setIcon(programIcon("reset-views"));
  actAbout_ = make(tr("&About FPI Lab"), {}, tr("Version and reference"), [this] {
    QMessageBox::about(this, tr("About FPI Lab"),
                       tr("<b>FPI Lab %1</b><p>Simulator of the fixed point iteration-based adaptive controller in its "
                          "multiple-components form (abstract rotation), controlling a time-delayed van der Pol "
                          "oscillator through an imprecise model.</p><p>Method: “Multiple Components Fixed Point "
                          "Iteration in the Adaptive Control of Single Variable 2nd Order Systems”, J. K. Tar’s "
                          "school, Óbuda University.</p>")
                           .arg(QCoreApplication::applicationVersion()));
  });
  actAbout_->setIcon(programIcon("about"));
}

void MainWindow::buildDocks() {
  paramDock_ = new QDockWidget(tr("Parameters"), this);
  paramDock_->setObjectName(QStringLiteral("parameterDock"));
  paramDock_->setFeatures(QDockWidget::DockWidgetClosable | QDockWidget::DockWidgetMovable |
                          QDockWidget::DockWidgetFloatable);
  auto* side = new QWidget(paramDock_);
  auto* layout = new QVBoxLayout(side);
  layout->setContentsMargins(2, 0, 2, 2);
  params_ = new ParameterPanel(side);
  params_->setObjectName(QStringLiteral("parameterPanel"));
  layout->addWidget(params_, 1);
  auto* metricsBox = new QGroupBox(tr("Metrics"), side);
  metricsBox->setToolTip(tr("docs/method.md §7 metrics of each run so far, side by side for twins"));
  auto* metricsLayout = new QVBoxLayout(metricsBox);
  metricsLayout->setContentsMargins(1, 2, 1, 2);
  metrics_ = new MetricsPanel(metricsBox);
  metricsLayout->addWidget(metrics_);
  // QMainWindow keeps a dock at the width it was given, and the side's minimum (250) lets it
  // be narrower than its content: where the table or the preset box came to need more
  // (longer row heads in Hungarian, presentation mode's fonts), the dock widens by what they
  // lack rather than cut the values and the names.
  connect(metrics_, &MetricsPanel::widthChanged, this, [this, side] {
    const int lack = side->minimumSizeHint().width() - side->width();
    if (lack > 0 && paramDock_->isVisible() && !paramDock_->isFloating())
      resizeDocks({paramDock_}, {paramDock_->width() + lack}, Qt::Horizontal);
  }, Qt::QueuedConnection);
  layout->addWidget(metricsBox, 0);
  side->setMinimumWidth(250);
  paramDock_->setWidget(side);
  addDockWidget(Qt::LeftDockWidgetArea, paramDock_);

  helpDock_ = new QDockWidget(tr("Help"), this);
  helpDock_->setObjectName(QStringLiteral("helpDock"));
  help_ = new HelpPanel(helpDock_);
  helpDock_->setWidget(help_);
  helpDock_->setMinimumWidth(380);
  addDockWidget(Qt::RightDockWidgetArea, helpDock_);
  helpDock_->hide();

  mapDock_ = new QDockWidget(tr("Stability map"), this);
  mapDock_->setObjectName(QStringLiteral("mapDock"));
  map_ = new MapView(mapDock_);
  map_->setScenarioSource([this] { return current_; });
  mapDock_->setWidget(map_);
  mapDock_->setMinimumWidth(440);
  addDockWidget(Qt::RightDockWidgetArea, mapDock_);
  mapDock_->hide();
  connect(map_, &MapView::cellChosen, this, &MainWindow::loadMapCell);
  connect(this, &MainWindow::runStarted, map_, &MapView::updateOperatingPoint);

  bufferDock_ = new QDockWidget(tr("Buffer view"), this);
  bufferDock_->setObjectName(QStringLiteral("bufferDock"));
  buffer_ = new BufferView(bufferDock_);
  buffer_->setRun(&live_, [this] { return isPaused(); });
  for (Figure f : kFigures)
    if (f != Figure::Phase) buffer_->watchTimePlot(plots_->plot(f));
  bufferDock_->setWidget(buffer_);
  addDockWidget(Qt::RightDockWidgetArea, bufferDock_);

  actHelp_ = helpDock_->toggleViewAction();
  actHelp_->setText(tr("&Help"));
  actHelp_->setShortcut(QKeySequence::HelpContents);
  actHelp_->setToolTip(tr("Show the explanation of the method, the plots and the symbols (F1)"));
  actHelp_->setIcon(programIcon("help"));
  addAction(actHelp_);
  if (QToolBar* bar = findChild<QToolBar*>(QStringLiteral("runToolBar"))) {
    bar->addSeparator();
    bar->addAction(actHelp_);
  }
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(actOpen_);
  file->addAction(actSave_);
  file->addSeparator();
  file->addAction(actExportData_);
  file->addAction(actExportFigures_);
  file->addAction(actExportAnimation_);
  file->addSeparator();
  file->addAction(actQuit_);
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->addAction(history_->undoAction());
  edit->addAction(history_->redoAction());
  QMenu* run = menuBar()->addMenu(tr("&Run"));
  run->addAction(actRunPause_);
  run->addAction(actRun_);
  run->addAction(actPause_);
  run->addAction(actStop_);
  run->addAction(actReset_);
  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(actResetViews_);
  view->addAction(paramDock_->toggleViewAction());
  view->addAction(bufferDock_->toggleViewAction());
  paramDock_->toggleViewAction()->setIcon(programIcon("parameters"));
  bufferDock_->toggleViewAction()->setIcon(programIcon("buffer-view"));
  QAction* map = mapDock_->toggleViewAction();
  map->setIcon(programIcon("stability-map"));
  map->setText(tr("Stability &map…"));
  map->setStatusTip(tr("Heat map of the rms error over two parameters of the current scenario"));
  view->addSeparator();
  view->addMenu(presentation_->windowMenu());
  view->addAction(presentation_->toggleAction());
  view->addMenu(presentation_->menu());
  view->addSeparator();
  addLanguageMenu(view, this, [this](const QString& code) { switchLanguage(this, code); });
  QMenu* tools = menuBar()->addMenu(tr("&Tools"));
  tools->addAction(map);
  tools->addAction(tr("&Tune…"), this, [this] {
    showTuneDialog(this, [this] { return current_; }, map_, [this](const auto& v, const QString& name) {
      loadValues(v, name, tr("Not applied from the tune: %1"));
    });
  })->setObjectName(QStringLiteral("tuneAction"));
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(actHelp_);
  help->addAction(actAbout_);
}

// ---- parameters ----------------------------------------------------------------------

QString MainWindow::whyNotRunnable(const Scenario& s) {
  try {
    validate(s);
  } catch (const ScenarioError& e) {
    return QString::fromUtf8(e.what());
  }
  return {};  // any length: the window decimates what it keeps (LiveRun), the core bounds the cycles
}

// One controller: the scenario with it. Several: the adaptive scenario they derive from.
Scenario MainWindow::withMode(Scenario s) const {
  return withController(s, controllers_.size() == 1 ? controllers_.front() : ControllerChoice::Adaptive);
}

void MainWindow::onParametersEdited() { debounce_.start(); }

void MainWindow::applyParameters() {
  if (exporting_) {  // after the export
    pendingEdit_ = true;
    return;
  }
  Scenario s;
  QString why;
  try {
    s = withMode(params_->scenario());
    why = whyNotRunnable(s);
  } catch (const ScenarioError& e) {
    why = QString::fromUtf8(e.what());
  }
  if (!why.isEmpty()) {
    params_->setError(tr("Not run: %1").arg(why));
    stateLabel_->setText(tr("Invalid parameters — the plots show the last valid run"));
    return;
  }
  params_->setError({});
  if (haveRun_ && s == changes_.inForce()) return;
  if (haveRun_ && applyLive(s)) return;
  current_ = s;
  updatePresetSelection();
  updateTitle();
  startRun();
}

// A run paced for watching keeps running: the changed keys become an event (ui/live_changes.h).
bool MainWindow::applyLive(const Scenario& s) {
  if (!live_.active() || speed_ <= 0.0 || live_.generation() != worker_->generation()) return false;
  if (!changes_.request(*worker_, live_.generation(), comparison_, current_, s)) return false;
  statusBar()->showMessage(tr("Changed during the run: it goes on with the new values from the next cycle"), 4000);
  return true;
}

bool MainWindow::kick(double amplitude, double width_s) {
  if (!live_.active() || live_.generation() != worker_->generation()) return false;
  worker_->applyLive(live_.generation(), LiveChanges::kick(amplitude, width_s));
  return true;
}

void MainWindow::takeAppliedChanges() {
  if (!changes_.record(live_.takeApplied(), current_)) return;
  params_->setScenario(changes_.inForce());
  history_->sync(changes_.inForce());
  updatePresetSelection();
  updateTitle();
}

bool MainWindow::setScenario(const Scenario& s, const QString& sourceDescription) {
  const QString why = whyNotRunnable(s);
  if (!why.isEmpty()) {
    showError(tr("Not run: %1").arg(why));
    return false;
  }
  if (controllers_.size() == 1) {
    controllers_ = {s.controller.adaptive ? ControllerChoice::Adaptive : ControllerChoice::NonAdaptive};
    modeCombo_->setCurrentIndex(std::max(0, modeCombo_->findData(utf8(choiceNames(controllers_)))));
  }
  debounce_.stop();
  params_->setScenario(s);
  params_->setError({});
  if (haveRun_) history_->recordLoad(s, sourceDescription);  // the first scenario is where the history starts
  else history_->sync(s, sourceDescription);
  current_ = withMode(s);
  source_ = sourceDescription;
  sourceScenario_ = s;
  updatePresetSelection();
  updateTitle();
  startRun();
  return true;
}

void MainWindow::onPresetChosen(const QString& name) {
  try {
    setScenario(presetScenario(name.toStdString()), tr("preset %1").arg(name));
  } catch (const ScenarioError& e) {
    showError(QString::fromUtf8(e.what()));
  }
}

void MainWindow::updatePresetSelection() {
  params_->setPresetName(matchingPreset(current_, params_->presetName(), controllers_.size() == 1,
                                        [this](Scenario s) { return withMode(std::move(s)); }));
}

void MainWindow::updateTitle() {
  QString what = tr("custom scenario");
  if (!params_->presetName().isEmpty()) what = tr("preset %1").arg(params_->presetName());
  else if (!source_.isEmpty() && withMode(sourceScenario_) == current_) what = source_;
  setWindowTitle(tr("FPI Lab — %1 (%2)").arg(what, controllersName(controllers_)));
}

void MainWindow::loadMapCell(const QString& keyX, const QString& valueX, const QString& keyY, const QString& valueY) {
  loadValues({{keyX.toStdString(), valueX.toStdString()}, {keyY.toStdString(), valueY.toStdString()}}, {},
             tr("Not loaded from the map: %1"));
}

void MainWindow::loadValues(const std::vector<Override>& values, const QString& stepName, const QString& failure) {
  Scenario s;
  try {
    s = applyOverrides(params_->scenario(), values);
  } catch (const ScenarioError&) {
    try {  // the panel holds an invalid edit: take the cell over the current run instead
      s = applyOverrides(current_, values);
    } catch (const ScenarioError& e) {
      showError(failure.arg(QString::fromUtf8(e.what())));
      return;
    }
  }
  params_->setScenario(s);
  history_->recordEdit(stepName);
  applyParameters();
}

void MainWindow::showError(const QString& message) {
  params_->setError(message);
  statusBar()->showMessage(withShortWords(message), 10000);
}

// ---- running -------------------------------------------------------------------------

void MainWindow::startRun() {
  debounce_.stop();
  comparison_ = comparisonOf(current_, controllers_);
  std::vector<Scenario> sides;
  std::vector<QString> labels;
  for (const Variant& v : comparison_.variants) {
    sides.push_back(v.scenario);
    labels.push_back(coreText(v.label));
  }
  changes_.reset(current_);
  const std::uint64_t generation = worker_->start(sides, speed_);
  live_.reset(generation, sides, labels);
  haveRun_ = true;
  plots_->beginRun(labels);
  plots_->replot(false);
  metrics_->setSides(labels, comparison_.hasBaseline() ? static_cast<int>(comparison_.baseline) : -1);
  metrics_->setPlantKind(current_.plant.kind);
  banner_->hide();
  runClock_.restart();
  plotPending_ = false;
  actPause_->setChecked(false);
  frameTimer_.start();
  for (int ms : kEarlyFrames_ms)
    QTimer::singleShot(ms, this, [this, generation] {
      if (live_.generation() == generation && live_.active()) onFrame();
    });
  updateStatus();
  updateActions();
  emit runStarted(generation);
}

bool MainWindow::isPaused() const { return live_.active() && worker_->paused(); }

void MainWindow::setPaused(bool paused) {
  if (!live_.active()) {
    actPause_->setChecked(false);
    return;
  }
  worker_->setPaused(paused);
  actPause_->setChecked(paused);
  updateStatus();
  updateActions();
}

void MainWindow::stopRun() {
  if (live_.active()) worker_->stop(live_.generation());
}

void MainWindow::resetRun() {
  plots_->resetViews();
  startRun();
}

void MainWindow::setSpeed(double speed) {
  speed_ = std::max(0.0, speed);
  worker_->setSpeed(speed_);
  int index = speedCombo_->count() - 1;
  for (int i = 0; i < speedCombo_->count(); ++i)
    if (speedCombo_->itemData(i).toDouble() == speed_) index = i;
  speedCombo_->setCurrentIndex(index);
  updateStatus();
}

void MainWindow::setControllers(const std::vector<ControllerChoice>& controllers) {
  if (controllers.empty()) return;
  controllers_ = controllers;
  modeCombo_->setCurrentIndex(std::max(0, modeCombo_->findData(utf8(choiceNames(controllers_)))));
  bool rfpt = false;
  for (ControllerChoice c : controllers_) rfpt = rfpt || c == ControllerChoice::Rfpt;
  params_->setShowAllControllers(rfpt);
  current_ = withMode(current_);
  updatePresetSelection();
  updateTitle();
  if (haveRun_) startRun();
}

void MainWindow::onFrame() {
  if (exporting_) return;
  // Rows the last frame had no time for come first; the worker waits for them.
  RunBatch batch = live_.hasBacklog() ? RunBatch{} : worker_->take();
  const bool changed = live_.append(batch, kAppendBudget);  // drops the rows of a cancelled run
  takeAppliedChanges();
  if (live_.finished()) {
    finishRun();
    return;
  }
  // The plots pace themselves (a plot that is slow to draw is updated less often); rows
  // they have not taken yet are offered again on the next frame.
  if (changed || plotPending_) plotPending_ = !plots_->showRuns(live_.records(), false, live_.rowsGenerations());
  if (changed) updateStatus();
}

void MainWindow::finishRun() {
  frameTimer_.stop();
  wallTime_ms_ = runClock_.elapsed();
  plotPending_ = false;
  updateStatus();
  updateBanner();
  updateActions();
  finishPlots(live_.generation(), 0);
}

// The last update of each plot (all rows, axes fitted as in the exports, redrawn) in an
// event loop turn of its own, so that even a long run's last frame does not freeze the
// window for the six plots at once.
void MainWindow::finishPlots(std::uint64_t generation, std::size_t next) {
  if (generation != live_.generation()) return;  // a new run has started meanwhile
  if (next < kFigures.size()) {
    plots_->finishPlot(kFigures[next], live_.records(), live_.rowsGenerations());
    // A timer, not a posted call: input and paint events get their turn between plots.
    QTimer::singleShot(1, this, [this, generation, next] { finishPlots(generation, next + 1); });
    return;
  }
  shownGeneration_ = generation;
  emit runFinished();
}

void MainWindow::updateStatus() {
  const double duration = live_.duration_s();
  const double t = live_.simulatedTime_s();
  progress_->setValue(duration > 0 ? static_cast<int>(std::clamp(t / duration, 0.0, 1.0) * 1000) : 0);
  progress_->setFormat(tr("t = %1 s of %2 s").arg(QString::number(t, 'f', t < 10 ? 3 : 2), seconds(duration)));
  for (int i = 0; i < live_.sideCount(); ++i)
    metrics_->setMetrics(i, live_.metrics(i), live_.active(), live_.stopped());

  QString state;
  if (live_.sideCount() == 0) state = tr("Ready");
  else if (isPaused()) state = tr("Paused");
  else if (live_.active())
    state = speed_ > 0 ? tr("Running at %1× real time").arg(speed_) : tr("Running as fast as possible");
  else if (!live_.error().empty()) state = tr("The run failed: %1").arg(utf8(live_.error()));
  else if (live_.stopped()) state = tr("Stopped at t = %1 s").arg(seconds(t));
  else {
    bool diverged = false;
    for (int i = 0; i < live_.sideCount(); ++i)
      diverged = diverged || live_.record(i).outcome.status == RunStatus::Diverged;
    state = diverged ? tr("Ended (diverged) after %1 ms").arg(wallTime_ms_)
                     : tr("Completed in %1 ms").arg(wallTime_ms_);
  }
  stateLabel_->setText(state);
}

void MainWindow::updateBanner() {
  QStringList lines;
  for (int i = 0; i < live_.sideCount(); ++i) {
    const RunRecord& r = live_.record(i);
    if (r.outcome.status != RunStatus::Diverged) continue;
    lines << tr("%1 run diverged at t = %2 s: %3 — the plots show the %4 computed cycles.")
                 .arg(capitalised(live_.label(i)), seconds(r.outcome.divergedAt_s.value_or(0.0)),
                      reasonText(r.outcome))
                 .arg(r.outcome.steps);
  }
  banner_->setText(lines.join(QLatin1Char('\n')));
  banner_->setVisible(!lines.isEmpty());
}

void MainWindow::updateActions() {
  const bool active = live_.active();
  actPause_->setEnabled(active);
  actStop_->setEnabled(active);
  kick_->button()->setEnabled(active);
  actRun_->setText(isPaused() ? tr("Resume") : tr("Run"));
  actRun_->setEnabled(!active || isPaused());
}

// ---- window events -------------------------------------------------------------------

void MainWindow::closeEvent(QCloseEvent* event) {
  frameTimer_.stop();
  debounce_.stop();
  worker_->cancel();  // the worker gives up within one control cycle
  map_->cancel();     // its thread is joined when the view is destroyed
  saveSettings();
  event->accept();
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  // The first time, unless the docks' sizes were restored: the docks narrow enough for two
  // columns of readable plots between them (PlotPanel's Auto), on a projector's 1280 px too.
  if (!dockWidthsChosen_) {
    dockWidthsChosen_ = true;
    if (!stateRestored_) {
      const int side = std::clamp(width() * 22 / 100, 270, 420);
      resizeDocks({paramDock_, bufferDock_}, {side, side}, Qt::Horizontal);
      emit metrics_->widthChanged();  // the metrics may need more than that
    }
  }
  // Moving to a screen of another pixel density: redraw the plots at its resolution.
  if (QWindow* handle = windowHandle(); handle && !property("fpiScreenHooked").toBool()) {
    setProperty("fpiScreenHooked", true);
    connect(handle, &QWindow::screenChanged, this, [this] {
      for (Figure f : kFigures) {
        QCustomPlot* plot = plots_->plot(f);
        plot->setBufferDevicePixelRatio(plot->devicePixelRatioF());
      }
      plots_->replot(false);
    });
  }
}

}  // namespace fpi::ui
