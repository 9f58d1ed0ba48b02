#pragma once
// An animation (ui/animation.h) exported while the window goes on answering. The frames are
// drawn on the GUI thread, because the figures are QCustomPlot widgets, one frame per turn
// of the event loop; they are encoded and written on a BackgroundJob (ui/background_job.h)
// a few frames behind, so that drawing and encoding overlap. The file is the one
// exportAnimation writes, byte for byte.
//
// A stop ends the drawing after the frame in hand; the frames drawn so far are written as a
// shorter, valid animation (no file at all when none was drawn), as exportAnimation does.
// Destroying the job while it runs abandons it: the temporary is removed, the file asked for
// is neither written nor touched, and finished() is not emitted.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <QObject>

#include "core/recording.h"
#include "ui/animation.h"
#include "ui/background_job.h"

namespace fpi::ui {

class AnimationJob : public QObject {
  Q_OBJECT
 public:
  explicit AnimationJob(QObject* parent = nullptr);
  ~AnimationJob() override;

  // Starts the export of `runs` (their records are copied: the caller's may change while the
  // job runs) to `path`. finished() follows, from the event loop, also when the settings or
  // the path are refused. A start while a job runs abandons that one first.
  void start(const std::vector<RunView>& runs, const AnimationSettings& s, const QString& path);
  // Ends the export after the frame in hand; finished() follows.
  void stop();
  bool running() const { return running_; }
  // Frames written so far and of the whole animation (0 before the first is drawn).
  std::int64_t framesWritten() const;
  std::int64_t frameCount() const { return total_; }

 signals:
  // On the job's thread, once per start.
  void finished(const fpi::ui::AnimationOutcome& outcome);

 private:
  struct Shared;
  void abandon();
  void drawMore(std::uint64_t generation);
  void scheduleDrawing();
  void startWriting();
  void end(const AnimationOutcome& outcome);

  std::vector<RunRecord> records_;  // the copies the views point into
  std::vector<RunView> views_;
  AnimationSettings settings_;
  std::optional<AnimationPlan> plan_;
  std::unique_ptr<AnimationRenderer> renderer_;  // drawing, on the GUI thread
  std::shared_ptr<Shared> shared_;               // the frames handed over to the writer
  std::uint64_t generation_ = 0;
  bool running_ = false, stopping_ = false;
  std::int64_t total_ = 0;
  BackgroundJob writer_;  // last: stopped and joined before the rest goes
};

}  // namespace fpi::ui
