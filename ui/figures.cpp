// Setting up a figure (ui/figures.h): its layout, axes, curves and legend.
#include "ui/figures.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <QFontInfo>
#include <QLocale>
#include <QVariant>

#include <qcustomplot.h>

#include "ui/dashed_lines.h"
#include "ui/figure_data.h"
#include "ui/figure_text.h"

namespace fpi::ui {

using namespace figure_parts;

namespace {

// ---------------------------------------------------------------------------------------
// Tick labels: every label of an axis has the same number of decimals (so labels keep
// their width while a live plot grows), and very large or small values share one power
// of ten ("1.5·10⁻⁵"), which QCustomPlot typesets from the "e" notation.

// The labels never run into each other: on a short axis the step grows (1, 2, 2.5, 5 × 10ⁿ)
// until neighbouring labels are apart by their size and a gap (a label's height on a
// value axis, its width on a time axis), at the axis's last laid-out length.
class ReadableTicker : public QCPAxisTicker {
 public:
  explicit ReadableTicker(const QCPAxis* axis = nullptr) : axis_(axis) {}

 protected:
  double getTickStep(const QCPRange& range) override {
    step_ = QCPAxisTicker::getTickStep(range);
    for (int grow = 0; grow < 12 && crowded(range); ++grow) step_ = nextNiceStep(step_);
    setDecimals(range, step_, exponent_, decimals_);
    return step_;
  }

  QString getTickLabel(double tick, const QLocale& locale, QChar, int) override {
    return label(tick, locale, step_, exponent_, decimals_);
  }

 private:
  static void setDecimals(const QCPRange& range, double step, int& exponent, int& decimals) {
    const double largest = std::max(std::abs(range.lower), std::abs(range.upper));
    exponent = largest >= 1e5 || (largest < 1e-2 && largest > 0) ? static_cast<int>(std::floor(std::log10(largest))) : 0;
    const double scaledStep = step / std::pow(10.0, exponent);
    decimals = 0;
    while (decimals < 6) {
      const double shifted = scaledStep * std::pow(10.0, decimals);
      if (std::abs(shifted - std::round(shifted)) < 1e-6 * std::max(1.0, shifted)) break;
      ++decimals;
    }
  }

  static QString label(double tick, const QLocale& locale, double step, int exponent, int decimals) {
    if (std::abs(tick) < step * 1e-9) tick = 0.0;  // "-0.0" and "1e-17" of rounding
    if (exponent == 0) return locale.toString(tick, 'f', decimals);
    if (tick == 0.0) return QStringLiteral("0");
    const double mantissa = tick / std::pow(10.0, exponent);
    return locale.toString(mantissa, 'f', decimals) + QStringLiteral("e%1").arg(exponent);
  }

  static double nextNiceStep(double step) {
    const double magnitude = std::pow(10.0, std::floor(std::log10(step)));
    const double mantissa = step / magnitude;
    for (double m : {2.0, 2.5, 5.0, 10.0})
      if (m > mantissa * (1 + 1e-9)) return m * magnitude;
    return 20.0 * magnitude;
  }

  // Whether labels `step_` apart would touch on the axis as it was last laid out.
  bool crowded(const QCPRange& range) const {
    if (!axis_ || !axis_->axisRect() || !(step_ > 0) || !(range.size() > 0)) return false;
    const bool horizontal = axis_->orientation() == Qt::Horizontal;
    const int length = horizontal ? axis_->axisRect()->width() : axis_->axisRect()->height();
    if (length <= 1) return false;
    const double pixelsPerTick = length * step_ / range.size();
    const QFontMetricsF metrics(axis_->tickLabelFont());
    if (!horizontal) return pixelsPerTick < 1.6 * metrics.height();
    int exponent = 0, decimals = 0;
    setDecimals(range, step_, exponent, decimals);
    const QLocale c = QLocale::c();
    const double wide = std::max(metrics.horizontalAdvance(label(range.lower, c, step_, exponent, decimals)),
                                 metrics.horizontalAdvance(label(range.upper, c, step_, exponent, decimals)));
    return pixelsPerTick < wide + 3 * metrics.averageCharWidth();
  }

