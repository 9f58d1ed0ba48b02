#include "ui/language_menu.h"

#include <QAction>
#include <QActionGroup>
#include <QCoreApplication>
#include <QMenu>

#include "ui/language.h"

namespace fpi::ui {

QMenu* addLanguageMenu(QMenu* menu, QObject* context, const std::function<void(const QString& code)>& choose) {
  QMenu* languageMenu = menu->addMenu(QCoreApplication::translate("fpi::ui::LanguageMenu", "&Language"));
  languageMenu->setObjectName(QStringLiteral("languageMenu"));
  auto* group = new QActionGroup(languageMenu);
  // Each language named in itself, so that one can find one's own in either.
  const std::pair<QString, QString> names[] = {{QStringLiteral("en"), QStringLiteral("English")},
                                               {QStringLiteral("hu"), QStringLiteral("Magyar")}};
  for (const auto& [code, name] : names) {
    QAction* a = languageMenu->addAction(name);
    a->setObjectName(QStringLiteral("language-%1").arg(code));
    a->setCheckable(true);
    a->setChecked(code == currentLanguage());
    group->addAction(a);
    QObject::connect(a, &QAction::triggered, context, [choose, code = code] { choose(code); });
  }
  return languageMenu;
}

}  // namespace fpi::ui
