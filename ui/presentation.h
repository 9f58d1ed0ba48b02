#pragma once
// What the plot area shows, in the window and in presentation mode.
//
// The window (View ▸ Plots): any subset of the plot panel's cells, Auto (the default: as
// many to a page as keep every data area readable at the window's size) or 1, 2, 4 or 6 to
// a page, with pages to flip (Page Down / Page Up, or the page selector in the status bar).
//
// Presentation mode (View ▸ Presentation mode, F11): the window full screen, every font and
// line of the plots and the panels scaled (×1.5, ×2, …), and a choice of its own of the
// plots shown, 1, 2, 4 or 6 to a screen, with pages likewise.
//
// Both choices are kept in QSettings ("layout/…", "presentation/…") between sessions.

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

// The window's own choice (outside presentation mode).
struct PlotLayout {
  int perScreen = 0;       // 0: Auto (PlotPanel::kAutoPerScreen), else 1, 2, 4 or 6
  QStringList plots;       // the cells shown; empty: all
  int page = 0;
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
  bool isFullScreen() const { return on_ && fullScreen_; }  // on, and full screen
  // On: the choices take effect, full screen when `fullScreen` (a screenshot keeps the
  // window's size, which stands for the screen). Off: the window as it was (`fullScreen`
  // is not looked at).
  void setOn(bool on, bool fullScreen = true);
  const PresentationSettings& settings() const { return settings_; }
  void setSettings(const PresentationSettings& s);
  const PlotLayout& windowLayout() const { return windowLayout_; }
  void setWindowLayout(const PlotLayout& l);
  void setScale(double scale);
  // These act on the plots of the mode in force: presentation mode's when it is on, else
  // the window's (where n = 0 is Auto).
  void setPlotsPerScreen(int n);
  void setPlots(const QStringList& names);  // names that are no cell are left out; none left: all
  void setPage(int page);
  int page() const { return on_ ? settings_.page : windowLayout_.page; }
  int pageCount() const;
  void nextPage() { setPage(settings_.page + 1); }
  void previousPage() { setPage(settings_.page - 1); }

  QAction* toggleAction() const { return toggle_; }  // F11, checkable
  QMenu* menu() const { return menu_; }              // scale, plots per screen, plots, pages
  QMenu* windowMenu() const { return windowMenu_; }  // the window's: Auto or per page, plots, pages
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
  void fillPlotsMenu(QMenu* menu, bool presentation);
  void setWindowPlots(const QStringList& names);
  void setWindowPlotsPerScreen(int n);  // 0: Auto
  void scaleDocks(double scale);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:

  QMainWindow* window_;
  PlotPanel* plots_;
  PresentationSettings settings_;
  PlotLayout windowLayout_;
  bool on_ = false;
  bool fullScreen_ = true;
  Qt::WindowStates stateBefore_;       // the window's state before it went full screen
  QList<QPair<QPointer<QWidget>, int>> dockWidths_;  // the docks' widths before scaling
  QList<QPair<QPointer<QWidget>, int>> fixedWidths_;  // addFixedWidth: at ×1
  double appliedScale_ = 1.0;          // of the window's fonts now
  double dockScale_ = 1.0;             // of the docks' widths now
  bool pendingDocks_ = false;
  bool applying_ = false;              // apply() is arranging the plots          // the docks wait for the window to be shown

  QAction* toggle_ = nullptr;
  QAction* leave_ = nullptr;
  QAction* next_ = nullptr;
  QAction* previous_ = nullptr;
  QActionGroup* scaleGroup_ = nullptr;
  QActionGroup* layoutGroup_ = nullptr;
  QMenu* menu_ = nullptr;
  QMenu* plotsMenu_ = nullptr;
  QMenu* windowMenu_ = nullptr;
  QMenu* windowPlotsMenu_ = nullptr;
  QActionGroup* windowLayoutGroup_ = nullptr;
  QWidget* pageBar_ = nullptr;
  QLabel* pageLabel_ = nullptr;
};

}  // namespace fpi::ui
