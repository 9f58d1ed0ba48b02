// The plot panel's scaled look (PlotPanel, ui/plot_panel.h): presentation mode enlarges
// the fonts, pens, ticks and marks of every plot by its scale.
#include "ui/plot_panel.h"

#include "ui/live_plot.h"

#include <cmath>

#include <qcustomplot.h>

namespace fpi::ui {

namespace {

// A pen `scale` times as wide; a cosmetic pen (width 0, one pixel) counts as 1.
QPen scaledPen(QPen pen, double scale) {
  if (scale == 1.0) return pen;
  pen.setWidthF((pen.widthF() > 0 ? pen.widthF() : 1.0) * scale);
  return pen;
}

QFont scaledFont(QFont font, double scale) {
  if (font.pointSizeF() > 0) font.setPointSizeF(font.pointSizeF() * scale);
  else if (font.pixelSize() > 0) font.setPixelSize(static_cast<int>(std::lround(font.pixelSize() * scale)));
  return font;
}

int scaled(int v, double scale) { return static_cast<int>(std::lround(v * scale)); }

const char* const kBasePenProp = "fpiBasePenWidth";

}  // namespace

void PlotPanel::captureLook(PlotState& s) {
  QCustomPlot& plot = *s.plot;
  s.axes.clear();
  for (QCPAxis* a : plot.axisRect()->axes())
    s.axes.push_back({a->tickLabelFont(), a->labelFont(), a->basePen(), a->tickPen(), a->subTickPen(), a->grid()->pen(),
                      a->grid()->zeroLinePen(), a->tickLengthIn(), a->tickLengthOut(), a->subTickLengthIn(),
                      a->subTickLengthOut(), a->labelPadding(), a->tickLabelPadding(),
                      a->ticker() ? a->ticker()->tickCount() : 5});
  s.penWidths.clear();
  for (int i = 0; i < plot.plottableCount(); ++i) s.penWidths.push_back(plot.plottable(i)->pen().widthF());
}

void PlotPanel::applyScale(PlotState& s) {
  applyAxisLook(s, scale_);
  QCustomPlot& plot = *s.plot;
  const double k = scale_;
  for (int i = 0; i < plot.plottableCount() && i < static_cast<int>(s.penWidths.size()); ++i) {
    QCPAbstractPlottable* p = plot.plottable(i);
    QPen pen = p->pen();
    pen.setWidthF(s.penWidths[static_cast<std::size_t>(i)] * k);
    p->setPen(pen);
  }
  scaleItems(s);
}

// The axes' captured look at `k` times its size. At 1 it is what the figure set: beginRun
// goes back to it before the figure is set up again, since setupFigure sets the axes' fonts
// and grid anew but not their lines, ticks and gaps (captured scaled, these grew by the
// scale at every run).
void PlotPanel::applyAxisLook(PlotState& s, double k) {
  QCustomPlot& plot = *s.plot;
  const QList<QCPAxis*> axes = plot.axisRect()->axes();
  for (qsizetype i = 0; i < axes.size() && i < static_cast<qsizetype>(s.axes.size()); ++i) {
    QCPAxis* a = axes[i];
    const PlotState::AxisLook& look = s.axes[static_cast<std::size_t>(i)];
    a->setTickLabelFont(scaledFont(look.tickFont, k));
    a->setLabelFont(scaledFont(look.labelFont, k));  // the value axis label is fitted after this
    a->setBasePen(scaledPen(look.basePen, k));
    a->setTickPen(scaledPen(look.tickPen, k));
    a->setSubTickPen(scaledPen(look.subTickPen, k));
    a->grid()->setPen(scaledPen(look.gridPen, k));
    a->grid()->setZeroLinePen(scaledPen(look.zeroPen, k));
    a->setTickLength(scaled(look.tickIn, k), scaled(look.tickOut, k));
    a->setSubTickLength(scaled(look.subTickIn, k), scaled(look.subTickOut, k));
    // Gaps grow less than the text: the data keep the room (√k).
    a->setLabelPadding(scaled(look.labelPadding, std::sqrt(k)));
    a->setTickLabelPadding(scaled(look.tickLabelPadding, std::sqrt(k)));
  }
}

// A curve drawn long (a noisy one) keeps a one-pixel pen when the plot is scaled up
// (ui/figures.h, DrawnLength): Qt took seconds to stroke the scaled pens of three noisy
// controllers, and the window in presentation mode stopped answering for as long. Run after
// each layout, when the axis rect has its size.
void PlotPanel::fitPens(PlotState& s) {
  QCustomPlot& plot = *s.plot;
  s.strokes.resize(static_cast<std::size_t>(plot.plottableCount()));
  for (int i = 0; i < plot.plottableCount() && i < static_cast<int>(s.penWidths.size()); ++i) {
    QCPAbstractPlottable* p = plot.plottable(i);
    double width = s.penWidths[static_cast<std::size_t>(i)] * scale_;
    if (width > 1.0 && isDrawnTooLong(*p, s.strokes[static_cast<std::size_t>(i)])) width = 1.0;
    if (p->pen().widthF() != width) {
      QPen pen = p->pen();
      pen.setWidthF(width);
      p->setPen(pen);
    }
  }
}

// The marks of events and divergences: their lines, and their notes at the legend's size
// scaled. (The notes took the legend's font as it was fitted: where a plot lists nothing,
// as the control force with three controllers, that font stayed unscaled and its note
// read half as large as the others in presentation mode.)
void PlotPanel::scaleItems(PlotState& s) {
  QCustomPlot& plot = *s.plot;
  for (int i = 0; i < plot.itemCount(); ++i) {
    if (auto* note = qobject_cast<QCPItemText*>(plot.item(i))) {
      QFont font = note->font();
      if (font.pointSizeF() != s.legendPt * scale_) {
        font.setPointSizeF(s.legendPt * scale_);
        note->setFont(font);
      }
      continue;
    }
    auto* line = qobject_cast<QCPItemStraightLine*>(plot.item(i));
    if (!line) continue;
    if (!line->property(kBasePenProp).isValid()) line->setProperty(kBasePenProp, line->pen().widthF());
    QPen pen = line->pen();
    pen.setWidthF(line->property(kBasePenProp).toDouble() * scale_);
    line->setPen(pen);
  }
}

void PlotPanel::setScale(double scale) {
  if (!(scale > 0)) return;
  scale_ = scale;
  for (PlotState& s : plots_) {
    applyScale(s);
    fitText(s);
    static_cast<LivePlot*>(s.plot)->queueRedraw();
  }
  for (const Cell& c : cells_)
    if (c.setScale) c.setScale(scale_);
  if (perScreen_ == kAutoPerScreen) decideAuto();
}

}  // namespace fpi::ui
