#include "ui/figures.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <span>
#include <system_error>

#include <QApplication>
#include <QBuffer>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QFontInfo>
#include <QImage>
#include <QLocale>
#include <QPainter>
#include <QPixmap>
#include <QRegularExpression>
#include <QSvgGenerator>
#include <QThread>
#include <QVariant>

#include <qcustomplot.h>

#include "core/output_file.h"
#include "core/plant_kinds.h"
#include "ui/event_markers.h"
#include "ui/run_text.h"

namespace fpi::ui {
namespace {

// ---------------------------------------------------------------------------------------
// What each figure draws

enum class Value { Channel, TrackingError };  // TrackingError: e = qᴺ − q (docs/method.md §7)

struct SeriesSpec {
  Channel key;
  Channel value;
  Value kind = Value::Channel;
  bool nominal = false;  // drawn once, black (from one of the runs: see kNominalSourceProp)
  int shade = 0;         // colour within the run's family: 0 main, 1 second, 2 third
  Qt::PenStyle style = Qt::SolidLine;
  const char* role = "";  // word after the symbol in the legend ("nominal", "desired")
  double widthFactor = 1.0;
  // With several runs colour tells the runs apart, so a run's channels differ by line
  // style and width instead (NoPen: the same style as alone).
  Qt::PenStyle overlayStyle = Qt::NoPen;
};

struct FigureSpec {
  std::string_view name;
  const char* title;
  bool parametric;  // phase portrait: QCPCurve of (key, value) instead of a time graph
  const char* keyQuantity;
  Channel keyUnitOf;
  const char* valueQuantity;  // may name symbols; the unit is appended
  Channel valueUnitOf;
  std::span<const SeriesSpec> series;  // in drawing order (last on top)
};

using C = Channel;
// The nominal is drawn last and dashed, so a realised curve that lies on it shows through.
constexpr SeriesSpec kTrajectory[] = {
    {C::t, C::q, Value::Channel, false, 0, Qt::SolidLine, QT_TRANSLATE_NOOP("fpi::ui::Figures", "realised")},
    {C::t, C::qN, Value::Channel, true, 0, Qt::DashLine, QT_TRANSLATE_NOOP("fpi::ui::Figures", "nominal")},
};
// In the phase portrait the nominal ellipse repeats every period, so its dashes fill in:
// it goes beneath, and the realised orbits stay visible where they reach it.
constexpr SeriesSpec kPhase[] = {
    {C::qN, C::qN_dot, Value::Channel, true, 0, Qt::DashLine, QT_TRANSLATE_NOOP("fpi::ui::Figures", "nominal")},
    {C::q, C::q_dot, Value::Channel, false, 0, Qt::SolidLine, QT_TRANSLATE_NOOP("fpi::ui::Figures", "realised")},
};
// The realised q̈ is a wide band under the thin q̈ᴰᵉˢ: where the controller realises the
// desired acceleration, both stay visible. q̈ᴰᵉˢ is solid, not dashed: with measurement
// noise it is a dense zigzag, and dashing that is slow to draw and unreadable.
constexpr SeriesSpec kAccelerations[] = {
    {C::t, C::qdd_def, Value::Channel, false, 2, Qt::SolidLine, QT_TRANSLATE_NOOP("fpi::ui::Figures", "deformed"), 1.0,
     Qt::DashLine},
    {C::t, C::qdd, Value::Channel, false, 0, Qt::SolidLine, QT_TRANSLATE_NOOP("fpi::ui::Figures", "realised"), 2.0},
    {C::t, C::qdd_des, Value::Channel, false, 1, Qt::SolidLine, QT_TRANSLATE_NOOP("fpi::ui::Figures", "desired")},
    {C::t, C::qN_ddot, Value::Channel, true, 0, Qt::DotLine, QT_TRANSLATE_NOOP("fpi::ui::Figures", "nominal")},
};
constexpr SeriesSpec kControl[] = {{C::t, C::u}};
constexpr SeriesSpec kRotation[] = {{C::t, C::phi}};
constexpr SeriesSpec kError[] = {{C::t, C::q, Value::TrackingError}};

const FigureSpec& spec(Figure f) {
  static const FigureSpec specs[] = {
      {"trajectory", QT_TRANSLATE_NOOP("fpi::ui::Figures", "Trajectory and nominal"), false,
       QT_TRANSLATE_NOOP("fpi::ui::Figures", "time"), C::t, QT_TRANSLATE_NOOP("fpi::ui::Figures", "position"), C::q,
       kTrajectory},
      {"phase", QT_TRANSLATE_NOOP("fpi::ui::Figures", "Phase portrait"), true,
       QT_TRANSLATE_NOOP("fpi::ui::Figures", "position q"), C::q, QT_TRANSLATE_NOOP("fpi::ui::Figures", "velocity q̇"),
       C::q_dot, kPhase},
      {"accelerations", QT_TRANSLATE_NOOP("fpi::ui::Figures", "Nominal, desired, deformed and realised acceleration"),
       false, QT_TRANSLATE_NOOP("fpi::ui::Figures", "time"), C::t,
       QT_TRANSLATE_NOOP("fpi::ui::Figures", "acceleration"), C::qdd, kAccelerations},
      {"control", QT_TRANSLATE_NOOP("fpi::ui::Figures", "Control force"), false,
       QT_TRANSLATE_NOOP("fpi::ui::Figures", "time"), C::t, QT_TRANSLATE_NOOP("fpi::ui::Figures", "control force u"),
       C::u, kControl},
      {"rotation", QT_TRANSLATE_NOOP("fpi::ui::Figures", "Angle of the abstract rotation"), false,
       QT_TRANSLATE_NOOP("fpi::ui::Figures", "time"), C::t, QT_TRANSLATE_NOOP("fpi::ui::Figures", "rotation angle φ"),
       C::phi, kRotation},
      {"error", QT_TRANSLATE_NOOP("fpi::ui::Figures", "Tracking error"), false,
       QT_TRANSLATE_NOOP("fpi::ui::Figures", "time"), C::t,
       QT_TRANSLATE_NOOP("fpi::ui::Figures", "tracking error e = qᴺ − q"), C::q, kError},
  };
  return specs[static_cast<int>(f)];
}

QString text(std::string_view s) { return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size())); }

// A text of the tables above (marked with QT_TRANSLATE_NOOP) in the current language.
QString translated(const char* english) { return QCoreApplication::translate("fpi::ui::Figures", english); }

