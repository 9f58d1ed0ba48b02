#include "ui/sweep_figure.h"

#include <cmath>
#include <limits>

#include <QCoreApplication>

#include <qcustomplot.h>

#include "ui/figures.h"

namespace fpi::ui {
namespace {

const QColor kDivergedColour(213, 94, 0);  // Okabe–Ito vermillion

bool numericAxis(const SweepAxis& axis, std::vector<double>* out = nullptr) {
  std::vector<double> values;
  for (const auto& v : axis.values) {
    bool ok = false;
    const double d = QString::fromStdString(v).toDouble(&ok);
    if (!ok || !std::isfinite(d)) return false;
    values.push_back(d);
  }
  if (out) *out = std::move(values);
  return true;
}

// Axis ticks at the value indices 0…n−1, labelled with the values (any spacing, any type).
QSharedPointer<QCPAxisTickerText> indexTicker(const SweepAxis& axis, std::size_t maxTicks = 12) {
  auto ticker = QSharedPointer<QCPAxisTickerText>::create();
  const std::size_t n = axis.values.size();
  const std::size_t every = std::max<std::size_t>(1, n / maxTicks);
  for (std::size_t i = 0; i < n; i += every) {
    // Numbers with six significant digits (0.30000000000000004 reads as 0.3).
    bool numeric = false;
    const double v = QString::fromStdString(axis.values[i]).toDouble(&numeric);
    ticker->addTick(static_cast<double>(i), numeric ? QString::number(v, 'g', 6) : QString::fromStdString(axis.values[i]));
  }
  return ticker;
}

// Log ticks whose labels differ: over less than a decade QCPAxisTickerLog falls back to
// linear steps (0.1216, 0.1218, …), which two significant digits would all print as 0.12.
class DistinctLogTicker : public QCPAxisTickerLog {
 protected:
  QVector<QString> createLabelVector(const QVector<double>& ticks, const QLocale& locale, QChar formatChar,
                                     int precision) override {
    QVector<QString> labels;
    for (int digits = precision; digits <= 17; ++digits) {
      labels = QCPAxisTickerLog::createLabelVector(ticks, locale, formatChar, digits);
      if (QSet<QString>(labels.begin(), labels.end()).size() == labels.size()) break;
    }
    return labels;
  }
};

// The rms error's log axis: 0.05, 0.1, 1 ("eb" with precision 0 printed 2·10⁻¹ twice),
// with more digits where the range needs them.
void setRmsErrorAxis(QCPAxis* axis) {
  axis->setScaleType(QCPAxis::stLogarithmic);
  axis->setTicker(QSharedPointer<DistinctLogTicker>::create());
  axis->setNumberFormat("gb");
  axis->setNumberPrecision(2);
}

// Viridis: perceptually uniform and readable with colour-vision deficiencies.
QCPColorGradient viridis() {
  QCPColorGradient g;
  g.clearColorStops();
  g.setColorStopAt(0.0, QColor(68, 1, 84));
  g.setColorStopAt(0.25, QColor(59, 82, 139));
  g.setColorStopAt(0.5, QColor(33, 145, 140));
  g.setColorStopAt(0.75, QColor(94, 201, 98));
  g.setColorStopAt(1.0, QColor(253, 231, 37));
  g.setNanHandling(QCPColorGradient::nhNanColor);
  g.setNanColor(QColor(235, 235, 235));
  return g;
}

// The diverged runs as crosses, counted in the legend; nothing when there are none.
void addDivergedMarkers(QCustomPlot& plot, const QVector<double>& x, const QVector<double>& y, double size) {
  if (x.isEmpty()) return;
  auto* d = plot.addGraph();
  d->setName(QCoreApplication::translate("fpi::ui::SweepFigure", "diverged (%1)").arg(x.size()));
  d->setLineStyle(QCPGraph::lsNone);
  d->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCross, kDivergedColour, size));
  d->setPen(QPen(kDivergedColour, 2));
  d->setData(x, y);
}

std::size_t divergedCount(const SweepResult& r) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < r.metrics.size(); ++i)
    if (r.done[i] && r.metrics[i].outcome.status == RunStatus::Diverged) ++n;
  return n;
}

QString titleOf(const SweepPlan& plan, const SweepResult& result) {
  const std::size_t diverged = divergedCount(result);
  QString t =
      QCoreApplication::translate("fpi::ui::SweepFigure", "rms tracking error over %1 runs").arg(plan.size());
  t += diverged ? QCoreApplication::translate("fpi::ui::SweepFigure", " — %1 of %2 diverged (marked ×)")
                      .arg(diverged)
                      .arg(result.completed)
                : QCoreApplication::translate("fpi::ui::SweepFigure", " — none diverged");
  if (result.completed < plan.size())
    t += QCoreApplication::translate("fpi::ui::SweepFigure", " — %1 not run")
             .arg(plan.size() - result.completed);
  return t;
}