  const QCPAxis* axis_ = nullptr;
  double step_ = 1.0;
  int exponent_ = 0;
  int decimals_ = 0;
};

// ---------------------------------------------------------------------------------------
// The phase portrait of a long run retraces its orbit hundreds of times, and a QCPCurve
// has no adaptive sampling: it strokes every segment (~0.5 s for a million points, the
// dashed nominal worst of all). Drawn segments that add nothing are skipped: steps shorter
// than half a pixel, and segments along pixels the curve has already covered.
// The data stay complete (a reader's zoom or a test sees every point); only the drawing
// is thinned, and only for curves of many points.

class ThinnedCurve : public QCPCurve {
 public:
  using QCPCurve::QCPCurve;
  static constexpr int kThinFrom = 20000;  // points; smaller curves are drawn as they are

 protected:
  void draw(QCPPainter* painter) override {
    if (mDataContainer->size() < kThinFrom || mLineStyle != lsLine || !mKeyAxis || !mValueAxis) {
      QCPCurve::draw(painter);
      return;
    }
    QVector<QPointF> lines = thinnedLines();
    painter->setPen(mPen);
    painter->setBrush(Qt::NoBrush);
    drawCurveLine(painter, lines);  // NaN points separate the polylines
  }
  void drawCurveLine(QCPPainter* painter, const QVector<QPointF>& lines) const override {
    if (!drawsLineItself(*painter, lines, mKeyAxis)) {
      QCPCurve::drawCurveLine(painter, lines);
      return;
    }
    applyDefaultAntialiasingHint(painter);
    drawDashesAsLines(*painter, lines);
  }

 private:
  QVector<QPointF> thinnedLines() const {
    const QRect rect = mKeyAxis->axisRect()->rect();
    const int w = std::max(1, rect.width() + 8), h = std::max(1, rect.height() + 8);
    const QRectF box(rect.left() - 4, rect.top() - 4, w, h);  // drawn area, with margin for the pen
    std::vector<std::uint8_t> covered(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
    auto cell = [&](const QPointF& p) -> std::uint8_t& {
      const int x = std::clamp(static_cast<int>(p.x() - box.left()), 0, w - 1);
      const int y = std::clamp(static_cast<int>(p.y() - box.top()), 0, h - 1);
      return covered[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)];
    };
    auto cover = [&](const QPointF& a, const QPointF& b) {
      const int steps = static_cast<int>(std::abs(b.x() - a.x()) + std::abs(b.y() - a.y())) + 1;
      for (int k = 0; k <= steps; ++k) cell(a + (b - a) * (static_cast<double>(k) / steps)) = 1;
    };
    // Every pixel along a–b (sampled at most one pixel apart) is drawn already.
    auto coveredAlong = [&](const QPointF& a, const QPointF& b) {
      const int steps = static_cast<int>(std::abs(b.x() - a.x()) + std::abs(b.y() - a.y())) + 1;
      for (int k = 0; k <= steps; ++k)
        if (!cell(a + (b - a) * (static_cast<double>(k) / steps))) return false;
      return true;
    };
    const QPointF gap(qQNaN(), qQNaN());
    QVector<QPointF> out;
    out.reserve(std::min<int>(mDataContainer->size(), 4 * (w + h) * 8));
    bool open = false;  // `out` ends with a polyline the next point may continue
    QPointF last;       // where the pen is: the last point kept, or skipped over
    bool haveLast = false;
    // Linear axes map (key, value) to pixels affinely: three points give the map.
    const bool linear = mKeyAxis->scaleType() == QCPAxis::stLinear && mValueAxis->scaleType() == QCPAxis::stLinear;
    const QPointF origin = coordsToPixels(0.0, 0.0);
    const QPointF perKey = coordsToPixels(1.0, 0.0) - origin, perValue = coordsToPixels(0.0, 1.0) - origin;
    for (auto it = mDataContainer->constBegin(); it != mDataContainer->constEnd(); ++it) {
      const QPointF p = linear ? origin + it->key * perKey + it->value * perValue : coordsToPixels(it->key, it->value);
      if (!haveLast) {
        last = p, haveLast = true;
        continue;
      }
      QPointF a = last, b = p;
      if (!clip(box, a, b)) {  // the segment lies outside the plot
        if (open) out.append(gap), open = false;
        last = p;
        continue;
      }
      const double dx = b.x() - a.x(), dy = b.y() - a.y();
      const double length2 = dx * dx + dy * dy;
      if (open && a == last && length2 < 0.25) continue;  // under half a pixel: wait for more
      if (cell(a) && cell(b) && coveredAlong(a, b)) {       // already drawn there
        if (open) out.append(gap), open = false;
        last = p;
        continue;
      }
      if (!open || a != last) {
        if (open) out.append(gap);
        out.append(a);
        open = true;
      }
      out.append(b);
      cover(a, b);
      last = p;
      if (b != p) {  // left the plot: the next segment starts a new polyline
        out.append(gap);
        open = false;
      }
    }
    return out;
  }