QString symbol(const SeriesSpec& s) {
  return s.kind == Value::TrackingError ? QStringLiteral("e") : text(info(s.value).label);
}

// The channel as a legend names it: "q̈ᴰᵉᶠ deformed", "(q, q̇) realised".
QString channelName(const SeriesSpec& s) {
  QString name = symbol(s);
  if (s.key != C::t)  // phase portrait: the pair of coordinates
    name = QStringLiteral("(%1, %2)").arg(text(info(s.key).label), name);
  if (*s.role) name += QLatin1Char(' ') + translated(s.role);
  return name;
}

// The plottable's name (the cursor readout's): the channel, and the run when there are several.
QString legendName(const SeriesSpec& s, const std::vector<QString>& runLabels, int run) {
  QString name = channelName(s);
  if (!s.nominal && runLabels.size() > 1 && !runLabels[run].isEmpty())
    name += QStringLiteral(" (%1)").arg(runLabels[run]);
  return name;
}

// The axis title with the unit of the plant's kind (an angle in rad for the pendulum).
QString axisLabel(const char* quantity, Channel unitOf, int plantKind = 0) {
  const QString q = translated(quantity);
  const QString sym = unitOf == C::t ? QStringLiteral(" ") + text(info(C::t).label) : QString();
  return QStringLiteral("%1%2 (%3)").arg(q, sym, QString::fromStdString(channelUnit(info(unitOf).unit, plantKind)));
}

// ---------------------------------------------------------------------------------------
// Colours: Okabe & Ito (2008), "Color Universal Design".

const QColor kBlack(0x00, 0x00, 0x00);
const QColor kSkyBlue(0x56, 0xB4, 0xE9);
const QColor kBluishGreen(0x00, 0x9E, 0x73);
const QColor kBlue(0x00, 0x72, 0xB2);
const QColor kVermillion(0xD5, 0x5E, 0x00);
const QColor kReddishPurple(0xCC, 0x79, 0xA7);

// One run: a family of three Okabe–Ito colours for its quantities. Several runs (twins,
// a comparison of controllers): colour says which run — one main colour each (blue,
// vermillion, bluish green, reddish purple), with a lighter and a darker shade of it for a
// run's second and third quantity — and line style and width say which quantity, so the
// legend lists the runs once and the quantities once.
const QColor kMainColours[] = {kBlue, kVermillion, kBluishGreen, kReddishPurple};

QColor familyColor(int run, int shade, int runs) {
  static const std::array<QColor, 3> single = {kBlue, kBluishGreen, kSkyBlue};
  if (runs <= 1) return single[static_cast<std::size_t>(shade % 3)];
  const QColor main = kMainColours[static_cast<std::size_t>(run % 4)];
  switch (shade % 3) {
    case 1: return main.lighter(150);
    case 2: return main.darker(150);
    default: return main;
  }
}

Qt::PenStyle seriesStyle(const SeriesSpec& s, int runs) {
  return runs > 1 && s.overlayStyle != Qt::NoPen ? s.overlayStyle : s.style;
}

QPen seriesPen(const SeriesSpec& s, int run, int runs, double width) {
  width *= s.widthFactor;
  if (s.nominal) return QPen(kBlack, width, s.style);
  return QPen(familyColor(run, s.shade, runs), width, seriesStyle(s, runs));
}

// The pen of a channel in a legend that stands for every run: the channel's style and
// width in a neutral grey (the nominal keeps its black).
QPen channelPen(const SeriesSpec& s, int runs, double width) {
  if (s.nominal) return QPen(kBlack, width * s.widthFactor, s.style);
  const QColor grey = s.shade == 1 ? QColor(150, 150, 150) : QColor(70, 70, 70);
  return QPen(grey, width * s.widthFactor, seriesStyle(s, runs));
}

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

// ---------------------------------------------------------------------------------------
// Text that never loses both ends: a line too long for its room is cut after its last word
// that fits, with an ellipsis.

QString elideAtWord(const QString& text, const QFontMetricsF& metrics, double width) {
  if (metrics.horizontalAdvance(text) <= width) return text;
  const QString ellipsis = QStringLiteral("…");
  for (qsizetype at = text.lastIndexOf(QLatin1Char(' ')); at > 0; at = text.lastIndexOf(QLatin1Char(' '), at - 1)) {
    const QString head = text.left(at).trimmed() + ellipsis;
    if (metrics.horizontalAdvance(head) <= width) return head;
  }
  return metrics.elidedText(text, Qt::ElideRight, static_cast<int>(width));
}

// ---------------------------------------------------------------------------------------
// The legend of a plot with several runs lists its channels once: an entry stands for the
// channel in every run (it is the legend item of run 0's plottable), drawn in a neutral
// grey with the channel's line style and width; the runs are named once, in the status
// line (exports) or the window's strip of controllers. Text too wide for the plot is elided.

class ChannelLegendItem : public QCPPlottableLegendItem {
 public:
  // `text` empty: the plottable's own name; `icon` Qt::NoPen: the plottable's own icon;
  // `symbol`: the short form a crowded legend shows (setLegendCompact).
  ChannelLegendItem(QCPLegend* legend, QCPAbstractPlottable* plottable, QString text, QPen icon, QString symbol)
      : QCPPlottableLegendItem(legend, plottable), text_(std::move(text)), icon_(std::move(icon)),
        symbol_(std::move(symbol)) {}

  QString entryText() const {
    if (mParentLegend->property(kCompactLegendProp).toBool() && !symbol_.isEmpty()) return symbol_;
    return text_.isEmpty() ? mPlottable->name() : text_;
  }
  static constexpr const char* kCompactLegendProp = "fpiCompactLegend";

  QSize minimumOuterSizeHint() const override {
    const QSize natural = naturalSize();
    return {std::min(natural.width(), roomWidth()), natural.height()};
  }

