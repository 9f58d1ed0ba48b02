#pragma once
// The program's own icons: SVG drawings in resources/icons/ (24 × 24, one stroke style),
// compiled into the program under :/fpisim/icons/, so that the toolbar and the menus show
// them on every desktop, with an icon theme or without one.

#include <QIcon>
#include <QString>

namespace fpi::ui {

// The icon resources/icons/<name>.svg ("run", "stop", "open", …).
inline QIcon programIcon(const char* name) {
  return QIcon(QStringLiteral(":/fpisim/icons/%1.svg").arg(QLatin1String(name)));
}

}  // namespace fpi::ui
