#include "ui/buffer_figure.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <QApplication>
#include <QCoreApplication>
#include <QFontInfo>
#include <QHash>
#include <qcustomplot.h>

#include "core/plant_kinds.h"
#include "ui/dashed_lines.h"

namespace fpi::ui {

namespace {

class BufferFigure {
  Q_DECLARE_TR_FUNCTIONS(BufferFigure)
};


const char* const kPlaneName = "bufferPlane";
const char* const kAspectProp = "fpiBufferPlaneAspect";

// Okabe–Ito, as the other figures.
const QColor kGrey(120, 120, 120), kBlue(0, 114, 178), kVermillion(213, 94, 0), kBlack(0, 0, 0),
    kLight(200, 200, 200);

// The plane's drawing spans this box (unit vectors from the origin, and their labels).
constexpr double kPlaneX[2] = {-0.32, 1.42}, kPlaneY[2] = {-0.22, 1.3};

QString num(double x, int digits = 4) { return QString::number(x, 'g', digits); }

QString unit(const char* u, int kind) { return QString::fromStdString(channelUnit(u, kind)); }

// Equal scales on both axes of the plane (an angle looks like itself), after every layout.
void fitPlane(QCustomPlot& plot) {
  auto* rect = plot.findChild<QCPAxisRect*>(QLatin1String(kPlaneName));
  if (!rect || rect->width() < 2 || rect->height() < 2) return;
  const double scale = std::min(rect->width() / (kPlaneX[1] - kPlaneX[0]), rect->height() / (kPlaneY[1] - kPlaneY[0]));
  const double cx = 0.5 * (kPlaneX[0] + kPlaneX[1]), cy = 0.5 * (kPlaneY[0] + kPlaneY[1]);
  const double hx = 0.5 * rect->width() / scale, hy = 0.5 * rect->height() / scale;
  rect->axis(QCPAxis::atBottom)->setRange(cx - hx, cx + hx);
  rect->axis(QCPAxis::atLeft)->setRange(cy - hy, cy + hy);
}

struct Plane {
  QCustomPlot& plot;
  QCPAxisRect* rect;
  QFont font;
  double pen;

