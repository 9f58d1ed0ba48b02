#pragma once
// Presentation mode (View ▸ Presentation mode, F11): the window full screen, every font and
// line of the plots and the panels scaled (×1.5, ×2, …), and a choice of the plots shown —
// any subset of the plot panel's cells, 1, 2, 4 or 6 to a screen, with pages to flip
// (Page Down / Page Up, or the page selector in the status bar) when more are chosen than
// fit. The choices are kept in QSettings ("presentation/…") between sessions.

#include <QObject>
#include <QPointer>
#include <QSize>
#include <QStringList>

class QAction;
class QActionGroup;
class QLabel;
class QMainWindow;
class QMenu;
class QSettings;
class QToolButton;
class QWidget;

namespace fpi::ui {

class PlotPanel;

struct PresentationSettings {
  double scale = 1.5;      // of every font and line
  int perScreen = 4;       // plots on a screen: 1, 2, 4 or 6
  QStringList plots;       // the cells shown (PlotPanel::cellNames); empty: all
  int page = 0;            // from 0
};

// The choices the menu offers; the command line takes any scale in [kMinScale, kMaxScale].
inline constexpr double kPresentationScales[] = {1.0, 1.5, 2.0};
inline constexpr int kPlotsPerScreen[] = {1, 2, 4, 6};
inline constexpr double kMinPresentationScale = 1.0, kMaxPresentationScale = 3.0;
bool isPlotsPerScreen(int n);

class Presentation : public QObject {
  Q_OBJECT
 public:
  // Scales `window` (its fonts, toolbars and docks) and arranges `plots`.
  Presentation(QMainWindow* window, PlotPanel* plots);

  bool isOn() const { return on_; }
  // On: the choices take effect, full screen when `fullScreen` (a screenshot keeps the
  // window's size, which stands for the screen). Off: the window as it was (`fullScreen`
  // is not looked at).
  void setOn(bool on, bool fullScreen = true);
  const PresentationSettings& settings() const { return settings_; }
  void setSettings(const PresentationSettings& s);
  void setScale(double scale);
  void setPlotsPerScreen(int n);
  void setPlots(const QStringList& names);  // names that are no cell are left out; none left: all
  void setPage(int page);
  int pageCount() const;
  void nextPage() { setPage(settings_.page + 1); }
  void previousPage() { setPage(settings_.page - 1); }

  QAction* toggleAction() const { return toggle_; }  // F11, checkable
  QMenu* menu() const { return menu_; }              // scale, plots per screen, plots, pages
  QWidget* pageSelector() const { return pageBar_; }  // "◀ Page 1 of 2 ▶", shown when there are pages

  // A widget of fixed width (a progress bar) whose width scales with the text.
  void addFixedWidth(QWidget* widget);

  void restoreSettings(QSettings& settings);
  void saveSettings(QSettings& settings) const;

 signals:
  void changed();

 private:
  void apply();
  void applyWindow(bool wasOn);
  void updateControls();
  void fillPlotsMenu();
  void scaleDocks(double scale);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:

  QMainWindow* window_;
  PlotPanel* plots_;
  PresentationSettings settings_;
  bool on_ = false;
  bool fullScreen_ = true;
  Qt::WindowStates stateBefore_;       // the window's state before it went full screen
  QList<QPair<QPointer<QWidget>, int>> dockWidths_;  // the docks' widths before scaling
  QList<QPair<QPointer<QWidget>, int>> fixedWidths_;  // addFixedWidth: at ×1
  double appliedScale_ = 1.0;          // of the window's fonts now
  double dockScale_ = 1.0;             // of the docks' widths now
  bool pendingDocks_ = false;          // the docks wait for the window to be shown

  QAction* toggle_ = nullptr;
  QAction* leave_ = nullptr;
  QAction* next_ = nullptr;
  QAction* previous_ = nullptr;
  QActionGroup* scaleGroup_ = nullptr;
  QActionGroup* layoutGroup_ = nullptr;
  QMenu* menu_ = nullptr;
  QMenu* plotsMenu_ = nullptr;
  QWidget* pageBar_ = nullptr;
  QLabel* pageLabel_ = nullptr;
};

}  // namespace fpi::ui
