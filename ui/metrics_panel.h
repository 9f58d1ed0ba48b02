#pragma once
// The live metrics of SPEC.md §7, one column per side (adaptive and non-adaptive twins
// side by side).

#include <vector>

#include <QWidget>

#include "core/metrics.h"

class QTableWidget;

namespace fpi::ui {

class MetricsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit MetricsPanel(QWidget* parent = nullptr);

  void setSides(const std::vector<QString>& labels);  // clears the values
  // The metrics of one side so far; `running`/`stopped` describe a run that has no final
  // outcome yet.
  void setMetrics(int side, const Metrics& m, bool running, bool stopped);
  QTableWidget* table() const { return table_; }
  QString text(int row, int side) const;  // for tests: what a cell shows

 private:
  QTableWidget* table_;
};

}  // namespace fpi::ui