 protected:
  void draw(QCPPainter* painter) override {
    painter->setFont(getFont());
    painter->setPen(QPen(getTextColor()));
    const QSize icon = mParentLegend->iconSize();
    const double padding = mParentLegend->iconTextPadding();
    const QFontMetricsF metrics(getFont());
    const double textWidth = std::max(10.0, mRect.width() - icon.width() - padding);
    const QRectF textRect(mRect.x() + icon.width() + padding, mRect.y(), textWidth, mRect.height());
    painter->drawText(textRect, Qt::AlignLeft | Qt::AlignVCenter, elideAtWord(entryText(), metrics, textWidth));
    const QRectF iconRect(mRect.x(), mRect.y() + (mRect.height() - icon.height()) / 2.0, icon.width(), icon.height());
    painter->save();
    painter->setClipRect(iconRect);
    QPen pen = mPlottable->pen();  // alone: the curve's own pen, as QCPGraph draws its icon
    if (icon_.style() != Qt::NoPen) {
      pen = icon_;  // scaled with the legend (presentation mode enlarges its icons)
      pen.setWidthF(icon_.widthF() * std::max(0.8, icon.height() / 14.0));
    }
    painter->setPen(pen);
    painter->drawLine(QLineF(iconRect.left(), iconRect.center().y(), iconRect.right(), iconRect.center().y()));
    painter->restore();
  }

 private:
  QSize naturalSize() const {
    const QFontMetrics metrics(getFont());
    const QSize icon = mParentLegend->iconSize();
    const QRect text = metrics.boundingRect(0, 0, 0, icon.height(), Qt::TextDontClip, entryText());
    return {icon.width() + mParentLegend->iconTextPadding() + text.width() + mMargins.left() + mMargins.right(),
            std::max(text.height(), icon.height()) + mMargins.top() + mMargins.bottom()};
  }
  // The widest an entry may be: the plot's width less the legend's margins.
  int roomWidth() const {
    const int width = mParentPlot ? mParentPlot->viewport().width() : 10000;
    return std::max(40, width - mParentLegend->margins().left() - mParentLegend->margins().right() - 16);
  }

  QString text_;
  QPen icon_;
  QString symbol_;
};

// ---------------------------------------------------------------------------------------
// The status line of an exported figure: one entry per run, "label — status", each after
// a swatch of the run's colour when there are several runs, so the runs are named once for
// the whole figure. Entries flow onto further lines rather than run off the image, and an
// entry wider than the image is cut after a word. Its text() holds the plain line.

class RunsLine : public QCPTextElement {
 public:
  struct Entry {
    QString text;
    QPen swatch;  // Qt::NoPen: none
    QColor colour;
  };

  RunsLine(QCustomPlot* plot, const QFont& font) : QCPTextElement(plot, QStringLiteral(" "), font) {}

  void setEntries(std::vector<Entry> entries, const QString& plain, const QColor& colour) {
    entries_ = std::move(entries);
    setText(plain);
    setTextColor(colour);
  }

  QSize minimumOuterSizeHint() const override {
    if (!active()) return QCPTextElement::minimumOuterSizeHint();
    const QFontMetricsF metrics(mFont);
    const int lines = static_cast<int>(placeAll(innerWidth()).size());
    return {mMargins.left() + mMargins.right(),
            static_cast<int>(std::ceil(lines * metrics.lineSpacing())) + mMargins.top() + mMargins.bottom()};
  }
  QSize maximumOuterSizeHint() const override {
    if (!active()) return QCPTextElement::maximumOuterSizeHint();
    return {QWIDGETSIZE_MAX, minimumOuterSizeHint().height()};
  }

 protected:
  void draw(QCPPainter* painter) override {
    if (!active()) {
      QCPTextElement::draw(painter);
      return;
    }
    const QFontMetricsF metrics(mFont);
    painter->setFont(mFont);
    const auto lines = placeAll(mRect.width());
    double y = mRect.top();
    for (const auto& line : lines) {
      double lineWidth = 0;
      for (const Placed& p : line) lineWidth = std::max(lineWidth, p.x + p.width);
      const double x0 = mRect.left() + std::max(0.0, (mRect.width() - lineWidth) / 2.0);
      for (const Placed& p : line) {
        const Entry& e = entries_[p.entry];
        double x = x0 + p.x;
        if (e.swatch.style() != Qt::NoPen) {
          painter->setPen(e.swatch);
          const double mid = y + metrics.lineSpacing() / 2.0;
          painter->drawLine(QLineF(x, mid, x + kSwatch, mid));
          x += kSwatch + kSwatchGap;
        }
        painter->setPen(e.colour);
        painter->drawText(QRectF(x, y, p.textWidth + 2, metrics.lineSpacing()), Qt::AlignLeft | Qt::AlignVCenter,
                          p.text);
      }
      y += metrics.lineSpacing();
    }
  }

 private:
  static constexpr double kSwatch = 22, kSwatchGap = 6, kEntryGap = 28;
  struct Placed {
    std::size_t entry;
    double x, width, textWidth;
    QString text;
  };

  bool active() const { return !entries_.empty() && !text().trimmed().isEmpty(); }
  double innerWidth() const {
    const int width = mParentPlot ? mParentPlot->viewport().width() : 800;
    return std::max(40, width - mMargins.left() - mMargins.right());
  }
  std::vector<std::vector<Placed>> placeAll(double width) const {
    const QFontMetricsF metrics(mFont);
    std::vector<std::vector<Placed>> lines(1);
    double x = 0;
    for (std::size_t i = 0; i < entries_.size(); ++i) {
      const Entry& e = entries_[i];
      const double swatch = e.swatch.style() != Qt::NoPen ? kSwatch + kSwatchGap : 0;
      const QString shown = elideAtWord(e.text, metrics, std::max(10.0, width - swatch));
      const double textWidth = metrics.horizontalAdvance(shown);
      const double entryWidth = swatch + textWidth;
      if (!lines.back().empty() && x + kEntryGap + entryWidth > width) {
        lines.emplace_back();
        x = 0;
      }
      if (!lines.back().empty()) x += kEntryGap;
      lines.back().push_back({i, x, entryWidth, textWidth, shown});
      x += entryWidth;
    }
    return lines;
  }

  std::vector<Entry> entries_;
};

// ---------------------------------------------------------------------------------------
// Bookkeeping on the plot: which plottable draws which series of which run.

