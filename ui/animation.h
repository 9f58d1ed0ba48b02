#pragma once
// Animations of a run for slides: the figures of ui/figures.h drawn for the rows up to
// each frame's time, composed into one frame (a grid), written as an animated GIF
// (giflib) or, when FPI Lab was built with FFmpeg's libraries, as an MP4 video.
//
// Frame k (0-based) of n = ceil(T · fps / speed) frames (T: animationDuration) shows the run up to
// t = min(T, (k + 1) · speed / fps): the animation lasts T / speed seconds, the last
// frame shows the whole run. The axes keep the ranges of the whole run, so they do not
// jump while the curves grow.
//
// The file is written under a temporary name in its directory and renamed when complete.
// A stop request ends the export after the frame in hand: the frames so far are then
// written as a shorter, valid animation (no file at all when no frame was made).
//
// The drawing here draws widgets: call it from the GUI thread with a QApplication alive.
// Only AnimationFile, which encodes and writes, may be used on another thread.

#include <atomic>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <variant>
#include <vector>

#include <QImage>
#include <QSize>
#include <QString>

#include "ui/figures.h"

class QCustomPlot;

namespace fpi::ui {

class FrameEncoder;

enum class AnimationFormat { Gif, Mp4 };

// What an animation shows and how fast.
struct AnimationSettings {
  std::vector<Figure> plots = {Figure::Trajectory, Figure::Phase};
  int fps = 0;                          // frames per second; 0: the format's default
  double speed = 1.0;                   // simulated seconds per second of the animation
  int maxWidth = 960, maxHeight = 540;  // the frame is at most this size (pixels)
};

inline constexpr int kDefaultGifFps = 15;
inline constexpr int kDefaultMp4Fps = 25;
inline constexpr int kMaxFps = 60;
// GIF delays are centiseconds, and viewers slow delays under 2 cs down to 10 cs.
inline constexpr int kMaxGifFps = 50;
inline constexpr double kMaxSpeed = 1e6;
inline constexpr int kMinAnimationWidth = 160, kMinAnimationHeight = 120;
inline constexpr int kMaxAnimationWidth = 3840, kMaxAnimationHeight = 2160;
inline constexpr std::int64_t kMaxAnimationFrames = 20000;

// The format of `path` by its extension (".gif", ".mp4", case-insensitive), if known.
std::optional<AnimationFormat> animationFormatOf(const QString& path);
// Whether this build writes MP4 (FFmpeg's libraries were found when it was configured).
bool mp4Available();
// The name of the video encoder MP4 uses ("libx264", "mpeg4"), empty without FFmpeg.
QString mp4EncoderName();

int effectiveFps(const AnimationSettings& s, AnimationFormat format);
// The simulated time an animation of `runs` covers, T: the scenario's duration for a run
// that completed; the time of its last row for one that diverged or was stopped (the
// frames after it would all be the same); the longest of the runs.
double animationDuration(const std::vector<RunView>& runs);
// ceil(duration · fps / speed), at least 1.
std::int64_t animationFrameCount(double duration_s, double speed, int fps);
// The time up to which frame `k` shows the run.
double animationFrameTime(std::int64_t k, double duration_s, double speed, int fps);
// The frame size for `plots` figures within maxWidth × maxHeight: that size, made even
// (as the video encoders need).
QSize animationFrameSize(const AnimationSettings& s);
// The grid of `plots` figures: columns × rows.
QSize animationGrid(int plots);

// Why the settings cannot make an animation of a run of `duration_s` in `format`: the
// value at fault and one line saying why (with the value), or nothing when they can.
struct AnimationProblem {
  enum class Field { Format, Plots, Fps, Speed, Size, Frames } field;
  QString message;
};
std::optional<AnimationProblem> animationSettingsProblem(const AnimationSettings& s, AnimationFormat format,
                                                         double duration_s);

// Draws the frames of an animation one after the other.
class AnimationRenderer {
 public:
  // `runs` must outlive the renderer; the settings must be valid for `fps`.
  AnimationRenderer(const std::vector<RunView>& runs, const AnimationSettings& s, int fps);
  ~AnimationRenderer();
  AnimationRenderer(const AnimationRenderer&) = delete;
  AnimationRenderer& operator=(const AnimationRenderer&) = delete;

