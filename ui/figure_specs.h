#pragma once
// Inside the figures (ui/figures.h), not for other includers: what each figure draws (its
// series, axes and title, docs/method.md §7), the names of its channels, and the colours and
// pens of its curves. ui/figure_specs.cpp holds the tables.

#include <span>
#include <string_view>
#include <vector>

#include <QColor>
#include <QPen>
#include <QString>

#include "core/channels.h"
#include "ui/figures.h"

namespace fpi::ui::figure_parts {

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

const FigureSpec& spec(Figure f);

QString text(std::string_view s);
// A text of the tables (marked with QT_TRANSLATE_NOOP) in the current language.
QString translated(const char* english);
QString symbol(const SeriesSpec& s);
// The channel as a legend names it: "q̈ᴰᵉᶠ deformed", "(q, q̇) realised".
QString channelName(const SeriesSpec& s);
// The plottable's name (the cursor readout's): the channel, and the run when there are several.
QString legendName(const SeriesSpec& s, const std::vector<QString>& runLabels, int run);
// The axis title with the unit of the plant's kind (an angle in rad for the pendulum).
QString axisLabel(const char* quantity, Channel unitOf, int plantKind = 0);

// The colour of a diverged run's status.
extern const QColor kVermillion;
// Run `run`'s colour of shade `shade` (0 main, 1 second, 2 third) among `runs` runs.
QColor familyColor(int run, int shade, int runs);
Qt::PenStyle seriesStyle(const SeriesSpec& s, int runs);
QPen seriesPen(const SeriesSpec& s, int run, int runs, double width);
// The pen of a channel in a legend that stands for every run.
QPen channelPen(const SeriesSpec& s, int runs, double width);

}  // namespace fpi::ui::figure_parts
