#pragma once
// The six live plots in a grid, paired as in the seed paper's figures (trajectory | phase
// portrait, accelerations | control force, rotation angle | error), under a strip that
// names the overlaid controllers once (ui/run_strip.h). The figures are drawn by
// ui/figures.h, so the window looks like the exports; this panel adds what only a live
// window needs: streaming, steady axes while a run grows, zoom and pan with the mouse,
// reset view, legend clicks that hide a channel, the strip's clicks that hide a
// controller, a readout of the values under the cursor, and a layout that fits the
// space: as many plots to a page as keep every data area readable (Auto), or a count
// chosen, with pages.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include <QElapsedTimer>
#include <QSet>
#include <qcustomplot.h>
#include <QString>
#include <QStringList>
#include <QWidget>

#include "core/recording.h"
#include "ui/figures.h"

class QCustomPlot;
class QCPAbstractLegendItem;
class QMouseEvent;

namespace fpi::ui {

class RunStrip;

class PlotPanel : public QWidget {
  Q_OBJECT
 public:
  explicit PlotPanel(QWidget* parent = nullptr);

  QCustomPlot* plot(Figure f) const { return plots_[static_cast<std::size_t>(f)].plot; }

  // Clears the plots for a new run drawn with these labels (one per overlaid run). A view
  // the user zoomed or panned and the curves they hid stay as they were.
  void beginRun(const std::vector<QString>& labels);
  // Shows the rows of each run not shown yet and redraws, while a run streams in. The
  // value axes only widen (in steps, so they do not move every frame), and each plot
  // keeps its updates below a third of the time (a plot that takes 50 ms to draw waits
  // 100 ms before the next update), and one call draws plots for about kFrameBudget_ms
  // at most, so the event loop keeps running. Returns false when a plot left rows for a
  // later call. `rowsGenerations` (one per run, LiveRun::rowsGenerations) tells when a
  // run's rows were rebuilt (coarser decimation): that run is then redrawn from row 0.
  bool showRuns(const std::vector<const RunRecord*>& runs, bool final = false,
                const std::vector<std::uint64_t>& rowsGenerations = {});
  // The last update of one plot after its run ended: all rows, the axes fitted to the
  // data as the exported figure does, redrawn at once.
  void finishPlot(Figure f, const std::vector<const RunRecord*>& runs,
                  const std::vector<std::uint64_t>& rowsGenerations = {});

  static constexpr int kFrameBudget_ms = 12;
  // Back to the automatic view (all plots, or one).
  void resetViews();
  void resetView(Figure f);
  void replot(bool immediately);

  bool userView(Figure f) const { return plots_[static_cast<std::size_t>(f)].userView; }

  // The cells of the grid, each a plot with a name (ui/plot_list.h): the six figures, then
  // any other plot added. By default every cell is shown, two to a row.
  QStringList cellNames() const;
  QString cellTitle(const QString& name) const;
  QWidget* cell(const QString& name) const;  // nullptr when there is no such cell
  // Adds a plot after those there: `widget` (reparented into the panel), its title for
  // menus, and how it scales its fonts and lines (called at once with the current scale).
  // `presentationOnly`: the cell is laid out only when presentation mode arranges the
  // plots (the buffer view, which is a dock otherwise).
  void addCell(const QString& name, const QString& title, QWidget* widget, std::function<void(double)> setScale,
               bool presentationOnly = false);

  // Shows only the cells `names` (in the panel's order; empty: all), `perScreen` to a
  // screen (1, 2, 4 or 6: one, side by side, 2 × 2, 3 × 2), page `page` of them
  // (clamped). perScreen = kAutoPerScreen: the most plots to a page for which every plot's
  // data area (its axis rect) stays at least kAutoMinDataSize × the scale, decided again
  // whenever the panel's size, the runs or the scale change. The count and grid shown stay
  // while every data area keeps kAutoKeep of that: a nudge of the window's edge, or tick
  // labels that widen as the data come (a rotation angle of 2·10⁻⁷ rad), do not turn the
  // pages over. `presentation`: the cells that exist only there (the buffer view) may be
  // chosen too.
  static constexpr int kAutoPerScreen = 0;
  static constexpr QSize kAutoMinDataSize{250, 150};
  static constexpr double kAutoKeep = 0.95;
  void arrange(const QStringList& names, int perScreen, int page, bool presentation = false);
  int perScreen() const { return perScreen_; }           // as chosen (kAutoPerScreen: Auto)
  int shownPerScreen() const { return shownPerScreen_; }  // Auto's choice, or the one chosen
  int page() const { return page_; }
  int pageCount() const;
  QStringList shownCells() const;  // the cells on screen now
  // The plot cells' data areas a page of `perScreen` plots in a grid of `rows` × `columns`
  // would give, at the panel's current size and content (for Auto, and for tests).
  QSize smallestDataArea(int rows, int columns);

  // The strip of controllers; a controller hidden there is hidden in every plot.
  RunStrip* runStrip() const { return strip_; }
  bool isRunHidden(int run) const { return hiddenRuns_.contains(run); }

