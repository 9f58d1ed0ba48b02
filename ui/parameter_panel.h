#pragma once
// The parameter panel: the preset selector, the inline validation message, and one
// editor per scenario key (SPEC.md §6), grouped as Controller, Timing & noise,
// Plant (exact), Model (approximate), Nominal. Every editor is named after its key
// (objectName "buffer_length", its slider "buffer_length/slider").

#include <functional>
#include <vector>

#include <QString>
#include <QWidget>

#include "core/scenario.h"

class QComboBox;
class QLabel;
class QLineEdit;

namespace fpi::ui {

class LinkedSlider;
class SciSpinBox;

class ParameterPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ParameterPanel(QWidget* parent = nullptr);

  // Shows `s` in the editors without emitting edited().
  void setScenario(const Scenario& s);
  // The editors' values over the scenario last set (keys without an editor keep its
  // values). Not validated; throws ScenarioError when an editor holds no number (seed).
  Scenario scenario() const;

  // The inline message under the preset selector (empty hides it).
  void setError(const QString& message);
  QString error() const;
  QLabel* errorLabel() const { return errorLabel_; }

  // Selects the preset in the selector without emitting presetChosen; "" = custom.
  void setPresetName(const QString& name);
  QString presetName() const;
  QComboBox* presetCombo() const { return presetCombo_; }

 signals:
  void edited();                          // the user changed an editor
  void presetChosen(const QString& name);  // the user chose a preset

 private:
  struct NumberEditor {
    std::function<double(const Scenario&)> get;
    std::function<void(Scenario&, double)> set;
    LinkedSlider* linked = nullptr;  // either this
    SciSpinBox* spin = nullptr;      // or this
  };
  struct ChoiceEditor {
    std::function<QString(const Scenario&)> get;
    std::function<void(Scenario&, const QString&)> set;
    QComboBox* combo = nullptr;
  };

  void showPresetDescription();

  Scenario base_;
  std::vector<NumberEditor> numbers_;
  std::vector<ChoiceEditor> choices_;
  QLineEdit* seedEdit_ = nullptr;
  QComboBox* presetCombo_ = nullptr;
  QLabel* presetDescription_ = nullptr;
  QLabel* errorLabel_ = nullptr;
};

}  // namespace fpi::ui
