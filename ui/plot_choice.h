#pragma once
// A choice of figures by name, as the command line gives it: "trajectory,phase", "all".
// The names are those of figureName() (the file stems of the exported figures).

#include <optional>
#include <vector>

#include <QString>

#include "ui/figures.h"

namespace fpi::ui {

// The figures of a comma-separated list, in the order given; "all" stands for the six.
// Names are case-insensitive and may have spaces around them. Returns nothing and sets
// *error (naming the bad entry and the valid names) for an empty list, an unknown name
// or a name given twice.
std::optional<std::vector<Figure>> parsePlotList(const QString& list, QString* error = nullptr);

// "trajectory,phase": the list that parsePlotList reads back.
QString plotListText(const std::vector<Figure>& figures);

// "trajectory, phase, accelerations, control, rotation, error, all"
QString validPlotNames();

}  // namespace fpi::ui