  // Every font and line of the plots scaled by `scale` (1: the figures' own sizes): titles,
  // axis and tick labels, legends, curves, axes, grids, ticks and marks.
  void setScale(double scale);
  double scale() const { return scale_; }

 signals:
  void readout(const QString& text);       // values under the cursor; empty when it left
  void exportRequested(Figure f);          // "Export this plot…" of the context menu
  void arrangementChanged();               // another count to a page, or pages (Auto)

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  struct PlotState {
    QCustomPlot* plot = nullptr;
    Figure figure = Figure::Trajectory;
    bool userView = false;        // zoomed or panned by the user: streaming leaves it alone
    bool haveAuto = false;        // the automatic view of the current run exists
    double autoX[2] = {0, 1}, autoY[2] = {0, 1};  // the automatic view while streaming
    double figureX[2] = {0, 1};   // the key range the figure code chose (time: 0 … T)
    std::vector<std::size_t> shown;  // rows given to the plot, per run
    std::vector<std::uint64_t> shownRows;  // the rows generation they belong to, per run
    QSet<int> hidden;             // the channels hidden from the legend (plottableChannel)
    struct Extent {
      int seen = 0;               // data points already looked at
      bool found = false;
      double keyMin = 0, keyMax = 0, valueMin = 0, valueMax = 0;
    };
    std::vector<Extent> extents;  // per plottable, grown with the data (O(new points))
    qint64 nextUpdateAt_ms = 0;   // on the panel's clock
    // The figure's own sizes, before fitting the text to a small plot.
    double titlePt = 12, legendPt = 10, labelPt = 11;
    int legendColumns = 1;
    QSize legendIcon{40, 14};
    int legendSpacing = 24;
    // What the figure set, before scaling (captured after each setupFigure).
    struct AxisLook {
      QFont tickFont, labelFont;
      QPen basePen, tickPen, subTickPen, gridPen, zeroPen;
      int tickIn = 0, tickOut = 0, subTickIn = 0, subTickOut = 0, labelPadding = 0, tickLabelPadding = 0;
      int tickCount = 5;
    };
    std::vector<AxisLook> axes;
    std::vector<double> penWidths;  // per plottable
    std::vector<DrawnLength> strokes;  // per plottable: how long it is drawn (fitPens)
  };
  struct Cell {
    QString name, title;
    QWidget* widget = nullptr;
    std::function<void(double)> setScale;
    bool presentationOnly = false;
  };

  void applyRanges(PlotState& s, bool final);
  void update(PlotState& s, const std::vector<const RunRecord*>& runs, bool final,
              const std::vector<std::uint64_t>& rowsGenerations);
  static bool behind(const PlotState& s, const std::vector<const RunRecord*>& runs,
                     const std::vector<std::uint64_t>& rowsGenerations);
  static bool visibleRanges(PlotState& s, QCPRange& keys, QCPRange& values);
  void applyHidden(PlotState& s);
  // Fits the text to the plot at `size` (its own size when empty), and lays it out there.
  void fitText(PlotState& s, QSize size = {});
  // Auto's choice of plots a page and grid for the grid's size; lays them out when they
  // change (true then).
  bool decideAuto();
  int autoChoice(QSize* grid);
  void captureLook(PlotState& s);
  void applyScale(PlotState& s);
  void applyAxisLook(PlotState& s, double k);
  void fitPens(PlotState& s);
  void scaleItems(PlotState& s);
  void relayout();
  // Decides and lays out again after the relayout under way (a queued call, once).
  void relayoutLater();
  void applyRunVisibility();
  static void hideStatusLine(QCustomPlot& plot);
  void onLegendClick(PlotState& s, QCPAbstractLegendItem* item);
  void onMouseMove(PlotState& s, QMouseEvent* event);
  void showContextMenu(PlotState& s, const QPoint& pos);

  std::array<PlotState, kFigures.size()> plots_;
  QElapsedTimer clock_;
  bool final_ = false;
  std::size_t nextPlot_ = 0;  // where the next showRuns starts, so every plot gets its turn
  std::vector<Cell> cells_;   // the figures first, in kFigures order
  QStringList chosen_;        // arrange(): the cells to show; empty: all
  int perScreen_ = kAutoPerScreen, page_ = 0;
  bool presentation_ = false;
  int shownPerScreen_ = 6;    // Auto's choice, or perScreen_
  QSize autoGrid_{2, 3};      // Auto's grid: columns × rows
  RunStrip* strip_ = nullptr;
  QWidget* grid_ = nullptr;   // the cells' parent
  QSet<int> hiddenRuns_;
  double scale_ = 1.0;
  std::vector<QWidget*> fillers_;  // empty places of a page's grid
  // relayout() shows the cells it places, and a widget shown activates the layouts above it:
  // the grid can be resized from within relayout(), and Auto would decide again there and
  // delete the layout being filled (found by the monkey, seeds 115 and 117). What comes
  // during a relayout waits for its end.
  bool relayingOut_ = false, relayoutQueued_ = false;
};

}  // namespace fpi::ui
