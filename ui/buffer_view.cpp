#include "ui/buffer_view.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <stop_token>

#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QMouseEvent>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include "ui/background_job.h"
#include "ui/buffer_figure.h"
#include "ui/live_plot.h"
#include "ui/live_run.h"
#include "ui/plot_panel.h"
#include "ui/presentation.h"

namespace fpi::ui {

namespace {
constexpr int kRefresh_ms = 100;  // the view follows a run ~10 times per second
constexpr int kClickSlop_px = 3;  // a press and release farther apart is a drag (a pan)
}  // namespace

// Replays runs to the cycle asked for on a BackgroundJob (ui/background_job.h), the newest
// request first: a new request stops the replay in hand (within a batch of cycles) and its
// end is never delivered. The replay's state is kept from one request to the next, so a
// later cycle of the same run continues from where the last one stopped; only one job at a
// time touches it. Results go back to the view by the job's queued call (the job is stopped
// and joined before the view goes, so none arrives after it).
class BufferView::Replayer {
 public:
  explicit Replayer(BufferView* view) : view_(view) {}
  void request(std::uint64_t id, const Scenario& s, std::int64_t cycle) {
    job_.start(
        view_,
        [this, s, cycle](std::stop_token stop, BackgroundJob::Progress&) {
          std::atomic<bool> cancel{false};  // BufferReplay's way to be stopped
          const std::stop_callback onStop(stop, [&cancel] { cancel = true; });
          result_ = replay_.at(s, cycle, &cancel);
        },
        [this, id] { view_->replayed(id, std::move(result_)); });
  }
  // A new run: replays of the old one are useless.
  void forget() {
    job_.wait();
    replay_ = BufferReplay{};
  }

