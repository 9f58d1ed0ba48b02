#pragma once
// A plot of the window that redraws once per pass of the event loop, however often a
// layout resizes it, and one plot per pass when several wait. QCustomPlot's own
// resizeEvent redraws at once, each time: switching presentation mode on resized every
// plot about four times while the layout settled, 23 redraws of the scaled curves of three
// controllers, 0.6 s in which the window did not answer. The layout (where the axis rects
// lie) still follows each resize at once: only the drawing waits. Exports draw with an
// explicit replot and are not concerned.

#include <qcustomplot.h>

namespace fpi::ui {

class LivePlot final : public QCustomPlot {
 public:
  // One paint buffer, not two: QCustomPlot gives its overlay layer a buffer of its own (to
  // redraw it alone), which these plots never do; each resize reallocated and each redraw
  // filled both, a cost that grows with the window: a resize to 3149 × 1774 took 233 ms of
  // the GUI thread, 160-173 ms with one buffer; presentation mode at 3840 × 2160 at most
  // 245 ms, now 189 ms.
  explicit LivePlot(QWidget* parent = nullptr) : QCustomPlot(parent) {
    if (QCPLayer* overlay = layer(QStringLiteral("overlay"))) overlay->setMode(QCPLayer::lmLogical);
  }

  // A redraw in a coming pass of the event loop, however often asked for before it. The
  // plots that wait are drawn one per pass, in the order they asked (ui/live_plot.cpp):
  // what the user does in between (a click, a key, a resize) is answered after one plot's
  // drawing, not after all of them (at 3840 × 2160 with three controllers the six plots
  // take 100-190 ms together). QCustomPlot's own queued replot is a zero timer per plot
  // that redraws whatever happened meanwhile; all of them fired in the same pass.
  void queueRedraw();
  // Whether a queued redraw will draw the plot: a frame that brings new rows then leaves
  // the drawing to it.
  bool redrawQueued() const { return queued_; }
  // Whether any plot waits for its redraw: a frame that brings new rows then adds its plot
  // to the queue instead of drawing it in the same pass as the queue's next drawing.
  static bool anyQueued();

 protected:
  void resizeEvent(QResizeEvent*) override {
    setViewport(rect());
    updateLayout();  // the axis rects have their new geometry at once; the drawing waits
    queueRedraw();
  }

 private:
  friend class RedrawQueue;
  bool queued_ = false;
};

// A redraw in the queue for a plot of the window (a LivePlot), QCustomPlot's own queued one
// for another: what a view calls when it changes a plot it does not own (the buffer view's
// cycle marker on the time plots).
inline void queueRedrawOf(QCustomPlot* plot) {
  if (auto* live = dynamic_cast<LivePlot*>(plot)) live->queueRedraw();
  else plot->replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace fpi::ui