constexpr const char* kTitleName = "fpi-figure-title";
constexpr const char* kStatusName = "fpi-figure-status";
constexpr const char* kFigureProp = "fpiFigure";
constexpr const char* kLabelsProp = "fpiRunLabels";
constexpr const char* kStatusProp = "fpiRunStatus";
constexpr const char* kDurationProp = "fpiRunDuration";  // the time span each run covers
constexpr const char* kDivergenceNoteProp = "fpiDivergedAt";  // on a divergence note: its t
// The nominal is the same in every run. It is drawn from the first run that brings rows
// until that run has diverged with fewer rows than another, then from the longer run.
constexpr const char* kNominalSourceProp = "fpiNominalSource";  // the run it is drawn from
constexpr const char* kRunProp = "fpiRun";
constexpr const char* kSeriesProp = "fpiSeries";
constexpr const char* kAxesBoxProp = "fpiAxesBox";
constexpr const char* kBaseNameProp = "fpiBaseName";
constexpr const char* kNominalProp = "fpiNominal";
constexpr const char* kDivergedProp = "fpiRunDiverged";
constexpr const char* kPenWidthProp = "fpiPenWidth";  // the pen width setupFigure was given
// The key and value ranges of a plottable's data (QCPRange), extended as fill() adds points.
constexpr const char* kKeyRangeProp = "fpiKeyRange";
constexpr const char* kValueRangeProp = "fpiValueRange";

// The run a plottable or item of this module draws, or -1 for anything else on the plot.
int runOf(const QObject* o) {
  const QVariant v = o->property(kRunProp);
  return v.isValid() ? v.toInt() : -1;
}

// The status line under the title: one "label — status" per run (after a swatch of the
// run's colour when there are several); vermillion when a run diverged, so a stopped run
// cannot pass for a finished one.
void updateStatusLine(QCustomPlot& plot) {
  auto* line = dynamic_cast<RunsLine*>(plot.findChild<QCPTextElement*>(QLatin1String(kStatusName)));
  if (!line) return;
  const QStringList labels = plot.property(kLabelsProp).toStringList();
  const QStringList status = plot.property(kStatusProp).toStringList();
  const QVariantList divergedRuns = plot.property(kDivergedProp).toList();
  const int runs = static_cast<int>(labels.size());
  QStringList parts;
  std::vector<RunsLine::Entry> entries;
  bool anyDiverged = false;
  const QColor normal(60, 60, 60), alarm = kVermillion.darker(115);
  const double width = std::max(2.0, 2.0 * plot.property(kPenWidthProp).toDouble());
  for (int i = 0; i < runs; ++i) {
    const bool diverged = divergedRuns.value(i).toBool();
    QString text = status.value(i);
    if (text.isEmpty() && runs < 2) continue;
    if (!labels.value(i).isEmpty()) text = text.isEmpty() ? labels[i] : labels[i] + QStringLiteral(" — ") + text;
    if (text.isEmpty()) continue;
    anyDiverged = anyDiverged || diverged;
    parts << text;
    entries.push_back({text, runs > 1 ? QPen(familyColor(i, 0, runs), width) : QPen(Qt::NoPen), diverged ? alarm : normal});
  }
  line->setEntries(std::move(entries), parts.isEmpty() ? QStringLiteral(" ") : parts.join(QStringLiteral("     ·     ")),
                   anyDiverged ? alarm : normal);
}

QCPRange padded(QCPRange r) {
  const double span = r.upper - r.lower;
  const double size = std::max(std::abs(r.lower), std::abs(r.upper));
  if (!(span > 1e-12 * size) || span <= 0) {  // constant (φ ≡ 0 without adaptation)
    const double half = size > 0 ? 0.1 * size : 1.0;
    return {r.center() - half, r.center() + half};
  }
  return {r.lower - 0.05 * span, r.upper + 0.05 * span};
}

}  // namespace

bool fitsAxes(QCustomPlot& plot, const QCPAbstractPlottable* p) {
  const int run = runOf(p);
  if (run < 0 || p->property(kNominalProp).toBool()) return true;
  const QVariantList diverged = plot.property(kDivergedProp).toList();
  if (!diverged.value(run).toBool()) return true;
  // A healthy twin: a run that did not diverge and draws more than a constant here (the
  // non-adaptive φ ≡ 0 leaves the axes to the adaptive run, diverged or not).
  for (int i = 0; i < plot.plottableCount(); ++i) {
    const QCPAbstractPlottable* q = plot.plottable(i);
    const int r = runOf(q);
    if (r < 0 || r == run || q->property(kNominalProp).toBool() || diverged.value(r).toBool()) continue;
    const QVariant range = q->property(kValueRangeProp);
    if (range.isValid() && range.value<QCPRange>().size() > 0) return false;
  }
  return true;
}