 private:
  BufferView* view_;
  BufferReplay replay_;                   // the job's while one runs
  std::optional<CycleBuffers> result_;    // the last job's, read by its end
  BackgroundJob job_;  // last: stopped and joined before the rest goes
};

BufferView::~BufferView() { replayer_.reset(); }

BufferView::BufferView(QWidget* parent) : QWidget(parent), replayer_(std::make_unique<Replayer>(this)) {
  setObjectName(QStringLiteral("bufferView"));
  baseFontPt_ = font().pointSizeF() > 0 ? font().pointSizeF() : 10.0;
  auto* column = new QVBoxLayout(this);
  column->setContentsMargins(2, 2, 2, 2);
  column->setSpacing(2);

  sides_ = new QComboBox(this);
  sides_->setObjectName(QStringLiteral("bufferSide"));
  sides_->setToolTip(tr("Which of the overlaid runs the buffer view shows"));
  sides_->setVisible(false);
  column->addWidget(sides_);

  plot_ = new LivePlot(this);
  plot_->setObjectName(QStringLiteral("bufferPlot"));
  plot_->setMinimumSize(240, 300);  // its text shrinks to fit a narrowed dock
  plot_->setContextMenuPolicy(Qt::CustomContextMenu);
  plot_->setToolTip(tr("<b>Buffer view</b><br>The controller's buffers at one cycle: the measured positions W, "
                       "the fitted (observed) buffer F = O, the desired buffer D and the deformed buffer X, against "
                       "the buffer index. Beside them the rotation that turns X, in the plane of O and D. While the "
                       "run streams it shows the newest cycle; pause it (or let it end) to choose a cycle with the "
                       "slider or by a click on a time plot."));
  column->addWidget(plot_, 1);

  auto* row = new QHBoxLayout;
  auto* caption = new QLabel(tr("Cycle"), this);
  row->addWidget(caption);
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName(QStringLiteral("bufferSlider"));
  slider_->setToolTip(tr("The cycle whose buffers are shown (when the run is paused or has ended)"));
  slider_->setEnabled(false);
  row->addWidget(slider_, 1);
  cycleLabel_ = new QLabel(this);
  cycleLabel_->setObjectName(QStringLiteral("bufferCycle"));
  cycleLabel_->setMinimumWidth(fontMetrics().horizontalAdvance(QStringLiteral("t = 00.000 s")));
  row->addWidget(cycleLabel_);
  column->addLayout(row);

  connect(slider_, &QSlider::valueChanged, this, [this](int value) {
    if (!following_) chooseCycle(value);
  });
  connect(sides_, &QComboBox::activated, this, [this](int index) { chooseSide(index); });
  connect(plot_, &QWidget::customContextMenuRequested, this, &BufferView::showContextMenu);
  timer_.setInterval(kRefresh_ms);
  connect(&timer_, &QTimer::timeout, this, &BufferView::refresh);
  redraw();
}

void BufferView::setRun(const LiveRun* run, std::function<bool()> paused) {
  run_ = run;
  paused_ = std::move(paused);
  generation_ = 0;
  if (run_) timer_.start();
  else timer_.stop();
  refresh();
}

void BufferView::watchTimePlot(QCustomPlot* plot) {
  markers_.push_back({plot, nullptr});
  connect(plot, &QCustomPlot::mousePress, this, [this, plot](QMouseEvent* e) {
    if (e->button() != Qt::LeftButton) return;
    pressedPlot_ = plot;
    pressAt_ = e->position().toPoint();
  });
  connect(plot, &QCustomPlot::mouseRelease, this, [this, plot](QMouseEvent* e) {
    if (e->button() != Qt::LeftButton || pressedPlot_ != plot) return;
    pressedPlot_ = nullptr;
    const QPoint at = e->position().toPoint();
    if ((at - pressAt_).manhattanLength() > kClickSlop_px) return;
    QCPAxisRect* rect = plot->axisRect();
    if (!rect || !rect->rect().contains(at)) return;
    chooseTime(rect->axis(QCPAxis::atBottom)->pixelToCoord(at.x()));
  });
}

void BufferView::setScale(double scale) {
  if (!(scale > 0.0) || !std::isfinite(scale)) return;
  scale_ = std::clamp(scale, 0.5, 4.0);
  // The slider's caption and the cycle's time grow with the figure's text.
  QFont f = font();
  f.setPointSizeF(baseFontPt_ * scale_);
  setFont(f);
  redraw();
}

void BufferView::beginRun() {
  generation_ = run_->generation();
  shown_.reset();
  following_ = false;
  replayer_->forget();
  ++request_;
  requestedCycle_ = -1;
  // The adaptive run with the abstract rotation first (the view's subject), else an adaptive one.
  int preferred = -1;
  for (int pass = 0; pass < 2 && preferred < 0; ++pass)
    for (int i = 0; i < run_->sideCount() && preferred < 0; ++i) {
      const ControllerParams& c = run_->record(i).scenario.controller;
      if (c.adaptive && (pass == 1 || c.deformation == DeformationKind::AbstractRotation)) preferred = i;
    }
  side_ = std::max(preferred, 0);
  const QSignalBlocker block(sides_);
  sides_->clear();
  for (int i = 0; i < run_->sideCount(); ++i) sides_->addItem(run_->label(i));
  sides_->setCurrentIndex(side_);
  sides_->setVisible(run_->sideCount() > 1);
}

std::int64_t BufferView::lastCycle() const {
  if (!run_ || side_ >= run_->sideCount()) return -1;
  const std::int64_t taken = run_->cycles(side_) - 1;
  const auto& latest = run_->latestBuffers(side_);
  return latest ? std::max(taken, latest->buffers.cycle) : taken;
}

void BufferView::refresh() {
  if (!run_) return;
  if (run_->sideCount() == 0) return;
  if (run_->generation() != generation_) {
    beginRun();
    redraw();
  }
  if (run_->active() && !(paused_ && paused_())) {
    if (!following_) {
      following_ = true;
      updateMarkers();
    }
    requestedCycle_ = -1;
    const auto& latest = run_->latestBuffers(side_);
    if (latest && (!shown_ || shown_->buffers.cycle != latest->buffers.cycle)) show(latest);
    updateSlider();
    return;
  }
  // Just paused, or ended: the newest cycle, until one is chosen.
  if (following_ || !shown_) {
    following_ = false;
    if (!chooseCycle(lastCycle()) && shown_) show(std::nullopt);
  }
  updateSlider();
  emitIfSettled();
}

bool BufferView::isSettled() const {
  if (!run_ || run_->sideCount() == 0) return true;  // nothing to show, nothing coming
  if (run_->generation() != generation_ || following_ || requestedCycle_ >= 0) return false;
  if (run_->active() && !(paused_ && paused_())) return false;
  return shown_.has_value() || lastCycle() < 0;
}

void BufferView::settleNow() {
  refresh();
  redraw();
  plot_->replot(QCustomPlot::rpImmediateRefresh);
}

void BufferView::emitIfSettled() {
  if (isSettled()) emit settled();
}

bool BufferView::chooseCycle(std::int64_t cycle) {
  if (!run_ || run_->sideCount() == 0) return false;
  if (run_->generation() != generation_) beginRun();
  if (run_->active() && !(paused_ && paused_())) return false;
  following_ = false;
  const std::int64_t last = lastCycle();
  if (last < 0) return false;
  cycle = std::clamp<std::int64_t>(cycle, 0, last);
  if (shown_ && shown_->buffers.cycle == cycle && requestedCycle_ < 0) {
    updateSlider();
    return true;
  }
  ++request_;  // whatever was asked before is answered by this
  const auto& latest = run_->latestBuffers(side_);
  if (latest && latest->buffers.cycle == cycle) {
    requestedCycle_ = -1;
    show(latest);
  } else {
    requestedCycle_ = cycle;
    replayer_->request(request_, run_->record(side_).scenario, cycle);
  }
  updateSlider();
  return true;
}

void BufferView::replayed(std::uint64_t request, std::optional<CycleBuffers> cycle) {
  if (request != request_ || following_) return;  // an older choice, or the run goes on
  requestedCycle_ = -1;
  show(std::move(cycle));
  updateSlider();
  emitIfSettled();
}

bool BufferView::chooseTime(double t_s) {
  if (!run_ || run_->sideCount() == 0 || !std::isfinite(t_s)) return false;
  const double dt = run_->record(side_).scenario.cycleTime_s;
  const double k = std::round(t_s / dt);
  return chooseCycle(k < 0 ? 0 : k > 9e18 ? std::numeric_limits<std::int64_t>::max() : static_cast<std::int64_t>(k));
}

void BufferView::chooseSide(int side) {
  if (!run_ || side < 0 || side >= run_->sideCount() || side == side_) return;
  const std::int64_t cycle = shownCycle();
  side_ = side;
  {
    const QSignalBlocker block(sides_);
    sides_->setCurrentIndex(side);
  }
  shown_.reset();
  if (following_) {
    if (const auto& latest = run_->latestBuffers(side_)) show(latest);
    else redraw();
  } else if (!chooseCycle(cycle >= 0 ? cycle : lastCycle())) {
    redraw();
  }
  updateSlider();
}

void BufferView::show(std::optional<CycleBuffers> cycle) {
  shown_ = std::move(cycle);
  redraw();
  updateMarkers();
  emit cycleShown(shownCycle());
}

// What the figure draws of the cycle shown: its buffers, the run's cycle time, kind and name.
BufferFigureInput BufferView::figureInput() const {
  BufferFigureInput in;
  in.cycle = shown_ ? &*shown_ : nullptr;
  if (run_ && side_ < run_->sideCount()) {
    const Scenario& s = run_->record(side_).scenario;
    in.cycleTime_s = s.cycleTime_s;
    in.plantKind = s.plant.kind;
    if (run_->sideCount() > 1) in.runLabel = run_->label(side_);
  }
  return in;
}

void BufferView::redraw() {
  BufferFigureInput in = figureInput();
  if (run_ && side_ < run_->sideCount() && shown_)
    in.note = following_ ? tr("Following the run (pause it to choose a cycle)")
                         : tr("Chosen with the slider below or a click on a time plot");
  drawBufferFigure(*plot_, in, kLivePenWidth, scale_);
  queueRedrawOf(plot_);
}

void BufferView::updateSlider() {
  const std::int64_t last = lastCycle();
  const QSignalBlocker block(slider_);
  slider_->setRange(0, static_cast<int>(std::clamp<std::int64_t>(last, 0, std::numeric_limits<int>::max())));
  const std::int64_t at = requestedCycle_ >= 0 ? requestedCycle_ : shownCycle();
  if (at >= 0) slider_->setValue(static_cast<int>(std::min<std::int64_t>(at, slider_->maximum())));
  slider_->setPageStep(std::max(1, slider_->maximum() / 20));
  slider_->setEnabled(!following_ && last >= 0);
  if (requestedCycle_ >= 0) cycleLabel_->setText(tr("computing…"));
  else cycleLabel_->setText(shown_ ? tr("t = %1 s").arg(QString::number(shown_->row.t(), 'f', 3)) : QString());
}

// The chosen cycle's time on every watched time plot; none while the view follows the run.
void BufferView::updateMarkers() {
  const bool on = shown_ && !following_;
  for (Marker& m : markers_) {
    if (!m.plot || !m.plot->axisRect()) continue;
    if (!on) {
      if (m.line && m.line->visible()) {
        m.line->setVisible(false);
        queueRedrawOf(m.plot);
      }
      continue;
    }
    QCPAxisRect* rect = m.plot->axisRect();
    if (!m.line) {
      m.line = new QCPItemStraightLine(m.plot);
      m.line->setProperty("fpiBufferCycle", true);
      m.line->setPen(QPen(QColor(204, 121, 167), 1.5, Qt::DashLine));  // reddish purple: no curve has it
      m.line->setSelectable(false);
      m.line->setClipAxisRect(rect);
      for (QCPItemPosition* p : {m.line->point1, m.line->point2})
        p->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    }
    const double t = shown_->row.t();
    m.line->point1->setCoords(t, 0.0);
    m.line->point2->setCoords(t, 1.0);
    m.line->setVisible(true);
    queueRedrawOf(m.plot);
  }
}

void BufferView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  // Beside or below: the figure's layout follows the shape; after the plot took its size.
  QMetaObject::invokeMethod(this, [this] { redraw(); }, Qt::QueuedConnection);
}