  // Liang–Barsky: clips the segment a–b to `box`; false when nothing of it is inside.
  static bool clip(const QRectF& box, QPointF& a, QPointF& b) {
    if (box.contains(a) && box.contains(b)) return true;
    const double dx = b.x() - a.x(), dy = b.y() - a.y();
    double t0 = 0, t1 = 1;
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {a.x() - box.left(), box.right() - a.x(), a.y() - box.top(), box.bottom() - a.y()};
    for (int i = 0; i < 4; ++i) {
      if (p[i] == 0) {
        if (q[i] < 0) return false;
        continue;
      }
      const double t = q[i] / p[i];
      if (p[i] < 0) t0 = std::max(t0, t);
      else t1 = std::min(t1, t);
      if (t0 > t1) return false;
    }
    const QPointF a0 = a;
    if (t1 < 1) b = a0 + QPointF(dx, dy) * t1;
    if (t0 > 0) a = a0 + QPointF(dx, dy) * t0;
    return std::isfinite(a.x()) && std::isfinite(a.y()) && std::isfinite(b.x()) && std::isfinite(b.y());
  }
};

void styleAxis(QCPAxis* axis, const QFont& tickFont, const QFont& labelFont) {
  axis->setTicker(QSharedPointer<ReadableTicker>::create(axis));
  axis->setNumberFormat(QStringLiteral("gbd"));
  axis->setTickLabelFont(tickFont);
  axis->setLabelFont(labelFont);
  axis->grid()->setPen(QPen(QColor(215, 215, 215), 0, Qt::SolidLine));
  axis->grid()->setZeroLinePen(QPen(QColor(150, 150, 150), 0, Qt::SolidLine));
  axis->grid()->setSubGridVisible(false);
}

}  // namespace

void setupFigure(QCustomPlot& plot, Figure f, const std::vector<QString>& runLabels, double penWidth) {
  const FigureSpec& fs = spec(f);
  const int runs = std::max<int>(1, static_cast<int>(runLabels.size()));
  std::vector<QString> labels = runLabels;
  labels.resize(static_cast<std::size_t>(runs));

  plot.clearPlottables();
  plot.clearItems();
  plot.setLocale(QLocale::c());
  plot.setAutoAddPlottableToLegend(false);
  plot.setBackground(QBrush(Qt::white));
  // Stroke dense polylines segment by segment: Qt's wide antialiased polyline stroker
  // takes seconds on a noisy 10 000-point curve (the u of a noisy adaptive run).
  plot.setPlottingHint(QCP::phFastPolylines, true);

  // Layout, top to bottom: title, status line, legend, axes. The legend sits outside the
  // axes so it never hides a curve.
  QCPAxisRect* rect = plot.axisRect();
  if (!rect) {  // another drawing cleared the layout
    rect = new QCPAxisRect(&plot);
    plot.xAxis = rect->axis(QCPAxis::atBottom);
    plot.yAxis = rect->axis(QCPAxis::atLeft);
    plot.xAxis2 = rect->axis(QCPAxis::atTop);
    plot.yAxis2 = rect->axis(QCPAxis::atRight);
  }
  if (!plot.legend) {
    plot.legend = new QCPLegend;
    plot.legend->setLayer(QStringLiteral("legend"));
  }
  QCPLayoutGrid* layout = plot.plotLayout();
  if (plot.legend->layout()) plot.legend->layout()->take(plot.legend);
  layout->take(rect);
  layout->clear();  // deletes the previous title, status line and legend row
  // Without shaping: HarfBuzz misplaces DejaVu Sans's combining dots (q̇, q̈) on Debian's
  // Qt 6.4, and the plain placement puts them right; the labels are Latin text anyway.
  QFont base = plot.font();
  base.setFamily(QFontInfo(base).family());  // the real family ("DejaVu Sans"), named in SVG files
  base.setStyleStrategy(QFont::PreferNoShaping);
  plot.setFont(base);
  QFont titleFont = base;
  titleFont.setPointSizeF(12);
  titleFont.setBold(true);
  QFont statusFont = base;
  statusFont.setPointSizeF(10);
  auto* title = new QCPTextElement(&plot, figureTitle(f), titleFont);
  title->setObjectName(QLatin1String(kTitleName));
  title->setMargins(QMargins(8, 8, 8, 0));
  auto* statusLine = new RunsLine(&plot, statusFont);
  statusLine->setObjectName(QLatin1String(kStatusName));
  statusLine->setMargins(QMargins(8, 2, 8, 2));
  // The legend is centred between two empty spacers that take the rest of the row.
  auto* legendRow = new QCPLayoutGrid;
  layout->addElement(0, 0, title);
  layout->addElement(1, 0, statusLine);
  layout->addElement(2, 0, legendRow);
  layout->addElement(3, 0, rect);
  legendRow->addElement(0, 0, new QCPLayoutElement(&plot));
  legendRow->addElement(0, 1, plot.legend);
  legendRow->addElement(0, 2, new QCPLayoutElement(&plot));
  legendRow->setColumnStretchFactors({1.0, 0.001, 1.0});
  layout->setRowSpacing(0);
  layout->setRowStretchFactors({0.001, 0.001, 0.001, 1.0});
  rect->setMinimumMargins(QMargins(12, 8, 16, 8));  // right: room for the last tick label

  QFont tickFont = base, labelFont = base, legendFont = base;
  tickFont.setPointSizeF(10);
  labelFont.setPointSizeF(11);
  legendFont.setPointSizeF(10);

  if (!rect->property(kAxesBoxProp).toBool()) {  // once: it connects the mirrored axes' ranges
    rect->setupFullAxesBox(/*connectRanges=*/true);
    rect->setProperty(kAxesBoxProp, true);
  }
  for (QCPAxis* axis : rect->axes()) styleAxis(axis, tickFont, labelFont);
  plot.xAxis->setLabel(axisLabel(fs.keyQuantity, fs.keyUnitOf));
  plot.yAxis->setLabel(axisLabel(fs.valueQuantity, fs.valueUnitOf));
  plot.xAxis2->setTickLabels(false);
  plot.yAxis2->setTickLabels(false);
  plot.xAxis2->grid()->setVisible(false);
  plot.yAxis2->grid()->setVisible(false);

  QCPLegend* legend = plot.legend;
  legend->setVisible(true);
  legend->clearItems();
  legend->setFont(legendFont);
  legend->setBorderPen(Qt::NoPen);
  legend->setBrush(Qt::NoBrush);
  legend->setIconSize(40, 14);
  legend->setMargins(QMargins(8, 2, 8, 2));
  legend->setColumnSpacing(24);
  legend->setRowSpacing(0);
  legend->setProperty(ChannelLegendItem::kCompactLegendProp, false);

  // Drawing order follows the spec, run after run. Alone, a run's legend lists each curve
  // (the nominal first, then desired → deformed → realised). With several runs it lists
  // each channel once, in a neutral grey with the channel's line style: colour names the
  // run, in the status line or the window's strip; a figure of one channel then needs no
  // legend (its axis names the channel).
  std::vector<QCPAbstractPlottable*> legendOrder;
  std::vector<QCPAbstractPlottable*> nominalEntries;
  for (int run = 0; run < runs; ++run) {
    for (std::size_t si = 0; si < fs.series.size(); ++si) {
      const SeriesSpec& s = fs.series[si];
      if (s.nominal && run > 0) continue;
      QCPAbstractPlottable* p = nullptr;
      if (fs.parametric) {
        auto* curve = new ThinnedCurve(plot.xAxis, plot.yAxis);
        curve->setLineStyle(QCPCurve::lsLine);
        p = curve;
      } else {
        QCPGraph* graph = new DashedGraph(plot.xAxis, plot.yAxis);  // registers with the plot
        graph->setAdaptiveSampling(true);
        graph->setLineStyle(QCPGraph::lsLine);
        p = graph;
      }
      p->setPen(seriesPen(s, run, runs, penWidth));
      p->setBrush(Qt::NoBrush);
      p->setName(legendName(s, labels, run));
      p->setProperty(kBaseNameProp, p->name());
      p->setProperty(kRunProp, run);
      p->setProperty(kSeriesProp, static_cast<uint>(si));
      p->setProperty(kNominalProp, s.nominal);
      if (runs == 1 || run == 0) (s.nominal ? nominalEntries : legendOrder).push_back(p);
    }
  }
  auto rank = [&](QCPAbstractPlottable* p) {
    const SeriesSpec& s = fs.series[p->property(kSeriesProp).toUInt()];
    const QString role = QString::fromUtf8(s.role);
    if (role == QLatin1String("desired")) return 0;
    if (role == QLatin1String("deformed")) return 1;
    return 2;
  };
  std::stable_sort(legendOrder.begin(), legendOrder.end(), [&](auto* a, auto* b) { return rank(a) < rank(b); });
  const bool oneChannel = nominalEntries.empty() && legendOrder.size() == 1;
  if (runs > 1 && oneChannel) legendOrder.clear();
  const int total = static_cast<int>(nominalEntries.size() + legendOrder.size());
  legend->setWrap(std::max(std::min(total, 4), 1));
  legend->setFillOrder(QCPLayoutGrid::foColumnsFirst, true);
  auto addEntry = [&](QCPAbstractPlottable* p) {
    const SeriesSpec& s = fs.series[p->property(kSeriesProp).toUInt()];
    const QString sym = s.key != C::t ? QStringLiteral("(%1, %2)").arg(text(info(s.key).label), symbol(s)) : symbol(s);
    legend->addItem(new ChannelLegendItem(legend, p, runs > 1 ? channelName(s) : QString(),
                                          runs > 1 ? channelPen(s, runs, penWidth) : QPen(Qt::NoPen), sym));
  };
  for (QCPAbstractPlottable* p : nominalEntries) addEntry(p);
  for (QCPAbstractPlottable* p : legendOrder) addEntry(p);
  plot.setProperty(kPenWidthProp, penWidth);

  plot.setProperty(kFigureProp, static_cast<int>(f) + 1);
  QStringList labelList, status;
  QVariantList durations, diverged;
  for (const QString& l : labels) {
    labelList << l;
    status << QString();
    durations << 0.0;
    diverged << false;
  }
  plot.setProperty(kLabelsProp, labelList);
  plot.setProperty(kStatusProp, status);
  plot.setProperty(kDurationProp, durations);
  plot.setProperty(kDivergedProp, diverged);
  plot.setProperty(kNominalSourceProp, QVariant());  // the first run to bring rows
  updateStatusLine(plot);
  updateRanges(plot, fs);
}

}  // namespace fpi::ui
