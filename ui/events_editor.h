#pragma once
// The events list of a scenario (docs/method.md §9.3): one row per event, its time and what it
// sets ("plant.m = 6"), with Add, Edit and Remove. An event is edited in a dialog that
// offers the keys an event may set under the scenario's kinds and checks every value
// against the table of keys. Live changes made while a run is paced arrive here too.

#include <vector>

#include <QWidget>

#include "core/scenario.h"

class QToolButton;
class QTableWidget;

namespace fpi::ui {

class EventsEditor : public QWidget {
  Q_OBJECT
 public:
  explicit EventsEditor(QWidget* parent = nullptr);

  // Shows s.events (without emitting edited()); s's kinds decide the keys offered.
  void setScenario(const Scenario& s);
  const std::vector<Event>& events() const { return events_; }
  // Appends an event, as Add does after its dialog; emits edited().
  void addEvent(const Event& e);
  void removeEvent(int index);
  QTableWidget* table() const { return table_; }

  // "plant.m = 6, model.k = 120"
  static QString describe(const Event& e);

 signals:
  void edited();

 private:
  void refresh();
  // The dialog for one event; false when cancelled.
  bool editInDialog(Event& e);

  Scenario scenario_;
  std::vector<Event> events_;
  QTableWidget* table_;
  QToolButton* edit_;
  QToolButton* remove_;
};

}  // namespace fpi::ui
