#pragma once
// The toolbar's Kick: a pulse disturbance of the chosen amplitude and width, added to the
// run in progress at its current time (docs/method.md §9.3: it becomes a disturbance term of the
// scenario, so a saved scenario run again gives the same kick).

#include <QWidget>

class QDoubleSpinBox;
class QToolButton;

namespace fpi::ui {

class KickControl : public QWidget {
  Q_OBJECT
 public:
  explicit KickControl(QWidget* parent = nullptr);

  double amplitude() const;  // N
  double width_s() const;
  void setAmplitude(double newtons);
  void setWidth(double seconds);
  QToolButton* button() const { return button_; }

 signals:
  void kick(double amplitude, double width_s);

 private:
  QToolButton* button_;
  QDoubleSpinBox* amplitude_;
  QDoubleSpinBox* width_;
};

}  // namespace fpi::ui
