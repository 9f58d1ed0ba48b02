#pragma once
// Tools ▸ Tune…: the window's form of `fpisim --tune` (core/tune.h, README "Tuning"). The
// user chooses the keys to tune and their boxes from the table of keys, the objective, the
// variants (--over) and how they combine, and the budget; the tune runs from the window's
// current scenario, off the GUI thread; the points found so far, the best one and its values
// are shown as they come, over the stability map when the two tuned keys are its axes and
// in the tune's figure (ui/tune_figure.h) always. Apply puts the best values into the
// parameter panel as one undo step.
//
// Threads: the tune is a BackgroundJob (ui/background_job.h). Its progress callback hands
// each new evaluation over under a mutex; a timer on the GUI thread takes them and redraws;
// the whole result is left under the mutex at the end and taken by the queued end (or, when
// the dialog or the window closes during a tune, right after the job is stopped and
// joined). Cancel asks core's tune to stop: no new point starts, the point in hand is
// dropped, the points so far are kept. Only the GUI thread touches widgets.

#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <QDialog>
#include <QPointer>

#include "core/tune.h"
#include "ui/background_job.h"

class QCheckBox;
class QComboBox;
class QCustomPlot;
class QDoubleSpinBox;
class QGridLayout;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTimer;

namespace fpi::ui {

class MapView;

class TuneDialog : public QDialog {
  Q_OBJECT
 public:
  // Puts values into the parameter panel as one undo step named `stepName`.
  using ApplyHandler = std::function<void(const std::vector<Override>& values, const QString& stepName)>;

  // `source`: the scenario a tune starts from (the window's current one); `map`: the
  // stability map to draw the points over (may be null).
  TuneDialog(std::function<Scenario()> source, MapView* map, ApplyHandler apply, QWidget* parent = nullptr);
  ~TuneDialog() override;

  // Rebuilds the rows of keys when the source's scenario has other tunable keys than shown
  // (another kind); the boxes the user chose for the keys that stay are kept.
  void refreshKeys();

  // What the user would do in the form (the tests; a box as typed, unchecked).
  bool setRange(const std::string& key, double lo, double hi);  // checks the key's box too
  bool setTuned(const std::string& key, bool tuned);
  void setObjective(TuneObjective objective);
  void setRobust(TuneRobust robust);
  void setBudget(int budget);
  // Variant row `row` (0 … kVariantRows − 1): a key ("" for none) and its values as --over
  // takes them (V1,V2,... or START:STOP:STEP).
  static constexpr int kVariantRows = 3;
  bool setVariant(int row, const std::string& key, const QString& values);

  // The settings of the form, checked against the source's scenario; nullopt (and the
  // reason shown inline, Run disabled) when they cannot run.
  std::optional<TuneSettings> checkedSettings();

  bool run();     // starts the tune (false, with the reason shown, when the form is invalid)
  void cancel();  // stops promptly; the points so far are kept and shown
  void stop();    // stops and joins the tune now, keeping its points (closing)
  bool apply();   // the best point's values into the panel; false when there is none
  bool isRunning() const { return running_; }

  const TuneSettings& settings() const { return settings_; }  // of the tune shown
  const TuneResult& result() const { return result_; }        // its points so far
  QLabel* errorLabel() const { return error_; }
  QLabel* statusLabel() const { return status_; }
  QLabel* bestLabel() const { return best_; }
  QProgressBar* progressBar() const { return progress_; }
  QPushButton* runButton() const { return runButton_; }
  QPushButton* cancelButton() const { return cancelButton_; }
  QPushButton* applyButton() const { return applyButton_; }
  QCustomPlot* figure() const { return figure_; }
  // The name Apply gives its undo step: "Tune: λₐ = 0.216809, Λ = 20".
  QString stepName() const;

 signals:
  void pointsArrived();  // new points are shown
  void finished();       // the tune ended (budget, converged, cancelled or failed) and is shown

 protected:
  void closeEvent(QCloseEvent* event) override;
  void done(int r) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  struct KeyEditors {
    std::string key;
    QCheckBox* use = nullptr;
    QLabel* label = nullptr;
    QDoubleSpinBox* lo = nullptr;  // a SciSpinBox, or for an integer key
    QDoubleSpinBox* hi = nullptr;
    QSpinBox* loInt = nullptr;
    QSpinBox* hiInt = nullptr;
    double loValue() const;
    double hiValue() const;
  };
  struct VariantEditors {
    QComboBox* key = nullptr;
    QLineEdit* values = nullptr;
  };

  void buildKeys(const Scenario& s);
  KeyEditors* editorsOf(const std::string& key);
  void validate();
  void takeNewPoints();  // the timer's slot
  void onFinished();     // the job's end (queued, or after stop())
  void showResult();
  void drawFigure();
  void setError(const QString& message);

  std::function<Scenario()> source_;
  QPointer<MapView> map_;
  ApplyHandler apply_;

  std::vector<std::string> shownKeys_;
  std::vector<KeyEditors> keys_;
  QWidget* keysWidget_ = nullptr;
  QGridLayout* keysGrid_ = nullptr;
  VariantEditors variants_[kVariantRows];
  QComboBox* objective_ = nullptr;
  QComboBox* robust_ = nullptr;
  QSpinBox* budget_ = nullptr;
  QLabel* error_ = nullptr;
  QLabel* status_ = nullptr;
  QLabel* best_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QPushButton* runButton_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
  QPushButton* applyButton_ = nullptr;
  QCustomPlot* figure_ = nullptr;
  QTimer* drawTimer_ = nullptr;

  TuneSettings settings_;  // of the tune shown (checked: integer keys known)
  TuneResult result_;
  bool running_ = false;
  bool validating_ = false;

  std::mutex mutex_;                     // guards fresh_, delivered_, failure_
  std::vector<TuneEvaluation> fresh_;    // evaluated by the running job, not shown yet
  std::optional<TuneResult> delivered_;  // the job's whole result
  std::string failure_;                  // what the job threw
  BackgroundJob job_;                    // last: stopped and joined before the members its work uses go
};

// Shows the window's one tune dialog (made on the first call, a child of `window`).
TuneDialog* showTuneDialog(QWidget* window, std::function<Scenario()> source, MapView* map,
                           TuneDialog::ApplyHandler apply);

}  // namespace fpi::ui
