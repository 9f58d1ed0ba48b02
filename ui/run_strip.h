#pragma once
// The strip of controllers above the plots: each overlaid run once, a swatch of its colour
// and its name, so the plots' own legends list only their channels (colour says which
// controller, line style which channel). A click hides that controller in every plot, and
// another shows it again. Hidden when one run is shown.

#include <vector>

#include <QString>
#include <QWidget>

class QHBoxLayout;
class QLabel;
class QToolButton;

namespace fpi::ui {

class RunStrip : public QWidget {
  Q_OBJECT
 public:
  explicit RunStrip(QWidget* parent = nullptr);

  // The runs, by label, in their order (run i has runColor(i)); the shown state of each
  // run is kept when the labels are those already there.
  void setRuns(const std::vector<QString>& labels);
  int runCount() const { return static_cast<int>(buttons_.size()); }
  bool isRunShown(int run) const;
  void setRunShown(int run, bool shown);  // as a click would, with the signal
  QToolButton* button(int run) const;

 signals:
  void runShownChanged(int run, bool shown);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void updateButton(int run);
  void retranslate();

  QHBoxLayout* row_ = nullptr;
  QLabel* caption_ = nullptr;
  std::vector<QString> labels_;
  std::vector<QToolButton*> buttons_;
};

}  // namespace fpi::ui
