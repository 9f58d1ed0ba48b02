#pragma once
// The marks of a scenario's events and disturbance onsets in a time figure (docs/method.md §9.3):
// a dotted vertical line at each time, labelled with what happens there ("m = 6 kg",
// "kick 400 N · 50 ms"). Drawn by the figures, so the window and every export show them.

#include <QString>
#include <QStringList>

#include "core/scenario.h"

class QCustomPlot;
class QCPAbstractItem;
class QFont;

namespace fpi::ui {

// Replaces the marks this function made before in `plot` by those of `s`. Each label is
// placed when the plot is drawn: inside the axis rect, shortened at a word boundary ("b₂ =
// 20 N·s/m; λₐ …") when the rect is shorter than it, and on the other side of its line or
// below its neighbour when the line of another label is closer than the label is thick.
void markEvents(QCustomPlot& plot, const Scenario& s, const QFont& font);

// The property of a label (a QCPItemText) that holds its whole text, which it shows
// shortened where the axis rect is too short for it.
inline constexpr const char* kEventLabelProp = "fpiEventLabel";
// Whether the label `item` was drawn at the last replot (false while its line is outside
// the shown range, or where no room is left for it).
bool eventLabelShown(const QCPAbstractItem* item);

// What happens at each marked time, in time order, in the current language, with the
// symbols and units of the table of keys: (t, ["m = 6 kg", "kick 400 N · 50 ms", …]).
std::vector<std::pair<double, QStringList>> eventMarks(const Scenario& s);

}  // namespace fpi::ui
