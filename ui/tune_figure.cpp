#include "ui/tune_figure.h"

#include <cmath>
#include <limits>
#include <map>

#include <QCoreApplication>

#include <qcustomplot.h>

#include "ui/figures.h"

namespace fpi::ui {
namespace {

const QColor kDivergedColour(213, 94, 0);  // Okabe–Ito vermillion, as the sweep's crosses
const QColor kGlobalColour(0, 114, 178);   // blue
const QColor kLocalColour(230, 159, 0);    // orange

// Viridis, as the sweep's heat map: perceptually uniform and readable with colour-vision
// deficiencies.
QCPColorGradient viridis() {
  QCPColorGradient g;
  g.clearColorStops();
  g.setColorStopAt(0.0, QColor(68, 1, 84));
  g.setColorStopAt(0.25, QColor(59, 82, 139));
  g.setColorStopAt(0.5, QColor(33, 145, 140));
  g.setColorStopAt(0.75, QColor(94, 201, 98));
  g.setColorStopAt(1.0, QColor(253, 231, 37));
  return g;
}

QString number(double v) { return QString::number(v, 'g', 4); }

QString titleOf(const TuneSettings& settings, const TuneResult& result) {
  const QString metric = QString::fromLatin1(toString(settings.objective).data());
  if (!result.best)
    return QCoreApplication::translate("fpi::ui::TuneFigure", "tune of %1: no point evaluated").arg(metric);
  const TuneEvaluation& best = result.evaluations[*result.best];
  QStringList at;
  for (std::size_t k = 0; k < settings.axes.size(); ++k)
    at << QString::fromStdString(settings.axes[k].key) + " = " + number(best.values[k]);
  QString title =
      settings.over.empty() ? QCoreApplication::translate("fpi::ui::TuneFigure", "best %1 %2 at evaluation %3 of %4")
                                  .arg(metric, number(best.objective))
      : settings.robust == TuneRobust::Worst
          ? QCoreApplication::translate("fpi::ui::TuneFigure", "best worst-variant %1 %2 at evaluation %3 of %4")
                .arg(metric, number(best.objective))
          : QCoreApplication::translate("fpi::ui::TuneFigure", "best mean %1 %2 at evaluation %3 of %4")
                .arg(metric, number(best.objective));
  title = title.arg(*result.best + 1).arg(result.evaluations.size());
  return title + "\n" + at.join(", ");
}

// Log ticks at 1, 2 and 5 times the powers of ten within the range, so that a range of a
// decade or two is labelled along its whole length (QCPAxisTickerLog labels only the
// powers of ten there, or falls back to linear steps); a range that holds fewer than three
// of them gets linear steps. Labels have the fewest digits that tell them apart.
class OneTwoFiveTicker : public QCPAxisTicker {
 protected:
  QVector<double> createTickVector(double tickStep, const QCPRange& range) override {
    QVector<double> ticks;
    if (range.lower > 0 && range.upper > range.lower)
      for (int e = static_cast<int>(std::floor(std::log10(range.lower))); e <= std::ceil(std::log10(range.upper)); ++e)
        for (const double m : {1.0, 2.0, 5.0}) {
          const double v = m * std::pow(10.0, e);
          if (v >= range.lower && v <= range.upper) ticks << v;
        }
    return ticks.size() >= 3 ? ticks : QCPAxisTicker::createTickVector(tickStep, range);
  }
  QVector<double> createSubTickVector(int, const QVector<double>&) override { return {}; }
  QVector<QString> createLabelVector(const QVector<double>& ticks, const QLocale& locale, QChar, int) override {
    QVector<QString> labels;
    for (int digits = 2; digits <= 17; ++digits) {
      labels.clear();
      for (double t : ticks) labels << locale.toString(t, 'g', digits);
      if (QSet<QString>(labels.begin(), labels.end()).size() == labels.size()) break;
    }
    return labels;
  }
};

// The objective axis: logarithmic when every finite objective is positive.
void setObjectiveAxis(QCPAxis* axis, bool logarithmic) {
  if (!logarithmic) return;
  axis->setScaleType(QCPAxis::stLogarithmic);
  axis->setTicker(QSharedPointer<OneTwoFiveTicker>::create());
}

QCPGraph* dots(QCustomPlot& plot, QCPAxisRect* rect, const QString& name, QCPScatterStyle style) {
  auto* g = plot.addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
  g->setName(name);
  g->setLineStyle(QCPGraph::lsNone);
  g->setScatterStyle(style);
  return g;
}

}  // namespace

void drawTune(QCustomPlot& plot, const TuneSettings& settings, const TuneResult& result) {
  plot.clearPlottables();
  plot.clearItems();
  plot.plotLayout()->clear();
  plot.setAntialiasedElements(QCP::aeAll);
  // The legend in a row of its own under the title, so that it never hides the data.
  addTitleAndLegendRows(plot, titleOf(settings, result), 6);
  auto* panels = new QCPLayoutGrid;
  plot.plotLayout()->addElement(2, 0, panels);

  const QString metric = QString::fromLatin1(toString(settings.objective).data());
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  bool positive = true;
  for (const auto& e : result.evaluations)
    if (std::isfinite(e.objective)) {
      lo = std::min(lo, e.objective);
      hi = std::max(hi, e.objective);
      positive = positive && e.objective > 0.0;
    }
  const bool anyFinite = std::isfinite(lo);
  const bool logarithmic = positive && anyFinite;
  // Diverged points are drawn above the finite ones.
  const double top = !anyFinite ? 1.0 : logarithmic ? hi * 2.0 : hi + 0.1 * std::max(hi - lo, std::abs(hi) + 1e-300);

  // The objective of each evaluation, by phase, and the best so far.
  auto* history = new QCPAxisRect(&plot);
  panels->addElement(0, 0, history);
  QVector<double> gx, gy, lx, ly, sx, sy, dx, dy, bx, by;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < result.evaluations.size(); ++i) {
    const TuneEvaluation& e = result.evaluations[i];
    const double x = static_cast<double>(i + 1);
    if (!std::isfinite(e.objective)) {
      dx << x;
      dy << top;
    } else if (e.phase == TunePhase::Start) {
      sx << x;
      sy << e.objective;
    } else if (e.phase == TunePhase::Local) {
      lx << x;
      ly << e.objective;
    } else {
      gx << x;
      gy << e.objective;
    }
    best = std::min(best, e.objective);
    if (std::isfinite(best)) {
      bx << x;
      by << best;
    }
  }
  auto* bestLine = plot.addGraph(history->axis(QCPAxis::atBottom), history->axis(QCPAxis::atLeft));
  bestLine->setName(QCoreApplication::translate("fpi::ui::TuneFigure", "best so far"));
  bestLine->setLineStyle(QCPGraph::lsStepLeft);
  bestLine->setPen(QPen(Qt::black, 2));
  bestLine->setData(bx, by, true);
  dots(plot, history, QCoreApplication::translate("fpi::ui::TuneFigure", "global phase"),
       QCPScatterStyle(QCPScatterStyle::ssDisc, kGlobalColour, 5))
      ->setData(gx, gy, true);
  dots(plot, history, QCoreApplication::translate("fpi::ui::TuneFigure", "local phase"),
       QCPScatterStyle(QCPScatterStyle::ssDisc, kLocalColour, 5))
      ->setData(lx, ly, true);
  if (!sx.isEmpty())
    dots(plot, history, QCoreApplication::translate("fpi::ui::TuneFigure", "the scenario's own values"),
         QCPScatterStyle(QCPScatterStyle::ssSquare, QPen(Qt::black, 1.5), Qt::white, 8))
        ->setData(sx, sy, true);
  if (!dx.isEmpty())
    dots(plot, history, QCoreApplication::translate("fpi::ui::TuneFigure", "diverged (%1)").arg(dx.size()),
         QCPScatterStyle(QCPScatterStyle::ssCross, QPen(kDivergedColour, 2), Qt::NoBrush, 8))
        ->setData(dx, dy, true);
  QCPAxis* hx = history->axis(QCPAxis::atBottom);
  QCPAxis* hy = history->axis(QCPAxis::atLeft);
  hx->setLabel(QCoreApplication::translate("fpi::ui::TuneFigure", "evaluation"));
  const QString objectiveLabel =
      settings.over.empty() ? metric
      : settings.robust == TuneRobust::Worst
          ? QCoreApplication::translate("fpi::ui::TuneFigure", "%1 of the worst variant").arg(metric)
          : QCoreApplication::translate("fpi::ui::TuneFigure", "mean %1 of the variants").arg(metric);
  hy->setLabel(objectiveLabel);
  setObjectiveAxis(hy, logarithmic);
  hx->setRange(-0.01 * static_cast<double>(result.evaluations.size()),
               std::max<double>(1.0, static_cast<double>(result.evaluations.size())) + 1);
  if (anyFinite) {
    if (logarithmic) hy->setRange(lo / 1.5, (dx.isEmpty() ? hi : top) * 1.5);
    else hy->setRange(lo - 0.05 * (top - lo + 1e-300), top + 0.05 * (top - lo + 1e-300));
  }

