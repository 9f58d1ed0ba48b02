#include "ui/animation_dialog.h"

#include <algorithm>

#include <QApplication>
#include <QCheckBox>
#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include "ui/animation_job.h"
#include "ui/job_progress.h"
#include "ui/run_text.h"

namespace fpi::ui {

AnimationDialog::AnimationDialog(Exporter exporter, const QString& suggestedPath, QWidget* parent)
    : QDialog(parent), exporter_(std::move(exporter)) {
  setWindowTitle(tr("Export animation"));
  auto* form = new QFormLayout(this);

  auto* plotGrid = new QGridLayout;
  int i = 0;
  for (Figure f : kFigures) {
    auto* box = new QCheckBox(figureTitle(f), this);
    plotGrid->addWidget(box, i / 2, i % 2);
    plots_.emplace_back(f, box);
    ++i;
  }
  fps_ = new QSpinBox(this);
  fps_->setRange(0, kMaxFps);
  fps_->setSpecialValueText(tr("default (GIF %1, MP4 %2)").arg(kDefaultGifFps).arg(kDefaultMp4Fps));
  fps_->setSuffix(tr(" frames/s"));
  speed_ = new QDoubleSpinBox(this);
  speed_->setDecimals(3);
  speed_->setRange(0.001, kMaxSpeed);
  speed_->setSuffix(tr(" simulated s per s"));
  width_ = new QSpinBox(this);
  width_->setRange(kMinAnimationWidth, kMaxAnimationWidth);
  height_ = new QSpinBox(this);
  height_->setRange(kMinAnimationHeight, kMaxAnimationHeight);
  auto* size = new QHBoxLayout;
  size->addWidget(width_);
  size->addWidget(new QLabel(QStringLiteral("×"), this));
  size->addWidget(height_);
  path_ = new QLineEdit(suggestedPath, this);
  auto* browse = new QPushButton(tr("Browse…"), this);
  auto* pathRow = new QHBoxLayout;
  pathRow->addWidget(path_, 1);
  pathRow->addWidget(browse);
  error_ = new QLabel(this);
  error_->setWordWrap(true);
  error_->setStyleSheet(QStringLiteral("color: #b00020"));
  error_->hide();

  form->addRow(tr("Plots"), plotGrid);
  form->addRow(tr("Frame rate"), fps_);
  form->addRow(tr("Speed"), speed_);
  form->addRow(tr("Size at most (px)"), size);
  form->addRow(tr("Save to"), pathRow);
  form->addRow(error_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Save | QDialogButtonBox::Cancel, this);
  form->addRow(buttons);
  setSettings(AnimationSettings{});

  connect(browse, &QPushButton::clicked, this, [this] {
    const QString filter =
        mp4Available() ? tr("GIF animation (*.gif);;MP4 video (*.mp4)") : tr("GIF animation (*.gif)");
    const QString chosen = QFileDialog::getSaveFileName(this, tr("Export animation"), path_->text(), filter);
    if (!chosen.isEmpty()) path_->setText(chosen);
  });
  connect(buttons, &QDialogButtonBox::accepted, this, [this] { save(); });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
}

AnimationSettings AnimationDialog::settings() const {
  AnimationSettings s;
  s.plots.clear();
  for (const auto& [f, box] : plots_)
    if (box->isChecked()) s.plots.push_back(f);
  s.fps = fps_->value();
  s.speed = speed_->value();
  s.maxWidth = width_->value();
  s.maxHeight = height_->value();
  return s;
}

void AnimationDialog::setSettings(const AnimationSettings& s) {
  for (const auto& [f, box] : plots_) box->setChecked(std::find(s.plots.begin(), s.plots.end(), f) != s.plots.end());
  fps_->setValue(s.fps);
  speed_->setValue(s.speed);
  width_->setValue(s.maxWidth);
  height_->setValue(s.maxHeight);
}

QString AnimationDialog::path() const { return path_->text(); }
void AnimationDialog::setPath(const QString& path) { path_->setText(path); }
QString AnimationDialog::errorText() const { return error_->isVisible() ? error_->text() : QString(); }

bool AnimationDialog::save() {
  QString error;
  if (exporter_ && exporter_(settings(), path(), &error)) {
    error_->hide();
    accept();
    return true;
  }
  error_->setText(error.isEmpty() ? tr("the animation was not written") : withShortWords(error));
  error_->show();
  return false;
}

AnimationOutcome exportAnimationWithProgress(QWidget* parent, const std::vector<RunView>& runs,
                                             const AnimationSettings& s, const QString& path) {
  // Modal to the whole application from the start: the event loop runs while the frames are
  // drawn, and neither the window nor the Export animation dialog (which stays open, and whose
  // Save would start a second export) may take input meanwhile.
  JobProgress progress(parent, QCoreApplication::translate("AnimationDialog", "Export animation"),
                       QCoreApplication::translate("AnimationDialog", "Drawing the animation…"),
                       QCoreApplication::translate("AnimationDialog", "Stop"), Qt::ApplicationModal);
  progress.setObjectName(QStringLiteral("animationProgress"));
  AnimationOutcome outcome;
  AnimationJob job;  // after the progress window: abandoned before it goes
  QObject::connect(&progress, &JobProgress::stopRequested, &job, &AnimationJob::stop);
  QObject::connect(&job, &AnimationJob::finished, &progress, [&](const AnimationOutcome& made) {
    outcome = made;
    progress.finish();
  });
  job.start(runs, s, path);
  progress.wait([&job] {
    return job.frameCount() > 0 ? static_cast<double>(job.framesWritten()) / static_cast<double>(job.frameCount()) : 0.0;
  });
  return outcome;
}

}  // namespace fpi::ui
