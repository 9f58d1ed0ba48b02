#include "ui/job_progress.h"

#include <algorithm>
#include <cmath>

#include <QApplication>
#include <QDialogButtonBox>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

namespace fpi::ui {

JobProgress::JobProgress(QWidget* parent, const QString& title, const QString& text, const QString& stopText,
                         Qt::WindowModality modality)
    : QDialog(parent) {
  setWindowTitle(title);
  setWindowModality(modality);
  auto* layout = new QVBoxLayout(this);
  text_ = new QLabel(text, this);
  layout->addWidget(text_);
  bar_ = new QProgressBar(this);
  bar_->setRange(0, 1000);
  bar_->setValue(0);
  layout->addWidget(bar_);
  auto* buttons = new QDialogButtonBox(this);
  stop_ = buttons->addButton(stopText, QDialogButtonBox::RejectRole);
  stop_->setObjectName(QStringLiteral("stop"));
  layout->addWidget(buttons);
  connect(buttons, &QDialogButtonBox::rejected, this, &JobProgress::stopRequested);
  poll_.setInterval(50);
  show_.setSingleShot(true);
  connect(&show_, &QTimer::timeout, this, [this] {
    if (!finished_) show();
  });
}

void JobProgress::wait(Read read, int delay_ms) {
  connect(&poll_, &QTimer::timeout, this, [this, read = std::move(read)] {
    bar_->setValue(static_cast<int>(std::lround(1000.0 * std::clamp(read(), 0.0, 1.0))));
  });
  if (finished_) return;
  poll_.start();
  if (delay_ms > 0) show_.start(delay_ms);
  else show();
  QApplication::setOverrideCursor(Qt::BusyCursor);
  loop_.exec();
  QApplication::restoreOverrideCursor();
  poll_.stop();
  show_.stop();
  hide();
}

void JobProgress::finish() {
  finished_ = true;
  loop_.quit();
}

void JobProgress::reject() { emit stopRequested(); }

}  // namespace fpi::ui
