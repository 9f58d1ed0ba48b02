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
  using QCustomPlot::QCustomPlot;

 protected:
  void resizeEvent(QResizeEvent*) override {
    setViewport(rect());
    updateLayout();  // the axis rects have their new geometry at once; the drawing waits
    replot(rpQueuedReplot);
  }
};

}  // namespace fpi::ui