  // Two keys: the points over the box, coloured by objective, the best one ringed.
  if (settings.axes.size() == 2) {
    auto* box = new QCPAxisRect(&plot);
    panels->addElement(0, 1, box);
    auto* scale = new QCPColorScale(&plot);
    panels->addElement(0, 2, scale);
    scale->setType(QCPAxis::atRight);
    scale->setGradient(viridis());
    if (logarithmic) {
      scale->setDataScaleType(QCPAxis::stLogarithmic);
      setObjectiveAxis(scale->axis(), true);
    }
    const QCPRange range(anyFinite ? lo : 0.0, anyFinite && hi > lo ? hi : (anyFinite ? lo * 10 + 1e-300 : 1.0));
    scale->setDataRange(range);
    scale->axis()->setLabel(objectiveLabel);
    auto* margins = new QCPMarginGroup(&plot);
    history->setMarginGroup(QCP::msBottom | QCP::msTop, margins);
    box->setMarginGroup(QCP::msBottom | QCP::msTop, margins);
    scale->setMarginGroup(QCP::msBottom | QCP::msTop, margins);
    QCPColorGradient gradient = viridis();
    std::map<QRgb, QCPGraph*> byColour;  // one graph per colour: QCPGraph has one scatter style
    QVector<double> ddx, ddy;
    for (const auto& e : result.evaluations) {
      if (!std::isfinite(e.objective)) {
        ddx << e.values[0];
        ddy << e.values[1];
        continue;
      }
      const QRgb colour = gradient.color(e.objective, range, logarithmic);
      auto& g = byColour[colour];
      if (!g) {
        g = dots(plot, box, {}, QCPScatterStyle(QCPScatterStyle::ssDisc, QColor::fromRgb(colour), 6));
        g->removeFromLegend();
      }
      g->addData(e.values[0], e.values[1]);
    }
    if (!ddx.isEmpty()) {
      auto* d =
          dots(plot, box, {}, QCPScatterStyle(QCPScatterStyle::ssCross, QPen(kDivergedColour, 2), Qt::NoBrush, 8));
      d->setData(ddx, ddy);
      d->removeFromLegend();
    }
    if (!result.evaluations.empty() && result.evaluations.front().phase == TunePhase::Start) {
      const TuneEvaluation& own = result.evaluations.front();
      auto* mark =
          dots(plot, box, {}, QCPScatterStyle(QCPScatterStyle::ssSquare, QPen(Qt::black, 1.5), Qt::NoBrush, 10));
      mark->setData(QVector<double>{own.values[0]}, QVector<double>{own.values[1]});
      mark->removeFromLegend();
    }
    if (result.best) {
      const TuneEvaluation& b = result.evaluations[*result.best];
      auto* mark = dots(plot, box, QCoreApplication::translate("fpi::ui::TuneFigure", "best point"),
                        QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(Qt::black, 2.5), Qt::NoBrush, 16));
      mark->setData(QVector<double>{b.values[0]}, QVector<double>{b.values[1]});
    }
    QCPAxis* x = box->axis(QCPAxis::atBottom);
    QCPAxis* y = box->axis(QCPAxis::atLeft);
    x->setLabel(QString::fromStdString(settings.axes[0].key));
    y->setLabel(QString::fromStdString(settings.axes[1].key));
    auto pad = [](const TuneAxis& a) { return 0.03 * (a.hi - a.lo) + (a.integer ? 0.5 : 0.0); };
    x->setRange(settings.axes[0].lo - pad(settings.axes[0]), settings.axes[0].hi + pad(settings.axes[0]));
    y->setRange(settings.axes[1].lo - pad(settings.axes[1]), settings.axes[1].hi + pad(settings.axes[1]));
  }
  plot.legend->setVisible(plot.legend->itemCount() > 0);
}

bool saveTuneFigure(const TuneSettings& settings, const TuneResult& result, ImageFormat format, const QString& path,
                    int width, int height, QString* error) {
  QCustomPlot plot;
  plot.resize(width, height);
  drawTune(plot, settings, result);
  return savePlot(plot, format, path, width, height, error);
}

}  // namespace fpi::ui
