#pragma once
// The stability map: a heat map of rms_error over two scenario keys, computed from the
// window's current scenario by fpi::runSweep on a thread of its own (never on the GUI
// thread), drawn by fpi::ui::drawSweep with the current operating point marked. A click on
// a cell hands that cell's two values to the window (cellChosen); the map itself is not
// recomputed.
//
// Threads: the computation is a BackgroundJob (ui/background_job.h) that owns a copy of the
// plan, counts its runs in the job's progress, hands each finished cell over under a mutex
// (the count and the cells are drawn at most every kProgressiveDrawMs while the map is
// computed: the cells appear as they finish, and cells that end within a few cycles cannot
// flood the event loop with repaints of the bar) and leaves its result under the mutex; its
// end comes back as a queued call (a computation stopped by a newer one never delivers).
// Only the GUI thread touches widgets. Destroying the view stops the computation and waits
// for it.

#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>

#include <QElapsedTimer>
#include <QStringList>
#include <QWidget>

#include "core/sweep.h"
#include "ui/background_job.h"

class QComboBox;
class QTimer;
class QCustomPlot;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;

namespace fpi::ui {

// The map refuses plans with more cells than this (a 50 × 50 grid).
inline constexpr std::uint64_t kMaxMapCells = 2500;
// The finished cells of a map being computed are drawn at most this often.
inline constexpr int kProgressiveDrawMs = 33;

// Points of a tune (ui/tune_dialog.h) over the map: drawn while the map shown has keyX and
// keyY as its two axes (in either order), the best one marked.
struct MapOverlay {
  std::string keyX, keyY;
  std::vector<std::pair<double, double>> points;  // (value of keyX, value of keyY)
  std::optional<std::size_t> best;                // an index into points
};

class MapView : public QWidget {
  Q_OBJECT
 public:
  explicit MapView(QWidget* parent = nullptr);
  ~MapView() override;

  // Where the base scenario of a map and the operating point come from (the window's
  // current scenario).
  void setScenarioSource(std::function<Scenario()> source);

  // Fills the editors of axis 0 (x) or 1 (y); start/stop/step as the user would type them.
  void setAxis(int axis, const QString& key, const QString& start, const QString& stop, const QString& step);
  // The numeric scenario keys offered on the axes, dotted.
  static QStringList numericKeys();

  // Validates the editors and starts computing (cancelling a computation still running).
  // Returns false and shows why inline when the map cannot be computed.
  bool compute();
  void cancel();  // the thread stops within one control-cycle batch; what it finished is drawn
  bool isComputing() const { return computing_; }

  // The map shown (empty before the first one has finished).
  const SweepPlan& plan() const { return plan_; }
  const SweepResult& result() const { return result_; }
  bool hasMap() const { return plan_.axes.size() == 2 && !result_.done.empty(); }

  // Draws `overlay` over the map shown (and over later maps of the same two keys); nullopt
  // removes it.
  void setOverlay(std::optional<MapOverlay> overlay);
  // Whether the overlay is drawn on the map shown now (its keys are the map's axes).
  bool overlayShown() const { return overlayShown_; }
  // Whether the keys are the two axes of the map shown (in either order).
  bool hasAxes(const std::string& keyX, const std::string& keyY) const;

  QCustomPlot* plot() const { return plot_; }
  QLabel* errorLabel() const { return error_; }
  QLabel* statusLabel() const { return status_; }
  QProgressBar* progressBar() const { return progress_; }
  QPushButton* computeButton() const { return computeButton_; }
  QPushButton* cancelButton() const { return cancelButton_; }
  // The map being computed as far as it is drawn: its cells finished so far.
  const SweepResult& partialResult() const { return partial_; }
  int progressiveDraws() const { return progressiveDraws_; }
  // Shows the runs counted so far and draws the cells finished since the last drawing (the
  // timer's slot).
  void drawFinishedCells();

 public slots:
  // Emits cellChosen for the cell (value index on x, on y) of the map shown; false when
  // there is no such cell.
  bool chooseCell(int i, int j);
  // Redraws the operating-point marker from the scenario source (no recomputation).
  void updateOperatingPoint();

 signals:
  void cellChosen(const QString& keyX, const QString& valueX, const QString& keyY, const QString& valueY);
  void computed();  // a map (complete or cancelled) has been drawn

 private:
  struct AxisEditors {
    QComboBox* key = nullptr;
    QLineEdit* start = nullptr;
    QLineEdit* stop = nullptr;
    QLineEdit* step = nullptr;
  };

  void onComputed();
  void redraw();
  void setError(const QString& message);
  void drawOverlay(const SweepPlan& plan);
  std::optional<std::pair<double, double>> operatingPoint(const SweepPlan& plan) const;

  std::function<Scenario()> source_;
  AxisEditors axes_[2];
  QPushButton* computeButton_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* error_ = nullptr;
  QLabel* status_ = nullptr;
  QCustomPlot* plot_ = nullptr;

  SweepPlan plan_;      // of the map shown
  SweepResult result_;
  SweepPlan pending_;   // of the map being computed
  bool computing_ = false;
  QElapsedTimer clock_;

  std::mutex mutex_;  // guards delivered_ and finishedCells_
  std::optional<SweepResult> delivered_;
  std::vector<std::pair<std::size_t, Metrics>> finishedCells_;  // of the running job, not drawn yet
  SweepResult partial_;  // of pending_: the cells drawn so far
  QTimer* drawTimer_ = nullptr;
  int progressiveDraws_ = 0;
  std::optional<MapOverlay> overlay_;
  bool overlayShown_ = false;
  BackgroundJob job_;  // last: stopped and joined before the members its work uses go
};

}  // namespace fpi::ui
