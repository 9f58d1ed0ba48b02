#pragma once
// The figure of a tune (core/tune.h): the objective of every evaluation and the best so far
// against the evaluations (log scale, diverged points marked at the top); for two tuned
// keys beside it the evaluated points over the box, coloured by their objective (log
// colour scale), the best one marked.

#include <QString>

#include "core/tune.h"
#include "ui/figures.h"

class QCustomPlot;

namespace fpi::ui {

void drawTune(QCustomPlot& plot, const TuneSettings& settings, const TuneResult& result);

bool saveTuneFigure(const TuneSettings& settings, const TuneResult& result, ImageFormat format, const QString& path,
                    int width, int height, QString* error);

}  // namespace fpi::ui
