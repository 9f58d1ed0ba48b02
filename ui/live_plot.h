#pragma once
// A plot of the window that redraws once per pass of the event loop, however often a
// layout resizes it. QCustomPlot's own resizeEvent redraws at once, each time: switching
// presentation mode on resized every plot about four times while the layout settled, 23
// redraws of the scaled curves of three controllers, 0.6 s in which the window did not
// answer. The layout (where the axis rects lie) still follows each resize at once: only
// the drawing waits. Exports draw with an explicit replot and are not concerned.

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
    connect(this, &QCustomPlot::afterReplot, this, [this] { resized_ = false; });
  }

  // Whether a resize's redraw is still queued: a frame that brings new rows then leaves the
  // drawing to it rather than drawing the plot twice in one pass of the event loop (at
  // 3840 × 2160 each drawing of the plots costs 100-190 ms of the GUI thread).
  bool redrawQueued() const { return resized_; }

 protected:
  void resizeEvent(QResizeEvent*) override {
    setViewport(rect());
    updateLayout();  // the axis rects have their new geometry at once; the drawing waits
    resized_ = true;
    replot(rpQueuedReplot);
  }

 private:
  bool resized_ = false;
};

}  // namespace fpi::ui
