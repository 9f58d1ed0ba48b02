#pragma once
// File → Export animation… of the window: the plots, frame rate, speed, size and file of
// an animation (ui/animation.h), and the export itself behind a progress dialog whose
// Stop ends it after the frame in hand, keeping the frames so far.

#include <functional>
#include <vector>

#include <QDialog>

#include "ui/animation.h"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace fpi::ui {

class AnimationDialog : public QDialog {
  Q_OBJECT
 public:
  // Writes the animation; false with *error set (shown in the dialog) on failure.
  using Exporter = std::function<bool(const AnimationSettings&, const QString& path, QString* error)>;

  AnimationDialog(Exporter exporter, const QString& suggestedPath, QWidget* parent = nullptr);

  // The values of the dialog, settable (tests fill the dialog without typing).
  AnimationSettings settings() const;
  void setSettings(const AnimationSettings& s);
  QString path() const;
  void setPath(const QString& path);
  // The message of the last refused or failed export (empty while there is none).
  QString errorText() const;

  // Save: exports with the values shown; accepts the dialog when the file was written,
  // else shows why in the dialog and stays open. Returns whether it was written.
  bool save();

 private:
  Exporter exporter_;
  std::vector<std::pair<Figure, QCheckBox*>> plots_;
  QSpinBox* fps_ = nullptr;
  QDoubleSpinBox* speed_ = nullptr;
  QSpinBox* width_ = nullptr;
  QSpinBox* height_ = nullptr;
  QLineEdit* path_ = nullptr;
  QLabel* error_ = nullptr;
};

// Exports `runs` as exportAnimation does, with an AnimationJob (ui/animation_job.h): the
// window goes on answering while a modal progress dialog counts the frames written,
// and its Stop button ends the export after the frame in hand. Returns when the file is
// written (waiting in an event loop of its own, which the job's end quits).
AnimationOutcome exportAnimationWithProgress(QWidget* parent, const std::vector<RunView>& runs,
                                             const AnimationSettings& s, const QString& path);

}  // namespace fpi::ui