void drawLine(QCustomPlot& plot, const SweepPlan& plan, const SweepResult& result) {
  const SweepAxis& axis = plan.axes[0];
  std::vector<double> xs;
  const bool numeric = numericAxis(axis, &xs);
  if (!numeric) {
    xs.clear();
    for (std::size_t i = 0; i < axis.values.size(); ++i) xs.push_back(static_cast<double>(i));
    plot.xAxis->setTicker(indexTicker(axis));
  }
  QVector<double> x, y, dx;
  double minY = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (!result.done[i]) continue;
    const Metrics& m = result.metrics[i];
    const double xi = xs[plan.valueIndex(i, 0)];
    if (m.outcome.status == RunStatus::Diverged) {
      dx << xi;
    } else if (m.rmsError && *m.rmsError > 0) {
      x << xi;
      y << *m.rmsError;
      minY = std::min(minY, *m.rmsError);
    }
  }
  auto* g = plot.addGraph();
  g->setName(QCoreApplication::translate("fpi::ui::SweepFigure", "rms_error (converged runs)"));
  g->setPen(QPen(QColor(0, 114, 178), 2));
  g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 6));
  g->setData(x, y, numeric);
  // Diverged runs have no rms error: crossed at the bottom of the converged ones.
  addDivergedMarkers(plot, dx, QVector<double>(dx.size(), std::isfinite(minY) ? minY : 1.0), 10);
  plot.xAxis->setLabel(QString::fromStdString(axis.key));
  plot.yAxis->setLabel(QCoreApplication::translate("fpi::ui::SweepFigure", "rms error of q (m)"));
  setRmsErrorAxis(plot.yAxis);
  plot.rescaleAxes();
  const double span = plot.xAxis->range().size();
  plot.xAxis->setRange(plot.xAxis->range().lower - 0.05 * span - 0.5 * (span == 0),
                       plot.xAxis->range().upper + 0.05 * span + 0.5 * (span == 0));
  plot.yAxis->setRange(plot.yAxis->range().lower / 1.5, plot.yAxis->range().upper * 1.5);
  plot.legend->setVisible(true);
}

// The panels of a heat map: one per combination of the keys after the first two, the
// last key varying fastest as in the plan (a single panel for two keys).
std::size_t panelCount(const SweepPlan& plan) {
  std::size_t n = 1;
  for (std::size_t a = 2; a < plan.axes.size(); ++a) n *= plan.axes[a].values.size();
  return n;
}

std::size_t panelOf(const SweepPlan& plan, std::size_t combination) {
  std::size_t panel = 0;
  for (std::size_t a = 2; a < plan.axes.size(); ++a)
    panel = panel * plan.axes[a].values.size() + plan.valueIndex(combination, a);
  return panel;
}

QString panelTitle(const SweepPlan& plan, std::size_t combination) {
  QStringList parts;
  for (std::size_t a = 2; a < plan.axes.size(); ++a)
    parts << QString::fromStdString(plan.axes[a].key) + " = " +
                 QString::fromStdString(plan.axes[a].values[plan.valueIndex(combination, a)]);
  return parts.join(", ");
}