  std::int64_t frameCount() const { return frames_; }
  QSize frameSize() const { return size_; }
  double duration() const { return duration_; }
  // The next frame (frames come in order), as a QImage::Format_RGB32 image.
  QImage nextFrame();
  std::int64_t framesDrawn() const { return next_; }
  // The whole run as the last frame shows it (also before any frame was drawn).
  QImage wholeRun();
  // The plot of the i-th chosen figure, as the last frame left it (for tests).
  QCustomPlot& plot(int i);

 private:
  struct Panel;
  QImage compose();
  std::vector<RunView> runs_;
  std::vector<std::unique_ptr<RunRecord>> partial_;  // the rows up to the current frame
  std::vector<std::unique_ptr<Panel>> panels_;
  AnimationSettings settings_;
  int fps_;
  double duration_ = 0;
  std::int64_t frames_ = 0, next_ = 0;
  QSize size_, grid_;
  QImage whole_;
};

struct AnimationOutcome {
  bool ok = false;          // a file was written (also a shorter one after a stop)
  bool stopped = false;     // a stop request ended it early
  std::int64_t frames = 0;  // frames written
  std::int64_t total = 0;   // frames of the whole animation
  double shownUpTo_s = 0;   // the time of the last frame written
  QSize size;
  int fps = 0;
  QString error;  // why it failed (naming the path)
};

// Called after each frame with the frames done and the total.
using AnimationProgress = std::function<void(std::int64_t done, std::int64_t total)>;

// What an export checks before it draws anything, and then knows: the format, the frame
// rate, the duration and the file, written under a temporary name beside it.
struct AnimationPlan {
  AnimationFormat format = AnimationFormat::Gif;
  int fps = 0;
  double duration_s = 0;
  QString shownPath;                     // the path asked for, as the messages name it
  std::filesystem::path target, part;    // that file, and the temporary written first
};

// The plan of an animation of `runs` to `path`, or the outcome of its refusal (error set;
// nothing is written).
std::variant<AnimationPlan, AnimationOutcome> planAnimation(const std::vector<RunView>& runs,
                                                            const AnimationSettings& s, const QString& path);

// The file of an animation while its frames come: the encoder writes the plan's temporary;
// commit() ends it and renames it into place; without a commit the temporary is removed.
// It draws nothing, so it may live on another thread than the GUI's. The constructor, add
// and commit throw OutputError (animationErrorText makes the message).
class AnimationFile {
 public:
  // `frameSize` is AnimationRenderer::frameSize(); `wholeRun` (AnimationRenderer::wholeRun)
  // gives a GIF its palette, in which the colours of the first `runs` runs stay exact.
  AnimationFile(const AnimationPlan& plan, QSize frameSize, const QImage& wholeRun, std::size_t runs);
  ~AnimationFile();
  AnimationFile(const AnimationFile&) = delete;
  AnimationFile& operator=(const AnimationFile&) = delete;

  void add(const QImage& frame);
  // Ends the file and renames it into place.
  void commit();

 private:
  std::filesystem::path target_, part_;
  std::unique_ptr<FrameEncoder> encoder_;
  bool committed_ = false;
};

// The message of an OutputError thrown while writing the plan's file, naming the path asked
// for rather than the temporary.
QString animationErrorText(const AnimationPlan& plan, const std::exception& e);

// Writes the animation of `runs` (overlaid as the figures overlay them) to `path`, in
// the format of its extension, drawing and encoding each frame in turn on the calling
// (GUI) thread. The window's export (ui/animation_job.h) gives the same bytes.
AnimationOutcome exportAnimation(const std::vector<RunView>& runs, const AnimationSettings& s, const QString& path,
                                 const AnimationProgress& progress = {}, const std::atomic<bool>* stop = nullptr);

}  // namespace fpi::ui
