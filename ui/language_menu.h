#pragma once
// The window's Language menu: English or Magyar, switched at once. The window is built
// anew in the chosen language (its scenario, controllers, speed, docks and geometry carry
// over; the run restarts from t = 0), and the choice is remembered for the next start.

#include <QString>

class QMenu;

namespace fpi::ui {

class MainWindow;

// Adds the submenu "Language" to `menu`; its entries switch `window`'s language.
QMenu* addLanguageMenu(QMenu* menu, MainWindow* window);

// Installs `code` and replaces `window` by a new one in that language, which it returns
// (`window` is closed; deleted if it has Qt::WA_DeleteOnClose). Returns `window` itself
// when `code` is already the language, nullptr for an unknown code.
MainWindow* switchLanguage(MainWindow* window, const QString& code);

}  // namespace fpi::ui
