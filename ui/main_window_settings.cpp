// The window's settings (MainWindow, ui/main_window.h): its geometry and docks, the
// controllers, the last folder, presentation mode and the scenario of the session, kept by
// QSettings ("FPI Lab", "fpisim") from one start of the window to the next.
#include "ui/main_window.h"

#include <algorithm>

#include <QComboBox>
#include <QSettings>

#include "ui/presentation.h"

namespace fpi::ui {

namespace {

const char* const kOrganization = "FPI Lab";
const char* const kApplication = "fpisim";

QString utf8(const std::string& s) { return QString::fromStdString(s); }

}  // namespace

void MainWindow::restoreSettings() {
  QSettings settings(QString::fromLatin1(kOrganization), QString::fromLatin1(kApplication));
  if (!restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray())) resize(1280, 800);
  stateRestored_ = restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
  try {
    const QString mode = settings.value(QStringLiteral("run/controllers")).toString();
    if (!mode.isEmpty()) controllers_ = parseControllerList(mode.toStdString());
  } catch (const ScenarioError&) {  // a setting of another version: the default
  }
  modeCombo_->setCurrentIndex(std::max(0, modeCombo_->findData(utf8(choiceNames(controllers_)))));
  lastDir_ = settings.value(QStringLiteral("files/lastDirectory")).toString();
  presentation_->restoreSettings(settings);
}

std::optional<Scenario> MainWindow::savedSessionScenario() const {
  if (!options_.useSettings) return std::nullopt;
  QSettings settings(QString::fromLatin1(kOrganization), QString::fromLatin1(kApplication));
  const QString json = settings.value(QStringLiteral("session/scenario")).toString();
  if (json.isEmpty()) return std::nullopt;
  try {
    Scenario s = scenarioFromJson(json.toStdString());
    if (whyNotRunnable(s).isEmpty()) return s;
  } catch (const ScenarioError&) {
  }
  return std::nullopt;
}

void MainWindow::saveSettings() {
  if (!options_.useSettings) return;
  QSettings settings(QString::fromLatin1(kOrganization), QString::fromLatin1(kApplication));
  settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings.setValue(QStringLiteral("window/state"), saveState());
  settings.setValue(QStringLiteral("run/controllers"), utf8(choiceNames(controllers_)));
  settings.setValue(QStringLiteral("files/lastDirectory"), lastDir_);
  presentation_->saveSettings(settings);
  if (haveRun_) settings.setValue(QStringLiteral("session/scenario"), utf8(scenarioToJson(current_)));
}

}  // namespace fpi::ui