  QCPItemLine* line(QPointF from, QPointF to, const QColor& colour, double width, Qt::PenStyle style, bool arrow) {
    auto* l = new QCPItemLine(&plot);
    l->setClipAxisRect(rect);
    for (QCPItemPosition* p : {l->start, l->end}) p->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    l->start->setCoords(from);
    l->end->setCoords(to);
    l->setPen(QPen(colour, width, style, Qt::RoundCap));
    if (arrow) l->setHead(QCPLineEnding(QCPLineEnding::esSpikeArrow, 6 + 2 * width, 10 + 2 * width));
    return l;
  }
  QCPItemText* text(QPointF at, const QString& s, Qt::Alignment align, const QColor& colour) {
    auto* t = new QCPItemText(&plot);
    t->setClipAxisRect(rect);
    t->position->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    t->position->setCoords(at);
    t->setPositionAlignment(align);
    t->setTextAlignment(Qt::AlignLeft);
    t->setText(s);
    t->setFont(font);
    t->setColor(colour);
    return t;
  }
  void arc(double radius, double from, double to, const QColor& colour, Qt::PenStyle style) {
    auto* c = new QCPCurve(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    constexpr int kPoints = 64;
    QVector<double> t(kPoints), x(kPoints), y(kPoints);
    for (int k = 0; k < kPoints; ++k) {
      const double a = from + (to - from) * k / (kPoints - 1);
      t[k] = k;
      x[k] = radius * std::cos(a);
      y[k] = radius * std::sin(a);
    }
    c->setData(t, x, y);
    c->setPen(QPen(colour, pen, style));
  }
  QPointF at(double radius, double angle) const { return {radius * std::cos(angle), radius * std::sin(angle)}; }
};

// The rotation's plane: e1 along O, D at φ, X turned by λa·φ; magnified beside when tiny.
// Returns the sentence under the picture.
QString drawPlane(Plane& p, const RotationPlane& r, double lambdaA) {
  constexpr double kHalfPi = std::numbers::pi / 2;
  p.arc(1.0, -0.08, kHalfPi + 0.08, kLight, Qt::SolidLine);
  p.line({0, 0}, {1.22, 0}, kGrey, 1.0, Qt::SolidLine, true);
  p.line({0, 0}, {0, 1.18}, kGrey, 1.0, Qt::SolidLine, true);
  p.text({1.25, 0}, QStringLiteral("e1"), Qt::AlignLeft | Qt::AlignVCenter, kGrey);
  p.text({0.04, 1.2}, QStringLiteral("e2"), Qt::AlignLeft | Qt::AlignVCenter, kGrey);

  // To scale.
  p.line({0, 0}, {1, 0}, kBlue, 2.0 * p.pen, Qt::SolidLine, true);
  p.line({0, 0}, p.at(1.0, r.phi), kBlack, 1.5 * p.pen, Qt::SolidLine, true);
  p.line({0, 0}, p.at(1.0, r.theta), kVermillion, 1.5 * p.pen, Qt::DashLine, false);
  p.text({0.98, -0.04}, BufferFigure::tr("O = F"), Qt::AlignRight | Qt::AlignTop, kBlue);

  const bool visible = r.phi >= kVisibleAngle_rad;
  double shown = r.phi, magnification = 1.0;
  if (!visible && r.phi > 0.0) {
    magnification = 0.7 / r.phi;  // φ drawn as 40°
    shown = 0.7;
  }
  const double shownTheta = lambdaA * shown;
  const Qt::PenStyle style = visible ? Qt::SolidLine : Qt::DashLine;
  if (r.phi > 0.0) {
    if (!visible) {
      p.line({0, 0}, p.at(1.0, shown), kBlack, p.pen, Qt::DashLine, true);
      p.line({0, 0}, p.at(1.0, shownTheta), kVermillion, p.pen, Qt::DotLine, true);
    }
    p.arc(0.62, 0.0, shown, kBlack, style);
    p.arc(0.42, 0.0, shownTheta, kVermillion, style);
    p.text(p.at(0.66, 0.5 * shown), QStringLiteral("φ"), Qt::AlignLeft | Qt::AlignVCenter, kBlack);
    p.text(p.at(0.38, 0.5 * shownTheta), QStringLiteral("λa·φ"), Qt::AlignRight | Qt::AlignVCenter, kVermillion);
    p.text(p.at(1.04, shown), BufferFigure::tr("D"), Qt::AlignLeft | Qt::AlignBottom, kBlack);
    p.text(p.at(1.04, shownTheta), BufferFigure::tr("X"), Qt::AlignLeft | Qt::AlignVCenter, kVermillion);
  }
  if (r.phi <= 0.0) return BufferFigure::tr("φ = 0: D lies along O, no rotation.");
  if (!visible)
    return BufferFigure::tr("X is turned by λa·φ towards D. To scale (solid) D and X lie on O;\n"
                 "dashed: the angles magnified M = %1 times.")
        .arg(num(magnification, 2));
  return BufferFigure::tr("X is turned by λa·φ towards D (drawn to scale).");
}

}  // namespace

QString bufferFigureTitle() { return BufferFigure::tr("Buffers of the controller"); }

namespace {
// The widths, in pixels, that the texts of the side (by object name) break at words to fit.
using TextRooms = QHash<QString, int>;
void drawOnce(QCustomPlot& plot, const BufferFigureInput& in, double penWidth, double fontScale,
              const TextRooms& rooms = {});

// Each line of `text` broken at words into lines of at most rooms[name] pixels (no room: as it is).
QString fitted(const QString& text, const QFont& font, const TextRooms& rooms, const QString& name) {
  const int room = rooms.value(name, 0);
  if (room <= 0) return text;
  QStringList lines = text.split(QLatin1Char('\n'));
  for (QString& l : lines) l = wrapAtWords(l, font, room, 6);
  return lines.join(QLatin1Char('\n'));
}

// The width a text element needs for its text on one line per line, margins included.
int neededWidth(const QCPTextElement& t) {
  const QFontMetrics fm(t.font());
  return fm.boundingRect(QRect(), Qt::TextDontClip | t.textFlags(), t.text()).width() + t.margins().left() +
         t.margins().right();
}

// How much wider than its place the widest text is (1: every text fits), after a layout.
// The width the buffers' x axis label needs, and the axis' length.
std::pair<int, int> xLabelNeedAndRoom(const QCustomPlot& plot) {
  if (!plot.xAxis || plot.xAxis->label().isEmpty()) return {0, 0};
  const QFontMetrics fm(plot.xAxis->labelFont());
  return {fm.boundingRect(QRect(), Qt::TextDontClip, plot.xAxis->label()).width(), plot.xAxis->axisRect()->width()};
}

double overflow(QCustomPlot& plot) {
  plot.plotLayout()->setOuterRect(plot.viewport());
  plot.plotLayout()->update(QCPLayoutElement::upPreparation);
  plot.plotLayout()->update(QCPLayoutElement::upMargins);
  plot.plotLayout()->update(QCPLayoutElement::upLayout);
  double worst = 1.0;
  for (QCPLayoutElement* e : plot.plotLayout()->elements(true)) {
    auto* t = qobject_cast<QCPTextElement*>(e);
    if (!t || t->text().isEmpty() || t->outerRect().width() <= 0) continue;
    worst = std::max(worst, static_cast<double>(neededWidth(*t)) / t->outerRect().width());
  }
  const auto [need, room] = xLabelNeedAndRoom(plot);
  if (room > 0) worst = std::max(worst, static_cast<double>(need) / room);
  return worst;
}

// Breaks at words every text wider than its place (rooms: the widths); false when none can
// (each is a single word too wide, or already broken at that width).
bool breakWideTexts(QCustomPlot& plot, TextRooms& rooms) {
  bool wrapped = false;
  const auto narrower = [&](const QString& name, int room) {
    if (room <= 40 || room >= rooms.value(name, std::numeric_limits<int>::max())) return;
    rooms[name] = room;
    wrapped = true;
  };
  for (QCPLayoutElement* e : plot.plotLayout()->elements(true)) {
    auto* t = qobject_cast<QCPTextElement*>(e);
    if (t && !t->objectName().isEmpty() && t->outerRect().width() > 0 && neededWidth(*t) > t->outerRect().width())
      narrower(t->objectName(), t->outerRect().width() - t->margins().left() - t->margins().right());
  }
  const auto [need, room] = xLabelNeedAndRoom(plot);
  if (need > room) narrower(QStringLiteral("xLabel"), room);
  return wrapped;
}
}  // namespace

// A narrow place (a narrowed dock, Hungarian words, presentation mode's larger text): the
// text first shrinks, to 80 % of its size at most; a text still wider than its place then
// breaks at words; what still does not fit (a word wider than its place) shrinks further,
// to 60 %.
void drawBufferFigure(QCustomPlot& plot, const BufferFigureInput& in, double penWidth, double fontScale) {
  const double gentle = 0.8 * fontScale;
  TextRooms rooms;
  drawOnce(plot, in, penWidth, fontScale, rooms);
  for (int i = 0; i < 10; ++i) {
    const double over = overflow(plot);
    if (over <= 1.0) break;
    if (fontScale > gentle + 1e-9) {
      fontScale = std::max(gentle, fontScale / over * 0.97);
    } else if (breakWideTexts(plot, rooms)) {
      drawOnce(plot, in, penWidth, fontScale, rooms);
      continue;
    } else {
      if (fontScale <= 0.6) break;
      fontScale = std::max(0.6, fontScale / over * 0.97);
      rooms.clear();  // (the smaller text may need no breaks)
    }
    drawOnce(plot, in, penWidth, fontScale, rooms);
  }
}

namespace {
void drawOnce(QCustomPlot& plot, const BufferFigureInput& in, double penWidth, double fontScale, const TextRooms& rooms) {
  plot.clearPlottables();
  plot.clearItems();
  plot.setLocale(QLocale::c());
  plot.setAutoAddPlottableToLegend(false);
  plot.setBackground(QBrush(Qt::white));
  QCPLayoutGrid* layout = plot.plotLayout();
  layout->clear();  // the axis rects and the legend of the last drawing
  if (!plot.property(kAspectProp).toBool()) {
    plot.setProperty(kAspectProp, true);
    QObject::connect(&plot, &QCustomPlot::afterLayout, &plot, [p = &plot] { fitPlane(*p); });
  }

  // As the other figures: the real family, no shaping (the combining dots of q̈).
  QFont base = plot.font();
  base.setFamily(QFontInfo(base).family());
  base.setStyleStrategy(QFont::PreferNoShaping);
  plot.setFont(base);
  auto font = [&](double pt, bool bold = false) {
    QFont f = base;
    f.setPointSizeF(std::max(4.0, pt * fontScale));
    f.setBold(bold);
    return f;
  };

  const CycleBuffers* c = in.cycle;
  const int kind = in.plantKind;
  const QString posUnit = unit("m", kind), accUnit = unit("m/s²", kind);
  QString title = bufferFigureTitle();
  if (c) {
    title = BufferFigure::tr("Buffers at cycle i = %1, t = %2 s").arg(c->buffers.cycle).arg(num(c->row.t(), 6));
  }
  // The run's name (overlaid runs) leads the note line: the title stays short.
  QString noteText = in.note;
  if (!in.runLabel.isEmpty()) noteText = noteText.isEmpty() ? in.runLabel : in.runLabel + QStringLiteral(" — ") + noteText;
  // Never cut: a title or note wider than the figure breaks at words (a narrowed dock).
  const double room = std::max(60, plot.viewport().width() - 16);
  title = wrapAtWords(title, font(12, true), room);
  noteText = wrapAtWords(noteText, font(10), room);
  auto* titleElement = new QCPTextElement(&plot, title, font(12, true));
  titleElement->setMargins(QMargins(8, 6, 8, 0));
  int row = 0;
  layout->addElement(row++, 0, titleElement);
  if (!noteText.isEmpty()) {
    auto* note = new QCPTextElement(&plot, noteText, font(10));
    note->setMargins(QMargins(8, 2, 8, 0));
    layout->addElement(row++, 0, note);
  }
  auto* legendRow = new QCPLayoutGrid;
  layout->addElement(row++, 0, legendRow);
  auto* body = new QCPLayoutGrid;
  layout->addElement(row++, 0, body);
  QList<double> stretch(row, 0.001);
  stretch.back() = 1.0;
  layout->setRowStretchFactors(stretch);
  layout->setRowSpacing(0);

  // The buffers against their index.
  auto* rect = new QCPAxisRect(&plot);
  rect->setupFullAxesBox(true);
  rect->setMinimumMargins(QMargins(12, 6, 12, 6));
  plot.xAxis = rect->axis(QCPAxis::atBottom);
  plot.yAxis = rect->axis(QCPAxis::atLeft);
  plot.xAxis2 = rect->axis(QCPAxis::atTop);
  plot.yAxis2 = rect->axis(QCPAxis::atRight);
  for (QCPAxis* a : rect->axes()) {
    a->setTickLabelFont(font(10));
    a->setLabelFont(font(11));
    a->setNumberFormat(QStringLiteral("gbd"));
    a->grid()->setPen(QPen(QColor(215, 215, 215), 0, Qt::SolidLine));
    a->grid()->setSubGridVisible(false);
  }
  plot.xAxis2->setTickLabels(false);
  plot.yAxis2->setTickLabels(false);
  plot.xAxis2->grid()->setVisible(false);
  plot.yAxis2->grid()->setVisible(false);
  plot.xAxis->setLabel(fitted(BufferFigure::tr("buffer index j (1 oldest … L newest)"), font(11), rooms,
                              QStringLiteral("xLabel")));
  plot.yAxis->setLabel(BufferFigure::tr("position (%1)").arg(posUnit));

  // Wide: the buffers | a column of the values and the plane. Tall: all in one column.
  const bool wide = plot.width() >= 1.3 * plot.height();
  auto* side = new QCPLayoutGrid;
  body->addElement(0, 0, rect);
  if (wide) {
    body->addElement(0, 1, side);
    body->setColumnStretchFactors({1.5, 1.0});
  } else {
    body->addElement(1, 0, side);
    body->setRowStretchFactors({1.0, 1.1});
  }
  body->setRowSpacing(0);

  auto* legend = new QCPLegend;
  plot.legend = legend;
  legend->setFont(font(10));
  legend->setBorderPen(Qt::NoPen);
  legend->setBrush(Qt::NoBrush);
  legend->setIconSize(static_cast<int>(32 * fontScale), static_cast<int>(12 * fontScale));
  legend->setMargins(QMargins(8, 2, 8, 2));
  legend->setColumnSpacing(static_cast<int>(16 * fontScale));
  legend->setRowSpacing(0);
  legend->setFillOrder(QCPLayoutGrid::foColumnsFirst, true);
  legend->setWrap(wide ? 4 : 2);
  legendRow->addElement(0, 0, new QCPLayoutElement(&plot));
  legendRow->addElement(0, 1, legend);
  legendRow->addElement(0, 2, new QCPLayoutElement(&plot));
  legendRow->setColumnStretchFactors({1.0, 0.001, 1.0});
  legend->setLayer(QStringLiteral("legend"));  // now that it belongs to the plot

  const BufferSnapshot* b = c ? &c->buffers : nullptr;
  const int L = b ? static_cast<int>(b->fitted.size()) : 0;
  double lo = 0, hi = 0;
  bool any = false;
  auto graph = [&](const std::vector<double>& values, const QString& name, const QColor& colour, Qt::PenStyle style,
                   QCPScatterStyle::ScatterShape shape, bool line) {
    if (values.empty()) return;
    QCPGraph* g = new DashedGraph(plot.xAxis, plot.yAxis);  // registers with the plot
    QVector<double> x, y;
    for (std::size_t j = 0; j < values.size(); ++j) {
      if (!std::isfinite(values[j])) continue;
      x << static_cast<double>(j + 1);
      y << values[j];
      lo = any ? std::min(lo, values[j]) : values[j];
      hi = any ? std::max(hi, values[j]) : values[j];
      any = true;
    }
    g->setData(x, y, true);
    g->setName(name);
    g->setPen(line ? QPen(colour, penWidth * 1.5, style) : QPen(Qt::NoPen));
    if (!line) g->setLineStyle(QCPGraph::lsNone);
    g->setScatterStyle(QCPScatterStyle(shape, colour, colour, 7 * fontScale));
    // Where L markers and their gaps do not fit across the plot, every n-th is drawn: a
    // marker per buffer entry is for buffers of tens (a buffer of L = 100 000 drew its markers
    // for 0.45 s whenever its values jumped across the plot).
    const double markerSpan = 2 * 7 * fontScale;
    const auto every = static_cast<int>(std::ceil(static_cast<double>(values.size()) * markerSpan / std::max(1, plot.width())));
    g->setScatterSkip(std::max(0, every - 1));
    g->addToLegend(legend);
  };
  if (b) {
    graph(b->measured, BufferFigure::tr("W measured q̃"), kGrey, Qt::SolidLine, QCPScatterStyle::ssCircle, false);
    graph(b->fitted, BufferFigure::tr("F = O fitted"), kBlue, Qt::SolidLine, QCPScatterStyle::ssDisc, true);
    graph(b->desired, BufferFigure::tr("D desired"), kBlack, Qt::DashLine, QCPScatterStyle::ssSquare, true);
    graph(b->deformed, BufferFigure::tr("X deformed"), kVermillion, Qt::DotLine, QCPScatterStyle::ssTriangle, true);
  }
  plot.xAxis->setRange(0.6, std::max(L, 1) + 0.4);
  auto ticker = QSharedPointer<QCPAxisTickerFixed>::create();
  ticker->setTickStep(L <= 12 ? 1.0 : L <= 30 ? 2.0 : 5.0);
  ticker->setScaleStrategy(QCPAxisTickerFixed::ssMultiples);
  plot.xAxis->setTicker(ticker);
  if (any) {
    const double span = std::max(hi - lo, 1e-9 * std::max(1.0, std::abs(hi)));
    plot.yAxis->setRange(lo - 0.12 * span, hi + 0.12 * span);
  } else {
    plot.yAxis->setRange(-1, 1);
  }

  // Beside the buffers: the cycle's values, and the rotation's plane (or why there is none).
  QStringList lines;
  QString message;  // instead of the plane
  QString planeTitle, planeNote;
  QCPAxisRect* planeRect_ = nullptr;
  if (!c) {
    message = BufferFigure::tr("No cycle computed yet");
  } else {
    const Sample& r = c->row;
    const bool rfpt = b->deformation == DeformationKind::Rfpt;
    lines << BufferFigure::tr("q̈ᴰᵉˢ = %1 %2  (kinematic block)").arg(num(r.qdd_des(), 5), accUnit);
    lines << (rfpt && b->adaptive ? BufferFigure::tr("q̈ᴰᵉᶠ = %1 %2  (RFPT, to the model)")
                                  : BufferFigure::tr("q̈ᴰᵉᶠ = %1 %2  (to the model)"))
                 .arg(num(r.qdd_def(), 5), accUnit);
    lines << BufferFigure::tr("q̈ᴼᵇˢ = %1 %2  (observed, from F)").arg(num(r.qdd_obs(), 5), accUnit);
    if (!b->adaptive) {
      message = BufferFigure::tr("Non-adaptive controller:\nno deformation, q̈ᴰᵉᶠ = q̈ᴰᵉˢ");
    } else if (rfpt) {
      message = BufferFigure::tr("RFPT: no rotation\n(it deforms q̈ itself, φ = 0)");
    } else {
      const RotationPlane plane = rotationPlane(*b);
      lines << BufferFigure::tr("φ = %1 rad   λa·φ = %2 rad").arg(num(r.phi(), 4), num(b->lambdaA * r.phi(), 4));
      lines << BufferFigure::tr("R = %1   λa = %2").arg(num(b->R, 6), num(b->lambdaA, 4));
      if (b->cycle < L - 1) message = BufferFigure::tr("The buffer does not hold L samples yet:\nX = D, no rotation");
      else if (!plane.exists) message = BufferFigure::tr("The rotation does not exist here");
      else {
        auto* planeRect = new QCPAxisRect(&plot, false);
        planeRect->setObjectName(QLatin1String(kPlaneName));
        planeRect->addAxes(QCPAxis::atBottom | QCPAxis::atLeft);
        for (QCPAxis* a : planeRect->axes()) {
          a->setVisible(false);
          a->grid()->setVisible(false);
        }
        planeRect->setAutoMargins(QCP::msNone);
        planeRect->setMargins(QMargins(6, 6, 6, 6));
        planeRect->setMinimumSize(120, 100);
        Plane p{plot, planeRect, font(9), penWidth};
        planeNote = drawPlane(p, plane, b->lambdaA);
        planeTitle = BufferFigure::tr("Rotation in the plane (e1, e2), method.md §3");
        planeRect_ = planeRect;
      }
    }
  }
  // The side, top to bottom: values, the plane's title, the plane (or why there is none), its note.
  auto* values = new QCPTextElement(&plot, fitted(lines.join(QLatin1Char('\n')), font(10), rooms, QStringLiteral("values")), font(10));
  values->setObjectName(QStringLiteral("values"));
  values->setTextFlags(Qt::AlignLeft | Qt::AlignVCenter);
  values->setMargins(QMargins(10, 4, 10, 4));
  int at = 0;
  side->addElement(at++, 0, values);
  QList<double> sideStretch{0.001};
  if (planeRect_) {
    auto* heading = new QCPTextElement(&plot, fitted(planeTitle, font(10, true), rooms, QStringLiteral("planeTitle")),
                                       font(10, true));
    heading->setObjectName(QStringLiteral("planeTitle"));
    heading->setMargins(QMargins(6, 4, 6, 0));
    side->addElement(at++, 0, heading);
    side->addElement(at++, 0, planeRect_);
    auto* note = new QCPTextElement(&plot, fitted(planeNote, font(9), rooms, QStringLiteral("planeNote")), font(9));
    note->setObjectName(QStringLiteral("planeNote"));
    note->setMargins(QMargins(6, 0, 6, 4));
    side->addElement(at++, 0, note);
    sideStretch << 0.001 << 1.0 << 0.001;
  } else if (!message.isEmpty()) {
    auto* m = new QCPTextElement(&plot, fitted(message, font(10, true), rooms, QStringLiteral("message")), font(10, true));
    m->setObjectName(QStringLiteral("message"));
    m->setTextColor(QColor(90, 90, 90));
    side->addElement(at++, 0, m);
    sideStretch << 0.001;
  }
  // Text elements have a fixed height: without an element that may grow, the side's
  // height would cap the row of the buffers beside it.
  // Below the buffers (tall), the side takes only the height its text needs instead.
  if (!planeRect_ && wide) {
    side->addElement(at++, 0, new QCPLayoutElement(&plot));
    sideStretch << 1.0;
  }
  if (!planeRect_ && !wide) body->setRowStretchFactors({1.0, 0.001});
  side->setRowStretchFactors(sideStretch);
  side->setRowSpacing(0);
}

}  // namespace

bool saveBufferFigure(const BufferFigureInput& in, ImageFormat format, const QString& path, int width, int height,
                      QString* error) {
  if (!qobject_cast<QApplication*>(QCoreApplication::instance())) {
    if (error) *error = QStringLiteral("cannot write '%1': drawing a figure needs a QApplication").arg(path);
    return false;
  }
  QCustomPlot plot;
  plot.resize(std::max(width, 1), std::max(height, 1));
  drawBufferFigure(plot, in, kExportPenWidth);
  return savePlot(plot, format, path, width, height, error);
}

}  // namespace fpi::ui
