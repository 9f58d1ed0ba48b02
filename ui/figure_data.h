#pragma once
// Inside the figures (ui/figures.h), not for other includers: what a figure keeps on its
// plot (which plottable draws which series of which run), and the updates that setting up
// a figure and filling it share.

#include <QObject>

#include "ui/figure_specs.h"

class QCustomPlot;

namespace fpi::ui::figure_parts {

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
int runOf(const QObject* o);

// The status line under the title: one "label — status" per run (after a swatch of the
// run's colour when there are several); vermillion when a run diverged, so a stopped run
// cannot pass for a finished one.
void updateStatusLine(QCustomPlot& plot);

// Value ranges fit the data. When some runs diverged and others did not, they fit the
// nominal and the runs that did not: the blow-up of a diverged run (up to |q| = 1e6)
// would flatten its twin to a line; its curve runs off the scale where its marker is.
void updateRanges(QCustomPlot& plot, const FigureSpec& fs);

}  // namespace fpi::ui::figure_parts
