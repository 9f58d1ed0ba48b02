#pragma once
// The interactive window: parameter panel on the left, the six live plots on the right,
// a toolbar to run, pause, stop and restart, the divergence banner, live metrics, and
// the files (scenario JSON, trajectory CSV, figures).
//
// Threads: the GUI thread never computes a simulation — a RunWorker does, and this window
// takes its batches on a ~30 Hz timer, keeps them in a LiveRun and appends them to the
// plots. Every parameter change (debounced) validates the scenario, shows an error
// inline or restarts the run from t = 0.
//
// main_window.cpp builds the window and runs it; each feature's members are in a file of
// their own: main_window_toolbar.cpp (the run toolbar), main_window_settings.cpp (what is
// kept between starts), main_window_files.cpp (scenario open and save),
// main_window_data_export.cpp and main_window_figure_export.cpp (the exports).

#include <cstdint>
#include <memory>
#include <optional>

#include <QElapsedTimer>
#include <QMainWindow>
#include <QTimer>

#include "core/comparison.h"
#include "core/scenario.h"
#include "ui/animation.h"
#include "ui/figures.h"
#include "ui/live_changes.h"
#include "ui/live_run.h"

class QAction;
class QComboBox;
class QDockWidget;
class QLabel;
class QProgressBar;

namespace fpi::ui {

class BufferView;
class HelpPanel;
class KickControl;
class MapView;
class MetricsPanel;
class ParameterHistory;
class ParameterPanel;
class PlotPanel;
class Presentation;
class RunWorker;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  struct Options {
    bool useSettings = true;  // read and write QSettings ("FPI Lab", "fpisim")
  };

  explicit MainWindow(QWidget* parent = nullptr) : MainWindow(Options{}, parent) {}
  explicit MainWindow(const Options& options, QWidget* parent = nullptr);
  ~MainWindow() override;

  // Shows `s` in the panel and restarts the run. Returns false (and shows why, keeping
  // the current scenario) when the window cannot run it.
  bool setScenario(const Scenario& s, const QString& sourceDescription = {});
  // The scenario of the last session, if one was saved and is still valid.
  std::optional<Scenario> savedSessionScenario() const;

  // Files. Each returns false with *error set (naming the path) on failure; open also
  // shows the error in the parameter panel and keeps the current scenario.
  bool openScenarioFile(const QString& path, QString* error = nullptr);
  bool saveScenarioFile(const QString& path, QString* error = nullptr);
  // The trajectory CSV of docs/method.md §7; with twins one file per side, named
  // "<stem>-adaptive.csv" and "<stem>-nonadaptive.csv". Every computed row: a side whose
  // rows the window decimated is computed again (deterministically) on a thread of its
  // own and streamed to the file, while a progress dialog waits.
  bool exportData(const QString& path, QString* error = nullptr);
  // One figure to `path`, or (figure = nullopt) all six into the directory `path` as
  // "<figure>.<format>".
  bool exportFigures(std::optional<Figure> figure, ImageFormat format, const QString& path, int width, int height,
                     QString* error = nullptr);
  // The run as it unfolds, as an animated GIF or MP4 (ui/animation.h), the overlaid
  // controllers as the plots show them, behind a progress dialog; a stopped export keeps
  // the frames so far.
  bool exportAnimation(const AnimationSettings& settings, const QString& path, QString* error = nullptr);

  // Run control.
  void startRun();               // from t = 0 with the current scenario
  void setPaused(bool paused);
  void stopRun();                // keeps what was computed
  void resetRun();               // restart from t = 0 and reset the plot views
  void setSpeed(double speed);   // simulated s per wall-clock s; 0 = as fast as possible
  double speed() const { return speed_; }
  // The controllers run side by side (a comparison, core/comparison.h): one, the adaptive
  // and non-adaptive twins, or several (non-adaptive, abstract rotation, RFPT).
  void setControllers(const std::vector<ControllerChoice>& controllers);
  const std::vector<ControllerChoice>& controllers() const { return controllers_; }
  const Comparison& comparison() const { return comparison_; }
  // A pulse disturbance of `amplitude` (N) for `width_s` at the current time of the run in
  // progress, without restarting it (false when no run is in progress).
  bool kick(double amplitude, double width_s);

  // What tests (and screenshots) look at.
  const Scenario& scenario() const { return current_; }  // the scenario of the current run
  const Options& options() const { return options_; }
  const QString& sourceDescription() const { return source_; }
  const LiveRun& liveRun() const { return live_; }
  bool isRunActive() const { return live_.active(); }     // streaming (also while paused)
  // The run has ended and every plot shows all of it (runFinished has been emitted).
  bool isRunShown() const { return live_.finished() && shownGeneration_ == live_.generation(); }
  bool isPaused() const;
  PlotPanel* plotPanel() const { return plots_; }
  ParameterPanel* parameterPanel() const { return params_; }
  MetricsPanel* metricsPanel() const { return metrics_; }
  QLabel* banner() const { return banner_; }
  QProgressBar* progressBar() const { return progress_; }
  KickControl* kickControl() const { return kick_; }
  HelpPanel* helpPanel() const { return help_; }
  QDockWidget* helpDock() const { return helpDock_; }
  MapView* mapView() const { return map_; }
  QDockWidget* mapDock() const { return mapDock_; }
  Presentation* presentation() const { return presentation_; }  // ui/presentation.h
  ParameterHistory* history() const { return history_; }        // undo and redo, ui/undo.h
  BufferView* bufferView() const { return buffer_; }
  QDockWidget* bufferDock() const { return bufferDock_; }

