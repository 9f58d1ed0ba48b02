#pragma once
// The window that waits for a background job the user started (a data export computed
// again, an animation): a text, a bar and one button that stops the job, modal, with a
// busy cursor. Unlike QProgressDialog, whose setValue runs the event loop itself when the
// dialog is modal, the bar is read from the job by a timer and only repaints.

#include <functional>

#include <QDialog>
#include <QEventLoop>
#include <QTimer>

class QLabel;
class QProgressBar;
class QPushButton;

namespace fpi::ui {

class JobProgress : public QDialog {
  Q_OBJECT

 public:
  // The fraction of the job done, in [0, 1].
  using Read = std::function<double()>;

  JobProgress(QWidget* parent, const QString& title, const QString& text, const QString& stopText,
              Qt::WindowModality modality);

  // Runs the event loop until finish() is called: the window shows after `delay_ms` (at
  // once for 0), the bar follows `read` every 50 ms, and the button, Escape or the close
  // button emit stopRequested (the job then ends and calls finish()).
  void wait(Read read, int delay_ms = 0);
  void finish();

  QPushButton* stopButton() const { return stop_; }

 signals:
  void stopRequested();

 private:
  void reject() override;  // Escape, the close button: ask the job to stop, keep waiting

  QLabel* text_ = nullptr;
  QProgressBar* bar_ = nullptr;
  QPushButton* stop_ = nullptr;
  QEventLoop loop_;
  QTimer poll_;
  QTimer show_;
  bool finished_ = false;
};

}  // namespace fpi::ui
