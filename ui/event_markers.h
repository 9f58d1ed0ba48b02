#pragma once
// The marks of a scenario's events and disturbance onsets in a time figure (SPEC.md §9.3):
// a dotted vertical line at each time, labelled with what happens there ("plant.m = 6",
// "pulse 400 N, 50 ms"). Drawn by the figures, so the window and every export show them.

#include <QString>
#include <QStringList>

#include "core/scenario.h"

class QCustomPlot;
class QFont;

namespace fpi::ui {

// Replaces the marks this function made before in `plot` by those of `s`.
void markEvents(QCustomPlot& plot, const Scenario& s, const QFont& font);

// What happens at each marked time, in time order: (t, ["plant.m = 6", …]).
std::vector<std::pair<double, QStringList>> eventMarks(const Scenario& s);

}  // namespace fpi::ui
