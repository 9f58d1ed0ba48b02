#include "ui/map_view.h"

#include <atomic>
#include <stop_token>

#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMouseEvent>
#include <QProgressBar>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>

#include <qcustomplot.h>

#include "core/keys.h"
#include "ui/live_plot.h"
#include "ui/run_text.h"
#include "ui/sweep_figure.h"

namespace fpi::ui {

namespace {

// The value of a numeric key of `s`, if it has that key.
std::optional<double> numberAt(const Scenario& s, const std::string& key) {
  const KeyRow* row = findKey(key, s);
  if (!row || (row->type != ValueType::Number && row->type != ValueType::Integer)) return std::nullopt;
  return numberOf(row->get(s));
}

}  // namespace

QStringList MapView::numericKeys() {
  static const QStringList keys = [] {
    QStringList out;
    for (const std::string& k : scenarioKeys()) {
      bool numeric = false;
      for (const KeyRow& row : keyTable())
        if (row.key == k && (row.type == ValueType::Number || row.type == ValueType::Integer) && row.key != "seed")
          numeric = true;
      if (numeric) out << QString::fromStdString(k);
    }
    return out;
  }();
  return keys;
}

MapView::MapView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("mapView"));
  auto* column = new QVBoxLayout(this);
  column->setContentsMargins(4, 4, 4, 4);

  auto* grid = new QGridLayout;
  grid->addWidget(new QLabel(tr("Parameter"), this), 0, 1);
  grid->addWidget(new QLabel(tr("from"), this), 0, 2);
  grid->addWidget(new QLabel(tr("to"), this), 0, 3);
  grid->addWidget(new QLabel(tr("step"), this), 0, 4);
  const char* names[2] = {"x", "y"};
  for (int a = 0; a < 2; ++a) {
    AxisEditors& e = axes_[a];
    const QString prefix = QStringLiteral("map/%1/").arg(QLatin1String(names[a]));
    grid->addWidget(new QLabel(a == 0 ? tr("x") : tr("y"), this), a + 1, 0);
    e.key = new QComboBox(this);
    e.key->addItems(numericKeys());
    e.key->setObjectName(prefix + QStringLiteral("key"));
    e.key->setToolTip(tr("The scenario key on this axis (docs/method.md §6)"));
    grid->addWidget(e.key, a + 1, 1);
    QLineEdit** edits[3] = {&e.start, &e.stop, &e.step};
    const char* parts[3] = {"start", "stop", "step"};
    for (int p = 0; p < 3; ++p) {
      *edits[p] = new QLineEdit(this);
      (*edits[p])->setObjectName(prefix + QLatin1String(parts[p]));
      (*edits[p])->setMaximumWidth(80);
      grid->addWidget(*edits[p], a + 1, p + 2);
      connect(*edits[p], &QLineEdit::returnPressed, this, [this] { compute(); });
    }
  }
  grid->setColumnStretch(1, 1);
  column->addLayout(grid);

  auto* buttons = new QHBoxLayout;
  computeButton_ = new QPushButton(tr("Compute map"), this);
  computeButton_->setObjectName(QStringLiteral("map/compute"));
  computeButton_->setToolTip(tr("Run every combination of the two ranges from the current scenario, in parallel"));
  cancelButton_ = new QPushButton(tr("Cancel"), this);
  cancelButton_->setObjectName(QStringLiteral("map/cancel"));
  cancelButton_->setEnabled(false);
  progress_ = new QProgressBar(this);
  progress_->setObjectName(QStringLiteral("map/progress"));
  progress_->setRange(0, 1);
  progress_->setValue(0);
  progress_->setFormat(tr("%v of %m runs"));
  buttons->addWidget(computeButton_);
  buttons->addWidget(cancelButton_);
  buttons->addWidget(progress_, 1);
  column->addLayout(buttons);
  connect(computeButton_, &QPushButton::clicked, this, [this] { compute(); });
  connect(cancelButton_, &QPushButton::clicked, this, &MapView::cancel);

  error_ = new QLabel(this);
  error_->setObjectName(QStringLiteral("map/error"));
  error_->setWordWrap(true);
  error_->setStyleSheet(QStringLiteral("QLabel { color: #b00020; }"));
  error_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  error_->hide();
  column->addWidget(error_);
  status_ = new QLabel(tr("Choose two parameters and their ranges, then compute the map."), this);
  status_->setObjectName(QStringLiteral("map/status"));
  status_->setWordWrap(true);
  column->addWidget(status_);

  plot_ = new LivePlot(this);
  plot_->setObjectName(QStringLiteral("map/plot"));
  plot_->setMinimumSize(320, 280);
  plot_->setToolTip(tr("rms tracking error of each combination (log colour scale); × diverged; ○ the current "
                       "scenario. Click a cell to run the simulation with its two values."));
  column->addWidget(plot_, 1);
  connect(plot_, &QCustomPlot::mousePress, this, [this](QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || !hasMap()) return;
    const QPointF pos = event->position();
    if (!plot_->xAxis->axisRect()->rect().contains(pos.toPoint())) return;
    const auto cell = sweepCellAt(plan_, plot_->xAxis->pixelToCoord(pos.x()), plot_->yAxis->pixelToCoord(pos.y()));
    if (cell) chooseCell(static_cast<int>(cell->first), static_cast<int>(cell->second));
  });
  drawTimer_ = new QTimer(this);
  drawTimer_->setInterval(kProgressiveDrawMs);
  connect(drawTimer_, &QTimer::timeout, this, &MapView::drawFinishedCells);

  setAxis(0, QStringLiteral("buffer_length"), QStringLiteral("3"), QStringLiteral("25"), QStringLiteral("1"));
  setAxis(1, QStringLiteral("controller.lambda_a"), QStringLiteral("0.1"), QStringLiteral("1.0"), QStringLiteral("0.1"));
}