void drawHeatMap(QCustomPlot& plot, const SweepPlan& plan, const SweepResult& result,
                 std::optional<std::pair<double, double>> operatingPoint) {
  const SweepAxis& ax = plan.axes[0];
  const SweepAxis& ay = plan.axes[1];
  const int nx = static_cast<int>(ax.values.size()), ny = static_cast<int>(ay.values.size());
  const std::size_t panels = panelCount(plan);
  const int columns = panels <= 3 ? static_cast<int>(panels) : panels == 4 ? 2 : panels <= 9 ? 3 : 4;
  const int rows = static_cast<int>((panels + columns - 1) / columns);

  // Panels: the axis rect drawSweep made for one map, a grid of titled rects for several.
  std::vector<QCPAxisRect*> rects;
  if (panels == 1) {
    rects.push_back(plot.axisRect());
  } else {
    plot.plotLayout()->remove(plot.axisRect());
    auto* grid = new QCPLayoutGrid;
    plot.plotLayout()->addElement(2, 0, grid);
    for (std::size_t p = 0; p < panels; ++p) {
      std::size_t first = 0;  // a combination of this panel, for its title
      while (first + 1 < plan.size() && panelOf(plan, first) != p) ++first;
      auto* cell = new QCPLayoutGrid;
      grid->addElement(static_cast<int>(p) / columns, static_cast<int>(p) % columns, cell);
      auto* caption = new QCPTextElement(&plot, panelTitle(plan, first), QFont("DejaVu Sans", 9, QFont::Bold));
      cell->addElement(0, 0, caption);
      auto* rect = new QCPAxisRect(&plot);
      cell->addElement(1, 0, rect);
      cell->setRowStretchFactor(0, 0.01);
      rects.push_back(rect);
    }
    plot.xAxis = rects[0]->axis(QCPAxis::atBottom);
    plot.yAxis = rects[0]->axis(QCPAxis::atLeft);
    plot.xAxis2 = rects[0]->axis(QCPAxis::atTop);
    plot.yAxis2 = rects[0]->axis(QCPAxis::atRight);
  }

  std::vector<QCPColorMap*> maps;
  std::vector<QVector<double>> dx(panels), dy(panels);
  for (auto* rect : rects) {
    auto* map = new QCPColorMap(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    map->data()->setSize(nx, ny);
    map->data()->setRange(QCPRange(0, nx - 1), QCPRange(0, ny - 1));
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j) map->data()->setCell(i, j, std::numeric_limits<double>::quiet_NaN());
    maps.push_back(map);
  }
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (std::size_t c = 0; c < plan.size(); ++c) {
    if (!result.done[c]) continue;
    const std::size_t p = panelOf(plan, c);
    const int i = static_cast<int>(plan.valueIndex(c, 0)), j = static_cast<int>(plan.valueIndex(c, 1));
    const Metrics& m = result.metrics[c];
    if (m.outcome.status == RunStatus::Diverged) {
      dx[p] << i;
      dy[p] << j;
    } else if (m.rmsError && *m.rmsError > 0) {
      maps[p]->data()->setCell(i, j, *m.rmsError);
      lo = std::min(lo, *m.rmsError);
      hi = std::max(hi, *m.rmsError);
    }
  }
  // One colour scale for every panel, so that a colour means the same error in each.
  auto* scale = new QCPColorScale(&plot);
  plot.plotLayout()->addElement(2, 1, scale);
  scale->setType(QCPAxis::atRight);
  scale->setDataScaleType(QCPAxis::stLogarithmic);
  setRmsErrorAxis(scale->axis());
  scale->axis()->setLabel(QCoreApplication::translate("fpi::ui::SweepFigure", "rms error of q (m), log scale"));
  for (auto* map : maps) {
    map->setColorScale(scale);
    map->setGradient(viridis());
    map->setInterpolate(false);
  }
  if (std::isfinite(lo)) scale->setDataRange(QCPRange(lo, hi > lo ? hi : lo * 10));
  // Rects of one row share top and bottom margins, of one column left and right ones.
  std::vector<QCPMarginGroup*> rowMargins(rows), columnMargins(columns);
  for (auto& g : rowMargins) g = new QCPMarginGroup(&plot);
  for (auto& g : columnMargins) g = new QCPMarginGroup(&plot);
  for (std::size_t p = 0; p < rects.size(); ++p) {
    rects[p]->setMarginGroup(QCP::msBottom | QCP::msTop, rowMargins[p / columns]);
    rects[p]->setMarginGroup(QCP::msLeft | QCP::msRight, columnMargins[p % columns]);
  }
  if (panels == 1) scale->setMarginGroup(QCP::msBottom | QCP::msTop, rowMargins[0]);

  // Diverged cells, crossed; the legend counts them once for all panels.
  std::size_t diverged = 0;
  for (const auto& d : dx) diverged += static_cast<std::size_t>(d.size());
  bool inLegend = false;
  for (std::size_t p = 0; p < rects.size(); ++p) {
    if (dx[p].isEmpty()) continue;
    auto* d = plot.addGraph(rects[p]->axis(QCPAxis::atBottom), rects[p]->axis(QCPAxis::atLeft));
    d->setName(QCoreApplication::translate("fpi::ui::SweepFigure", "diverged (%1)").arg(diverged));
    d->setLineStyle(QCPGraph::lsNone);
    d->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCross, kDivergedColour, panels == 1 ? 9 : 7));
    d->setPen(QPen(kDivergedColour, 2));
    d->setData(dx[p], dy[p]);
    if (inLegend) d->removeFromLegend();
    inLegend = true;
  }
  if (operatingPoint && panels == 1) {
    const auto ix = sweepIndexOf(ax, operatingPoint->first), iy = sweepIndexOf(ay, operatingPoint->second);
    if (ix && iy) {
      auto* p = plot.addGraph();
      p->setName(QCoreApplication::translate("fpi::ui::SweepFigure", "current scenario"));
      p->setLineStyle(QCPGraph::lsNone);
      p->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, Qt::white, QColor(0, 0, 0), 14));
      p->setPen(QPen(Qt::white, 3));
      p->setData(QVector<double>{*ix}, QVector<double>{*iy});
    }
  }
  const std::size_t maxTicks = panels == 1 ? 12 : 6;  // small panels have room for fewer labels
  for (std::size_t p = 0; p < rects.size(); ++p) {
    QCPAxis* x = rects[p]->axis(QCPAxis::atBottom);
    QCPAxis* y = rects[p]->axis(QCPAxis::atLeft);
    x->setTicker(indexTicker(ax, maxTicks));
    y->setTicker(indexTicker(ay, maxTicks));
    // Keys once per row and column of panels: under the bottom row, left of the first column.
    if (p + columns >= panels) x->setLabel(QString::fromStdString(ax.key));
    if (static_cast<int>(p) % columns == 0) y->setLabel(QString::fromStdString(ay.key));
    x->setRange(-0.5, nx - 0.5);
    y->setRange(-0.5, ny - 0.5);
    x->grid()->setVisible(false);
    y->grid()->setVisible(false);
  }
  plot.legend->setVisible(plot.graphCount() > 0);
}

}  // namespace