 signals:
  void runStarted(quint64 generation);
  // The run ended (completed, diverged, or stopped) and the plots show all of it.
  void runFinished();

 protected:
  void closeEvent(QCloseEvent* event) override;
  void showEvent(QShowEvent* event) override;

 private:
  void buildActions();
  void buildToolBar();
  void buildMenus();
  void buildDocks();
  void restoreSettings();
  void saveSettings();

  void onParametersEdited();
  void applyParameters();
  void onPresetChosen(const QString& name);
  void onFrame();
  void finishRun();
  void finishPlots(std::uint64_t generation, std::size_t next);
  void updateStatus();
  void updateBanner();
  void updatePresetSelection();
  void updateTitle();
  void updateActions();
  void showError(const QString& message);
  // A click on a cell of the stability map: its two values go into the panel and the run restarts.
  void loadMapCell(const QString& keyX, const QString& valueX, const QString& keyY, const QString& valueY);
  // Values put into the panel as one undo step (named `stepName`, or after what changed); the
  // run restarts. `failure` ("…: %1") says why they could not be.
  void loadValues(const std::vector<Override>& values, const QString& stepName, const QString& failure);

  // validate(); an empty string when `s` can run here.
  static QString whyNotRunnable(const Scenario& s);
  Scenario withMode(Scenario s) const;
  // Takes the live changes that took effect into the current scenario (and its editors).
  void takeAppliedChanges();
  // Whether a change from current_ to `s` can be applied to the run in progress as an
  // event (all changed keys are ones an event may set, and the run is paced).
  bool applyLive(const Scenario& s);

  void openScenarioDialog();
  void saveScenarioDialog();
  void exportDataDialog();
  void exportFiguresDialog(std::optional<Figure> preselected = std::nullopt);
  void exportAnimationDialog();

  Options options_;
  std::unique_ptr<RunWorker> worker_;
  LiveRun live_;
  Scenario current_;     // the scenario of the run: as at t = 0, with the live changes as events
  LiveChanges changes_;  // … and the values in force now (the panel's)
  bool haveRun_ = false;
  bool stateRestored_ = false;     // the docks' layout came from the settings
  bool dockWidthsChosen_ = false;  // the first show chose the docks' widths
  std::vector<ControllerChoice> controllers_ = {ControllerChoice::Adaptive};
  Comparison comparison_;  // of the run shown
  bool exporting_ = false;  // an export's progress dialog is up: no frames, no restarts
  bool pendingEdit_ = false;  // an edit came in meanwhile
  double speed_ = 0.0;
  QString source_;       // where the scenario came from: "preset paper-L5-adaptive", "run.json"
  Scenario sourceScenario_;
  QString lastDir_;

  QTimer frameTimer_;    // takes the worker's batches and updates the plots, ~30 Hz
  QTimer debounce_;      // parameter edits → one restart
  QElapsedTimer runClock_;
  bool plotPending_ = false;  // rows the plots have not taken yet
  std::uint64_t shownGeneration_ = 0;
  qint64 wallTime_ms_ = 0;

  ParameterPanel* params_ = nullptr;
  PlotPanel* plots_ = nullptr;
  MetricsPanel* metrics_ = nullptr;
  HelpPanel* help_ = nullptr;
  QDockWidget* paramDock_ = nullptr;
  QDockWidget* helpDock_ = nullptr;
  MapView* map_ = nullptr;
  QDockWidget* mapDock_ = nullptr;
  Presentation* presentation_ = nullptr;
  ParameterHistory* history_ = nullptr;
  BufferView* buffer_ = nullptr;
  QDockWidget* bufferDock_ = nullptr;
  QLabel* banner_ = nullptr;
  QLabel* stateLabel_ = nullptr;
  QLabel* readoutLabel_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QComboBox* speedCombo_ = nullptr;
  QComboBox* modeCombo_ = nullptr;
  KickControl* kick_ = nullptr;

  QAction* actOpen_ = nullptr;
  QAction* actSave_ = nullptr;
  QAction* actExportData_ = nullptr;
  QAction* actExportFigures_ = nullptr;
  QAction* actExportAnimation_ = nullptr;
  QAction* actQuit_ = nullptr;
  QAction* actRun_ = nullptr;
  QAction* actPause_ = nullptr;
  QAction* actRunPause_ = nullptr;
  QAction* actStop_ = nullptr;
  QAction* actReset_ = nullptr;
  QAction* actResetViews_ = nullptr;
  QAction* actHelp_ = nullptr;
  QAction* actAbout_ = nullptr;
};

// "adaptive", "non-adaptive", "adaptive, non-adaptive", …: the controllers as the title names them.
QString controllersName(const std::vector<ControllerChoice>& controllers);

}  // namespace fpi::ui