MapView::~MapView() { job_.wait(); }

void MapView::setScenarioSource(std::function<Scenario()> source) { source_ = std::move(source); }

void MapView::setAxis(int axis, const QString& key, const QString& start, const QString& stop, const QString& step) {
  if (axis < 0 || axis > 1) return;
  AxisEditors& e = axes_[axis];
  const int index = e.key->findText(key);
  if (index >= 0) e.key->setCurrentIndex(index);
  e.start->setText(start);
  e.stop->setText(stop);
  e.step->setText(step);
}

void MapView::setError(const QString& message) {
  error_->setText(withShortWords(message));
  error_->setVisible(!message.isEmpty());
}

bool MapView::compute() {
  if (computing_) {
    job_.wait();  // prompt: runSweep gives up within 1024 cycles of each running combination
    computing_ = false;
    drawTimer_->stop();
  }
  std::vector<SweepAxis> axes;
  SweepPlan plan;
  try {
    for (const AxisEditors& e : axes_) {
      const QString spec = QStringLiteral("%1=%2:%3:%4")
                               .arg(e.key->currentText(), e.start->text().trimmed(), e.stop->text().trimmed(),
                                    e.step->text().trimmed());
      try {
        axes.push_back(parseSweepAxis(spec.toStdString()));
      } catch (const ScenarioError& error) {
        // The map's own context: the axis's key (the command line says "--sweep KEY").
        throw ScenarioError(e.key->currentText().toStdString() + ": " + error.detail());
      }
    }
    if (axes[0].key == axes[1].key)
      throw ScenarioError(tr("choose two different parameters for x and y").toStdString());
    const std::uint64_t cells = combinationCount(axes);
    if (cells > kMaxMapCells)
      throw ScenarioError(tr("%1 × %2 = %3 cells; the map computes at most %4 — widen the steps or "
                             "narrow the ranges")
                              .arg(axes[0].values.size())
                              .arg(axes[1].values.size())
                              .arg(cells)
                              .arg(kMaxMapCells)
                              .toStdString());
    if (!source_) throw ScenarioError(tr("there is no scenario to map").toStdString());
    plan = planSweep(source_(), axes);
  } catch (const ScenarioError& e) {
    // Without the command line's context ("--sweep combination …"): the detail names the key and value.
    setError(tr("Not computed: %1").arg(QString::fromStdString(e.detail())));
    return false;
  }
  setError({});
  pending_ = plan;
  computing_ = true;
  progress_->setRange(0, static_cast<int>(plan.size()));
  progress_->setValue(0);
  cancelButton_->setEnabled(true);
  status_->setText(tr("Computing %1 runs…").arg(plan.size()));
  clock_.start();
  partial_ = SweepResult{};
  partial_.metrics.resize(plan.size());
  partial_.done.assign(plan.size(), false);
  {
    std::lock_guard lock(mutex_);
    finishedCells_.clear();
    delivered_.reset();  // of a job stopped above
  }
  drawTimer_->start();
  job_.start(
      this,
      [this, plan = std::move(plan)](std::stop_token stop, BackgroundJob::Progress& progress) {
        std::atomic<bool> cancel{false};  // runSweep's way to be stopped
        const std::stop_callback onStop(stop, [&cancel] { cancel = true; });
        SweepResult r = runSweep(
            plan, 0,
            [&progress](std::size_t done, std::size_t) { progress.done = static_cast<std::int64_t>(done); },
            &cancel, {},
            [this](std::size_t cell, const Metrics& m) {  // a previous job was joined, its cells cleared
              std::lock_guard lock(mutex_);
              finishedCells_.emplace_back(cell, m);
            });
        std::lock_guard lock(mutex_);
        delivered_ = std::move(r);
      },
      [this] { onComputed(); });
  return true;
}

