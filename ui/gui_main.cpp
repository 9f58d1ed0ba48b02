// The window's entry point (ui/gui_main.h), its language switch and screenshot mode
// (ui/screenshot.h).
#include "ui/gui_main.h"

#include <cstdio>
#include <memory>

#include <QApplication>
#include <QFileInfo>
#include <QSaveFile>
#include <QTimer>

#include "ui/buffer_view.h"
#include "ui/language.h"
#include "ui/main_window.h"
#include "ui/parameter_panel.h"
#include "ui/plot_panel.h"
#include "ui/presentation.h"
#include "ui/screenshot.h"

namespace fpi::ui {

bool grabToPng(QWidget& window, const QString& path, QString* error) {
  auto fail = [&](const QString& why) {
    if (error) *error = QStringLiteral("cannot write screenshot '%1': %2").arg(path, why);
    return false;
  };
  const QPixmap pixmap = window.grab();
  if (pixmap.isNull()) return fail(QStringLiteral("the window could not be rendered"));
  QSaveFile file(path);  // a temporary next to the target, renamed on commit
  if (!file.open(QIODevice::WriteOnly)) return fail(file.errorString());
  if (!pixmap.save(&file, "PNG")) {
    file.cancelWriting();
    return fail(QStringLiteral("PNG encoding failed"));
  }
  if (!file.commit()) return fail(file.errorString());
  return true;
}

void whenSettled(BufferView& view, QObject* context, std::function<void()> then) {
  view.settleNow();
  if (view.isSettled()) {
    then();
    return;
  }
  auto once = std::make_shared<QMetaObject::Connection>();
  *once = QObject::connect(&view, &BufferView::settled, context, [once, then = std::move(then)] {
    QObject::disconnect(*once);
    then();
  });
}

int runScreenshot(QApplication& app, const Scenario& scenario, const QString& sourceDescription,
                  const std::vector<ControllerChoice>& controllers, const QString& path, QSize size,
                  const std::optional<PresentationSettings>& presentation,
                  const std::function<void(MainWindow&)>& beforeGrab) {
  MainWindow window(MainWindow::Options{/*useSettings=*/false});
  window.setAttribute(Qt::WA_DontShowOnScreen);  // rendered, never flashed on a real display
  window.resize(size);
  window.setSpeed(0.0);
  if (!controllers.empty()) window.setControllers(controllers);
  if (presentation) {  // the window's size stands for the screen
    window.presentation()->setSettings(*presentation);
    window.presentation()->setOn(true, /*fullScreen=*/false);
  }
  window.show();

  int status = 1;
  bool finished = false;
  auto grab = [&] {
    window.plotPanel()->replot(true);
    window.bufferView()->settleNow();
    if (beforeGrab) beforeGrab(window);
    QString error;
    if (grabToPng(window, path, &error)) status = 0;
    else std::fprintf(stderr, "fpisim: %s\n", error.toLocal8Bit().constData());
    app.quit();
  };
  QObject::connect(&window, &MainWindow::runFinished, &window, [&] {
    if (finished) return;
    finished = true;
    // Let the layout and the queued replots settle; then the buffer view must have looked at
    // the ended run and drawn its last cycle (replayed on its thread when the worker's
    // newest buffers are older), whatever its timer did meanwhile.
    QTimer::singleShot(0, &window, [&] { whenSettled(*window.bufferView(), &window, grab); });
  });
  if (!window.setScenario(scenario, sourceDescription)) {
    std::fprintf(stderr, "fpisim: cannot take the screenshot '%s': the window cannot run this scenario\n",
                 path.toLocal8Bit().constData());
    return 1;
  }
  app.exec();
  if (!finished) {
    std::fprintf(stderr, "fpisim: cannot take the screenshot '%s': the window closed before the run ended\n",
                 path.toLocal8Bit().constData());
    return 1;
  }
  return status;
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

int runGui(QApplication& app, const Scenario& initial, const GuiOptions& options) {
  if (!options.screenshotPath.isEmpty())
    return runScreenshot(app, initial, options.sourceDescription, options.controllers, options.screenshotPath,
                         options.screenshotSize.isValid() ? options.screenshotSize : kScreenshotSize,
                         options.presentation);

  // On the heap: the Language menu replaces the window by a new one (ui/language_menu.h).
  auto* first = new MainWindow;
  first->setAttribute(Qt::WA_DeleteOnClose);
  MainWindow& window = *first;
  if (!options.controllers.empty()) window.setControllers(options.controllers);
  if (options.presentation) {
    window.presentation()->setSettings(*options.presentation);
    window.presentation()->setOn(true);
  }
  window.show();
  Scenario start = initial;
  QString source = options.sourceDescription;
  if (!options.scenarioGiven)
    if (auto saved = window.savedSessionScenario()) {
      start = *saved;
      source = QObject::tr("last session");
    }
  if (!window.setScenario(start, source)) {
    // Keep the reason on screen: the window runs the default scenario instead.
    const QString why = window.parameterPanel()->error();
    window.setScenario(Scenario{}, QObject::tr("default scenario"));
    window.parameterPanel()->setError(QObject::tr("%1 — %2 is not shown; this is the default scenario.").arg(why, source));
  }
  return app.exec();
}

}  // namespace fpi::ui