bool BufferView::exportTo(ImageFormat format, const QString& path, int width, int height, QString* error) const {
  return saveBufferFigure(figureInput(), format, path, width, height, error);
}

void BufferView::showContextMenu(const QPoint& pos) {
  QMenu menu(this);
  menu.addAction(tr("Export this plot…"), this, [this] { exportDialog(); });
  menu.exec(plot_->mapToGlobal(pos));
}

void BufferView::exportDialog() {
  const QString dir = lastDir_.isEmpty() ? QDir::homePath() : lastDir_;
  QString selected;
  QString path = QFileDialog::getSaveFileName(this, tr("Export the buffer view"),
                                              QDir(dir).filePath(QStringLiteral("buffer.png")),
                                              tr("PNG image (*.png);;SVG image (*.svg);;PDF document (*.pdf)"), &selected);
  if (path.isEmpty()) return;
  const QString suffix = QFileInfo(path).suffix().toLower();
  ImageFormat format = ImageFormat::Png;
  if (suffix == QLatin1String("svg")) format = ImageFormat::Svg;
  else if (suffix == QLatin1String("pdf")) format = ImageFormat::Pdf;
  else if (suffix != QLatin1String("png")) path += QStringLiteral(".png");
  QString error;
  if (!exportTo(format, path, 1200, 800, &error)) QMessageBox::warning(this, tr("Export the buffer view"), error);
  else lastDir_ = QFileInfo(path).absolutePath();
}

