#include "ui/dashed_lines.h"

#include <algorithm>
#include <cmath>

#include <QRectF>

namespace fpi::ui {

namespace {

// The part [t0, t1] of a → b (as fractions of it) inside `box`; false when none is
// (Liang–Barsky).
bool clipped(const QPointF& a, const QPointF& b, const QRectF& box, double& t0, double& t1) {
  t0 = 0, t1 = 1;
  const double d[2] = {b.x() - a.x(), b.y() - a.y()};
  const double lo[2] = {box.left() - a.x(), box.top() - a.y()};
  const double hi[2] = {box.right() - a.x(), box.bottom() - a.y()};
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0) {
      if (lo[axis] > 0 || hi[axis] < 0) return false;
      continue;
    }
    double enter = lo[axis] / d[axis], leave = hi[axis] / d[axis];
    if (enter > leave) std::swap(enter, leave);
    t0 = std::max(t0, enter);
    t1 = std::min(t1, leave);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

bool drawsDashesAsLines(const QCPPainter& painter) {
  const QPen pen = painter.pen();
  return pen.style() != Qt::SolidLine && pen.style() != Qt::NoPen && pen.widthF() > 1.0 &&
         !painter.modes().testFlag(QCPPainter::pmVectorized) && !painter.modes().testFlag(QCPPainter::pmNoCaching);
}

void drawDashesAsLines(QCPPainter& painter, const QVector<QPointF>& points) {
  const QPen pen = painter.pen();
  const QList<qreal> pattern = pen.dashPattern();  // dash, gap, dash, gap, … in pen widths
  const double unit = std::max(1.0, pen.widthF());
  double period = 0;
  for (qreal element : pattern) period += std::max<qreal>(element, 0) * unit;
  if (pattern.size() < 2 || pattern.size() % 2 != 0 || !(period > 0) || !std::isfinite(period)) {
    painter.drawPolyline(points.constData(), static_cast<int>(points.size()));
    return;
  }
  auto length = [&](qsizetype element) { return std::max<qreal>(pattern[element], 0) * unit; };
  // Where the pattern is: its element k (even k are dashes), with `left` pixels of it to go.
  qsizetype k = 0;
  double left = 0;
  // Moves the pattern on by `distance` pixels from its start.
  auto startAt = [&](double distance) {
    double phase = std::fmod(distance, period);
    if (phase < 0) phase += period;
    for (k = 0; k < pattern.size(); ++k) {
      if (phase < length(k)) break;
      phase -= length(k);
    }
    if (k == pattern.size()) k = 0, phase = 0;
    left = length(k) - phase;
  };
  double travelled = 0;  // along the current polyline, for the parts outside the box
  bool inStep = true;     // k and left are the pattern's at `travelled`
  auto restart = [&] {
    travelled = pen.dashOffset() * unit;
    startAt(travelled);
    inStep = true;
  };
  restart();
  // Outside the painter's clip (and a margin for the caps) nothing is drawn: far-off points
  // (a diverged run) only move the pattern on.
  QRectF box = painter.hasClipping() ? painter.clipBoundingRect() : QRectF(painter.viewport());
  box = box.adjusted(-2 * unit, -2 * unit, 2 * unit, 2 * unit);

  // The dashes, each a polyline: dashes[starts[j]] … up to the next start.
  QVector<QPointF> dashes;
  QVector<qsizetype> starts;
  dashes.reserve(points.size() * 2);
  bool open = false;  // the last dash goes on along the next segment
  auto piece = [&](const QPointF& from, const QPointF& to) {
    if (!open || dashes.isEmpty() || dashes.back() != from) {
      starts.append(dashes.size());
      dashes.append(from);
    }
    dashes.append(to);
    open = true;
  };
  bool haveLast = false;
  QPointF last;
  for (const QPointF& p : points) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) {
      haveLast = false;
      open = false;
      restart();
      continue;
    }
    if (!haveLast) {
      last = p;
      haveLast = true;
      continue;
    }
    const QPointF d = p - last;
    const double segment = std::hypot(d.x(), d.y());
    double t0 = 0, t1 = 0;
    if (!(segment > 0) || !std::isfinite(segment)) {
      if (!std::isfinite(segment)) inStep = false;
    } else if (!clipped(last, p, box, t0, t1)) {
      inStep = false;
      open = false;
    } else {
      if (t0 > 0 || !inStep) startAt(travelled + t0 * segment);
      const QPointF a = last + d * t0;
      const double visible = (t1 - t0) * segment;
      const QPointF unitStep = d / segment;
      double at = 0;  // along the visible part
      if (t0 > 0) open = false;
      while (visible - at > left) {
        if (k % 2 == 0 && left > 0) piece(a + unitStep * at, a + unitStep * (at + left));
        open = false;  // the dash ends here
        at += left;
        k = (k + 1) % pattern.size();
        left = length(k);
      }
      if (k % 2 == 0 && visible > at) piece(a + unitStep * at, a + unitStep * visible);
      if (t1 < 1) open = false;
      left -= visible - at;
      inStep = t1 >= 1;
    }
    travelled += segment;
    last = p;
  }
  QPen solid = pen;
  solid.setStyle(Qt::SolidLine);
  painter.setPen(solid);
  starts.append(dashes.size());
  for (qsizetype j = 0; j + 1 < starts.size(); ++j)
    painter.drawPolyline(dashes.constData() + starts[j], static_cast<int>(starts[j + 1] - starts[j]));
  painter.setPen(pen);
}

double drawnLength(const QVector<QPointF>& points) {
  double length = 0;
  bool have = false;
  QPointF last;
  for (const QPointF& p : points) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) {
      have = false;
      continue;
    }
    if (have) length += std::abs(p.x() - last.x()) + std::abs(p.y() - last.y());
    last = p;
    have = true;
  }
  return length;
}

double drawnLengthLimit(const QRect& rect) { return 40.0 * std::max(1, rect.width() + rect.height()) / 2.0; }

bool drawsLineItself(QCPPainter& painter, const QVector<QPointF>& lines, const QCPAxis* keyAxis) {
  if (painter.pen().widthF() > 1.0 && keyAxis && drawnLength(lines) > drawnLengthLimit(keyAxis->axisRect()->rect())) {
    QPen thin = painter.pen();
    thin.setWidthF(1.0);
    painter.setPen(thin);
  }
  return drawsDashesAsLines(painter) && painter.pen().color().alpha() != 0;
}

void DashedGraph::drawLinePlot(QCPPainter* painter, const QVector<QPointF>& lines) const {
  if (!drawsLineItself(*painter, lines, mKeyAxis)) {
    QCPGraph::drawLinePlot(painter, lines);
    return;
  }
  applyDefaultAntialiasingHint(painter);
  drawDashesAsLines(*painter, lines);
}

}  // namespace fpi::ui
