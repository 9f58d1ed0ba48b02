// fpisim: the window by default, or a headless export, a screenshot, a comparison or a
// sweep (SPEC.md §7).

#include <cstdio>
#include <cstdlib>

#include <QApplication>

#include "app/cli.h"
#include "app/headless.h"
#include "ui/gui_main.h"

namespace {

QtMessageHandler defaultHandler = nullptr;

// Without a session (CI, ssh) Qt warns on every start that XDG_RUNTIME_DIR is unset and
// then uses a fallback; that line says nothing about the run, so it is not passed on.
void filterMessages(QtMsgType type, const QMessageLogContext& context, const QString& message) {
  if (message.startsWith(QLatin1String("QStandardPaths: XDG_RUNTIME_DIR not set"))) return;
  if (defaultHandler) defaultHandler(type, context, message);
}

bool hasDisplay() { return qEnvironmentVariableIsSet("DISPLAY") || qEnvironmentVariableIsSet("WAYLAND_DISPLAY"); }

}  // namespace

int main(int argc, char** argv) {
  QStringList args;
  for (int i = 1; i < argc; ++i) args << QString::fromLocal8Bit(argv[i]);
  QCoreApplication::setOrganizationName("FPI Lab");
  QCoreApplication::setApplicationName("fpisim");
  QCoreApplication::setApplicationVersion(FPI_VERSION);

  const fpi::app::ParseOutcome parsed = fpi::app::parseCommandLine(args);
  if (!parsed.options) {
    if (!parsed.output.isEmpty()) std::fputs(parsed.output.toLocal8Bit().constData(), stdout);
    if (!parsed.error.isEmpty()) std::fprintf(stderr, "%s\n", parsed.error.toLocal8Bit().constData());
    return parsed.exitCode;
  }
  const fpi::app::Options& options = *parsed.options;

  // A headless export never needs a display; a screenshot uses the offscreen platform
  // when there is no display to open a window on.
  if (options.mode == fpi::app::Mode::Headless ||
      (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM") && !hasDisplay() && options.mode == fpi::app::Mode::Screenshot))
    qputenv("QT_QPA_PLATFORM", "offscreen");
  if (options.mode == fpi::app::Mode::Gui && !qEnvironmentVariableIsSet("QT_QPA_PLATFORM") && !hasDisplay()) {
    std::fprintf(stderr,
                 "fpisim: no display to open the window on (DISPLAY is not set); use --headless --out DIR to "
                 "export a run, or --screenshot FILE.png\n");
    return 1;
  }

  defaultHandler = qInstallMessageHandler(filterMessages);
  QApplication app(argc, argv);
  if (options.mode == fpi::app::Mode::Headless) return fpi::app::runHeadless(options);

  fpi::ui::GuiOptions gui;
  gui.screenshotPath = options.screenshotPath;
  gui.sourceDescription = options.sourceDescription;
  gui.scenarioGiven = options.scenarioGiven;
  gui.controllers = options.controllers;
  return fpi::ui::runGui(app, options.scenario, gui);
}
