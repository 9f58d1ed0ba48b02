#include "ui/sweep_figure.h"

#include <cmath>
#include <limits>

#include <qcustomplot.h>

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
QSharedPointer<QCPAxisTickerText> indexTicker(const SweepAxis& axis) {
  auto ticker = QSharedPointer<QCPAxisTickerText>::create();
  const std::size_t n = axis.values.size();
  const std::size_t every = std::max<std::size_t>(1, n / 12);
  for (std::size_t i = 0; i < n; i += every) {
    // Numbers with six significant digits (0.30000000000000004 reads as 0.3).
    bool numeric = false;
    const double v = QString::fromStdString(axis.values[i]).toDouble(&numeric);
    ticker->addTick(static_cast<double>(i), numeric ? QString::number(v, 'g', 6) : QString::fromStdString(axis.values[i]));
  }
  return ticker;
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
  d->setName(QString("diverged (%1)").arg(x.size()));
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
  QString t = "rms tracking error over " + QString::number(plan.scenarios.size()) + " runs";
  t += diverged ? QString(" — %1 of %2 diverged (marked ×)").arg(diverged).arg(result.completed)
                : QString(" — none diverged");
  if (result.completed < plan.scenarios.size())
    t += QString(" — %1 not run").arg(plan.scenarios.size() - result.completed);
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
  for (std::size_t i = 0; i < plan.scenarios.size(); ++i) {
    if (!result.done[i]) continue;
    const Metrics& m = result.metrics[i];
    const double xi = xs[plan.index[i][0]];
    if (m.outcome.status == RunStatus::Diverged) {
      dx << xi;
    } else if (m.rmsError && *m.rmsError > 0) {
      x << xi;
      y << *m.rmsError;
      minY = std::min(minY, *m.rmsError);
    }
  }
  auto* g = plot.addGraph();
  g->setName("rms_error (converged runs)");
  g->setPen(QPen(QColor(0, 114, 178), 2));
  g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 6));
  g->setData(x, y, numeric);
  // Diverged runs have no rms error: crossed at the bottom of the converged ones.
  addDivergedMarkers(plot, dx, QVector<double>(dx.size(), std::isfinite(minY) ? minY : 1.0), 10);
  plot.xAxis->setLabel(QString::fromStdString(axis.key));
  plot.yAxis->setLabel("rms error of q (m)");
  plot.yAxis->setScaleType(QCPAxis::stLogarithmic);
  plot.yAxis->setTicker(QSharedPointer<QCPAxisTickerLog>::create());
  plot.yAxis->setNumberFormat("gb");  // 0.05, 0.1, 1 — "eb" with precision 0 printed 2·10⁻¹ twice
  plot.yAxis->setNumberPrecision(2);
  plot.rescaleAxes();
  const double span = plot.xAxis->range().size();
  plot.xAxis->setRange(plot.xAxis->range().lower - 0.05 * span - 0.5 * (span == 0),
                       plot.xAxis->range().upper + 0.05 * span + 0.5 * (span == 0));
  plot.yAxis->setRange(plot.yAxis->range().lower / 1.5, plot.yAxis->range().upper * 1.5);
  plot.legend->setVisible(true);
}

