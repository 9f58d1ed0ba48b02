#pragma once
// The figure of a sweep: rms_error against one swept key (a line plot), or a heat map of
// rms_error over two keys (log colour scale, colour bar, diverged cells marked and counted).

#include <optional>
#include <utility>

#include <QString>

#include "core/sweep.h"
#include "ui/figures.h"

class QCustomPlot;

namespace fpi::ui {

// `operatingPoint`: the current scenario's coordinates on the two axes, marked when given.
void drawSweep(QCustomPlot& plot, const SweepPlan& plan, const SweepResult& result,
               std::optional<std::pair<double, double>> operatingPoint = std::nullopt);

bool saveSweepFigure(const SweepPlan& plan, const SweepResult& result, ImageFormat format, const QString& path,
                     int width, int height, QString* error);

// The cell (value index on axis 0, on axis 1) under plot coordinates of a heat map.
std::optional<std::pair<std::size_t, std::size_t>> sweepCellAt(const SweepPlan& plan, double x, double y);

}  // namespace fpi::ui
