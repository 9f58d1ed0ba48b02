#pragma once
// The six figures of a run (docs/method.md §7), drawn with QCustomPlot. The same code draws the
// window's live plots and the headless exports, so an exported image looks like the plot
// on screen.
//
// Everything here touches widgets: call it from the GUI thread, with a QApplication alive
// (headless: QT_QPA_PLATFORM=offscreen).
//
// The code: figures.cpp sets a figure up, figure_data.cpp fills it with runs,
// figure_export.cpp writes it to a file; figure_specs.h (what each figure draws, its
// colours and pens) and figure_text.h (text that fits, the legends, the status line) are
// their shared parts.

#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

#include <QColor>
#include <QString>

#include "core/recording.h"

class QCustomPlot;
class QCPAbstractItem;
class QCPAbstractLegendItem;
class QCPLegend;
class QCPAbstractPlottable;
class QFont;

namespace fpi::ui {

enum class Figure { Trajectory, Phase, Accelerations, Control, Rotation, Error };
inline constexpr std::array kFigures = {Figure::Trajectory, Figure::Phase, Figure::Accelerations,
                                        Figure::Control,    Figure::Rotation, Figure::Error};

// File stem of the figure: "trajectory", "phase", "accelerations", "control", "rotation", "error".
std::string_view figureName(Figure f);
// Human title: "Trajectory and nominal", ...
QString figureTitle(Figure f);

enum class ImageFormat { Png, Svg, Pdf };
std::string_view formatExtension(ImageFormat f);  // "png", "svg", "pdf"

// One run drawn into a figure: its data and the name it has in the legend
// ("adaptive", "non-adaptive"). Several runs are overlaid (twin / compare mode).
struct RunView {
  const RunRecord* run = nullptr;
  QString label;
};

// Pen widths: 1 keeps live plots of dense data fast; exports use the thicker pen.
inline constexpr double kLivePenWidth = 1.0;
inline constexpr double kExportPenWidth = 1.5;

// Qt strokes a pen wider than one pixel as the outline of the whole polyline: for a noisy
// curve (thousands of segments that each cross the plot, as u and q̈ of a noisy adaptive
// run, or its phase portrait) that takes seconds per figure, while a one-pixel pen takes
// milliseconds. A curve drawn longer than 40 plot sizes therefore keeps a one-pixel pen, in
// the exports (thinNoisyLines) and in the window's scaled plots. DrawnLength follows the
// length as the data grow (O(new points)); it starts again when the data were replaced or
// the plot's size or ranges changed.
struct DrawnLength {
  int seen = 0;
  bool started = false;  // a finite point was seen: x, y are the last one
  double length = 0, x = 0, y = 0;
  int rect[4] = {0, 0, 0, 0};
  double ranges[4] = {0, 0, 0, 0};
};
bool isDrawnTooLong(const QCPAbstractPlottable& p, DrawnLength& walk);

// Colours (Okabe–Ito, colour-blind safe). Quantities of the nominal trajectory are black
// and dashed. Alone, a run draws its quantities in blue, green and sky blue; overlaid, each
// run has one hue (blue, vermillion, bluish green, reddish purple, in shades) and its
// quantities differ by line style and width. runColor is run i's main colour among
// several (its realised q, u, φ, e): for the strip of controllers and labels.
QColor runColor(int runIndex);
QColor nominalColor();

// Prepares `plot` for figure `f` with `runLabels.size()` overlaid runs: axes with labels and
// units, grid, legend, title and status line, one graph (or curve, for the phase
// portrait) per drawn quantity and run, in colour-blind-safe colours. Clears what was
// there before: the plottables, the items and the whole plot layout (title, status line
// and legend above the one axis rect), so add own layout elements after this call.
// Quantities of the nominal trajectory (qᴺ, q̈ᴺ, the nominal phase curve) are drawn once,
// from run 0: overlaid runs share their nominal, as twin runs do. With more than one run
// each run's legend entries carry its label ("q (adaptive)").
void setupFigure(QCustomPlot& plot, Figure f, const std::vector<QString>& runLabels,
                 double penWidth = kLivePenWidth);

// Replaces the data of run `index` (as given to setupFigure) with the run's recording,
// skipping non-finite samples; sets the title's status line (diverged at t = … s: reason),
// marks where a diverged run stopped, and sets the axis ranges: time axes span the
// scenario's duration; value axes fit the data, leaving out diverged runs when another
// run did not diverge (so a blow-up does not flatten its twin). Does not replot.
void setFigureData(QCustomPlot& plot, Figure f, int index, const RunRecord& run);

// Live plots: appends rows [fromRow, run.recording.size()) of run `index` to what the plot
// already holds (rows before fromRow must have been given before), then updates the
// status line and the ranges like setFigureData. Does not replot.
void appendFigureData(QCustomPlot& plot, Figure f, int index, const RunRecord& run, std::size_t fromRow);

// What a plottable of setupFigure draws: the index of its run (-1 for anything else), the
// index of its channel within the figure (-1 likewise), and whether it is the nominal
// (drawn once for all runs). The window's legend clicks and its strip of controllers hide
// curves by channel and by run with these.
int plottableRun(const QCPAbstractPlottable* p);
int plottableChannel(const QCPAbstractPlottable* p);
bool plottableIsNominal(const QCPAbstractPlottable* p);
// The text of a legend entry as drawn (a channel's name; with one run, the curve's name).
QString legendEntryText(const QCPAbstractLegendItem* item);
// A crowded legend names each channel by its symbol alone ("q̈ᴰᵉᶠ" for "q̈ᴰᵉᶠ deformed"):
// the window's plots choose it when the full names would take more rows.
void setLegendCompact(QCustomPlot& plot, bool compact);
bool isLegendCompact(const QCustomPlot& plot);
// The run an item of the figure belongs to (a divergence mark), or -1.
int itemRun(const QCPAbstractItem* item);

// `text` cut after its last word that fits in `width` pixels, with an ellipsis ("…"); the
// text itself when it fits. Never cuts at the start.
QString elideAtWord(const QString& text, const QFont& font, double width);
// `text` broken at spaces into at most `maxLines` lines of at most `width` pixels ('\n'
// between them), the last line cut after a word when the rest does not fit.
QString wrapAtWords(const QString& text, const QFont& font, double width, int maxLines = 2);
// Wraps a legend into as many columns as fit in `width` pixels (at least one), so that no
// entry is cut; rearranges its items.
void wrapLegendToWidth(QCPLegend& legend, int width);

// Whether the axes of a figure fit this curve: all curves do, except those of a run that
// diverged when another run in the same plot did not (its blow-up would flatten its twin
// to a line; the divergence marker shows where it left the scale).
bool fitsAxes(QCustomPlot& plot, const QCPAbstractPlottable* p);

// The status of a run in one line, as the title shows it: "running: t = 1.2 s of 10 s",
// "stopped at t = 1.2 s of 10 s (stopped by the user)" (a Running outcome with a reason),
// "completed, T = 10 s (10000 cycles)", "diverged at t = 1.234 s: buffer norm ≥ R".
QString statusText(const RunRecord& run);

// Writes an already drawn plot (a figure, the sweep plot, a plot on screen — its widget is
// not resized) to `path` at width × height pixels, as saveFigure does. Returns false and
// sets *error (naming the path) on failure.
bool savePlot(QCustomPlot& plot, ImageFormat format, const QString& path, int width, int height,
              QString* error = nullptr);

// Sets up the figure, fills it with the runs, and writes it to `path` at width × height
// pixels (PNG, SVG or PDF). Returns false and sets *error (naming the path) on failure.
// The file is written under a temporary name in the same directory and renamed onto
// `path` when complete, so `path` never holds a partial image.
bool saveFigure(Figure f, const std::vector<RunView>& runs, ImageFormat format, const QString& path,
                int width = 1200, int height = 800, QString* error = nullptr);

}  // namespace fpi::ui
