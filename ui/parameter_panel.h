#pragma once
// The parameter panel: the preset selector, the inline validation message, and one
// editor per key of the current scenario, built from the table of keys (core/keys.h):
// its label, unit, tooltip, range and slider come from the key's row, so a value the
// table accepts is never clamped. Groups: Controller, RFPT, Timing & noise, Plant
// (exact), Model (approximate), Nominal, Disturbance, Events. Choosing a plant, model or
// nominal kind rebuilds that panel with the kind's keys. Every editor is named after its
// key (objectName "buffer_length", its slider "buffer_length/slider").

#include <vector>

#include <QString>
#include <QWidget>

#include "core/keys.h"
#include "core/scenario.h"

class QComboBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QScrollArea;
class QVBoxLayout;

namespace fpi::ui {

class EventsEditor;
class FieldTable;
class LinkedSlider;
class SciSpinBox;

class ParameterPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ParameterPanel(QWidget* parent = nullptr);

  // Shows `s` in the editors without emitting edited() (rebuilding them when its kinds
  // differ from those shown).
  void setScenario(const Scenario& s);
  // The editors' values over the scenario last set. Not validated; throws ScenarioError
  // when an editor holds no number (the seed, a cell of a list).
  Scenario scenario() const;
  // The RFPT keys are shown while the deformation is rfpt, or always (a comparison with RFPT).
  void setShowAllControllers(bool on);

  // The inline message under the preset selector (empty hides it).
  void setError(const QString& message);
  QString error() const;
  QLabel* errorLabel() const { return errorLabel_; }

  // Selects the preset in the selector without emitting presetChosen; "" = custom.
  void setPresetName(const QString& name);
  QString presetName() const;
  QComboBox* presetCombo() const { return presetCombo_; }

  EventsEditor* eventsEditor() const { return events_; }
  FieldTable* disturbanceEditor() const { return disturbance_; }
  FieldTable* termsEditor() const { return terms_; }

  // "Stiffness k [N/m]" and "<b>…</b> …" as the panel shows a key.
  static QString labelOf(const KeyRow& row);
  static QString toolTipOf(const KeyRow& row);

 // Its wrapped description would otherwise make the panel ask the height its scroll area
  // would like at the dock's width, as a minimum, and squeeze the metrics under it: the
  // panel takes what is left and scrolls.
  bool hasHeightForWidth() const override { return false; }

 signals:
  void edited();                          // the user changed an editor
  void presetChosen(const QString& name);  // the user chose a preset
  void dragStarted();                     // the user pressed a slider (its changes until release are one drag)

 private:
  struct KeyEditor {
    const KeyRow* row = nullptr;
    LinkedSlider* linked = nullptr;
    SciSpinBox* spin = nullptr;
    QComboBox* combo = nullptr;
    QLineEdit* line = nullptr;  // the seed: an unsigned 64-bit integer
  };

  // The rows the editors show for `s` (what a rebuild depends on).
  std::vector<const KeyRow*> shownRows(const Scenario& s) const;
  void rebuild();
  QLabel* addEditor(const KeyRow& row, QWidget* parent, QFormLayout* form);
  void setValues(const Scenario& s);
  void onKindChosen(const KeyRow& row, const QString& value);
  void showPresetDescription();

  Scenario base_;
  bool showAllControllers_ = false;
  std::vector<const KeyRow*> shown_;
  std::vector<KeyEditor> editors_;
  QScrollArea* scroll_ = nullptr;
  QComboBox* presetCombo_ = nullptr;
  QLabel* presetDescription_ = nullptr;
  QLabel* errorLabel_ = nullptr;
  FieldTable* disturbance_ = nullptr;
  FieldTable* terms_ = nullptr;
  EventsEditor* events_ = nullptr;
};

}  // namespace fpi::ui
