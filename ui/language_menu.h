#pragma once
// The window's Language menu: English or Magyar, each named in itself. Choosing one calls
// back to whoever built the menu; the window asks ui/gui_main.h's switchLanguage to build it
// anew in that language.

#include <functional>

#include <QString>

class QMenu;
class QObject;

namespace fpi::ui {

// Adds the submenu "Language" to `menu`; choosing an entry calls `choose` with its code
// ("en", "hu") while `context` lives.
QMenu* addLanguageMenu(QMenu* menu, QObject* context, const std::function<void(const QString& code)>& choose);

}  // namespace fpi::ui