void attachToPresentation(BufferView* view, QDockWidget* dock, PlotPanel* plots, Presentation* presentation) {
  auto* cell = new QWidget;
  auto* layout = new QVBoxLayout(cell);
  layout->setContentsMargins(0, 0, 0, 0);
  plots->addCell(QStringLiteral("buffer"), BufferView::tr("Buffer view"), cell, {}, /*presentationOnly=*/true);
  struct State {
    bool on = false, dockWasVisible = true;
  };
  auto state = std::make_shared<State>();
  QObject::connect(presentation, &Presentation::changed, view, [=] {
    const PresentationSettings& s = presentation->settings();
    const bool on = presentation->isOn();
    if (on && !state->on) state->dockWasVisible = dock->isVisible();
    const bool inCell = on && (s.plots.isEmpty() || s.plots.contains(QStringLiteral("buffer")));
    view->setScale(on ? s.scale : 1.0);
    if (inCell && view->parentWidget() != cell) {
      dock->setWidget(nullptr);
      layout->addWidget(view);
      view->setVisible(true);
    } else if (!inCell && view->parentWidget() == cell) {
      layout->removeWidget(view);
      dock->setWidget(view);
    }
    // Presentation mode shows only the plots chosen: the dock hides while it is on.
    if (on) dock->hide();
    else if (state->on) dock->setVisible(state->dockWasVisible);
    state->on = on;
  });
}

}  // namespace fpi::ui
