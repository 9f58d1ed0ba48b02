#pragma once
// Undo and redo of the parameters (Edit ▸ Undo, Ctrl+Z; Edit ▸ Redo, Ctrl+Shift+Z): every
// change the user makes in the parameter panel — a value, a kind, an event, a disturbance
// term, a cell of the stability map — is a step on a QUndoStack named after what changed
// ("λₐ 0.9 → 0.5", "plant kind van der Pol oscillator → Duffing oscillator", "add event"),
// with the key's symbol or label from the table of keys (core/keys.h). Loading a preset or
// a scenario file is one step: its undo brings back the whole previous scenario. A slider
// drag is one step: the changes of one key while its slider is held down merge.
//
// The history applies a step through the window's own hooks, so an undo during a run does
// what an edit does (a live change or a restart).

#include <functional>

#include <QObject>
#include <QString>

#include "core/scenario.h"

class QAction;
class QUndoStack;

namespace fpi::ui {

class ParameterPanel;

// What changed from `from` to `to`, as a step is named: one or two keys with their values
// ("λₐ 0.9 → 0.5"), a kind, an added, removed or edited event or disturbance term, or
// "N parameters". Empty when nothing differs.
QString describeChange(const Scenario& from, const Scenario& to);

class ParameterHistory : public QObject {
  Q_OBJECT
 public:
  struct Hooks {
    // Shows `s` in the panel and takes it as an edit (validated, live change or restart).
    std::function<void(const Scenario& s)> edit;
    // Loads `s` as the window loads a preset or a file, with where it came from.
    std::function<void(const Scenario& s, const QString& source)> load;
  };
  ParameterHistory(ParameterPanel* panel, Hooks hooks, QObject* parent = nullptr);

  QUndoStack* stack() const { return stack_; }
  QAction* undoAction() const { return undo_; }  // "Undo λₐ 0.9 → 0.5"
  QAction* redoAction() const { return redo_; }

  // The panel shows `s` now without a step (the first scenario, changes taking effect
  // during a run): the next edit is measured from here.
  void sync(const Scenario& s, const QString& source = {});
  // The user changed the panel (ParameterPanel::edited, or the window set it for them):
  // one step from the last scenario to the panel's, merged into the last step while the
  // same key's slider is held down. `name` names the step instead of what changed
  // ("Tune: λₐ = 0.2, Λ = 20"); a named step never merges.
  void recordEdit(const QString& name = {});
  // The window loaded `s` from `source` ("preset paper-L5-adaptive", "run.json"): one step
  // back to the scenario before. Ignored while a step of this history is being applied.
  void recordLoad(const Scenario& s, const QString& source);

  bool applying() const { return applying_; }

 private:
  friend class EditStep;
  friend class LoadStep;
  void applyEdit(const Scenario& s);
  void applyLoad(const Scenario& s, const QString& source);

  ParameterPanel* panel_;
  Hooks hooks_;
  QUndoStack* stack_;
  QAction* undo_;
  QAction* redo_;
  Scenario last_;        // the panel's scenario as the last step left it
  QString lastSource_;   // where the last loaded scenario came from
  bool applying_ = false;
  int drag_ = 0;         // counts slider presses: the steps of one drag share it
};

}  // namespace fpi::ui
