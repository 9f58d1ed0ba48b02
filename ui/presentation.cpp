#include "ui/presentation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QDockWidget>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QRegularExpression>
#include <QSettings>
#include <QStyle>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>

#include "ui/icons.h"
#include "ui/plot_panel.h"

namespace fpi::ui {

namespace {

QFont scaledFont(QFont font, double scale) {
  if (font.pointSizeF() > 0) font.setPointSizeF(font.pointSizeF() * scale);
  else if (font.pixelSize() > 0) font.setPixelSize(static_cast<int>(std::lround(font.pixelSize() * scale)));
  return font;
}

QString scaleText(double scale) { return Presentation::tr("×%1").arg(QLocale().toString(scale)); }

}  // namespace

bool isPlotsPerScreen(int n) { return std::find(std::begin(kPlotsPerScreen), std::end(kPlotsPerScreen), n) != std::end(kPlotsPerScreen); }

Presentation::Presentation(QMainWindow* window, PlotPanel* plots) : QObject(window), window_(window), plots_(plots) {
  window_->installEventFilter(this);
  toggle_ = new QAction(tr("&Presentation mode"), this);
  toggle_->setObjectName(QStringLiteral("presentationAction"));
  toggle_->setCheckable(true);
  toggle_->setShortcut(QKeySequence(Qt::Key_F11));
  toggle_->setIcon(programIcon("presentation"));
  toggle_->setStatusTip(tr("Full screen with larger text and lines, and only the plots chosen (F11)"));
  connect(toggle_, &QAction::triggered, this, [this](bool on) { setOn(on); });
  window_->addAction(toggle_);  // the shortcut works while the menu bar is hidden too

  leave_ = new QAction(tr("Leave presentation mode"), this);
  leave_->setShortcut(QKeySequence(Qt::Key_Escape));
  leave_->setIcon(programIcon("leave-presentation"));
  leave_->setEnabled(false);
  connect(leave_, &QAction::triggered, this, [this] { setOn(false); });
  window_->addAction(leave_);

  next_ = new QAction(tr("&Next page of plots"), this);
  next_->setShortcut(QKeySequence(Qt::Key_PageDown));
  next_->setIcon(programIcon("next"));
  connect(next_, &QAction::triggered, this, &Presentation::nextPage);
  window_->addAction(next_);
  previous_ = new QAction(tr("P&revious page of plots"), this);
  previous_->setShortcut(QKeySequence(Qt::Key_PageUp));
  previous_->setIcon(programIcon("previous"));
  connect(previous_, &QAction::triggered, this, &Presentation::previousPage);
  window_->addAction(previous_);

  menu_ = new QMenu(tr("Presentation &settings"), window_);
  menu_->setObjectName(QStringLiteral("presentationMenu"));
  menu_->addSection(tr("Size of text and lines"));
  scaleGroup_ = new QActionGroup(this);
  for (double scale : kPresentationScales) {
    QAction* a = menu_->addAction(scaleText(scale));
    a->setCheckable(true);
    a->setData(scale);
    scaleGroup_->addAction(a);
    connect(a, &QAction::triggered, this, [this, scale] { setScale(scale); });
  }
  menu_->addSection(tr("Plots per screen"));
  layoutGroup_ = new QActionGroup(this);
  for (int n : kPlotsPerScreen) {
    QAction* a = menu_->addAction(tr("%n plot(s)", nullptr, n));
    a->setCheckable(true);
    a->setData(n);
    layoutGroup_->addAction(a);
    connect(a, &QAction::triggered, this, [this, n] { setPlotsPerScreen(n); });
  }
  menu_->addSeparator();
  plotsMenu_ = menu_->addMenu(tr("Plots &shown"));
  connect(plotsMenu_, &QMenu::aboutToShow, this, [this] { fillPlotsMenu(plotsMenu_, true); });
  fillPlotsMenu(plotsMenu_, true);
  menu_->addSeparator();
  menu_->addAction(next_);
  menu_->addAction(previous_);

  windowMenu_ = new QMenu(tr("&Plots"), window_);
  windowMenu_->setObjectName(QStringLiteral("plotsMenu"));
  windowMenu_->addSection(tr("Plots to a page"));
  windowLayoutGroup_ = new QActionGroup(this);
  {
    QAction* a = windowMenu_->addAction(tr("&Auto: as many as stay readable"));
    a->setObjectName(QStringLiteral("plotsAuto"));
    a->setStatusTip(tr("As many plots to a page as keep every plot's data area at least %1 × %2 px at the window's size")
                        .arg(PlotPanel::kAutoMinDataSize.width())
                        .arg(PlotPanel::kAutoMinDataSize.height()));
    a->setCheckable(true);
    a->setData(PlotPanel::kAutoPerScreen);
    windowLayoutGroup_->addAction(a);
    connect(a, &QAction::triggered, this, [this] { setWindowPlotsPerScreen(PlotPanel::kAutoPerScreen); });
  }
  for (int n : kPlotsPerScreen) {
    QAction* a = windowMenu_->addAction(tr("%n plot(s)", nullptr, n));
    a->setCheckable(true);
    a->setData(n);
    windowLayoutGroup_->addAction(a);
    connect(a, &QAction::triggered, this, [this, n] { setWindowPlotsPerScreen(n); });
  }
  windowMenu_->addSeparator();
  windowPlotsMenu_ = windowMenu_->addMenu(tr("Plots &shown"));
  connect(windowPlotsMenu_, &QMenu::aboutToShow, this, [this] { fillPlotsMenu(windowPlotsMenu_, false); });
  fillPlotsMenu(windowPlotsMenu_, false);
  windowMenu_->addSeparator();
  windowMenu_->addAction(next_);
  windowMenu_->addAction(previous_);
  connect(plots_, &PlotPanel::arrangementChanged, this, [this] {
    if (applying_) return;  // apply() takes the page itself
    (on_ ? settings_.page : windowLayout_.page) = plots_->page();
    updateControls();
  });

  pageBar_ = new QWidget(window_);
  pageBar_->setObjectName(QStringLiteral("pageSelector"));
  auto* row = new QHBoxLayout(pageBar_);
  row->setContentsMargins(0, 0, 0, 0);
  auto* back = new QToolButton(pageBar_);
  back->setDefaultAction(previous_);
  pageLabel_ = new QLabel(pageBar_);
  pageLabel_->setObjectName(QStringLiteral("pageLabel"));
  auto* forward = new QToolButton(pageBar_);
  forward->setDefaultAction(next_);
  row->addWidget(back);
  row->addWidget(pageLabel_);
  row->addWidget(forward);
  pageBar_->hide();
  updateControls();
}

// The menu of the cells the panel has now (a plot may be added after the window is built):
// the window's choice, or presentation mode's (which may also show the buffer view).
void Presentation::fillPlotsMenu(QMenu* menu, bool presentation) {
  menu->clear();
  const QStringList& shown = presentation ? settings_.plots : windowLayout_.plots;
  auto choose = [this, presentation](const QStringList& names) {
    if (presentation) {
      PresentationSettings s = settings_;
      s.plots = names;
      setSettings(s);
    } else {
      setWindowPlots(names);
    }
  };
  QAction* all = menu->addAction(tr("All plots"));
  connect(all, &QAction::triggered, this, [choose] { choose({}); });
  menu->addSeparator();
  const QStringList names = presentation ? plots_->cellNames() : plots_->cellNames().filter(QRegularExpression(QStringLiteral("^(?!buffer$)")));
  for (const QString& name : names) {
    QAction* a = menu->addAction(plots_->cellTitle(name));
    a->setCheckable(true);
    a->setChecked(shown.isEmpty() || shown.contains(name));
    connect(a, &QAction::triggered, this, [this, name, names, presentation, choose](bool on) {
      const QStringList& now = presentation ? settings_.plots : windowLayout_.plots;
      QStringList chosen = now.isEmpty() ? names : now;
      if (on && !chosen.contains(name)) chosen << name;
      if (!on) chosen.removeAll(name);
      if (chosen.isEmpty()) chosen << name;  // one plot at least
      choose(chosen);
    });
  }
}

void Presentation::addFixedWidth(QWidget* widget) { fixedWidths_.append({widget, widget->width()}); }

void Presentation::setOn(bool on, bool fullScreen) {
  const bool wasOn = on_;
  on_ = on;
  if (on && !wasOn) fullScreen_ = fullScreen;  // leaving undoes what entering did
  if (on && !wasOn) stateBefore_ = window_->windowState();
  apply();
  applyWindow(wasOn);
}

void Presentation::setSettings(const PresentationSettings& s) {
  settings_.scale = std::clamp(s.scale, kMinPresentationScale, kMaxPresentationScale);
  settings_.perScreen = isPlotsPerScreen(s.perScreen) ? s.perScreen : PresentationSettings{}.perScreen;
  settings_.plots.clear();
  for (const QString& name : s.plots)
    if (plots_->cellNames().contains(name) && !settings_.plots.contains(name)) settings_.plots << name;
  settings_.page = std::max(0, s.page);
  apply();
  if (on_) applyWindow(true);
}

void Presentation::setScale(double scale) {
  PresentationSettings s = settings_;
  s.scale = scale;
  setSettings(s);
}

void Presentation::setWindowLayout(const PlotLayout& l) {
  windowLayout_.perScreen = l.perScreen == PlotPanel::kAutoPerScreen || isPlotsPerScreen(l.perScreen)
                                 ? l.perScreen
                                 : PlotLayout{}.perScreen;
  windowLayout_.plots.clear();
  for (const QString& name : l.plots)
    if (plots_->cellNames().contains(name) && name != QLatin1String("buffer") && !windowLayout_.plots.contains(name))
      windowLayout_.plots << name;
  windowLayout_.page = std::max(0, l.page);
  if (!on_) apply();
  else updateControls();
}

void Presentation::setWindowPlots(const QStringList& names) {
  PlotLayout l = windowLayout_;
  l.plots = names;
  setWindowLayout(l);
}

void Presentation::setWindowPlotsPerScreen(int n) {
  PlotLayout l = windowLayout_;
  // The first plot shown stays on screen (Auto chooses its own page size).
  if (n != PlotPanel::kAutoPerScreen) l.page = plots_->page() * plots_->shownPerScreen() / std::max(1, n);
  l.perScreen = n;
  setWindowLayout(l);
}

void Presentation::setPlotsPerScreen(int n) {
  if (!on_) {
    setWindowPlotsPerScreen(n);
    return;
  }
  PresentationSettings s = settings_;
  // The first plot of the page shown stays on screen.
  s.page = settings_.page * settings_.perScreen / std::max(1, n);
  s.perScreen = n;
  setSettings(s);
}

void Presentation::setPlots(const QStringList& names) {
  if (!on_) {
    setWindowPlots(names);
    return;
  }
  PresentationSettings s = settings_;
  s.plots = names;
  setSettings(s);
}

void Presentation::setPage(int page) {
  if (!on_) {
    PlotLayout l = windowLayout_;
    l.page = std::clamp(page, 0, pageCount() - 1);
    setWindowLayout(l);
    return;
  }
  PresentationSettings s = settings_;
  s.page = std::clamp(page, 0, pageCount() - 1);
  setSettings(s);
}

// Of the mode in force: the panel arranges the plots of that mode (apply()).
int Presentation::pageCount() const { return plots_->pageCount(); }

// The plots: the cells chosen, paged, scaled, in the window or in presentation mode.
void Presentation::apply() {
  applying_ = true;
  if (on_) {
    plots_->setScale(settings_.scale);
    plots_->arrange(settings_.plots, settings_.perScreen, settings_.page, /*presentation=*/true);
    settings_.page = plots_->page();
  } else {
    plots_->setScale(1.0);
    plots_->arrange(windowLayout_.plots, windowLayout_.perScreen, windowLayout_.page);
    windowLayout_.page = plots_->page();
  }
  applying_ = false;
  updateControls();
  emit changed();
}

// The window: its fonts (every panel, the toolbars, menus and status bar inherit them),
// its toolbars' icons, its docks' widths, and full screen.
void Presentation::applyWindow(bool wasOn) {
  const double scale = on_ ? settings_.scale : 1.0;
  if (scale != appliedScale_) {
    window_->setFont(scale == 1.0 ? QFont() : scaledFont(QApplication::font(window_), scale));
    // A widget with a style sheet does not take its parent's font: it gets its own.
    for (QWidget* w : window_->findChildren<QWidget*>())
      if (!w->styleSheet().isEmpty() && !w->isWindow())
        w->setFont(scale == 1.0 ? QFont() : scaledFont(QApplication::font(w), scale));
    const int icon = window_->style()->pixelMetric(QStyle::PM_ToolBarIconSize, nullptr, window_);
    for (QToolBar* bar : window_->findChildren<QToolBar*>())
      bar->setIconSize(scale == 1.0 ? QSize() : QSize(icon, icon) * scale);
    const int small = window_->style()->pixelMetric(QStyle::PM_SmallIconSize, nullptr, window_);
    for (QToolButton* button : pageBar_->findChildren<QToolButton*>()) button->setIconSize(QSize(small, small) * scale);
    for (const auto& [widget, width] : fixedWidths_)
      if (widget) widget->setFixedWidth(static_cast<int>(std::lround(width * scale)));
    appliedScale_ = scale;
  }
  // The plots take the height the menu bar had (its actions' shortcuts still work; Esc
  // or F11 leaves, Page Up/Down and the status bar's arrows flip the pages).
  window_->menuBar()->setVisible(!on_);
  if (window_->isVisible()) scaleDocks(scale);
  else pendingDocks_ = true;  // once the window is shown and laid out
  if (on_ && !wasOn && fullScreen_) window_->setWindowState(window_->windowState() | Qt::WindowFullScreen);
  if (!on_ && wasOn && fullScreen_) window_->setWindowState(stateBefore_ & ~Qt::WindowFullScreen);
}

// The docks as wide as their text needs: their widths at ×1 times the scale.
void Presentation::scaleDocks(double scale) {
  if (scale == dockScale_) return;
  if (dockScale_ == 1.0) {
    dockWidths_.clear();
    for (QDockWidget* dock : window_->findChildren<QDockWidget*>())
      if (dock->isVisible() && !dock->isFloating()) dockWidths_.append({dock, dock->width()});
  }
  QList<QDockWidget*> docks;
  QList<int> widths;
  // The plots keep most of the screen: a dock takes at most a third of it.
  const int widest = scale == 1.0 ? std::numeric_limits<int>::max() : window_->width() / 3;
  for (const auto& [dock, width] : dockWidths_)
    if (auto* d = qobject_cast<QDockWidget*>(dock.data())) {
      docks << d;
      widths << std::min(widest, std::max(width, static_cast<int>(std::lround(width * scale))));
    }
  if (!docks.isEmpty()) window_->resizeDocks(docks, widths, Qt::Horizontal);
  dockScale_ = scale;
}

bool Presentation::eventFilter(QObject* watched, QEvent* event) {
  if (watched == window_ && event->type() == QEvent::Show && pendingDocks_)
    QTimer::singleShot(0, this, [this] {
      pendingDocks_ = false;
      scaleDocks(on_ ? settings_.scale : 1.0);
    });
  return QObject::eventFilter(watched, event);
}

void Presentation::updateControls() {
  toggle_->setChecked(on_);
  leave_->setEnabled(on_);
  const int pages = pageCount();
  const int page = plots_->page();
  next_->setEnabled(page + 1 < pages);
  previous_->setEnabled(page > 0);
  for (QAction* a : scaleGroup_->actions()) a->setChecked(a->data().toDouble() == settings_.scale);
  for (QAction* a : layoutGroup_->actions()) a->setChecked(a->data().toInt() == settings_.perScreen);
  for (QAction* a : windowLayoutGroup_->actions()) a->setChecked(a->data().toInt() == windowLayout_.perScreen);
  pageLabel_->setText(tr("Page %1 of %2").arg(page + 1).arg(pages));
  pageBar_->setVisible(pages > 1);
}

void Presentation::restoreSettings(QSettings& settings) {
  PresentationSettings s;
  bool ok = false;
  const double scale = settings.value(QStringLiteral("presentation/scale")).toDouble(&ok);
  if (ok && scale >= kMinPresentationScale && scale <= kMaxPresentationScale) s.scale = scale;
  const int perScreen = settings.value(QStringLiteral("presentation/perScreen")).toInt(&ok);
  if (ok && isPlotsPerScreen(perScreen)) s.perScreen = perScreen;
  const QString plots = settings.value(QStringLiteral("presentation/plots")).toString();
  if (!plots.isEmpty()) s.plots = plots.split(QLatin1Char(','));
  s.page = std::max(0, settings.value(QStringLiteral("presentation/page")).toInt());
  setSettings(s);
  PlotLayout l;
  const int windowPerScreen = settings.value(QStringLiteral("layout/perScreen"), l.perScreen).toInt(&ok);
  if (ok) l.perScreen = windowPerScreen;
  const QString windowPlots = settings.value(QStringLiteral("layout/plots")).toString();
  if (!windowPlots.isEmpty()) l.plots = windowPlots.split(QLatin1Char(','));
  l.page = std::max(0, settings.value(QStringLiteral("layout/page")).toInt());
  setWindowLayout(l);
  if (settings.value(QStringLiteral("presentation/on")).toBool()) setOn(true);
}

void Presentation::saveSettings(QSettings& settings) const {
  settings.setValue(QStringLiteral("presentation/on"), on_);
  settings.setValue(QStringLiteral("presentation/scale"), settings_.scale);
  settings.setValue(QStringLiteral("presentation/perScreen"), settings_.perScreen);
  settings.setValue(QStringLiteral("presentation/plots"), settings_.plots.join(QLatin1Char(',')));
  settings.setValue(QStringLiteral("presentation/page"), settings_.page);
  settings.setValue(QStringLiteral("layout/perScreen"), windowLayout_.perScreen);
  settings.setValue(QStringLiteral("layout/plots"), windowLayout_.plots.join(QLatin1Char(',')));
  settings.setValue(QStringLiteral("layout/page"), windowLayout_.page);
}

}  // namespace fpi::ui
