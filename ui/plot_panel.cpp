#include "ui/plot_panel.h"

#include <algorithm>
#include <cmath>

#include <QElapsedTimer>
#include <QEvent>
#include <QGridLayout>
#include <QMenu>
#include <QMouseEvent>
#include <QVBoxLayout>

#include <qcustomplot.h>

#include "ui/live_plot.h"
#include "ui/run_strip.h"

namespace fpi::ui {

namespace {

const QColor kHiddenText(160, 160, 160);

// 5 % of margin around the data; a constant signal (φ ≡ 0 without adaptation) gets a
// band around its value.
QCPRange padded(const QCPRange& r) {
  const double span = r.upper - r.lower;
  const double size = std::max(std::abs(r.lower), std::abs(r.upper));
  if (!(span > 1e-12 * size) || span <= 0) {
    const double half = size > 0 ? 0.1 * size : 1.0;
    return {r.center() - half, r.center() + half};
  }
  return {r.lower - 0.05 * span, r.upper + 0.05 * span};
}

// The live view only widens: when the data leave it, it grows past them by a quarter of
// their span, so a growing run moves the axes a few times rather than on every frame.
void widen(double range[2], const QCPRange& target) {
  const double headroom = 0.25 * (target.upper - target.lower);
  if (target.lower < range[0]) range[0] = target.lower - headroom;
  if (target.upper > range[1]) range[1] = target.upper + headroom;
}

QString number(double v) { return QString::number(v, 'g', 5); }

QCPTextElement* titleOf(QCustomPlot& plot) {
  for (int i = 0; i < plot.plotLayout()->elementCount(); ++i)
    if (auto* title = qobject_cast<QCPTextElement*>(plot.plotLayout()->elementAt(i))) return title;
  return nullptr;
}

// Lays the plot out as replot() would at `area`, so the axis rect's size is known.
void layOut(QCustomPlot& plot, const QRect& area) {
  plot.plotLayout()->setOuterRect(area);
  plot.plotLayout()->update(QCPLayoutElement::upPreparation);
  plot.plotLayout()->update(QCPLayoutElement::upMargins);
  plot.plotLayout()->update(QCPLayoutElement::upLayout);
}

// The widest legend entry at the legend's current font.
int widestLegendItem(QCPLegend& legend) {
  int widest = 0;
  for (int i = 0; i < legend.itemCount(); ++i)  // cells of the grid, some of them empty
    if (QCPLayoutElement* item = legend.item(i)) widest = std::max(widest, item->minimumOuterSizeHint().width());
  return widest;
}

int legendEntries(QCPLegend& legend) {
  int n = 0;
  for (int i = 0; i < legend.itemCount(); ++i) n += legend.item(i) ? 1 : 0;
  return n;
}

}  // namespace

PlotPanel::PlotPanel(QWidget* parent) : QWidget(parent) {
  clock_.start();
  auto* column = new QVBoxLayout(this);
  column->setContentsMargins(0, 0, 0, 0);
  column->setSpacing(2);
  strip_ = new RunStrip(this);
  column->addWidget(strip_);
  grid_ = new QWidget(this);
  grid_->setObjectName(QStringLiteral("plotGrid"));
  grid_->installEventFilter(this);  // its resizes decide Auto's layout again
  column->addWidget(grid_, 1);
  connect(strip_, &RunStrip::runShownChanged, this, [this](int run, bool shown) {
    if (shown) hiddenRuns_.remove(run);
    else hiddenRuns_.insert(run);
    applyRunVisibility();
  });
  for (std::size_t i = 0; i < kFigures.size(); ++i) {
    PlotState& s = plots_[i];
    s.figure = kFigures[i];
    s.plot = new LivePlot(grid_);
    s.plot->setObjectName(QStringLiteral("plot/") + QString::fromUtf8(figureName(s.figure).data()));
    s.plot->setMinimumSize(220, 160);
    s.plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    s.plot->setNoAntialiasingOnDrag(true);
    s.plot->setPlottingHint(QCP::phFastPolylines, true);
    s.plot->setContextMenuPolicy(Qt::CustomContextMenu);
    s.plot->setToolTip(tr("Drag to pan, wheel to zoom (over an axis: that axis only), double-click to reset the view; "
                          "click a legend entry to hide or show its curve; right-click for more."));
    s.plot->installEventFilter(this);
    setupFigure(*s.plot, s.figure, {QString()});
    captureLook(s);
    cells_.push_back({QString::fromUtf8(figureName(s.figure).data()), figureTitle(s.figure), s.plot, {}});

    QCustomPlot* plot = s.plot;
    connect(plot, &QCustomPlot::legendClick, this,
            [this, &s](QCPLegend*, QCPAbstractLegendItem* item, QMouseEvent*) { onLegendClick(s, item); });
    connect(plot, &QCustomPlot::mouseMove, this, [this, &s](QMouseEvent* e) {
      if (e->buttons() & Qt::LeftButton) s.userView = true;  // a drag pans the view
      onMouseMove(s, e);
    });
    connect(plot, &QCustomPlot::mouseWheel, this, [&s](QWheelEvent*) { s.userView = true; });
    connect(plot, &QCustomPlot::mouseDoubleClick, this, [this, &s](QMouseEvent* e) {
      if (s.plot->legend->selectTest(e->position(), false) >= 0) return;  // a click on the legend
      resetView(s.figure);
    });
    connect(plot, &QWidget::customContextMenuRequested, this, [this, &s](const QPoint& pos) { showContextMenu(s, pos); });
    connect(plot, &QCustomPlot::afterLayout, this, [this, &s] { fitPens(s); });
  }
  relayout();
}

// Zooming over an axis zooms that axis alone; elsewhere both.
bool PlotPanel::eventFilter(QObject* watched, QEvent* event) {
  if (watched == grid_) {
    if (event->type() == QEvent::Resize && perScreen_ == kAutoPerScreen) decideAuto();
    return QWidget::eventFilter(watched, event);
  }
  if (event->type() == QEvent::Leave) emit readout(QString());
  if (event->type() == QEvent::Resize)
    for (PlotState& s : plots_)
      if (s.plot == watched)  // after QCustomPlot has taken the new size
        QMetaObject::invokeMethod(this, [this, &s] {
          fitText(s);
          static_cast<LivePlot*>(s.plot)->queueRedraw();
        }, Qt::QueuedConnection);
  if (event->type() == QEvent::Wheel)
    for (PlotState& s : plots_)
      if (s.plot == watched) {
        const QPointF pos = static_cast<QWheelEvent*>(event)->position();
        QCPAxisRect* rect = s.plot->axisRect();
        Qt::Orientations zoom = Qt::Horizontal | Qt::Vertical;
        if (s.plot->xAxis->selectTest(pos, false) >= 0) zoom = Qt::Horizontal;
        else if (s.plot->yAxis->selectTest(pos, false) >= 0) zoom = Qt::Vertical;
        rect->setRangeZoom(zoom);
      }
  return QWidget::eventFilter(watched, event);
}

void PlotPanel::beginRun(const std::vector<QString>& labels) {
  final_ = false;
  if (strip_->runCount() != static_cast<int>(labels.size())) hiddenRuns_.clear();
  else
    for (int i = 0; i < strip_->runCount(); ++i)
      if (strip_->button(i)->text() != labels[static_cast<std::size_t>(i)]) hiddenRuns_.clear();
  strip_->setRuns(labels);
  for (int i = 0; i < strip_->runCount(); ++i) strip_->setRunShown(i, !hiddenRuns_.contains(i));
  for (PlotState& s : plots_) {
    const QCPRange x = s.plot->xAxis->range(), y = s.plot->yAxis->range();
    applyAxisLook(s, 1.0);
    setupFigure(*s.plot, s.figure, labels);
    captureLook(s);
    if (QCPTextElement* title = titleOf(*s.plot)) s.titlePt = title->font().pointSizeF();
    s.legendPt = s.plot->legend->font().pointSizeF();
    s.labelPt = s.plot->yAxis->labelFont().pointSizeF();
    s.legendColumns = std::max(1, s.plot->legend->wrap());
    s.legendIcon = s.plot->legend->iconSize();
    s.legendSpacing = s.plot->legend->columnSpacing();
    applyScale(s);
    fitText(s);
    s.shown.assign(labels.size(), 0);
    s.shownRows.assign(labels.size(), 0);
    s.extents.clear();
    s.strokes.clear();
    s.nextUpdateAt_ms = 0;
    s.haveAuto = false;
    applyHidden(s);
    if (s.userView) {
      s.plot->xAxis->setRange(x);
      s.plot->yAxis->setRange(y);
    }
  }
  if (perScreen_ == kAutoPerScreen) decideAuto();  // the legends have other entries now
}

bool PlotPanel::behind(const PlotState& s, const std::vector<const RunRecord*>& runs,
                       const std::vector<std::uint64_t>& rowsGenerations) {
  for (std::size_t r = 0; r < runs.size() && r < s.shown.size(); ++r) {
    if (!runs[r]) continue;
    if (runs[r]->recording.size() != s.shown[r]) return true;
    if (r < rowsGenerations.size() && rowsGenerations[r] != s.shownRows[r]) return true;
  }
  return false;
}

bool PlotPanel::showRuns(const std::vector<const RunRecord*>& runs, bool final,
                         const std::vector<std::uint64_t>& rowsGenerations) {
  final_ = final;
  bool complete = true;
  QElapsedTimer frame;
  frame.start();
  const std::size_t first = nextPlot_;
  for (std::size_t k = 0; k < plots_.size(); ++k) {
    const std::size_t i = (first + k) % plots_.size();
    PlotState& s = plots_[i];
    if (!behind(s, runs, rowsGenerations) && !final) continue;
    if (!final && (clock_.elapsed() < s.nextUpdateAt_ms || frame.elapsed() >= kFrameBudget_ms)) {
      complete = false;
      continue;
    }
    QElapsedTimer cost;
    cost.start();
    update(s, runs, final, rowsGenerations);
    // Drawn now, unless plots wait for the queue (ui/live_plot.h): then it joins them, so that
    // no pass of the event loop draws twice.
    if (auto* live = static_cast<LivePlot*>(s.plot); !final && !live->redrawQueued()) {
      if (LivePlot::anyQueued()) live->queueRedraw();
      else s.plot->replot(QCustomPlot::rpImmediateRefresh);
    }
    s.nextUpdateAt_ms = clock_.elapsed() + 2 * cost.elapsed();
    nextPlot_ = (i + 1) % plots_.size();
  }
  return complete;
}

void PlotPanel::finishPlot(Figure f, const std::vector<const RunRecord*>& runs,
                           const std::vector<std::uint64_t>& rowsGenerations) {
  final_ = true;
  PlotState& s = plots_[static_cast<std::size_t>(f)];
  update(s, runs, true, rowsGenerations);
  s.plot->replot(QCustomPlot::rpImmediateRefresh);
}

void PlotPanel::update(PlotState& s, const std::vector<const RunRecord*>& runs, bool final,
                       const std::vector<std::uint64_t>& rowsGenerations) {
  const QCPRange x = s.plot->xAxis->range(), y = s.plot->yAxis->range();
  s.shownRows.resize(s.shown.size(), 0);
  for (std::size_t r = 0; r < runs.size() && r < s.shown.size(); ++r) {
    if (!runs[r]) continue;
    const std::size_t rows = runs[r]->recording.size();
    const std::uint64_t generation = r < rowsGenerations.size() ? rowsGenerations[r] : s.shownRows[r];
    if (generation != s.shownRows[r]) {  // rows rebuilt (coarser buckets): redraw this run
      setFigureData(*s.plot, s.figure, static_cast<int>(r), *runs[r]);
      s.shownRows[r] = generation;
      s.extents.clear();
      s.strokes.clear();
    } else {
      if (rows == s.shown[r] && !final) continue;
      appendFigureData(*s.plot, s.figure, static_cast<int>(r), *runs[r], s.shown[r]);  // also the status
    }
    s.shown[r] = rows;
  }
  scaleItems(s);  // the event and divergence marks are drawn anew with the data
  applyHidden(s);
  fitText(s);
  const QCPRange figureX = s.plot->xAxis->range();
  s.figureX[0] = figureX.lower;
  s.figureX[1] = figureX.upper;
  if (s.userView) {
    s.plot->xAxis->setRange(x);
    s.plot->yAxis->setRange(y);
  } else {
    applyRanges(s, final);
  }
}

// Key and value ranges of the visible curves (a hidden curve does not keep the axes
// wide). Each plottable's extent is kept and extended by the points added since the last
// look, so a growing run costs O(new points), not O(all points), per frame.
bool PlotPanel::visibleRanges(PlotState& s, QCPRange& keys, QCPRange& values) {
  QCustomPlot& plot = *s.plot;
  s.extents.resize(static_cast<std::size_t>(plot.plottableCount()));
  bool have = false;
  for (int i = 0; i < plot.plottableCount(); ++i) {
    QCPAbstractPlottable* p = plot.plottable(i);
    QCPPlottableInterface1D* data = p->interface1D();
    if (!data) continue;
    PlotState::Extent& e = s.extents[static_cast<std::size_t>(i)];
    const int count = data->dataCount();
    if (count < e.seen) e = {};  // replaced rather than extended
    for (int j = e.seen; j < count; ++j) {
      const double k = data->dataMainKey(j), v = data->dataMainValue(j);
      if (!std::isfinite(k) || !std::isfinite(v)) continue;
      if (!e.found) e = {j, true, k, k, v, v};
      e.keyMin = std::min(e.keyMin, k), e.keyMax = std::max(e.keyMax, k);
      e.valueMin = std::min(e.valueMin, v), e.valueMax = std::max(e.valueMax, v);
    }
    e.seen = count;
    if (!e.found || !p->visible() || !fitsAxes(plot, p)) continue;
    if (!have) {
      keys = {e.keyMin, e.keyMax};
      values = {e.valueMin, e.valueMax};
      have = true;
    } else {
      keys = {std::min(keys.lower, e.keyMin), std::max(keys.upper, e.keyMax)};
      values = {std::min(values.lower, e.valueMin), std::max(values.upper, e.valueMax)};
    }
  }
  return have;
}

void PlotPanel::applyRanges(PlotState& s, bool final) {
  const bool parametric = s.figure == Figure::Phase;
  QCPRange keys, values;
  QCPRange targetX(s.figureX[0], s.figureX[1]), targetY(-1, 1);
  if (visibleRanges(s, keys, values)) {
    targetY = padded(values);
    if (parametric) targetX = padded(keys);
  }
  if (final || !s.haveAuto) {
    s.autoX[0] = targetX.lower, s.autoX[1] = targetX.upper;
    s.autoY[0] = targetY.lower, s.autoY[1] = targetY.upper;
    s.haveAuto = true;
  } else {
    if (parametric) widen(s.autoX, targetX);
    else s.autoX[0] = targetX.lower, s.autoX[1] = targetX.upper;
    widen(s.autoY, targetY);
  }
  s.plot->xAxis->setRange(s.autoX[0], s.autoX[1]);
  s.plot->yAxis->setRange(s.autoY[0], s.autoY[1]);
}

void PlotPanel::resetViews() {
  for (const PlotState& s : plots_) resetView(s.figure);
}

void PlotPanel::resetView(Figure f) {
  PlotState& s = plots_[static_cast<std::size_t>(f)];
  s.userView = false;
  s.haveAuto = false;
  applyRanges(s, final_);
  static_cast<LivePlot*>(s.plot)->queueRedraw();
}

void PlotPanel::replot(bool immediately) {
  for (PlotState& s : plots_)
    if (immediately) s.plot->replot(QCustomPlot::rpImmediateRefresh);
    else static_cast<LivePlot*>(s.plot)->queueRedraw();
}

// The figure's status line ("adaptive — running: t = 1.2 s of 10 s", per run) is left out
// of the window, where plots are small and the banner, the metrics and the progress bar
// say the same; an empty text takes (almost) no height.
void PlotPanel::hideStatusLine(QCustomPlot& plot) {
  QCPTextElement* title = titleOf(plot);
  for (int i = 0; i < plot.plotLayout()->elementCount(); ++i)
    if (auto* text = qobject_cast<QCPTextElement*>(plot.plotLayout()->elementAt(i)); text && text != title) {
      QFont tiny = text->font();
      tiny.setPointSizeF(1);
      text->setFont(tiny);
      text->setText(QString());
      text->setMargins(QMargins(0, 0, 0, 0));
    }
}

// The window differs from an exported figure in one way only: a plot here can be much
// smaller than an image, so its text is fitted to it — the title loses the status line
// (the banner, the metrics and the progress bar show it), and title, legend and value
// label shrink (to no less than 8 pt) and the legend wraps into more rows rather than
// being clipped.
void PlotPanel::fitText(PlotState& s, QSize size) {
  QCustomPlot& plot = *s.plot;
  if (size.isEmpty()) size = plot.size();
  const QRect area(QPoint(0, 0), size);
  const int width = size.width();
  const double k = scale_;  // presentation: every size scaled, …
  const double f = std::sqrt(k);  // … and the floors less, so a crowded legend still fits
  hideStatusLine(plot);
  if (QCPTextElement* title = titleOf(plot)) {
    // One line if it fits at 9 pt or more, else two lines broken at the middle space.
    const QString line = figureTitle(s.figure);
    QString twoLines = line;
    if (const qsizetype middle = line.size() / 2, left = line.lastIndexOf(QLatin1Char(' '), middle),
        right = line.indexOf(QLatin1Char(' '), middle);
        left > 0 || right > 0) {
      const qsizetype at = right < 0 || (left > 0 && middle - left <= right - middle) ? left : right;
      twoLines[at] = QLatin1Char('\n');
    }
    QFont font = title->font();
    auto fits = [&](const QString& text, double pt) {
      font.setPointSizeF(pt);
      const QFontMetricsF metrics(font);
      double widest = 0;
      for (const QString& l : text.split(QLatin1Char('\n'))) widest = std::max(widest, metrics.horizontalAdvance(l));
      return widest <= width - 16 * k;
    };
    QString text = line;
    // Scaled up, titles grow less than the rest (at most ×1.5): the data keep the height.
    const double titleFull = s.titlePt * std::min(k, 1.5);
    double pt = titleFull;
    while (pt > 9 * f && !fits(text, pt)) pt -= 0.5;
    // Scaled up: two lines if much larger — unless height is what the plot lacks (a wide
    // cell), where one line stays while it keeps 60 % of its size.
    const bool heightScarce = size.height() < size.width();
    if ((!fits(text, pt) || k != 1.0) && twoLines != line) {
      double pt2 = titleFull;
      while (pt2 > 8 * f && !fits(twoLines, pt2)) pt2 -= 0.5;
      const bool oneLineSmall = heightScarce ? pt < 0.6 * titleFull : pt2 > 1.25 * pt;
      if (!fits(text, pt) || oneLineSmall) text = twoLines, pt = pt2;
    }
    if (!fits(text, pt)) {  // too long even on two lines at the smallest size: cut after a word
      QStringList lines = text.split(QLatin1Char('\n'));
      font.setPointSizeF(pt);
      for (QString& l : lines) l = elideAtWord(l, font, width - 16 * k);
      text = lines.join(QLatin1Char('\n'));
    }
    font.setPointSizeF(pt);
    title->setFont(font);
    title->setText(text);
  }

  // Fewest legend rows; then the figure's own icons and spacing; then the largest font.
  QCPLegend& legend = *plot.legend;
  const int n = legendEntries(legend);
  if (n > 0) {
    const int available = width - legend.margins().left() - legend.margins().right() - 8;
    struct Choice {
      int rows, columns;
      bool compact;
      double pt;
      bool clipped = true, tall = true;
    } best{n + 1, 1, false, s.legendPt * k};
    // Scaled up (presentation), a legend keeps the scaled size when it fits in more rows, and
    // goes below it only when its entries would be clipped or it would take more than a
    // third of the plot's height otherwise.
    auto better = [&](const Choice& c) {
      if (k == 1.0) return c.rows < best.rows;
      if (c.clipped != best.clipped) return !c.clipped;
      if (c.tall != best.tall) return !c.tall;
      const bool small = c.pt < 8 * k, bestSmall = best.pt < 8 * k;
      if (small != bestSmall) return !small;
      return c.rows < best.rows;
    };
    const QSize compactIcon = QSize(24, 12) * k, icon = s.legendIcon * k;
    const int compactSpacing = static_cast<int>(std::lround(10 * k)), spacing = static_cast<int>(std::lround(s.legendSpacing * k));
    QFont font = legend.font();
    // Full names first; the symbols alone only when they need fewer rows.
    bool symbols = false;
    for (bool shortNames : {false, true}) {
    if (shortNames && best.rows <= 1) break;
    setLegendCompact(plot, shortNames);
    const Choice full = best;
    for (bool compact : {false, true}) {
      legend.setIconSize(compact ? compactIcon : icon);
      legend.setColumnSpacing(compact ? compactSpacing : spacing);
      for (double pt = s.legendPt * k; pt >= 8 * f; pt -= 0.5) {
        font.setPointSizeF(pt);
        legend.setFont(font);
        const int widest = widestLegendItem(legend);
        int columns = std::min(s.legendColumns, n);
        while (columns > 1 && columns * widest + (columns - 1) * legend.columnSpacing() > available) --columns;
        const int rows = (n + columns - 1) / columns;
        int rowHeight = 0;
        for (int i = 0; i < legend.itemCount() && rowHeight == 0; ++i)
          if (QCPLayoutElement* item = legend.item(i)) rowHeight = item->minimumOuterSizeHint().height();
        const Choice c{rows, columns, compact, pt, columns == 1 && widest > available, rows * rowHeight > size.height() / 3};
        if (better(c) && (!shortNames || c.rows < full.rows)) best = c, symbols = shortNames;
      }
    }
    }
    setLegendCompact(plot, symbols);
    font.setPointSizeF(best.pt);
    legend.setFont(font);
    legend.setIconSize(best.compact ? compactIcon : icon);
    legend.setColumnSpacing(best.compact ? compactSpacing : spacing);
    if (legend.wrap() != best.columns) {
      legend.setWrap(best.columns);
      legend.setFillOrder(legend.fillOrder(), true);
    }
  }

  // The value axis label along the height of the axes.
  QFont label = plot.yAxis->labelFont();
  label.setPointSizeF(s.labelPt * k);
  plot.yAxis->setLabelFont(label);
  layOut(plot, area);
  const int height = plot.axisRect()->height();
  double pt = s.labelPt * k;
  for (; pt > 8 * f; pt -= 0.5) {
    label.setPointSizeF(pt);
    if (QFontMetricsF(label).horizontalAdvance(plot.yAxis->label()) <= height - 4) break;
  }
  label.setPointSizeF(pt);
  plot.yAxis->setLabelFont(label);

  // Larger tick labels: fewer ticks, so they do not run into each other (the figures'
  // ticker also spaces its labels by their size, at the laid-out length).
  const QList<QCPAxis*> axes = plot.axisRect()->axes();
  for (qsizetype i = 0; i < axes.size() && i < static_cast<qsizetype>(s.axes.size()); ++i) {
    QCPAxis* a = axes[i];
    if (!a->ticker()) continue;
    int count = s.axes[static_cast<std::size_t>(i)].tickCount;
    if (k != 1.0) {
      const bool horizontal = a->orientation() == Qt::Horizontal;
      const int length = horizontal ? plot.axisRect()->width() : plot.axisRect()->height();
      count = std::clamp(static_cast<int>(length / ((horizontal ? 90.0 : 30.0) * k)), horizontal ? 2 : 3, std::max(count, 3));
    }
    a->ticker()->setTickCount(count);
  }
}

// A curve shows when neither its channel (the legend) nor its run (the strip) is hidden;
// the nominal belongs to no run. A run's divergence mark goes with its curves.
void PlotPanel::applyHidden(PlotState& s) {
  for (int i = 0; i < s.plot->plottableCount(); ++i) {
    QCPAbstractPlottable* p = s.plot->plottable(i);
    const bool channelShown = !s.hidden.contains(plottableChannel(p));
    p->setVisible(channelShown && (plottableIsNominal(p) || !hiddenRuns_.contains(plottableRun(p))));
    if (QCPPlottableLegendItem* item = s.plot->legend->itemWithPlottable(p))
      item->setTextColor(channelShown ? s.plot->legend->textColor() : kHiddenText);
  }
  for (int i = 0; i < s.plot->itemCount(); ++i)
    if (const int run = itemRun(s.plot->item(i)); run >= 0) s.plot->item(i)->setVisible(!hiddenRuns_.contains(run));
}

void PlotPanel::applyRunVisibility() {
  for (PlotState& s : plots_) {
    applyHidden(s);
    if (!s.userView) {
      s.haveAuto = false;  // fit the curves that remain
      applyRanges(s, final_);
    }
    static_cast<LivePlot*>(s.plot)->queueRedraw();
  }
}

void PlotPanel::onLegendClick(PlotState& s, QCPAbstractLegendItem* item) {
  auto* entry = qobject_cast<QCPPlottableLegendItem*>(item);
  if (!entry) return;
  const int channel = plottableChannel(entry->plottable());
  if (s.hidden.contains(channel)) s.hidden.remove(channel);
  else s.hidden.insert(channel);
  applyHidden(s);
  if (!s.userView) {
    s.haveAuto = false;  // fit the curves that remain
    applyRanges(s, final_);
  }
  static_cast<LivePlot*>(s.plot)->queueRedraw();
}

void PlotPanel::onMouseMove(PlotState& s, QMouseEvent* event) {
  QCustomPlot& plot = *s.plot;
  const QPointF pos = event->position();
  if (!plot.axisRect()->rect().contains(pos.toPoint())) {
    emit readout(QString());
    return;
  }
  const double x = plot.xAxis->pixelToCoord(pos.x());
  const double y = plot.yAxis->pixelToCoord(pos.y());
  QString text = figureTitle(s.figure) + QStringLiteral(" — ");
  if (s.figure == Figure::Phase) {
    text += QStringLiteral("%1 = %2,  %3 = %4").arg(plot.xAxis->label(), number(x), plot.yAxis->label(), number(y));
    emit readout(text);
    return;
  }
  // The value of each visible curve at the sample nearest the cursor's time.
  QStringList values;
  double sampleKey = x;
  for (int i = 0; i < plot.graphCount(); ++i) {
    QCPGraph* g = plot.graph(i);
    if (!g->visible() || g->data()->isEmpty()) continue;
    auto it = g->data()->findBegin(x, false);
    if (it == g->data()->constEnd()) --it;
    if (it != g->data()->constBegin()) {
      auto before = it - 1;
      if (std::abs(before->key - x) < std::abs(it->key - x)) it = before;
    }
    const double pixels = std::abs(plot.xAxis->coordToPixel(it->key) - pos.x());
    if (pixels > 8) continue;  // the cursor is beyond this curve's data
    sampleKey = it->key;
    values << QStringLiteral("%1 = %2").arg(g->name(), number(it->value));
  }
  text += QStringLiteral("t = %1 s").arg(number(sampleKey));
  if (!values.isEmpty()) text += QStringLiteral(":  ") + values.join(QStringLiteral(",  "));
  text += QStringLiteral("   ") + tr("(cursor at %1)").arg(number(y));
  emit readout(text);
}

void PlotPanel::showContextMenu(PlotState& s, const QPoint& pos) {
  QMenu menu(this);
  menu.addAction(tr("Reset view"), this, [this, &s] { resetView(s.figure); });
  menu.addAction(tr("Reset all views"), this, [this] { resetViews(); });
  QAction* showAll = menu.addAction(tr("Show all curves"), this, [this, &s] {
    s.hidden.clear();
    applyHidden(s);
    if (!s.userView) {
      s.haveAuto = false;
      applyRanges(s, final_);
    }
    static_cast<LivePlot*>(s.plot)->queueRedraw();
  });
  showAll->setEnabled(!s.hidden.isEmpty());
  menu.addSeparator();
  menu.addAction(tr("Export this plot…"), this, [this, &s] { emit exportRequested(s.figure); });
  menu.exec(s.plot->mapToGlobal(pos));
}

}  // namespace fpi::ui