namespace {

// Value ranges fit the data. When some runs diverged and others did not, they fit the
// nominal and the runs that did not: the blow-up of a diverged run (up to |q| = 1e6)
// would flatten its twin to a line; its curve runs off the scale where its marker is.
void updateRanges(QCustomPlot& plot, const FigureSpec& fs) {
  std::vector<QCPAbstractPlottable*> drawn;
  for (int i = 0; i < plot.plottableCount(); ++i) {
    QCPAbstractPlottable* p = plot.plottable(i);
    if (runOf(p) < 0 || p->interface1D() == nullptr || p->interface1D()->dataCount() == 0) continue;
    if (fitsAxes(plot, p)) drawn.push_back(p);
  }
  QCPRange keys, values;
  bool haveKeys = false, haveValues = false;
  for (const QCPAbstractPlottable* p : drawn) {
    bool found = false;
    QCPRange k, v;
    if (const QVariant kr = p->property(kKeyRangeProp), vr = p->property(kValueRangeProp); kr.isValid() && vr.isValid()) {
      k = kr.value<QCPRange>(), v = vr.value<QCPRange>();  // kept up to date by fill(): no rescan
      found = true;
    } else {
      v = p->getValueRange(found);
    }
    if (found) {
      values = haveValues ? QCPRange(std::min(values.lower, v.lower), std::max(values.upper, v.upper)) : v;
      haveValues = true;
    }
    if (!p->property(kKeyRangeProp).isValid()) k = p->getKeyRange(found);
    if (found) {
      keys = haveKeys ? QCPRange(std::min(keys.lower, k.lower), std::max(keys.upper, k.upper)) : k;
      haveKeys = true;
    }
  }
  if (fs.parametric) {
    plot.xAxis->setRange(haveKeys ? padded(keys) : QCPRange(-1, 1));
  } else {
    double duration = 0;
    for (const QVariant& d : plot.property(kDurationProp).toList()) duration = std::max(duration, d.toDouble());
    plot.xAxis->setRange(0, duration > 0 ? duration : 1.0);
  }
  plot.yAxis->setRange(haveValues ? padded(values) : QCPRange(-1, 1));

  // Each divergence note sits on the side of its line with more room in the shown range.
  const QCPRange shown = plot.xAxis->range();
  for (int i = 0; i < plot.itemCount(); ++i) {
    auto* note = qobject_cast<QCPItemText*>(plot.item(i));
    if (!note || !note->property(kDivergenceNoteProp).isValid()) continue;
    const bool rightOfLine = note->property(kDivergenceNoteProp).toDouble() < shown.lower + 0.6 * shown.size();
    note->setPositionAlignment(Qt::AlignTop | (rightOfLine ? Qt::AlignLeft : Qt::AlignRight));
  }
}

// A diverged run gets a vertical line where it stopped, so the early end cannot be missed.
void markDivergence(QCustomPlot& plot, int index, const RunRecord& run, const QString& label, const QFont& font) {
  if (run.outcome.status != RunStatus::Diverged || !run.outcome.divergedAt_s) return;
  const double t = *run.outcome.divergedAt_s;
  const QColor colour = runColor(index);

  auto* line = new QCPItemStraightLine(&plot);
  line->setProperty(kRunProp, index);
  line->setPen(QPen(colour, 1.0, Qt::DashDotLine));
  line->point1->setCoords(t, 0);
  line->point2->setCoords(t, 1);
  line->setClipToAxisRect(true);

  // The note sits below the notes of earlier runs, on the side of the line with more room
  // (updateRanges chooses it once the range is known).
  auto* note = new QCPItemText(&plot);
  note->setProperty(kRunProp, index);
  note->setProperty(kDivergenceNoteProp, t);
  note->position->setTypeX(QCPItemPosition::ptPlotCoords);
  note->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
  note->position->setCoords(t, 0.02 + 0.06 * index);
  note->setPositionAlignment(Qt::AlignTop | Qt::AlignLeft);
  note->setPadding(QMargins(6, 2, 6, 2));
  const QString when =
      QCoreApplication::translate("fpi::ui::Figures", "diverged at t = %1 s").arg(QString::number(t, 'g', 6));
  note->setText(label.isEmpty() ? when : label + QLatin1Char(' ') + when);
  note->setFont(font);
  note->setColor(colour);
  note->setBrush(QBrush(Qt::white));
  note->setClipToAxisRect(true);
}

void store(QCPAbstractPlottable* p, const QVector<QCPGraphData>& points, bool replace) {
  auto* graph = qobject_cast<QCPGraph*>(p);
  if (!graph) return;
  if (replace)
    graph->data()->set(points, /*alreadySorted=*/true);
  else
    graph->data()->add(points, /*alreadySorted=*/true);
}

// The curve's sort key is the row number, so appended rows always come after.
void store(QCPAbstractPlottable* p, const QVector<QCPCurveData>& points, bool replace) {
  auto* curve = qobject_cast<QCPCurve*>(p);
  if (!curve) return;
  if (replace)
    curve->data()->set(points, /*alreadySorted=*/true);
  else
    curve->data()->add(points, /*alreadySorted=*/true);
}

// A dot of the curve's colour, drawn once into a pixmap: tens of thousands of them are
// blitted in a few milliseconds where as many painted discs took a fifth of a second.
// Vector exports get painted discs instead (savePlot).
QCPScatterStyle dotStyle(const QColor& colour, double diameter) {
  const int side = static_cast<int>(std::ceil(diameter)) + 2;
  QPixmap pixmap(side, side);
  pixmap.fill(Qt::transparent);
  QPainter painter(&pixmap);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setPen(Qt::NoPen);
  painter.setBrush(colour);
  painter.drawEllipse(QPointF(side / 2.0, side / 2.0), diameter / 2, diameter / 2);
  painter.end();
  QCPScatterStyle style(pixmap);
  style.setSize(diameter);
  return style;
}

void fill(QCustomPlot& plot, Figure f, int index, const RunRecord& run, std::size_t fromRow, bool replace) {
  if (plot.property(kFigureProp).toInt() != static_cast<int>(f) + 1) {
    qWarning("fpi::ui: figure data for a plot that was set up for another figure");
    return;
  }
  QStringList labels = plot.property(kLabelsProp).toStringList();
  if (index < 0 || index >= labels.size()) {
    qWarning("fpi::ui: figure data for run %d of %d", index, int(labels.size()));
    return;
  }
  const FigureSpec& fs = spec(f);
  const Recording& rec = run.recording;
  const std::size_t rows = rec.size();
  fromRow = replace ? 0 : std::min(fromRow, rows);

  int nominalSource = plot.property(kNominalSourceProp).isValid() ? plot.property(kNominalSourceProp).toInt() : index;
  bool nominalMoves = false;
  if (index != nominalSource && plot.property(kDivergedProp).toList().value(nominalSource).toBool()) {
    for (int i = 0; i < plot.plottableCount(); ++i)
      if (QCPAbstractPlottable* p = plot.plottable(i); p->property(kNominalProp).toBool()) {
        nominalMoves = static_cast<std::size_t>(p->interface1D()->dataCount()) < rows;
        break;
      }
    if (nominalMoves) nominalSource = index;
  }
  plot.setProperty(kNominalSourceProp, nominalSource);

  // A decimated recording (a long run) holds a few rows per time bucket, far apart in time:
  // joined by lines they would draw chords across the phase portrait. Its points are
  // true states of the run, so they are drawn as dots.
  const bool sampled = rows > 1 && std::llround((rec[C::t].back() - rec[C::t].front()) / run.scenario.cycleTime_s) + 1 >
                                       static_cast<long long>(rows);

  for (int i = 0; i < plot.plottableCount(); ++i) {
    QCPAbstractPlottable* p = plot.plottable(i);
    const bool nominal = p->property(kNominalProp).toBool();
    if (nominal ? index != nominalSource : runOf(p) != index) continue;
    if (auto* curve = qobject_cast<QCPCurve*>(p)) {
      curve->setLineStyle(sampled ? QCPCurve::lsNone : QCPCurve::lsLine);
      curve->setScatterStyle(sampled ? dotStyle(p->pen().color(), nominal ? 2.5 : 3.5)
                                     : QCPScatterStyle(QCPScatterStyle::ssNone));
    }
    const bool replaceHere = replace || (nominal && nominalMoves);
    const std::size_t from = replaceHere ? 0 : fromRow;
    const SeriesSpec& s = fs.series[p->property(kSeriesProp).toUInt()];
    const std::vector<double>& key = rec[s.key];
    const std::vector<double>& value = rec[s.kind == Value::TrackingError ? C::qN : s.value];
    const std::vector<double>& subtrahend = rec[C::q];
    auto valueAt = [&](std::size_t r) {
      return s.kind == Value::TrackingError ? value[r] - subtrahend[r] : value[r];
    };
    // The ranges grow with the appended points only (O(new points) per append).
    QCPRange keys, values;
    bool have = !replaceHere && p->property(kKeyRangeProp).isValid() && p->property(kValueRangeProp).isValid();
    if (have) keys = p->property(kKeyRangeProp).value<QCPRange>(), values = p->property(kValueRangeProp).value<QCPRange>();
    auto extend = [&](double k, double v) {
      if (!have) {
        keys = {k, k}, values = {v, v};
        have = true;
        return;
      }
      keys.lower = std::min(keys.lower, k), keys.upper = std::max(keys.upper, k);
      values.lower = std::min(values.lower, v), values.upper = std::max(values.upper, v);
    };
    if (fs.parametric) {
      QVector<QCPCurveData> points;
      points.reserve(static_cast<qsizetype>(rows - from));
      for (std::size_t r = from; r < rows; ++r) {
        const double k = key[r], v = valueAt(r);
        if (std::isfinite(k) && std::isfinite(v)) {
          points.append(QCPCurveData(static_cast<double>(r), k, v));
          extend(k, v);
        }
      }
      store(p, points, replaceHere);
    } else {
      QVector<QCPGraphData> points;
      points.reserve(static_cast<qsizetype>(rows - from));
      for (std::size_t r = from; r < rows; ++r) {
        const double k = key[r], v = valueAt(r);
        if (std::isfinite(k) && std::isfinite(v)) {
          points.append(QCPGraphData(k, v));
          extend(k, v);
        }
      }
      store(p, points, replaceHere);
    }
    p->setProperty(kKeyRangeProp, have ? QVariant::fromValue(keys) : QVariant());
    p->setProperty(kValueRangeProp, have ? QVariant::fromValue(values) : QVariant());
  }

  QStringList status = plot.property(kStatusProp).toStringList();
  status[index] = statusText(run);
  plot.setProperty(kStatusProp, status);
  QVariantList durations = plot.property(kDurationProp).toList();
  // A run that diverged covers only its computed cycles: alone, it is shown up to just past
  // the point where it stopped rather than as a sliver at the start of its duration.
  durations[index] = run.outcome.status == RunStatus::Diverged && run.outcome.divergedAt_s
                         ? std::max(1.05 * *run.outcome.divergedAt_s, 10 * run.scenario.cycleTime_s)
                         : run.scenario.duration_s;
  plot.setProperty(kDurationProp, durations);
  QVariantList diverged = plot.property(kDivergedProp).toList();
  diverged[index] = run.outcome.status == RunStatus::Diverged;
  plot.setProperty(kDivergedProp, diverged);

  updateStatusLine(plot);
  for (int i = plot.itemCount() - 1; i >= 0; --i)
    if (runOf(plot.item(i)) == index) plot.removeItem(i);
  const QString noteLabel = labels.size() > 1 ? labels[index] : QString();
  const QFont noteFont = plot.legend ? plot.legend->font() : plot.font();
  if (!fs.parametric) markDivergence(plot, index, run, noteLabel, noteFont);
  if (!fs.parametric && index == 0) markEvents(plot, run.scenario, noteFont);  // the variants share them
  if (index == 0) {  // the variants share the plant, and so its units
    plot.xAxis->setLabel(axisLabel(fs.keyQuantity, fs.keyUnitOf, run.scenario.plant.kind));
    plot.yAxis->setLabel(axisLabel(fs.valueQuantity, fs.valueUnitOf, run.scenario.plant.kind));
  }
  if (f == Figure::Rotation) {  // a flat φ ≡ 0 is no drawing fault: the legend says why
    const bool none = !run.scenario.controller.adaptive;
    for (int i = 0; i < plot.plottableCount(); ++i) {
      QCPAbstractPlottable* p = plot.plottable(i);
      if (runOf(p) != index) continue;
      const QString base = p->property(kBaseNameProp).toString();
      p->setName(none ? base + QCoreApplication::translate("fpi::ui::Figures", " ≡ 0: no rotation without adaptation")
                      : base);
    }
  }
  updateRanges(plot, fs);
}

void styleAxis(QCPAxis* axis, const QFont& tickFont, const QFont& labelFont) {
  axis->setTicker(QSharedPointer<ReadableTicker>::create(axis));
  axis->setNumberFormat(QStringLiteral("gbd"));
  axis->setTickLabelFont(tickFont);
  axis->setLabelFont(labelFont);
  axis->grid()->setPen(QPen(QColor(215, 215, 215), 0, Qt::SolidLine));
  axis->grid()->setZeroLinePen(QPen(QColor(150, 150, 150), 0, Qt::SolidLine));
  axis->grid()->setSubGridVisible(false);
}

QString qtPath(const QString& p) { return QDir::toNativeSeparators(p); }

// The SVG text of `plot`, drawn in memory; empty when drawing failed.
QByteArray svgBytes(QCustomPlot& plot, int width, int height, const QString& title) {
  QByteArray drawn;
  {
    QBuffer buffer(&drawn);
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator generator;
    generator.setOutputDevice(&buffer);
    generator.setSize(QSize(width, height));
    generator.setViewBox(QRect(0, 0, width, height));
    generator.setResolution(96);  // as the PNG, so text has the same size relative to the plot
    generator.setTitle(title);
    generator.setDescription(QStringLiteral("FPI Lab"));
    QCPPainter painter;
    if (!painter.begin(&generator)) return {};
    painter.setMode(QCPPainter::pmVectorized);
    plot.toPainter(&painter, width, height);
    if (!painter.end()) return {};
  }
  QString text = QString::fromUtf8(drawn);
  if (!text.contains(QLatin1String("</svg>"))) return {};
  // A viewer without the font falls back to its sans-serif rather than its default serif.
  text.replace(QRegularExpression(QStringLiteral("font-family=\"([^\",]*)\"")),
               QStringLiteral("font-family=\"\\1, sans-serif\""));
  return text.toUtf8();
}

// The PNG of `plot` in memory, as QCustomPlot::savePng writes it (96 dots per inch).
QByteArray pngBytes(QCustomPlot& plot, int width, int height) {
  QImage image = plot.toPixmap(width, height, 1.0).toImage();
  if (image.isNull()) return {};
  const int dotsPerMeter = static_cast<int>(96 / 0.0254);
  image.setDotsPerMeterX(dotsPerMeter);
  image.setDotsPerMeterY(dotsPerMeter);
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (!image.save(&buffer, "PNG")) return {};
  return bytes;
}

}  // namespace

