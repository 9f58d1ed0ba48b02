#include "ui/parameter_widgets.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLineEdit>
#include <QRegularExpression>
#include <QSignalBlocker>
#include <QSlider>

namespace fpi::ui {

namespace {

// "1e-05" → "1e-5", "1e+06" → "1e6".
QString tidyExponent(QString text) {
  static const QRegularExpression exponent(QStringLiteral("e([+-])0*(\\d)"));
  text.replace(exponent, QStringLiteral("e\\1\\2"));
  text.replace(QStringLiteral("e+"), QStringLiteral("e"));
  return text;
}

double roundSignificant(double v, int digits) {
  if (v == 0.0 || !std::isfinite(v)) return v;
  return QString::number(v, 'g', digits).toDouble();
}

// The 1-2-5 sequence next to v, upwards or downwards.
double nextOneTwoFive(double v, bool up) {
  const double decade = std::pow(10.0, std::floor(std::log10(v)) - 1.0);
  static constexpr double kMantissas[] = {1, 2, 5};
  double best = up ? std::numeric_limits<double>::infinity() : 0.0;
  for (int d = 0; d < 4; ++d)
    for (double m : kMantissas) {
      const double c = roundSignificant(m * decade * std::pow(10.0, d), 3);
      if (up && c > v * (1 + 1e-9)) best = std::min(best, c);
      if (!up && c < v * (1 - 1e-9)) best = std::max(best, c);
    }
  return best;
}

constexpr int kSliderSteps = 1000;

}  // namespace

QString withMathFont(const QString& html) {
  static const QRegularExpression word(QStringLiteral("[^\\s<>;,()\\[\\]]*[\\x{0300}-\\x{036F}][^\\s<>;,()\\[\\]]*"));
  QString out;
  qsizetype last = 0;
  for (auto it = word.globalMatch(html); it.hasNext();) {
    const auto m = it.next();
    out += html.mid(last, m.capturedStart() - last);
    out += QStringLiteral("<span style=\"font-family:'DejaVu Serif',serif\">%1</span>").arg(m.captured());
    last = m.capturedEnd();
  }
  return out + html.mid(last);
}

SciSpinBox::SciSpinBox(QWidget* parent) : QDoubleSpinBox(parent) {
  // QDoubleSpinBox rounds every value to `decimals` places; this many keeps any double.
  setDecimals(std::numeric_limits<double>::max_exponent10 + std::numeric_limits<double>::digits10);
  setKeyboardTracking(false);  // a value counts when typed to the end (Enter, focus out)
  setAccelerated(true);
  setCorrectionMode(QAbstractSpinBox::CorrectToPreviousValue);
  setAlignment(Qt::AlignRight | Qt::AlignVCenter);
}

QString SciSpinBox::textFromValue(double value) const {
  if (integer_) return QString::number(static_cast<qlonglong>(std::llround(value)));
  return tidyExponent(QString::number(value, 'g', digits_));
}

double SciSpinBox::valueFromText(const QString& text) const {
  const QString t = text.trimmed();
  if (t == textFromValue(value())) return value();  // unchanged text keeps the exact value
  bool ok = false;
  double v = t.toDouble(&ok);
  if (!ok) return value();
  if (integer_) v = std::round(v);
  return v;
}

QValidator::State SciSpinBox::validate(QString& text, int&) const {
  const QString t = text.trimmed();
  static const QRegularExpression real(QStringLiteral("^[+-]?\\d*\\.?\\d*([eE][+-]?\\d*)?$"));
  static const QRegularExpression integer(QStringLiteral("^[+-]?\\d*$"));
  if (!(integer_ ? integer : real).match(t).hasMatch()) return QValidator::Invalid;
  bool ok = false;
  const double v = t.toDouble(&ok);
  if (!ok || !std::isfinite(v)) return QValidator::Intermediate;
  if (v < minimum() || v > maximum()) return QValidator::Intermediate;
  return QValidator::Acceptable;
}

void SciSpinBox::fixup(QString& text) const {
  bool ok = false;
  const double v = text.trimmed().toDouble(&ok);
  if (ok && std::isfinite(v)) text = textFromValue(std::clamp(v, minimum(), maximum()));
}

// Space is the window's run / pause key; a number has no use for it.
bool SciSpinBox::event(QEvent* event) {
  if (event->type() == QEvent::ShortcutOverride && static_cast<QKeyEvent*>(event)->key() == Qt::Key_Space) {
    event->ignore();
    return false;
  }
  return QDoubleSpinBox::event(event);
}

void SciSpinBox::stepBy(int steps) {
  if (!logSteps_) {
    QDoubleSpinBox::stepBy(steps);
    return;
  }
  double v = value() > 0 ? value() : std::max(minimum(), std::numeric_limits<double>::min());
  for (int i = 0; i < std::abs(steps); ++i) v = nextOneTwoFive(v, steps > 0);
  setValue(std::clamp(v, minimum(), maximum()));
}

LinkedSlider::LinkedSlider(Scale scale, double sliderMin, double sliderMax, double spinMin, double spinMax,
                           QWidget* parent)
    : QWidget(parent), scale_(scale), lo_(sliderMin), hi_(sliderMax) {
  slider_ = new QSlider(Qt::Horizontal, this);
  spin_ = new SciSpinBox(this);
  spin_->setRange(spinMin, spinMax);
  if (scale_ == Scale::Integer) {
    slider_->setRange(static_cast<int>(lo_), static_cast<int>(hi_));
    slider_->setPageStep(5);
    spin_->setIntegerOnly(true);
    spin_->setSingleStep(1);
  } else {
    slider_->setRange(0, kSliderSteps);
    slider_->setPageStep(kSliderSteps / 10);
    if (scale_ == Scale::Logarithmic) spin_->setLogarithmicSteps(true);
    else spin_->setSingleStep((hi_ - lo_) / 100.0);
  }
  spin_->setMinimumWidth(spin_->fontMetrics().horizontalAdvance(QStringLiteral("0.000123456")) + 28);

  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(slider_, 1);
  layout->addWidget(spin_, 0);

  connect(slider_, &QSlider::valueChanged, this, [this](int position) {
    const double v = std::clamp(sliderValue(position), spin_->minimum(), spin_->maximum());
    {
      const QSignalBlocker block(spin_);
      spin_->setValue(v);
    }
    emit valueChanged(spin_->value());
  });
  connect(spin_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    syncSlider(v);
    emit valueChanged(v);
  });
}

