#pragma once
// Editors of one numeric parameter: a spin box that reads and writes any double exactly
// (scientific notation, no rounding to a fixed number of decimals), and a slider linked
// to it on a linear or logarithmic scale.

#include <QDoubleSpinBox>
#include <QWidget>

class QSlider;

namespace fpi::ui {

// Rich text with every word that carries a combining mark (q̇, q̈ᴰᵉˢ, m̂) set in a serif
// face: common sans-serif UI fonts (DejaVu Sans among them) drop such marks on q and m.
QString withMathFont(const QString& html);

// A QDoubleSpinBox that shows values with up to `significantDigits` digits in %g style,
// accepts "1e-4", and keeps the value it was given bit for bit (a scenario loaded from a
// file reads back unchanged). Logarithmic boxes step by a factor instead of an increment.
class SciSpinBox : public QDoubleSpinBox {
  Q_OBJECT
 public:
  explicit SciSpinBox(QWidget* parent = nullptr);
  void setLogarithmicSteps(bool on) { logSteps_ = on; }
  void setSignificantDigits(int digits) { digits_ = digits; }
  void setIntegerOnly(bool on) { integer_ = on; }

  QString textFromValue(double value) const override;
  double valueFromText(const QString& text) const override;
  QValidator::State validate(QString& text, int& pos) const override;
  void fixup(QString& text) const override;
  void stepBy(int steps) override;

 protected:
  bool event(QEvent* event) override;

 private:
  bool logSteps_ = false;
  bool integer_ = false;
  int digits_ = 8;
};

// A slider with its spin box. The slider covers the usual range [sliderMin, sliderMax]
// (pinned at an end for values outside it); the spin box accepts the whole valid range.
// valueChanged is emitted once per user change, from either widget.
class LinkedSlider : public QWidget {
  Q_OBJECT
 public:
  enum class Scale { Linear, Logarithmic, Integer };

  LinkedSlider(Scale scale, double sliderMin, double sliderMax, double spinMin, double spinMax,
               QWidget* parent = nullptr);

  double value() const;
  void setValue(double v);  // programmatic: emits nothing
  QSlider* slider() const { return slider_; }
  SciSpinBox* spinBox() const { return spin_; }
  // Names the slider "<name>/slider" and the spin box "<name>".
  void setObjectNames(const QString& name);
  void setToolTips(const QString& text);

 signals:
  void valueChanged(double value);

 private:
  int sliderPosition(double v) const;
  double sliderValue(int position) const;
  void syncSlider(double v);

  Scale scale_;
  double lo_, hi_;
  QSlider* slider_;
  SciSpinBox* spin_;
};

// Cuts every descendant of `root` off from `receiver`'s slots. What they signal while Qt
// deletes or hides them (a spin box hidden with a value typed into it reports that value)
// must not reach a receiver whose members are already gone or whose editors were replaced.
void disconnectDescendants(QObject* root, QObject* receiver);

}  // namespace fpi::ui
