// What each figure draws, its names, colours and pens (ui/figure_specs.h), and the public
// names of ui/figures.h that come from them.
#include "ui/figure_specs.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <QCoreApplication>

#include <qcustomplot.h>

#include "core/plant_kinds.h"
#include "ui/dashed_lines.h"

namespace fpi::ui {
namespace figure_parts {
namespace {

// ---------------------------------------------------------------------------------------
// What each figure draws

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

}  // namespace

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
QString axisLabel(const char* quantity, Channel unitOf, int plantKind) {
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

}  // namespace figure_parts

using namespace figure_parts;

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
  const double limit = drawnLengthLimit(r);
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

QString figureTitle(Figure f) { return translated(spec(f).title); }
QColor runColor(int runIndex) { return kMainColours[static_cast<std::size_t>(std::max(runIndex, 0) % 4)]; }
QColor nominalColor() { return kBlack; }

}  // namespace fpi::ui
