#include "ui/figure_export_dialog.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>

namespace fpi::ui {

// The dialog's texts keep the main window's context in the translations, where they were
// first written (lupdate reads the literal context of each translate call).

void runFigureExportDialog(QWidget* parent, const QString& folder, std::optional<Figure> preselected,
                           const SaveFigures& save) {
  QDialog dialog(parent);
  dialog.setWindowTitle(QCoreApplication::translate("fpi::ui::MainWindow", "Export figures"));
  auto* form = new QFormLayout(&dialog);
  auto* which = new QComboBox(&dialog);
  which->addItem(QCoreApplication::translate("fpi::ui::MainWindow", "All six plots (into a folder)"), -1);
  for (Figure f : kFigures) which->addItem(figureTitle(f), static_cast<int>(f));
  if (preselected) which->setCurrentIndex(which->findData(static_cast<int>(*preselected)));
  auto* format = new QComboBox(&dialog);
  format->addItem(QStringLiteral("PNG"), static_cast<int>(ImageFormat::Png));
  format->addItem(QStringLiteral("SVG"), static_cast<int>(ImageFormat::Svg));
  format->addItem(QStringLiteral("PDF"), static_cast<int>(ImageFormat::Pdf));
  auto* width = new QSpinBox(&dialog);
  width->setRange(200, 10000);
  width->setValue(1200);
  auto* height = new QSpinBox(&dialog);
  height->setRange(150, 10000);
  height->setValue(800);
  auto* size = new QHBoxLayout;
  size->addWidget(width);
  size->addWidget(new QLabel(QStringLiteral("×"), &dialog));
  size->addWidget(height);
  auto* target = new QLineEdit(&dialog);
  auto* browse = new QPushButton(QCoreApplication::translate("fpi::ui::MainWindow", "Browse…"), &dialog);
  auto* targetRow = new QHBoxLayout;
  targetRow->addWidget(target, 1);
  targetRow->addWidget(browse);
  form->addRow(QCoreApplication::translate("fpi::ui::MainWindow", "Plot"), which);
  form->addRow(QCoreApplication::translate("fpi::ui::MainWindow", "Format"), format);
  form->addRow(QCoreApplication::translate("fpi::ui::MainWindow", "Size (px)"), size);
  form->addRow(QCoreApplication::translate("fpi::ui::MainWindow", "Save to"), targetRow);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Save | QDialogButtonBox::Cancel, &dialog);
  form->addRow(buttons);

  auto ext = [format] {
    return QString::fromLatin1(formatExtension(static_cast<ImageFormat>(format->currentData().toInt())).data());
  };
  auto suggest = [&] {
    const int f = which->currentData().toInt();
    target->setText(f < 0 ? folder
                          : QDir(folder).filePath(QString::fromLatin1(figureName(static_cast<Figure>(f)).data()) +
                                                  QLatin1Char('.') + ext()));
  };
  suggest();
  QObject::connect(which, &QComboBox::activated, &dialog, suggest);
  QObject::connect(format, &QComboBox::activated, &dialog, suggest);
  QObject::connect(browse, &QPushButton::clicked, &dialog, [&] {
    const QString chosen =
        which->currentData().toInt() < 0
            ? QFileDialog::getExistingDirectory(
                  &dialog, QCoreApplication::translate("fpi::ui::MainWindow", "Folder for the figures"), target->text())
            : QFileDialog::getSaveFileName(&dialog, QCoreApplication::translate("fpi::ui::MainWindow", "Export figure"),
                                           target->text(),
                                           QCoreApplication::translate("fpi::ui::MainWindow", "Image (*.%1)").arg(ext()));
    if (!chosen.isEmpty()) target->setText(chosen);
  });
  QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, [&] {
    const int f = which->currentData().toInt();
    QString error;
    const bool ok = save(f < 0 ? std::nullopt : std::optional<Figure>(static_cast<Figure>(f)),
                         static_cast<ImageFormat>(format->currentData().toInt()), target->text(), width->value(),
                         height->value(), &error);
    if (ok) dialog.accept();
    else QMessageBox::warning(&dialog, QCoreApplication::translate("fpi::ui::MainWindow", "Export figures"), error);
  });
  QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  dialog.exec();
}

}  // namespace fpi::ui
