#include "ui/kick_control.h"

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>

namespace fpi::ui {

KickControl::KickControl(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("kickControl"));
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 0, 4, 0);
  layout->setSpacing(3);
  button_ = new QToolButton(this);
  button_->setObjectName(QStringLiteral("kick"));
  button_->setText(tr("Kick"));
  button_->setToolButtonStyle(Qt::ToolButtonTextOnly);
  const QString tip = tr("<b>Kick</b><br>A pulse force on the plant, of this amplitude and width, from the current time "
                         "of the run in progress on (\"a finger on the axle\"). It is added to the scenario's "
                         "disturbance list, so saving the scenario keeps it; the run is not restarted.");
  button_->setToolTip(tip);
  amplitude_ = new QDoubleSpinBox(this);
  amplitude_->setObjectName(QStringLiteral("kick/amplitude"));
  amplitude_->setRange(-1e6, 1e6);
  amplitude_->setDecimals(1);
  amplitude_->setValue(400.0);
  amplitude_->setSuffix(QStringLiteral(" N"));
  amplitude_->setToolTip(tr("Amplitude of the kick (N; a torque in N·m for the pendulum)"));
  width_ = new QDoubleSpinBox(this);
  width_->setObjectName(QStringLiteral("kick/width"));
  width_->setRange(0.001, 10000.0);
  width_->setDecimals(0);
  width_->setValue(50.0);
  width_->setSuffix(QStringLiteral(" ms"));
  width_->setToolTip(tr("How long the kick lasts (ms)"));
  layout->addWidget(button_);
  layout->addWidget(amplitude_);
  layout->addWidget(width_);
  connect(button_, &QToolButton::clicked, this, [this] { emit kick(amplitude(), width_s()); });
}

double KickControl::amplitude() const { return amplitude_->value(); }
double KickControl::width_s() const { return width_->value() * 1e-3; }
void KickControl::setAmplitude(double newtons) { amplitude_->setValue(newtons); }
void KickControl::setWidth(double seconds) { width_->setValue(seconds * 1e3); }

}  // namespace fpi::ui
