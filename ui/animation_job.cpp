#include "ui/animation_job.h"

#include <condition_variable>
#include <deque>
#include <mutex>
#include <utility>

#include "core/output_file.h"

namespace fpi::ui {
namespace {

// Frames drawn but not yet written, at most: enough for drawing and encoding to overlap,
// few enough that a stop is written at once (a frame of 3840 × 2160 is 33 MB).
constexpr std::size_t kFramesAhead = 3;

}  // namespace

struct AnimationJob::Shared {
  std::mutex mutex;
  std::condition_variable_any changed;
  std::deque<QImage> frames;   // drawn, not yet written
  bool last = false;           // no more frames will come
  bool drawerWaits = false;    // the GUI thread waits for room in `frames`
  bool failed = false;         // the writer gave up: draw no more
  AnimationOutcome outcome;    // the writer's, read once its end is delivered
};

AnimationJob::AnimationJob(QObject* parent) : QObject(parent) {}

AnimationJob::~AnimationJob() { abandon(); }

std::int64_t AnimationJob::framesWritten() const {
  return static_cast<std::int64_t>(writer_.fraction() * static_cast<double>(total_) + 0.5);
}

void AnimationJob::abandon() {
  ++generation_;      // drops the drawing already scheduled
  writer_.wait();     // the writer sees its stop token: the temporary goes, no end is delivered
  renderer_.reset();  // before the records its views point into
  shared_.reset();
  running_ = stopping_ = false;
}

void AnimationJob::start(const std::vector<RunView>& runs, const AnimationSettings& s, const QString& path) {
  abandon();
  records_.clear();
  views_.clear();
  records_.reserve(runs.size());
  for (const RunView& r : runs) records_.push_back(r.run ? *r.run : RunRecord{});
  for (std::size_t i = 0; i < runs.size(); ++i) views_.push_back({runs[i].run ? &records_[i] : nullptr, runs[i].label});
  settings_ = s;
  total_ = 0;
  running_ = true;
  const std::uint64_t generation = generation_;
  auto planned = planAnimation(views_, s, path);
  if (auto* refused = std::get_if<AnimationOutcome>(&planned)) {
    QMetaObject::invokeMethod(
        this,
        [this, generation, outcome = *refused] {
          if (generation == generation_) end(outcome);
        },
        Qt::QueuedConnection);
    return;
  }
  plan_ = std::get<AnimationPlan>(planned);
  shared_ = std::make_shared<Shared>();
  scheduleDrawing();
}

void AnimationJob::stop() {
  if (!running_) return;
  stopping_ = true;
  if (!shared_ || !renderer_) return;  // the drawing scheduled ends it
  {
    std::lock_guard lock(shared_->mutex);
    shared_->last = true;
  }
  shared_->changed.notify_all();
}

void AnimationJob::scheduleDrawing() {
  QMetaObject::invokeMethod(
      this, [this, generation = generation_] { drawMore(generation); }, Qt::QueuedConnection);
}

// One slice of the GUI thread's work: the renderer (which draws the whole run once), or one
// frame. Then back to the event loop.
void AnimationJob::drawMore(std::uint64_t generation) {
  if (generation != generation_ || !running_ || !shared_) return;
  if (!renderer_) {
    if (stopping_) {  // before the first frame: no file
      AnimationOutcome out;
      out.stopped = true;
      out.fps = plan_->fps;
      end(out);
      return;
    }
    renderer_ = std::make_unique<AnimationRenderer>(views_, settings_, plan_->fps);
    total_ = renderer_->frameCount();
    startWriting();
    scheduleDrawing();
    return;
  }
  {
    std::lock_guard lock(shared_->mutex);
    if (shared_->failed || shared_->last) return;
    if (stopping_ || renderer_->framesDrawn() >= total_) {
      shared_->last = true;
      shared_->changed.notify_all();
      return;
    }
    if (shared_->frames.size() >= kFramesAhead) {
      shared_->drawerWaits = true;  // the writer schedules the drawing when it takes a frame
      return;
    }
  }
  QImage frame = renderer_->nextFrame();
  {
    std::lock_guard lock(shared_->mutex);
    shared_->frames.push_back(std::move(frame));
  }
  shared_->changed.notify_all();
  scheduleDrawing();
}

void AnimationJob::startWriting() {
  AnimationOutcome first;
  first.fps = plan_->fps;
  first.total = total_;
  first.size = renderer_->frameSize();
  const std::uint64_t generation = generation_;
  writer_.start(
      this,
      [this, shared = shared_, plan = *plan_, whole = renderer_->wholeRun(), runs = views_.size(),
       speed = settings_.speed, first, generation](std::stop_token stop, BackgroundJob::Progress& progress) {
        AnimationOutcome out = first;
        progress.total = out.total;
        try {
          AnimationFile file(plan, out.size, whole, runs);
          for (;;) {
            QImage frame;
            bool wake = false;
            {
              std::unique_lock lock(shared->mutex);
              shared->changed.wait(lock, stop, [&] { return !shared->frames.empty() || shared->last; });
              if (stop.stop_requested()) return;  // abandoned: the file removes its temporary
              if (shared->frames.empty()) break;  // the last frame is written
              frame = std::move(shared->frames.front());
              shared->frames.pop_front();
              wake = std::exchange(shared->drawerWaits, false);
            }
            // The job is alive while this thread runs (its destructor joins it first).
            if (wake)
              QMetaObject::invokeMethod(
                  this, [this, generation] { drawMore(generation); }, Qt::QueuedConnection);
            file.add(frame);
            ++out.frames;
            out.shownUpTo_s = animationFrameTime(out.frames - 1, plan.duration_s, speed, plan.fps);
            progress.done = out.frames;
          }
          out.stopped = out.frames < out.total;
          if (out.frames > 0) {
            file.commit();
            out.ok = true;
          }
        } catch (const std::exception& e) {  // OutputError, or no memory for a frame
          out.ok = false;
          out.error = animationErrorText(plan, e);
        }
        std::lock_guard lock(shared->mutex);
        shared->failed = !out.error.isEmpty();
        shared->outcome = out;
      },
      [this] {
        AnimationOutcome out;
        {
          std::lock_guard lock(shared_->mutex);
          out = shared_->outcome;
        }
        end(out);
      });
}

void AnimationJob::end(const AnimationOutcome& outcome) {
  running_ = stopping_ = false;
  renderer_.reset();  // its plots are large; the records stay until the next start
  shared_.reset();
  emit finished(outcome);
}

}  // namespace fpi::ui
