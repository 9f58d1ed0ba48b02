#pragma once
// The language of the window, the figures and the report: English (the source texts) or
// Hungarian (translations/fpilab_hu.ts, compiled into the program). It follows the system
// locale unless `--lang hu|en` or the window's Language menu chose one (the menu's choice
// is remembered in QSettings). Numbers in files (CSV, JSON) never follow the language.
//
// The texts of core (the labels, help texts, units and choices of the table of keys, the
// plant kinds, the channels, the presets) are English in core, which knows no Qt; the
// window translates them when it shows them, in the context kCoreContext, from the entries
// that tools/core_strings.cpp writes into translations/core_strings.cpp for lupdate.

#include <string_view>

#include <QString>
#include <QStringList>

namespace fpi::ui {

inline constexpr const char* kCoreContext = "fpi::keys";

// "en", "hu".
QStringList languages();
bool isLanguage(const QString& code);
// "hu" when the system locale is Hungarian, else "en".
QString systemLanguage();
// The language installed last (by setLanguage); "en" before.
QString currentLanguage();
// Installs the translators of `code` into the application (removing those of another
// language), so that tr() from now on returns its texts. Returns false for an unknown code
// or a translation missing from the build.
bool setLanguage(const QString& code);
// The language the window's menu chose last time (QSettings "ui/language"); empty if none.
QString savedLanguage();
void saveLanguage(const QString& code);

// A text of core in the current language ("Buffer length L" → "Pufferhossz L").
QString coreText(std::string_view english);

}  // namespace fpi::ui
