#include "ui/live_plot.h"

#include <QCoreApplication>
#include <QPointer>

#include <deque>

namespace fpi::ui {

// The plots that wait for their redraw, drawn one per pass of the event loop. A plot deleted
// while it waits is skipped: its QPointer is null by then. Each drawing
// posts the next: Qt leaves an event posted while it delivers posted events to its next
// pass, after the window system's input and whatever was posted before it (the monkey's
// probe of the event loop, tests/ui/test_monkey.cpp).
class RedrawQueue {
 public:
  static RedrawQueue& instance() {
    static RedrawQueue queue;
    return queue;
  }

  void add(LivePlot* plot) {
    plots_.emplace_back(plot);
    post();
  }
  // Draws the next plot that still waits.
  void drawNext() {
    while (!plots_.empty()) {
      QPointer<LivePlot> plot = plots_.front();
      plots_.pop_front();
      if (!plot || !plot->queued_) continue;
      plot->queued_ = false;
      plot->replot(QCustomPlot::rpQueuedRefresh);  // the buffer now, the widget at its next paint
      return;
    }
  }
  bool waiting() const {
    for (const QPointer<LivePlot>& p : plots_)
      if (p && p->queued_) return true;
    return false;
  }

 private:
  void post() {
    if (posted_ || plots_.empty()) return;
    posted_ = true;
    QMetaObject::invokeMethod(
        qApp,
        [this] {
          posted_ = false;
          drawNext();
          post();
        },
        Qt::QueuedConnection);
  }

  std::deque<QPointer<LivePlot>> plots_;
  bool posted_ = false;
};

void LivePlot::queueRedraw() {
  if (queued_) return;
  queued_ = true;
  RedrawQueue::instance().add(this);
}

bool LivePlot::anyQueued() { return RedrawQueue::instance().waiting(); }

}  // namespace fpi::ui
