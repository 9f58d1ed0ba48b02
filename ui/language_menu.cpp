#include "ui/language_menu.h"

#include <QAction>
#include <QActionGroup>
#include <QCoreApplication>
#include <QMenu>

#include "ui/language.h"
#include "ui/main_window.h"

namespace fpi::ui {

QMenu* addLanguageMenu(QMenu* menu, MainWindow* window) {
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
    QObject::connect(a, &QAction::triggered, window, [window, code = code] { switchLanguage(window, code); });
  }
  return languageMenu;
}

MainWindow* switchLanguage(MainWindow* window, const QString& code) {
  if (!isLanguage(code)) return nullptr;
  if (code == currentLanguage()) return window;
  if (!setLanguage(code)) return nullptr;
  if (window->options().useSettings) saveLanguage(code);

  auto* fresh = new MainWindow(window->options());
  fresh->setAttribute(Qt::WA_DeleteOnClose);
  fresh->setAttribute(Qt::WA_DontShowOnScreen, window->testAttribute(Qt::WA_DontShowOnScreen));
  fresh->restoreGeometry(window->saveGeometry());
  fresh->restoreState(window->saveState());
  fresh->setSpeed(window->speed());
  fresh->setControllers(window->controllers());
  const Scenario scenario = window->scenario();
  const QString source = window->sourceDescription();
  if (window->isVisible()) fresh->show();
  fresh->setScenario(scenario, source);
  window->close();
  return fresh;
}

}  // namespace fpi::ui
