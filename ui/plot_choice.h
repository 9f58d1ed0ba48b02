#pragma once
// The figures an animation draws, chosen by name as --plots gives them
// ("trajectory,phase", "all"): the names and parser of ui/plot_list.h, mapped to the
// figures of ui/figures.h.

#include <optional>
#include <vector>

#include <QString>

#include "ui/figures.h"

namespace fpi::ui {

// The figures of a comma-separated list of plotNames(), in the order given; "all"
// stands for the six. nullopt with *error (naming the bad entry) for what parsePlotList
// refuses and for a plot that is not one of the six figures.
std::optional<std::vector<Figure>> parseFigureList(const QString& list, QString* error = nullptr);

// "trajectory,phase": the list that parseFigureList reads back.
QString figureListText(const std::vector<Figure>& figures);

}  // namespace fpi::ui
