// The window's scenario files (MainWindow, ui/main_window.h): File → Open and Save, JSON as
// in docs/method.md §6.
#include "ui/main_window.h"

#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QStatusBar>

#include "core/output_file.h"

namespace fpi::ui {

bool MainWindow::openScenarioFile(const QString& path, QString* error) {
  Scenario s;
  QString why;
  try {
    s = loadScenarioFile(QFile::encodeName(path).toStdString());
    why = whyNotRunnable(s);
  } catch (const ScenarioError& e) {
    why = QString::fromUtf8(e.what());
  }
  if (!why.isEmpty()) {
    const QString message = tr("Not loaded: %1. The previous scenario is kept.").arg(why);
    showError(message);
    if (error) *error = message;
    return false;
  }
  lastDir_ = QFileInfo(path).absolutePath();
  return setScenario(s, QFileInfo(path).fileName());
}

bool MainWindow::saveScenarioFile(const QString& path, QString* error) {
  try {
    writeFileAtomically(QFile::encodeName(path).toStdString(), scenarioToJson(current_));
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
  lastDir_ = QFileInfo(path).absolutePath();
  statusBar()->showMessage(tr("Scenario saved to %1").arg(QDir::toNativeSeparators(path)), 5000);
  return true;
}

void MainWindow::openScenarioDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open scenario"), lastDir_,
                                                    tr("Scenario (*.json);;All files (*)"));
  if (!path.isEmpty()) openScenarioFile(path);
}

void MainWindow::saveScenarioDialog() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save scenario"), QDir(lastDir_).filePath(QStringLiteral("scenario.json")),
                                                    tr("Scenario (*.json)"));
  if (path.isEmpty()) return;
  QString error;
  if (!saveScenarioFile(path, &error)) QMessageBox::warning(this, tr("Save scenario"), error);
}

}  // namespace fpi::ui