void drawSweep(QCustomPlot& plot, const SweepPlan& plan, const SweepResult& result,
               std::optional<std::pair<double, double>> operatingPoint) {
  plot.clearPlottables();
  plot.clearItems();
  plot.plotLayout()->clear();
  auto* rect = new QCPAxisRect(&plot);
  plot.plotLayout()->addElement(2, 0, rect);
  plot.xAxis = rect->axis(QCPAxis::atBottom);
  plot.yAxis = rect->axis(QCPAxis::atLeft);
  plot.xAxis2 = rect->axis(QCPAxis::atTop);
  plot.yAxis2 = rect->axis(QCPAxis::atRight);
  // The legend in a row of its own under the title, so that it never hides the data.
  QCPTextElement* title = addTitleAndLegendRows(plot, titleOf(plan, result), 4);
  plot.setAntialiasedElements(QCP::aeAll);
  if (plan.axes.size() == 1) {
    drawLine(plot, plan, result);
  } else if (const auto why = sweepFigureUnavailable(plan)) {
    title->setText(titleOf(plan, result) + "\n(" + *why + ")");
  } else {
    if (plan.axes.size() > 2) {
      QStringList keys;
      for (std::size_t a = 2; a < plan.axes.size(); ++a) keys << QString::fromStdString(plan.axes[a].key);
      title->setText(
          titleOf(plan, result) + "\n" +
          QCoreApplication::translate("fpi::ui::SweepFigure", "one map per value of %1").arg(keys.join(" × ")));
    }
    drawHeatMap(plot, plan, result, operatingPoint);
  }
}

std::optional<QString> sweepFigureUnavailable(const SweepPlan& plan) {
  if (plan.axes.size() <= 2) return std::nullopt;
  const std::size_t panels = panelCount(plan);
  if (panels <= kMaxSweepPanels) return std::nullopt;
  QStringList keys;
  for (std::size_t a = 2; a < plan.axes.size(); ++a) keys << QString::fromStdString(plan.axes[a].key);
  return QCoreApplication::translate(
             "fpi::ui::SweepFigure",
             "%1 maps, one per value of %2, would be too many for one figure (at most %3); the results are in "
             "sweep.csv")
      .arg(panels)
      .arg(keys.join(" × "))
      .arg(kMaxSweepPanels);
}

bool saveSweepFigure(const SweepPlan& plan, const SweepResult& result, ImageFormat format, const QString& path,
                     int width, int height, QString* error) {
  QCustomPlot plot;
  plot.resize(width, height);
  drawSweep(plot, plan, result);
  return savePlot(plot, format, path, width, height, error);
}

std::optional<double> sweepIndexOf(const SweepAxis& axis, double v) {
  std::vector<double> xs;
  if (!numericAxis(axis, &xs) || xs.empty()) return std::nullopt;
  if (xs.size() == 1) return 0.0;
  for (std::size_t k = 0; k + 1 < xs.size(); ++k) {
    const double a0 = xs[k], a1 = xs[k + 1];
    if ((v - a0) * (v - a1) <= 0 && a1 != a0) return k + (v - a0) / (a1 - a0);
  }
  return std::nullopt;
}

std::optional<std::pair<std::size_t, std::size_t>> sweepCellAt(const SweepPlan& plan, double x, double y) {
  if (plan.axes.size() != 2) return std::nullopt;
  const long i = std::lround(x), j = std::lround(y);
  if (i < 0 || j < 0 || i >= static_cast<long>(plan.axes[0].values.size()) ||
      j >= static_cast<long>(plan.axes[1].values.size()))
    return std::nullopt;
  return std::make_pair(static_cast<std::size_t>(i), static_cast<std::size_t>(j));
}

}  // namespace fpi::ui
