#pragma once
// The buffer view: the controller's buffers at one cycle (ui/buffer_figure.h), beside the
// six plots. While a run streams it shows the newest cycle the worker handed over (the
// worker sends the buffers with its rows); when the run is paused or has ended, the time
// slider under it, or a click on any time plot, chooses the cycle shown — its buffers are
// computed again from the run's scenario (core/buffer_replay.h: runs are deterministic,
// and the scenario holds the live changes as events), so any past cycle can be shown
// without keeping the buffers of every cycle. The replay runs on a background job of the
// view's own (the GUI thread computes no simulation); a newer choice stops an older replay.
//
// With several runs overlaid (twins, three controllers) a selector chooses the run; the
// adaptive run with the abstract rotation is shown first.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <QPoint>
#include <QPointer>
#include <QTimer>
#include <QDockWidget>
#include <QWidget>

#include "core/buffer_replay.h"
#include "ui/figures.h"
#include "ui/buffer_figure.h"

class QComboBox;
class QCPItemStraightLine;
class QCustomPlot;
class QLabel;
class QMouseEvent;
class QSlider;

namespace fpi::ui {

class LiveRun;

class BufferView : public QWidget {
  Q_OBJECT
 public:
  explicit BufferView(QWidget* parent = nullptr);
  ~BufferView() override;  // cancels a replay and joins its thread

  // The run to show (the window's LiveRun, which outlives this view) and how to know
  // whether it is paused. The view looks at it ~10 times per second.
  void setRun(const LiveRun* run, std::function<bool()> paused);
  // A click (press and release without a drag) on `plot`, whose bottom axis is time,
  // chooses the cycle at that time when the run is paused or has ended; a dashed line
  // marks the chosen cycle's time there.
  void watchTimePlot(QCustomPlot* plot);

  // Scales every text of the view (presentation mode); 1 is the default size.
  void setScale(double scale);
  double scale() const { return scale_; }

  // Paused or ended: shows `cycle` of the chosen run (clamped to the cycles computed).
  // False (and nothing changes) while the run streams or before it has a cycle.
  bool chooseCycle(std::int64_t cycle);
  // The cycle at time t (the nearest t_i).
  bool chooseTime(double t_s);
  // Which of the overlaid runs is shown.
  void chooseSide(int side);

  // What is shown.
  int side() const { return side_; }
  std::int64_t shownCycle() const { return shown_ ? shown_->buffers.cycle : -1; }
  const std::optional<CycleBuffers>& shown() const { return shown_; }
  bool following() const { return following_; }  // the run streams: its newest cycle
  // Nothing of the run is still to come here: it has ended (or is paused), the view has
  // looked at it since, and the cycle chosen is drawn (no replay in hand). A screenshot
  // waits for this (settled() says when it becomes true).
  bool isSettled() const;
  // Looks at the run now (rather than at the next tick) and draws the figure at once, not
  // at the next queued replot.
  void settleNow();

  QSize sizeHint() const override { return {440, 640}; }

  QCustomPlot* plot() const { return plot_; }
  QSlider* slider() const { return slider_; }
  QComboBox* sideSelector() const { return sides_; }

  // The figure of the cycle shown, at width × height pixels (as the exports of the plots).
  bool exportTo(ImageFormat format, const QString& path, int width, int height, QString* error = nullptr) const;

 public slots:
  // Looks at the run: follows it, or keeps the chosen cycle. Called by the view's timer.
  void refresh();

 signals:
  void cycleShown(qint64 cycle);
  // The view looked at the run (or a replay came back) and found itself settled.
  void settled();

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  class Replayer;
  void beginRun();
  void replayed(std::uint64_t request, std::optional<CycleBuffers> cycle);
  void show(std::optional<CycleBuffers> cycle);
  BufferFigureInput figureInput() const;
  void redraw();
  void emitIfSettled();
  std::int64_t lastCycle() const;  // the newest cycle of the side that can be shown; −1: none
  void updateSlider();
  void updateMarkers();
  void showContextMenu(const QPoint& pos);
  void exportDialog();

  const LiveRun* run_ = nullptr;
  std::function<bool()> paused_;
  std::uint64_t generation_ = 0;
  int side_ = 0;
  bool following_ = false;
  std::optional<CycleBuffers> shown_;
  std::unique_ptr<Replayer> replayer_;
  std::uint64_t request_ = 0;     // the newest replay asked for; older answers are dropped
  std::int64_t requestedCycle_ = -1;
  double scale_ = 1.0;
  double baseFontPt_ = 10.0;  // the widget's own text at scale 1
  QString lastDir_;

  QCustomPlot* plot_ = nullptr;
  QSlider* slider_ = nullptr;
  QLabel* cycleLabel_ = nullptr;
  QComboBox* sides_ = nullptr;
  QTimer timer_;
  struct Marker {
    QPointer<QCustomPlot> plot;
    QPointer<QCPItemStraightLine> line;  // made again after the plot cleared its items
  };
  std::vector<Marker> markers_;
  QPoint pressAt_;
  QCustomPlot* pressedPlot_ = nullptr;
};

class PlotPanel;
class Presentation;
// The buffer view in presentation mode: a plot among the others, "buffer" of --plots. While
// presentation mode is on and the buffer is among the plots chosen, the view moves from its
// dock into a cell of the plot panel (and the dock hides); when the mode ends it returns to
// the dock, shown as it was. Its text follows the presentation's scale in either place.
void attachToPresentation(BufferView* view, QDockWidget* dock, PlotPanel* plots, Presentation* presentation);

}  // namespace fpi::ui
