#pragma once
// The figure of a sweep: rms_error against one swept key (a line plot), or a heat map of
// rms_error over two keys (log colour scale, colour bar, diverged cells marked and counted);
// with more keys, small multiples: one heat map over the first two keys per combination
// of the others, on one colour scale.

#include <optional>
#include <utility>

#include <QString>

#include "core/sweep.h"
#include "ui/figures.h"

class QCustomPlot;

namespace fpi::ui {

// At most this many heat maps in one figure: more would be too small to read.
inline constexpr std::size_t kMaxSweepPanels = 12;

// Why the sweep has no figure (too many panels), or nothing when it has one.
std::optional<QString> sweepFigureUnavailable(const SweepPlan& plan);

// `operatingPoint`: the current scenario's coordinates on the two axes, marked when given
// (a single heat map only).
void drawSweep(QCustomPlot& plot, const SweepPlan& plan, const SweepResult& result,
               std::optional<std::pair<double, double>> operatingPoint = std::nullopt);

bool saveSweepFigure(const SweepPlan& plan, const SweepResult& result, ImageFormat format, const QString& path,
                     int width, int height, QString* error);

// A value of a numeric axis in the heat map's index coordinates (interpolated between
// neighbouring values); nullopt outside the axis's values or for a text axis.
std::optional<double> sweepIndexOf(const SweepAxis& axis, double v);

// The cell (value index on axis 0, on axis 1) under plot coordinates of a heat map.
std::optional<std::pair<std::size_t, std::size_t>> sweepCellAt(const SweepPlan& plan, double x, double y);

}  // namespace fpi::ui