double LinkedSlider::value() const { return spin_->value(); }

void LinkedSlider::setValue(double v) {
  const QSignalBlocker block(spin_);
  spin_->setValue(v);
  syncSlider(spin_->value());
}

void LinkedSlider::setObjectNames(const QString& name) {
  setObjectName(name + QStringLiteral("/editor"));
  spin_->setObjectName(name);
  slider_->setObjectName(name + QStringLiteral("/slider"));
}

void LinkedSlider::setToolTips(const QString& text) {
  slider_->setToolTip(text);
  spin_->setToolTip(text);
}

int LinkedSlider::sliderPosition(double v) const {
  switch (scale_) {
    case Scale::Integer: return static_cast<int>(std::llround(std::clamp(v, lo_, hi_)));
    case Scale::Linear: return static_cast<int>(std::lround((std::clamp(v, lo_, hi_) - lo_) / (hi_ - lo_) * kSliderSteps));
    case Scale::Logarithmic: {
      const double x = std::log10(std::clamp(v, lo_, hi_));
      return static_cast<int>(std::lround((x - std::log10(lo_)) / (std::log10(hi_) - std::log10(lo_)) * kSliderSteps));
    }
  }
  return 0;
}

double LinkedSlider::sliderValue(int position) const {
  const double f = static_cast<double>(position) / kSliderSteps;
  switch (scale_) {
    case Scale::Integer: return position;
    case Scale::Linear: {
      const double step = (hi_ - lo_) / kSliderSteps;
      return roundSignificant(lo_ + std::round(f * kSliderSteps) * step, 6);
    }
    case Scale::Logarithmic:
      return roundSignificant(std::pow(10.0, std::log10(lo_) + f * (std::log10(hi_) - std::log10(lo_))), 3);
  }
  return lo_;
}

void LinkedSlider::syncSlider(double v) {
  const QSignalBlocker block(slider_);
  slider_->setValue(sliderPosition(v));
}

void disconnectDescendants(QObject* root, QObject* receiver) {
  for (QObject* o : root->findChildren<QObject*>()) QObject::disconnect(o, nullptr, receiver, nullptr);
}

}  // namespace fpi::ui