// ---------------------------------------------------------------------------------------

bool isDrawnTooLong(const QCPAbstractPlottable& p, DrawnLength& walk) {
  QCPPlottableInterface1D* data = const_cast<QCPAbstractPlottable&>(p).interface1D();
  if (!data || !p.keyAxis() || !p.valueAxis()) return false;
  const QRect r = p.keyAxis()->axisRect()->rect();
  const QCPRange keys = p.keyAxis()->range(), values = p.valueAxis()->range();
  const int rect[4] = {r.x(), r.y(), r.width(), r.height()};
  const double ranges[4] = {keys.lower, keys.upper, values.lower, values.upper};
  const int count = data->dataCount();
  if (count < walk.seen || !std::equal(rect, rect + 4, walk.rect) || !std::equal(ranges, ranges + 4, walk.ranges)) {
    walk = {};
    std::copy(rect, rect + 4, walk.rect);
    std::copy(ranges, ranges + 4, walk.ranges);
  }
  const double limit = 40.0 * std::max(1, r.width() + r.height()) / 2.0;
  for (int j = walk.seen; j < count && walk.length <= limit; ++j) {
    const double x = p.keyAxis()->coordToPixel(data->dataMainKey(j));
    const double y = p.valueAxis()->coordToPixel(data->dataMainValue(j));
    walk.seen = j + 1;
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    if (walk.started) walk.length += std::abs(x - walk.x) + std::abs(y - walk.y);
    walk.x = x, walk.y = y, walk.started = true;
  }
  return walk.length > limit;
}

