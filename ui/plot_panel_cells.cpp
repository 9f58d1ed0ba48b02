// The plot panel's cells and pages (PlotPanel, ui/plot_panel.h): which plots and other
// cells are shown, how many to a page and in which grid, and Auto's choice of the count
// that leaves every plot readable.
#include "ui/plot_panel.h"

#include <algorithm>

#include <QGridLayout>
#include <QScopedValueRollback>

#include <qcustomplot.h>

namespace fpi::ui {

namespace {

// Rows × columns of a page of `perScreen` plots, for a wide screen.
QSize pageGrid(int perScreen) {
  switch (perScreen) {
    case 1: return {1, 1};
    case 2: return {2, 1};
    case 4: return {2, 2};
    default: return {3, 2};
  }
}

}  // namespace

QStringList PlotPanel::cellNames() const {
  QStringList names;
  for (const Cell& c : cells_) names << c.name;
  return names;
}

QString PlotPanel::cellTitle(const QString& name) const {
  for (const Cell& c : cells_)
    if (c.name == name) return c.title;
  return {};
}

QWidget* PlotPanel::cell(const QString& name) const {
  for (const Cell& c : cells_)
    if (c.name == name) return c.widget;
  return nullptr;
}

void PlotPanel::addCell(const QString& name, const QString& title, QWidget* widget, std::function<void(double)> setScale,
                        bool presentationOnly) {
  widget->setParent(grid_);
  if (setScale) setScale(scale_);
  cells_.push_back({name, title, widget, std::move(setScale), presentationOnly});
  relayout();
}

void PlotPanel::arrange(const QStringList& names, int perScreen, int page, bool presentation) {
  chosen_ = names;
  perScreen_ = perScreen;
  page_ = page;
  presentation_ = presentation;
  if (perScreen_ == kAutoPerScreen) decideAuto();
  else shownPerScreen_ = perScreen_;
  relayout();
}

namespace {

// The grids Auto tries for a page of n cells, as columns × rows: every row used.
std::vector<QSize> gridsFor(int n) {
  std::vector<QSize> grids;
  for (int rows = 1; rows <= std::min(n, 3); ++rows) {
    const int columns = (n + rows - 1) / rows;
    if (columns <= 3 && (rows - 1) * columns < n) grids.emplace_back(columns, rows);
  }
  return grids;
}

}  // namespace

// The smallest data area of the figures chosen, each laid out at the size of a cell of
// that grid on the panel's current size (the layout of a plot is computed, not drawn).
QSize PlotPanel::smallestDataArea(int rows, int columns) {
  const int spacing = 4;
  const QSize room = grid_->size();
  const QSize cell((room.width() - (columns - 1) * spacing) / std::max(1, columns),
                   (room.height() - (rows - 1) * spacing) / std::max(1, rows));
  QSize smallest(QWIDGETSIZE_MAX, QWIDGETSIZE_MAX);
  for (PlotState& s : plots_) {
    const QString name = QString::fromUtf8(figureName(s.figure).data());
    if (!chosen_.isEmpty() && !chosen_.contains(name)) continue;
    fitText(s, cell);
    const QSize area = s.plot->axisRect()->rect().size();
    smallest = smallest.boundedTo(area);
  }
  for (PlotState& s : plots_) fitText(s);  // back to the plot's own size
  return smallest.width() == QWIDGETSIZE_MAX ? cell : smallest;
}

// The largest count to a page (6, 4, 2, 1) that some grid gives every figure a data area
// of at least the minimum; `grid` gets the grid with the most room to spare. The page
// shown now needs only kAutoKeep of the minimum to stay.
int PlotPanel::autoChoice(QSize* grid) {
  int chosen = 0;
  for (const Cell& c : cells_)
    if ((presentation_ || !c.presentationOnly) && (chosen_.isEmpty() || chosen_.contains(c.name))) ++chosen;
  chosen = std::max(chosen, 1);
  const QSize need = kAutoMinDataSize * scale_;
  if (grid_->width() < 10 || grid_->height() < 10) {  // not laid out yet: as many as chosen, two to a row
    *grid = QSize(std::min(chosen, 2), (std::min(chosen, 6) + 1) / 2);
    return std::min(chosen, 6);
  }
  int tried = 0;
  for (int n : {6, 4, 2, 1}) {
    const int onPage = std::min(n, chosen);
    if (onPage == tried) continue;  // the same page as the larger count
    tried = onPage;
    double bestSpare = -1;
    for (const QSize& g : gridsFor(onPage)) {
      const QSize area = smallestDataArea(g.height(), g.width());
      const double spare = std::min(area.width() / double(need.width()), area.height() / double(need.height()));
      const bool shown = onPage == shownPerScreen_ && g == autoGrid_;
      if (spare >= (shown ? kAutoKeep : 1.0) && spare > bestSpare) bestSpare = spare, *grid = g;
    }
    if (bestSpare >= 0) return onPage;
    if (n == 1) {
      *grid = QSize(1, 1);
      return 1;
    }
  }
  *grid = QSize(1, 1);
  return 1;
}

bool PlotPanel::decideAuto() {
  if (relayingOut_) {
    relayoutLater();
    return false;
  }
  QSize grid;
  const int n = autoChoice(&grid);
  if (n == shownPerScreen_ && grid == autoGrid_) return false;
  // The first plot of the page shown stays on screen.
  page_ = shownPerScreen_ > 0 ? page_ * shownPerScreen_ / std::max(1, n) : 0;
  shownPerScreen_ = n;
  autoGrid_ = grid;
  relayout();
  emit arrangementChanged();
  return true;
}

// The cells arrange() chose, in the panel's order.
QStringList PlotPanel::shownCells() const {
  QStringList shown;
  for (const Cell& c : cells_)
    if (c.widget->isVisibleTo(const_cast<PlotPanel*>(this))) shown << c.name;
  return shown;
}

int PlotPanel::pageCount() const {
  int chosen = 0;
  for (const Cell& c : cells_)
    chosen += (presentation_ || !c.presentationOnly) && (chosen_.isEmpty() || chosen_.contains(c.name)) ? 1 : 0;
  return std::max(1, (chosen + shownPerScreen_ - 1) / std::max(1, shownPerScreen_));
}

void PlotPanel::relayoutLater() {
  if (relayoutQueued_) return;
  relayoutQueued_ = true;
  QMetaObject::invokeMethod(this, [this] {
    relayoutQueued_ = false;
    if (perScreen_ != kAutoPerScreen || !decideAuto()) relayout();
  }, Qt::QueuedConnection);
}

void PlotPanel::relayout() {
  if (relayingOut_) {
    relayoutLater();
    return;
  }
  const QScopedValueRollback<bool> busy(relayingOut_, true);
  std::vector<const Cell*> chosen;
  for (const Cell& c : cells_)
    if ((presentation_ || !c.presentationOnly) && (chosen_.isEmpty() || chosen_.contains(c.name))) chosen.push_back(&c);
  const int perPage = std::max(1, shownPerScreen_);
  page_ = std::clamp(page_, 0, pageCount() - 1);
  const QSize shape = perScreen_ == kAutoPerScreen ? autoGrid_ : pageGrid(perPage);
  const int columns = shape.width(), rows = shape.height();
  const std::size_t first = static_cast<std::size_t>(page_ * perPage);
  std::vector<const Cell*> shown(
      chosen.begin() + static_cast<std::ptrdiff_t>(std::min(first, chosen.size())),
      chosen.begin() + static_cast<std::ptrdiff_t>(std::min(first + static_cast<std::size_t>(perPage), chosen.size())));
  const bool paged = chosen.size() > static_cast<std::size_t>(perPage);
  for (const Cell& c : cells_)
    if (std::find(shown.begin(), shown.end(), &c) == shown.end()) c.widget->hide();
  delete grid_->layout();  // the widgets stay, children of the grid
  for (QWidget* f : fillers_) delete f;
  fillers_.clear();
  auto* grid = new QGridLayout(grid_);
  grid->setContentsMargins(0, 0, 0, 0);
  grid->setSpacing(4);
  for (int i = 0; i < rows * columns; ++i) {
    const int r = i / columns, c = i % columns;
    if (i < static_cast<int>(shown.size())) {
      grid->addWidget(shown[static_cast<std::size_t>(i)]->widget, r, c);
    } else if (paged) {  // the last page keeps the size of the plots
      auto* filler = new QWidget(grid_);
      fillers_.push_back(filler);
      grid->addWidget(filler, r, c);
    }
  }
  for (int r = 0; r < rows; ++r) grid->setRowStretch(r, 1);
  for (int c = 0; c < columns; ++c) grid->setColumnStretch(c, 1);
  // Shown once the grid is whole (each show activates the layouts above it).
  for (const Cell* c : shown) c->widget->show();
}

}  // namespace fpi::ui
