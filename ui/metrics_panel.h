#pragma once
// The live metrics of SPEC.md §7, one column per side (adaptive and non-adaptive twins
// side by side, then their ratio: first side ÷ second side).

#include <optional>
#include <vector>

#include <QWidget>

#include "core/metrics.h"

class QTableWidget;

namespace fpi::ui {

class MetricsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit MetricsPanel(QWidget* parent = nullptr);

  // Clears the values; two sides get a third column with their ratio.
  void setSides(const std::vector<QString>& labels);
  // The metrics of one side so far; `running`/`stopped` describe a run that has no final
  // outcome yet.
  void setMetrics(int side, const Metrics& m, bool running, bool stopped);
  QTableWidget* table() const { return table_; }
  QString text(int row, int side) const;  // for tests: what a cell shows (side 2: the ratio)
  std::optional<double> ratio(int row) const;  // the ratio column's number, as shown

 private:
  void updateRatios();

  QTableWidget* table_;
  int sides_ = 0;
  std::vector<Metrics> shown_;
};

}  // namespace fpi::ui
