// fpisim: the window by default, or a headless export, a screenshot, a comparison or a
// sweep (README, "The command line").

#include <cstdio>
#include <cstdlib>

#include <QApplication>

#include "app/cli.h"
#include "app/headless.h"
#include "ui/gui_main.h"
#include "ui/language.h"

namespace {

QtMessageHandler defaultHandler = nullptr;

// Qt's warnings that say nothing about the run, so that a failing run's stderr holds only
// its own line. Without a login session (CI, ssh, root in a container) Qt warns on every
// start that XDG_RUNTIME_DIR is unset; under sudo or su, where the variable still names
// the user's /run/user/<uid>, it warns instead that the directory is not root's (or has
// other permissions) — both then use a fallback this program never needs. The offscreen
// platform warns on every window shown that it cannot pass size hints on.
bool isHarmlessQtMessage(const QString& message) {
  static const QLatin1String kPrefixes[] = {
      QLatin1String("QStandardPaths: XDG_RUNTIME_DIR not set"),
      QLatin1String("QStandardPaths: runtime directory "),
      QLatin1String("QStandardPaths: wrong permissions on runtime directory "),
      QLatin1String("This plugin does not support propagateSizeHints()"),
  };
  for (const auto& prefix : kPrefixes)
    if (message.startsWith(prefix)) return true;
  return false;
}

void filterMessages(QtMsgType type, const QMessageLogContext& context, const QString& message) {
  if (type == QtWarningMsg && isHarmlessQtMessage(message)) return;
  if (defaultHandler) defaultHandler(type, context, message);
}

// The language of the help and the messages of the command line: --lang (also "--lang=hu",
// "-lang hu"), else the system's. Never the one the window's menu saved, so that the same
// command line says the same on every account. An unknown --lang, or more than one, gives
// the system's here and is refused by the parser.
QString commandLineLanguage(const QStringList& args) {
  QStringList given;
  for (int i = 0; i < args.size(); ++i) {
    const QString& a = args[i];
    if (a == QLatin1String("--")) break;
    if (a == QLatin1String("--lang") || a == QLatin1String("-lang"))
      given << (i + 1 < args.size() ? args[++i] : QString());
    else if (a.startsWith(QLatin1String("--lang=")) || a.startsWith(QLatin1String("-lang=")))
      given << a.mid(a.indexOf('=') + 1);
  }
  return given.size() == 1 && fpi::ui::isLanguage(given.front()) ? given.front() : fpi::ui::systemLanguage();
}

bool hasDisplay() { return qEnvironmentVariableIsSet("DISPLAY") || qEnvironmentVariableIsSet("WAYLAND_DISPLAY"); }

}  // namespace

int main(int argc, char** argv) {
  QStringList args;
  for (int i = 1; i < argc; ++i) args << QString::fromLocal8Bit(argv[i]);
  QCoreApplication::setOrganizationName("FPI Lab");
  QCoreApplication::setApplicationName("fpisim");
  QCoreApplication::setApplicationVersion(FPI_VERSION);

  // The translator needs an application to be installed in: a QCoreApplication for the
  // parsing only, gone before the QApplication (which may need the platform chosen below).
  fpi::app::ParseOutcome parsed;
  {
    int coreArgc = 1;
    QCoreApplication parsing(coreArgc, argv);
    fpi::ui::setLanguage(commandLineLanguage(args));
    parsed = fpi::app::parseCommandLine(args);
  }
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
  // --lang, else (in the window) the language its menu chose last, else the system's.
  QString language = options.language;
  if (language.isEmpty() && options.mode == fpi::app::Mode::Gui) language = fpi::ui::savedLanguage();
  if (language.isEmpty()) language = fpi::ui::systemLanguage();
  fpi::ui::setLanguage(language);
  if (options.mode == fpi::app::Mode::Headless) return fpi::app::runHeadless(options);

  fpi::ui::GuiOptions gui;
  gui.screenshotPath = options.screenshotPath;
  gui.sourceDescription = options.sourceDescription;
  gui.scenarioGiven = options.scenarioGiven;
  gui.controllers = options.controllers;
  if (options.presentationScale)
    gui.presentation = fpi::ui::PresentationSettings{*options.presentationScale, options.plotsPerScreen, options.plots,
                                                     options.page};
  if (options.screenshotWidth > 0) gui.screenshotSize = QSize(options.screenshotWidth, options.screenshotHeight);
  return fpi::ui::runGui(app, options.scenario, gui);
}
