#include "ui/run_strip.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPixmap>
#include <QToolButton>

#include "ui/figures.h"

namespace fpi::ui {

namespace {

// A short line of the run's colour, as its curves are drawn; dashed grey when hidden.
QIcon swatch(const QColor& colour, bool shown, int height) {
  const int h = std::max(8, height), w = 2 * h;
  QPixmap pixmap(w * 2, h * 2);  // drawn at twice the size: sharp on a high-density screen
  pixmap.setDevicePixelRatio(2.0);
  pixmap.fill(Qt::transparent);
  QPainter painter(&pixmap);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setPen(QPen(shown ? colour : QColor(170, 170, 170), std::max(2.5, h / 5.0), shown ? Qt::SolidLine : Qt::DotLine,
                      Qt::RoundCap));
  painter.drawLine(QPointF(2, h / 2.0), QPointF(w - 2, h / 2.0));
  painter.end();
  return QIcon(pixmap);
}

}  // namespace

RunStrip::RunStrip(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("runStrip"));
  row_ = new QHBoxLayout(this);
  row_->setContentsMargins(4, 0, 4, 0);
  row_->setSpacing(12);
  caption_ = new QLabel(this);
  row_->addWidget(caption_);
  row_->addStretch(1);
  retranslate();
  hide();
}

void RunStrip::retranslate() {
  caption_->setText(tr("Controllers:"));
  setToolTip(tr("Colour says which controller, line style which quantity. Click a controller to hide or show it "
                "in every plot."));
  for (int i = 0; i < runCount(); ++i) updateButton(i);
}

void RunStrip::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  if (event->type() == QEvent::FontChange)
    for (int i = 0; i < runCount(); ++i) updateButton(i);
  QWidget::changeEvent(event);
}

void RunStrip::setRuns(const std::vector<QString>& labels) {
  if (labels == labels_) return;
  labels_ = labels;
  for (QToolButton* b : buttons_) delete b;
  buttons_.clear();
  for (std::size_t i = 0; i < labels.size(); ++i) {
    auto* b = new QToolButton(this);
    b->setObjectName(QStringLiteral("runStrip/%1").arg(i));
    b->setCheckable(true);
    b->setChecked(true);
    b->setAutoRaise(true);
    b->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    const int run = static_cast<int>(i);
    connect(b, &QToolButton::toggled, this, [this, run](bool on) {
      updateButton(run);
      emit runShownChanged(run, on);
    });
    row_->insertWidget(row_->count() - 1, b);
    buttons_.push_back(b);
    updateButton(run);
  }
  setVisible(labels.size() > 1);
}

bool RunStrip::isRunShown(int run) const {
  return run >= 0 && run < runCount() && buttons_[static_cast<std::size_t>(run)]->isChecked();
}

void RunStrip::setRunShown(int run, bool shown) {
  if (run >= 0 && run < runCount()) buttons_[static_cast<std::size_t>(run)]->setChecked(shown);
}

QToolButton* RunStrip::button(int run) const {
  return run >= 0 && run < runCount() ? buttons_[static_cast<std::size_t>(run)] : nullptr;
}

void RunStrip::updateButton(int run) {
  QToolButton* b = buttons_[static_cast<std::size_t>(run)];
  const bool shown = b->isChecked();
  const int height = fontMetrics().height();
  b->setIconSize(QSize(2 * height, height));
  b->setIcon(swatch(runColor(run), shown, height));
  b->setText(labels_[static_cast<std::size_t>(run)]);
  QFont font = b->font();
  font.setStrikeOut(!shown);
  b->setFont(font);
  b->setToolTip(shown ? tr("%1: shown in every plot; click to hide it").arg(labels_[static_cast<std::size_t>(run)])
                      : tr("%1: hidden; click to show it again").arg(labels_[static_cast<std::size_t>(run)]));
}

}  // namespace fpi::ui