void MapView::cancel() {
  if (computing_) job_.requestStop();
}

void MapView::onComputed() {  // only the running job's end comes here
  if (!computing_) return;
  std::optional<SweepResult> taken;
  {
    std::lock_guard lock(mutex_);
    taken.swap(delivered_);
  }
  if (!taken) return;
  job_.wait();  // it has left runSweep; only its return remains
  computing_ = false;
  drawTimer_->stop();
  {
    std::lock_guard lock(mutex_);
    finishedCells_.clear();
  }
  cancelButton_->setEnabled(false);
  plan_ = std::move(pending_);
  pending_ = {};
  result_ = std::move(*taken);
  progress_->setValue(static_cast<int>(result_.completed));
  const double seconds = clock_.elapsed() / 1000.0;
  status_->setText(result_.cancelled
                       ? tr("Cancelled: %1 of %2 runs computed (grey cells were not run).")
                             .arg(result_.completed)
                             .arg(plan_.size())
                       : tr("%1 runs in %2 s. Click a cell to run the simulation with its values.")
                             .arg(plan_.size())
                             .arg(seconds, 0, 'f', 1));
  redraw();
  emit computed();
}

std::optional<std::pair<double, double>> MapView::operatingPoint(const SweepPlan& plan) const {
  if (!source_ || plan.axes.size() != 2) return std::nullopt;
  const Scenario s = source_();
  const auto x = numberAt(s, plan.axes[0].key);
  const auto y = numberAt(s, plan.axes[1].key);
  if (!x || !y) return std::nullopt;
  return std::make_pair(*x, *y);
}

void MapView::redraw() {
  if (!hasMap()) return;
  drawSweep(*plot_, plan_, result_, operatingPoint(plan_));
  drawOverlay(plan_);
  queueRedrawOf(plot_);
}

bool MapView::hasAxes(const std::string& keyX, const std::string& keyY) const {
  if (!hasMap()) return false;
  const std::string& a = plan_.axes[0].key;
  const std::string& b = plan_.axes[1].key;
  return (a == keyX && b == keyY) || (a == keyY && b == keyX);
}