std::string_view figureName(Figure f) { return spec(f).name; }

int plottableRun(const QCPAbstractPlottable* p) { return p ? runOf(p) : -1; }
int plottableChannel(const QCPAbstractPlottable* p) {
  const QVariant v = p ? p->property(kSeriesProp) : QVariant();
  return v.isValid() ? static_cast<int>(v.toUInt()) : -1;
}
bool plottableIsNominal(const QCPAbstractPlottable* p) { return p && p->property(kNominalProp).toBool(); }
int itemRun(const QCPAbstractItem* item) { return item ? runOf(item) : -1; }

QString legendEntryText(const QCPAbstractLegendItem* item) {
  if (auto* channel = dynamic_cast<const ChannelLegendItem*>(item)) return channel->entryText();
  if (auto* plottable = qobject_cast<const QCPPlottableLegendItem*>(item))
    return const_cast<QCPPlottableLegendItem*>(plottable)->plottable()->name();
  return {};
}

QString elideAtWord(const QString& text, const QFont& font, double width) {
  return elideAtWord(text, QFontMetricsF(font), width);
}

void setLegendCompact(QCustomPlot& plot, bool compact) {
  if (plot.legend) plot.legend->setProperty(ChannelLegendItem::kCompactLegendProp, compact);
}
bool isLegendCompact(const QCustomPlot& plot) {
  return plot.legend && plot.legend->property(ChannelLegendItem::kCompactLegendProp).toBool();
}

void wrapLegendToWidth(QCPLegend& legend, int width) {
  for (int wrap = std::max(legend.itemCount(), 1); wrap >= 1; --wrap) {
    legend.setWrap(wrap);
    legend.setFillOrder(legend.fillOrder(), /*rearrange=*/true);
    if (legend.minimumOuterSizeHint().width() <= width) return;
  }
}

QString wrapAtWords(const QString& text, const QFont& font, double width, int maxLines) {
  const QFontMetricsF metrics(font);
  if (metrics.horizontalAdvance(text) <= width || maxLines <= 1) return elideAtWord(text, metrics, width);
  const QStringList words = text.split(QLatin1Char(' '), Qt::SkipEmptyParts);
  QStringList lines;
  QString line;
  for (qsizetype i = 0; i < words.size(); ++i) {
    const QString candidate = line.isEmpty() ? words[i] : line + QLatin1Char(' ') + words[i];
    if (line.isEmpty() || metrics.horizontalAdvance(candidate) <= width) {
      line = candidate;
      continue;
    }
    lines << line;
    if (lines.size() == maxLines - 1) {  // the last line takes the rest, cut after a word
      QStringList rest = words.mid(i);
      lines << elideAtWord(rest.join(QLatin1Char(' ')), metrics, width);
      return lines.join(QLatin1Char('\n'));
    }
    line = words[i];
  }
  lines << elideAtWord(line, metrics, width);
  return lines.join(QLatin1Char('\n'));
}

QString figureTitle(Figure f) { return translated(spec(f).title); }

std::string_view formatExtension(ImageFormat f) {
  switch (f) {
    case ImageFormat::Png: return "png";
    case ImageFormat::Svg: return "svg";
    case ImageFormat::Pdf: return "pdf";
  }
  return "png";
}

QColor runColor(int runIndex) { return kMainColours[static_cast<std::size_t>(std::max(runIndex, 0) % 4)]; }
QColor nominalColor() { return kBlack; }

QString statusText(const RunRecord& run) {
  auto num = [](double x) { return QString::number(x, 'g', 6); };
  const RunOutcome& o = run.outcome;
  switch (o.status) {
    case RunStatus::Running: {  // still computing, or stopped early (the reason says by whom)
      const auto& t = run.recording[C::t];
      const QString at = num(t.empty() ? 0.0 : t.back()), of = num(run.scenario.duration_s);
      if (const QString why = reasonText(o); !why.isEmpty())
        return QCoreApplication::translate("fpi::ui::Figures", "stopped at t = %1 s of %2 s (%3)").arg(at, of, why);
      return QCoreApplication::translate("fpi::ui::Figures", "running: t = %1 s of %2 s").arg(at, of);
    }
    case RunStatus::Ok:
      return QCoreApplication::translate("fpi::ui::Figures", "completed, T = %1 s (%2 cycles)")
          .arg(num(run.scenario.duration_s))
          .arg(o.steps);
    case RunStatus::Diverged: {
      QString s = QCoreApplication::translate("fpi::ui::Figures", "diverged at t = %1 s")
                      .arg(num(o.divergedAt_s.value_or(0.0)));
      if (const QString why = reasonText(o); !why.isEmpty()) s += QStringLiteral(": ") + why;
      return s;
    }
  }
  return {};
}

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
        QCPGraph* graph = plot.addGraph(plot.xAxis, plot.yAxis);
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

