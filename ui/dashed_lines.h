#pragma once
// Dashed and dotted curves wider than one pixel, drawn dash by dash as solid lines.
//
// Qt draws such a pen by cutting the whole polyline into dashes, stroking their outline and
// filling it antialiased: on a dense curve of a live plot (the deformed q̈ of a noisy
// non-adaptive run, 10 000 points, in presentation mode at 1662 × 982) that took 66 of the
// plot's 85 ms, and about three times as long at 2784 × 1668, where one plot's drawing kept
// the window from answering for a quarter of a second. The same dashes drawn as solid
// segments, each with the pen's cap (as Qt caps each dash), take a few milliseconds and look
// the same. Vector output (SVG, PDF) keeps Qt's dashes: there the viewer draws them.

#include <QVector>
#include <QPointF>
#include <QRect>

#include <qcustomplot.h>

namespace fpi::ui {

// Whether `painter` would draw a polyline with its pen here by drawDashesAsLines: a dashed
// or dotted pen wider than one pixel, painting pixels (not a vector export).
bool drawsDashesAsLines(const QCPPainter& painter);

// Draws the polyline `points` (a non-finite point separates two polylines; the pattern
// starts again after it) with the painter's pen: its dash pattern (in pen widths, from its
// dash offset) cut along the polyline, each dash drawn as solid lines.
void drawDashesAsLines(QCPPainter& painter, const QVector<QPointF>& points);

// The length in pixels of the polyline `points` as drawn (|dx| + |dy| of each step between
// finite points), and the length beyond which a pen wider than one pixel is drawn one pixel
// wide: 40 sizes of the axis rect `rect` (its mean side), the rule of the window's plots and
// the exports (ui/figures.h, DrawnLength), for a dense zigzag that Qt strokes slowly in any
// style.
double drawnLength(const QVector<QPointF>& points);
double drawnLengthLimit(const QRect& rect);

// For a plottable's drawLinePlot or drawCurveLine, before it draws `lines` on the axes of
// `keyAxis`: gives the painter a one-pixel pen where the line is drawn longer than
// drawnLengthLimit, and says whether the line is then to be drawn by drawDashesAsLines
// (after the plottable's antialiasing hint), not by QCustomPlot's own way.
bool drawsLineItself(QCPPainter& painter, const QVector<QPointF>& lines, const QCPAxis* keyAxis);

// A graph whose wide dashed or dotted line is drawn by drawDashesAsLines, and whose line
// drawn longer than drawnLengthLimit takes a one-pixel pen for the drawing (the buffer
// view: a buffer of L = 1000 whose values jump across the plot took 465 ms with its solid
// 1.5 px pen).
class DashedGraph : public QCPGraph {
 public:
  using QCPGraph::QCPGraph;

 protected:
  void drawLinePlot(QCPPainter* painter, const QVector<QPointF>& lines) const override;
};

}  // namespace fpi::ui
