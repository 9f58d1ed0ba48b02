#pragma once
// The live metrics of docs/method.md §7, one column per variant of a comparison (a run, the
// adaptive and non-adaptive twins, three controllers), and the ratio variant ÷ baseline of
// every variant other than the baseline: for twins in a column of its own, for three or
// more variants under each value ("×0.12"); with three columns or more the row heads are
// short, over their units, and the values have three digits, so that every column fits a
// side dock.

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

  // Clears the values; with a baseline (an index of labels) every other variant gets a
  // ratio column, variant ÷ baseline.
  void setSides(const std::vector<QString>& labels, int baseline = -1);
  // The metrics of one side so far; `running`/`stopped` describe a run that has no final
  // outcome yet.
  void setMetrics(int side, const Metrics& m, bool running, bool stopped);
  QTableWidget* table() const { return table_; }
  // The units of the row headers: the plant kind's (rad and N·m for the pendulum).
  void setPlantKind(int kind);
  QString text(int row, int column) const;  // what a cell shows (columns after the variants: the ratios); its first line
  // The ratio of `variant` (default: the first that is not the baseline) to the baseline.
  std::optional<double> ratio(int row, int variant = -1) const;
  int ratioColumnOf(int variant) const;  // -1 for the baseline, and when the ratios stand under the values

 signals:
  void widthChanged();  // the table's width was fitted to its content again (sides, kind, font)

 protected:
  void changeEvent(QEvent* event) override;  // a larger font (presentation mode): larger rows

 private:
  void updateRatios();
  void updateRowHeads();  // the row heads for the plant kind, full or short (three or more variants)
  void fitToFont();  // row height, table height and the columns' widths for the current font

  QTableWidget* table_ = nullptr;
  int sides_ = 0;
  int kind_ = 0;
  int baseline_ = -1;
  std::vector<int> ratioOf_;  // per ratio: its variant
  bool compact_ = false;      // short row heads over their units, three digits (three columns or more)
  bool ratiosUnder_ = false;  // the ratios stand under the values (three or more variants), else in columns of their own
  std::vector<QString> labels_;
  std::vector<Metrics> shown_;
};

}  // namespace fpi::ui