void MapView::setOverlay(std::optional<MapOverlay> overlay) {
  overlay_ = std::move(overlay);
  if (computing_) {
    drawSweep(*plot_, pending_, partial_, operatingPoint(pending_));
    drawOverlay(pending_);
    queueRedrawOf(plot_);
  } else if (hasMap()) {
    redraw();
  } else {
    overlayShown_ = false;
  }
}

// The tune's points in the heat map's index coordinates; those outside the map's ranges are left out.
void MapView::drawOverlay(const SweepPlan& plan) {
  overlayShown_ = false;
  if (!overlay_ || plan.axes.size() != 2) return;
  const bool same = plan.axes[0].key == overlay_->keyX && plan.axes[1].key == overlay_->keyY;
  const bool swapped = plan.axes[0].key == overlay_->keyY && plan.axes[1].key == overlay_->keyX;
  if (!same && !swapped) return;
  QVector<double> xs, ys, bx, by;
  for (std::size_t k = 0; k < overlay_->points.size(); ++k) {
    auto [x, y] = overlay_->points[k];
    if (swapped) std::swap(x, y);
    const auto i = sweepIndexOf(plan.axes[0], x), j = sweepIndexOf(plan.axes[1], y);
    if (!i || !j) continue;
    xs << *i;
    ys << *j;
    if (overlay_->best == k) {
      bx << *i;
      by << *j;
    }
  }
  auto* points = plot_->addGraph();
  points->setName(tr("tuned points (%1)").arg(xs.size()));
  points->setLineStyle(QCPGraph::lsNone);
  points->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, QColor(20, 20, 20), QColor(255, 255, 255), 5));
  points->setPen(QPen(QColor(20, 20, 20), 1));
  points->setData(xs, ys, /*alreadySorted=*/false);
  auto* best = plot_->addGraph();
  best->setName(tr("best of the tune"));
  best->setLineStyle(QCPGraph::lsNone);
  const QColor bestColour(230, 25, 75);  // stands out on every colour of the viridis scale and on the legend's white
  best->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssStar, QPen(bestColour, 2.5), Qt::NoBrush, 16));
  best->setPen(QPen(bestColour, 2.5));
  best->setData(bx, by, /*alreadySorted=*/true);
  if (bx.isEmpty()) best->removeFromLegend();
  wrapLegendToWidth(*plot_->legend, std::max(100, plot_->width() - 16));  // two more entries: none cut
  overlayShown_ = true;
}

void MapView::updateOperatingPoint() {
  if (computing_) drawFinishedCells();
  else redraw();
}

void MapView::drawFinishedCells() {
  if (!computing_) return;
  if (job_.running()) progress_->setValue(static_cast<int>(job_.done()));  // the job of pending_
  std::vector<std::pair<std::size_t, Metrics>> cells;
  {
    std::lock_guard lock(mutex_);
    cells.swap(finishedCells_);
  }
  if (cells.empty()) return;
  for (auto& [cell, m] : cells) {
    if (cell >= partial_.metrics.size()) continue;
    partial_.metrics[cell] = std::move(m);
    partial_.done[cell] = true;
    ++partial_.completed;
  }
  partial_.cancelled = partial_.completed < partial_.metrics.size();
  drawSweep(*plot_, pending_, partial_, operatingPoint(pending_));
  drawOverlay(pending_);
  queueRedrawOf(plot_);
  ++progressiveDraws_;
}

bool MapView::chooseCell(int i, int j) {
  if (!hasMap() || i < 0 || j < 0 || i >= static_cast<int>(plan_.axes[0].values.size()) ||
      j >= static_cast<int>(plan_.axes[1].values.size()))
    return false;
  const SweepAxis& x = plan_.axes[0];
  const SweepAxis& y = plan_.axes[1];
  emit cellChosen(QString::fromStdString(x.key), QString::fromStdString(x.values[static_cast<std::size_t>(i)]),
                  QString::fromStdString(y.key), QString::fromStdString(y.values[static_cast<std::size_t>(j)]));
  return true;
}

}  // namespace fpi::ui