void drawHeatMap(QCustomPlot& plot, const SweepPlan& plan, const SweepResult& result,
                 std::optional<std::pair<double, double>> operatingPoint) {
  const SweepAxis& ax = plan.axes[0];
  const SweepAxis& ay = plan.axes[1];
  const int nx = static_cast<int>(ax.values.size()), ny = static_cast<int>(ay.values.size());
  auto* map = new QCPColorMap(plot.xAxis, plot.yAxis);
  map->data()->setSize(nx, ny);
  map->data()->setRange(QCPRange(0, nx - 1), QCPRange(0, ny - 1));
  QVector<double> dx, dy;
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) map->data()->setCell(i, j, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t c = 0; c < plan.scenarios.size(); ++c) {
    if (!result.done[c]) continue;
    const int i = static_cast<int>(plan.index[c][0]), j = static_cast<int>(plan.index[c][1]);
    const Metrics& m = result.metrics[c];
    if (m.outcome.status == RunStatus::Diverged) {
      dx << i;
      dy << j;
    } else if (m.rmsError && *m.rmsError > 0) {
      map->data()->setCell(i, j, *m.rmsError);
      lo = std::min(lo, *m.rmsError);
      hi = std::max(hi, *m.rmsError);
    }
  }
  auto* scale = new QCPColorScale(&plot);
  plot.plotLayout()->addElement(2, 1, scale);
  scale->setType(QCPAxis::atRight);
  scale->setDataScaleType(QCPAxis::stLogarithmic);
  scale->axis()->setTicker(QSharedPointer<QCPAxisTickerLog>::create());
  scale->axis()->setNumberFormat("gb");  // 0.05, 0.1, 1 — "eb" with precision 0 printed 2·10⁻¹ twice
  scale->axis()->setNumberPrecision(2);
  scale->axis()->setLabel("rms error of q (m), log scale");
  map->setColorScale(scale);
  map->setGradient(viridis());
  map->setInterpolate(false);
  if (std::isfinite(lo)) map->setDataRange(QCPRange(lo, hi > lo ? hi : lo * 10));
  auto* margins = new QCPMarginGroup(&plot);
  plot.axisRect()->setMarginGroup(QCP::msBottom | QCP::msTop, margins);
  scale->setMarginGroup(QCP::msBottom | QCP::msTop, margins);

  addDivergedMarkers(plot, dx, dy, 9);
  if (operatingPoint) {
    // Operating point in index coordinates: interpolate between neighbouring values.
    auto toIndex = [](const SweepAxis& a, double v) -> std::optional<double> {
      std::vector<double> xs;
      if (!numericAxis(a, &xs) || xs.empty()) return std::nullopt;
      if (xs.size() == 1) return 0.0;
      for (std::size_t k = 0; k + 1 < xs.size(); ++k) {
        const double a0 = xs[k], a1 = xs[k + 1];
        if ((v - a0) * (v - a1) <= 0 && a1 != a0) return k + (v - a0) / (a1 - a0);
      }
      return std::nullopt;
    };
    const auto ix = toIndex(ax, operatingPoint->first), iy = toIndex(ay, operatingPoint->second);
    if (ix && iy) {
      auto* p = plot.addGraph();
      p->setName("current scenario");
      p->setLineStyle(QCPGraph::lsNone);
      p->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, Qt::white, QColor(0, 0, 0), 14));
      p->setPen(QPen(Qt::white, 3));
      p->setData(QVector<double>{*ix}, QVector<double>{*iy});
    }
  }
  plot.xAxis->setTicker(indexTicker(ax));
  plot.yAxis->setTicker(indexTicker(ay));
  plot.xAxis->setLabel(QString::fromStdString(ax.key));
  plot.yAxis->setLabel(QString::fromStdString(ay.key));
  plot.xAxis->setRange(-0.5, nx - 0.5);
  plot.yAxis->setRange(-0.5, ny - 0.5);
  plot.xAxis->grid()->setVisible(false);
  plot.yAxis->grid()->setVisible(false);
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
  auto* title = new QCPTextElement(&plot, titleOf(plan, result), QFont("DejaVu Sans", 12, QFont::Bold));
  plot.plotLayout()->addElement(0, 0, title);
  plot.plotLayout()->setRowStretchFactor(0, 0.01);
  // The legend sits in a row of its own under the title, so it never hides a cell.
  plot.legend = new QCPLegend;
  auto* legendRow = new QCPLayoutGrid;
  plot.plotLayout()->addElement(1, 0, legendRow);
  legendRow->addElement(0, 0, plot.legend);
  legendRow->setMargins(QMargins(0, 0, 0, 4));
  plot.legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
  plot.legend->setWrap(4);
  plot.legend->setBorderPen(Qt::NoPen);
  plot.legend->setLayer("legend");
  plot.plotLayout()->setRowStretchFactor(1, 0.01);
  plot.legend->setFont(QFont("DejaVu Sans", 9));
  plot.setAntialiasedElements(QCP::aeAll);
  if (plan.axes.size() == 1) drawLine(plot, plan, result);
  else if (plan.axes.size() == 2) drawHeatMap(plot, plan, result, operatingPoint);
  else title->setText(titleOf(plan, result) + "\n(more than two swept keys: see sweep.csv)");
}

bool saveSweepFigure(const SweepPlan& plan, const SweepResult& result, ImageFormat format, const QString& path,
                     int width, int height, QString* error) {
  QCustomPlot plot;
  plot.resize(width, height);
  drawSweep(plot, plan, result);
  return savePlot(plot, format, path, width, height, error);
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
