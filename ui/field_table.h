#pragma once
// An editor of a list of entries made of numbers (fpi::FieldRow): the disturbance terms
// (with a kind per entry, whose fields it shows) and the multisine's terms. One row per
// entry, one column per field; Add and Remove below. Values are taken as typed and checked
// by fpi::validate, which names the entry and the field.

#include <optional>
#include <vector>

#include <QWidget>

#include "core/keys.h"

class QPushButton;
class QTableWidget;
class QToolButton;

namespace fpi::ui {

class FieldTable : public QWidget {
  Q_OBJECT
 public:
  // `kinds`: the kinds an entry may have (empty: entries have none); `maxRows`: the most
  // entries the list may hold.
  FieldTable(const std::vector<FieldRow>& fields, std::vector<DisturbanceKind> kinds, int maxRows,
             QWidget* parent = nullptr);

  struct Entry {
    std::optional<DisturbanceKind> kind;
    std::vector<double> values;  // by field, in the order of `fields`
  };
  // Shows the entries without emitting edited().
  void setEntries(const std::vector<Entry>& entries);
  // The entries as typed. A cell that holds no number throws ScenarioError naming `listKey`[row].field.
  std::vector<Entry> entries(const std::string& listKey) const;
  int rowCount() const;
  QTableWidget* table() const { return table_; }
  QToolButton* addButton() const { return add_; }
  QPushButton* removeButton() const { return remove_; }

  // Adds an entry with the fields' defaults (of kind `kind`) and emits edited().
  void addEntry(std::optional<DisturbanceKind> kind = std::nullopt);

 signals:
  void edited();

 private:
  void appendRow(const Entry& e);
  void showKind(int row, DisturbanceKind kind);

  std::vector<FieldRow> fields_;
  std::vector<DisturbanceKind> kinds_;
  int maxRows_;
  QTableWidget* table_;
  QToolButton* add_;
  QPushButton* remove_;
  bool filling_ = false;
};

// The scenario's disturbance list and the multisine's terms as FieldTable entries.
std::vector<FieldTable::Entry> entriesOf(const std::vector<Disturbance>& terms);
std::vector<Disturbance> disturbanceOf(const std::vector<FieldTable::Entry>& entries);
std::vector<FieldTable::Entry> entriesOf(const std::vector<MultisineTerm>& terms);
std::vector<MultisineTerm> termsOf(const std::vector<FieldTable::Entry>& entries);

}  // namespace fpi::ui