void setFigureData(QCustomPlot& plot, Figure f, int index, const RunRecord& run) {
  fill(plot, f, index, run, 0, /*replace=*/true);
}

void appendFigureData(QCustomPlot& plot, Figure f, int index, const RunRecord& run, std::size_t fromRow) {
  fill(plot, f, index, run, fromRow, /*replace=*/false);
}

void thinNoisyLines(QCustomPlot& plot) {
  for (int i = 0; i < plot.plottableCount(); ++i) {
    QCPAbstractPlottable* p = plot.plottable(i);
    if (p->pen().widthF() <= 1.0) continue;
    DrawnLength walk;
    if (isDrawnTooLong(*p, walk)) {
      QPen pen = p->pen();
      pen.setWidthF(1.0);
      p->setPen(pen);
    }
  }
}

bool savePlot(QCustomPlot& plot, ImageFormat format, const QString& path, int width, int height, QString* error) {
  auto fail = [&](const QString& why) {
    if (error) *error = QCoreApplication::translate("fpi::ui::Figures", "cannot write '%1': %2").arg(qtPath(path), why);
    return false;
  };
  if (width <= 0 || height <= 0)
    return fail(QCoreApplication::translate("fpi::ui::Figures", "invalid image size %1 × %2").arg(width).arg(height));
  if (QThread::currentThread() != plot.thread())
    return fail(QCoreApplication::translate("fpi::ui::Figures", "a plot can only be drawn in the GUI thread"));
  const QFileInfo target(path);
  const QDir dir = target.absoluteDir();
  if (!dir.exists())
    return fail(
        QCoreApplication::translate("fpi::ui::Figures", "the directory '%1' does not exist").arg(qtPath(dir.path())));
  if (target.isDir()) return fail(QCoreApplication::translate("fpi::ui::Figures", "it is a directory"));

  // The image is drawn in memory and written by the checked writer of every output
  // (core/output_file.h): under a hidden temporary of the same directory, renamed when whole,
  // and a failure names its cause ("No space left on device"). QPrinter writes only files: a
  // PDF is drawn into such a temporary, read back and written the same way.
  const std::filesystem::path finalPath(QFile::encodeName(target.absoluteFilePath()).toStdString());
  const QString title = plot.property(kFigureProp).isValid()
                            ? figureTitle(static_cast<Figure>(plot.property(kFigureProp).toInt() - 1))
                            : QFileInfo(path).completeBaseName();
  // The pixel lengths need a laid-out plot; a plot that was never drawn is laid out first.
  if (plot.axisRect() && plot.axisRect()->height() <= 1) plot.replot(QCustomPlot::rpImmediateRefresh);
  thinNoisyLines(plot);
  // Pixmap dots would be one embedded image per point in SVG and PDF: painted discs there.
  std::vector<std::pair<QCPCurve*, QCPScatterStyle>> dots;
  if (format != ImageFormat::Png)
    for (int i = 0; i < plot.plottableCount(); ++i)
      if (auto* curve = qobject_cast<QCPCurve*>(plot.plottable(i));
          curve && curve->scatterStyle().shape() == QCPScatterStyle::ssPixmap) {
        dots.emplace_back(curve, curve->scatterStyle());
        curve->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, curve->pen().color(), curve->scatterStyle().size()));
      }
  QByteArray bytes;
  switch (format) {
    case ImageFormat::Png: bytes = pngBytes(plot, width, height); break;
    case ImageFormat::Svg: bytes = svgBytes(plot, width, height, title); break;
    case ImageFormat::Pdf: {
      const std::filesystem::path partPath = temporaryNameFor(finalPath);
      const QString part = QFile::decodeName(QByteArray::fromStdString(partPath.string()));
      if (plot.savePdf(part, width, height, QCP::epAllowCosmetic, QStringLiteral("FPI Lab"), title)) {
        QFile drawn(part);
        if (drawn.open(QIODevice::ReadOnly)) bytes = drawn.readAll();
      }
      QFile::remove(part);
      // QPrinter does not say when a write failed: a PDF cut short has no end-of-file mark.
      if (!bytes.trimmed().endsWith("%%EOF")) {
        for (auto& [curve, style] : dots) curve->setScatterStyle(style);
        std::error_code ec;
        const auto space = std::filesystem::space(finalPath.parent_path(), ec);
        if (!ec && space.available < 64 * 1024) return fail(QString::fromLocal8Bit(std::strerror(ENOSPC)));
        return fail(QCoreApplication::translate("fpi::ui::Figures", "the image could not be written"));
      }
      break;
    }
  }
  for (auto& [curve, style] : dots) curve->setScatterStyle(style);
  if (bytes.isEmpty()) return fail(QCoreApplication::translate("fpi::ui::Figures", "the image could not be drawn"));
  try {
    writeFileAtomically(finalPath, std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
  } catch (const OutputError& e) {
    // "cannot write 'PATH': CAUSE": the cause, after the path as the user gave it.
    QString why = QString::fromLocal8Bit(e.what());
    const QString prefix = QStringLiteral("cannot write '%1': ").arg(QString::fromStdString(finalPath.string()));
    if (why.startsWith(prefix)) why = why.mid(prefix.size());
    return fail(why);
  }
  return true;
}

bool saveFigure(Figure f, const std::vector<RunView>& runs, ImageFormat format, const QString& path, int width,
                int height, QString* error) {
  if (!qobject_cast<QApplication*>(QCoreApplication::instance())) {
    if (error)
      *error =
          QCoreApplication::translate("fpi::ui::Figures", "cannot write '%1': drawing a figure needs a QApplication")
              .arg(qtPath(path));
    return false;
  }
  QCustomPlot plot;
  plot.resize(std::max(width, 1), std::max(height, 1));
  std::vector<QString> labels;
  for (const RunView& r : runs) labels.push_back(r.label);
  setupFigure(plot, f, labels, kExportPenWidth);
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (runs[i].run) setFigureData(plot, f, static_cast<int>(i), *runs[i].run);
  return savePlot(plot, format, path, width, height, error);
}

}  // namespace fpi::ui
