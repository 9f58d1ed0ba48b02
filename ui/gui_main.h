#pragma once
// Entry point of the interactive window, called by app/main.cpp.

#include <optional>
#include <vector>

#include <QSize>
#include <QString>

#include "core/comparison.h"
#include "core/scenario.h"
#include "ui/presentation.h"

class QApplication;

namespace fpi::ui {

class MainWindow;

struct GuiOptions {
  // Empty: interactive. Otherwise: let the run finish, grab the whole window into this
  // PNG file, and exit (README, "The command line": --screenshot).
  QString screenshotPath;
  // Where the initial scenario came from, for the title bar ("preset paper-L5-adaptive").
  QString sourceDescription;
  // True when the initial scenario was given on the command line (a preset or a file);
  // otherwise the window may restore the last session's scenario.
  bool scenarioGiven = false;
  // The controllers to start with, overlaid (empty: the scenario's own; --twin: the
  // adaptive and non-adaptive twins; --compare LIST).
  std::vector<ControllerChoice> controllers;
  // --presentation SCALE (with --layout, --plots, --page): start in presentation mode with
  // these choices (a screenshot: at the screenshot's size rather than full screen).
  std::optional<PresentationSettings> presentation;
  // The window's size in screenshot mode (--screenshot-size); empty: kScreenshotSize.
  QSize screenshotSize;
};

// Opens the main window on `initial` and runs the event loop. Returns the exit status.
int runGui(QApplication& app, const Scenario& initial, const GuiOptions& options);

// View → Language (ui/language_menu.h): installs `code` and replaces `window` by a new one
// in that language, which it returns. The scenario, controllers, speed, docks and geometry
// carry over; the run restarts from t = 0; the choice is remembered for the next start.
// `window` is closed (deleted if it has Qt::WA_DeleteOnClose). Returns `window` itself when
// `code` is already the language, nullptr for an unknown code.
MainWindow* switchLanguage(MainWindow* window, const QString& code);

}  // namespace fpi::ui
