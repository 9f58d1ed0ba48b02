#include "ui/animation.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QPainter>
#include <QPixmap>

#include <qcustomplot.h>

#include "core/output_file.h"
#include "ui/animation_encoder.h"

namespace fpi::ui {
namespace {

// The context of this file's translations.
class Animation {
  Q_DECLARE_TR_FUNCTIONS(Animation)
};

// The width a figure needs so that no title, status line or legend row is cut off, and
// at least 360 pixels for the axes.
double layoutWidth(QCustomPlot& plot) {
  int widest = 360;
  for (QCPLayoutElement* e : plot.plotLayout()->elements(/*recursive=*/true))
    if (qobject_cast<QCPTextElement*>(e) || qobject_cast<QCPLegend*>(e))
      widest = std::max(widest, e->minimumOuterSizeHint().width() + 16);
  return widest;
}

// The colours a GIF keeps exact: the background, text and nominal, the grid and zero
// lines of the figures, and each run's main colour.
std::vector<QRgb> exactColours(std::size_t runs) {
  std::vector<QRgb> exact = {qRgb(255, 255, 255), nominalColor().rgb(), qRgb(215, 215, 215), qRgb(150, 150, 150)};
  for (std::size_t r = 0; r < std::min<std::size_t>(runs, 4); ++r) exact.push_back(runColor(static_cast<int>(r)).rgb());
  return exact;
}

}  // namespace

std::optional<AnimationFormat> animationFormatOf(const QString& path) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  if (suffix == QLatin1String("gif")) return AnimationFormat::Gif;
  if (suffix == QLatin1String("mp4")) return AnimationFormat::Mp4;
  return std::nullopt;
}

bool mp4Available() { return haveMp4Encoder(); }
QString mp4EncoderName() { return mp4Encoder(); }

int effectiveFps(const AnimationSettings& s, AnimationFormat format) {
  if (s.fps != 0) return s.fps;
  return format == AnimationFormat::Gif ? kDefaultGifFps : kDefaultMp4Fps;
}

double animationDuration(const std::vector<RunView>& runs) {
  double longest = 0;
  for (const RunView& r : runs) {
    if (!r.run) continue;
    const auto& t = r.run->recording[Channel::t];
    const double covered = r.run->outcome.status == RunStatus::Ok ? r.run->scenario.duration_s
                           : t.empty()                            ? 0.0
                                                                  : t.back();
    longest = std::max(longest, covered);
  }
  return longest;
}

std::int64_t animationFrameCount(double duration_s, double speed, int fps) {
  const double exact = duration_s * fps / speed;
  // 1e-9 of slack: 2 s · 10 fps / 1 is 20 frames even when the product rounds up.
  const double n = std::ceil(exact - 1e-9 * std::max(1.0, exact));
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(std::min(n, 9e18)));
}

double animationFrameTime(std::int64_t k, double duration_s, double speed, int fps) {
  return std::min(duration_s, static_cast<double>(k + 1) * speed / fps);
}

QSize animationGrid(int plots) {
  const int columns = plots <= 1 ? 1 : plots <= 4 ? 2 : 3;
  return QSize(columns, (std::max(plots, 1) + columns - 1) / columns);
}

QSize animationFrameSize(const AnimationSettings& s) { return QSize(s.maxWidth / 2 * 2, s.maxHeight / 2 * 2); }

std::optional<AnimationProblem> animationSettingsProblem(const AnimationSettings& s, AnimationFormat format,
                                                         double duration_s) {
  using F = AnimationProblem::Field;
  if (format == AnimationFormat::Mp4 && !mp4Available())
    return AnimationProblem{F::Format,
                            Animation::tr("MP4 needs FFmpeg's libraries, which this build of FPI Lab was made "
                                          "without; write a .gif")};
  if (s.plots.empty()) return AnimationProblem{F::Plots, Animation::tr("no plot chosen")};
  const int fps = effectiveFps(s, format);
  const int maxFps = format == AnimationFormat::Gif ? kMaxGifFps : kMaxFps;
  if (fps < 1 || fps > maxFps)
    return AnimationProblem{F::Fps, Animation::tr("the frame rate must be from 1 to %1 frames a second%2, got %3")
                                        .arg(maxFps)
                                        .arg(format == AnimationFormat::Gif ? Animation::tr(" for a GIF") : QString())
                                        .arg(fps)};
  if (!std::isfinite(s.speed) || s.speed <= 0 || s.speed > kMaxSpeed)
    return AnimationProblem{F::Speed,
                            Animation::tr("the speed (simulated seconds per second) must be above 0 and at most "
                                          "%1, got %2")
                                .arg(kMaxSpeed, 0, 'g')
                                .arg(s.speed, 0, 'g', 6)};
  if (s.maxWidth < kMinAnimationWidth || s.maxHeight < kMinAnimationHeight || s.maxWidth > kMaxAnimationWidth ||
      s.maxHeight > kMaxAnimationHeight)
    return AnimationProblem{F::Size, Animation::tr("the size must be from %1×%2 to %3×%4 pixels, got %5×%6")
                                         .arg(kMinAnimationWidth)
                                         .arg(kMinAnimationHeight)
                                         .arg(kMaxAnimationWidth)
                                         .arg(kMaxAnimationHeight)
                                         .arg(s.maxWidth)
                                         .arg(s.maxHeight)};
  const double frames = std::ceil(duration_s * fps / s.speed);
  if (frames > static_cast<double>(kMaxAnimationFrames))
    return AnimationProblem{F::Frames,
                            Animation::tr("%1 s at speed %2 and %3 frames a second would be %4 frames, more than "
                                          "%5: raise the speed or lower the frame rate")
                                .arg(duration_s, 0, 'g', 6)
                                .arg(s.speed, 0, 'g', 6)
                                .arg(fps)
                                .arg(frames, 0, 'f', 0)
                                .arg(kMaxAnimationFrames)};
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------

struct AnimationRenderer::Panel {
  QCustomPlot plot;
  Figure figure;
  QCPRange keys, values;  // of the whole run
  QRect cell;             // where the figure goes in the frame
  double scale = 1.0;     // of the figure's layout into the cell
  double penWidth = kLivePenWidth;
  std::vector<std::size_t> shownRows;  // per run, the rows already in the plot
};

AnimationRenderer::AnimationRenderer(const std::vector<RunView>& runs, const AnimationSettings& s, int fps)
    : runs_(runs), settings_(s), fps_(fps) {
  duration_ = animationDuration(runs_);
  for (const RunView& r : runs_) {
    auto partial = std::make_unique<RunRecord>();
    if (r.run) partial->scenario = r.run->scenario;
    partial_.push_back(std::move(partial));
  }
  frames_ = animationFrameCount(duration_, s.speed, fps);
  size_ = animationFrameSize(s);
  grid_ = animationGrid(static_cast<int>(s.plots.size()));
  std::vector<QString> labels;
  for (const RunView& r : runs_) labels.push_back(r.label);
  for (std::size_t i = 0; i < s.plots.size(); ++i) {
    auto panel = std::make_unique<Panel>();
    panel->figure = s.plots[i];
    const int col = static_cast<int>(i) % grid_.width(), row = static_cast<int>(i) / grid_.width();
    const int x0 = col * size_.width() / grid_.width(), x1 = (col + 1) * size_.width() / grid_.width();
    const int y0 = row * size_.height() / grid_.height(), y1 = (row + 1) * size_.height() / grid_.height();
    panel->cell = QRect(x0, y0, x1 - x0, y1 - y0);
    // The whole run first: its axis ranges are those of every frame, and its title and
    // legend the widest the figure gets.
    setupFigure(panel->plot, panel->figure, labels, kLivePenWidth);
    for (std::size_t r = 0; r < runs_.size(); ++r)
      if (runs_[r].run) setFigureData(panel->plot, panel->figure, static_cast<int>(r), *runs_[r].run);
    panel->scale = std::min(1.0, panel->cell.width() / layoutWidth(panel->plot));
    panel->plot.resize(qRound(panel->cell.width() / panel->scale), qRound(panel->cell.height() / panel->scale));
    // Pens as wide as the window's once the figure is scaled into its cell (the whole
    // run drawn again with them: it gives the GIF its palette).
    panel->penWidth = kLivePenWidth / panel->scale;
    if (panel->scale < 1.0) {
      setupFigure(panel->plot, panel->figure, labels, panel->penWidth);
      for (std::size_t r = 0; r < runs_.size(); ++r)
        if (runs_[r].run) setFigureData(panel->plot, panel->figure, static_cast<int>(r), *runs_[r].run);
    }
    panel->keys = panel->plot.xAxis->range();
    panel->values = panel->plot.yAxis->range();
    panels_.push_back(std::move(panel));
  }
  whole_ = compose();
  for (auto& panel : panels_) {
    setupFigure(panel->plot, panel->figure, labels, panel->penWidth);
    panel->shownRows.assign(runs_.size(), 0);
  }
}

AnimationRenderer::~AnimationRenderer() = default;

QCustomPlot& AnimationRenderer::plot(int i) { return panels_[static_cast<std::size_t>(i)]->plot; }

QImage AnimationRenderer::wholeRun() { return whole_; }

QImage AnimationRenderer::nextFrame() {
  const double t = animationFrameTime(next_, duration_, settings_.speed, fps_);
  const bool last = next_ + 1 >= frames_;
  ++next_;
  for (std::size_t r = 0; r < runs_.size(); ++r) {
    if (!runs_[r].run) continue;
    const RunRecord& full = *runs_[r].run;
    RunRecord& shown = *partial_[r];
    const auto& times = full.recording[Channel::t];
    const double slack = 1e-9 * std::max(1.0, std::abs(t));
    std::size_t n = shown.recording.size();
    while (n < times.size() && (last || times[n] <= t + slack)) shown.recording.append(full.recording.row(n++));
    if (n == times.size()) {
      shown.outcome = full.outcome;  // "completed", "diverged at …", "stopped at …"
    } else {
      shown.outcome = RunOutcome{};
      shown.outcome.status = RunStatus::Running;  // "running: t = … s of … s"
      shown.outcome.steps = static_cast<std::int64_t>(n);
    }
  }
  for (auto& panel : panels_) {
    for (std::size_t r = 0; r < runs_.size(); ++r) {
      if (!runs_[r].run) continue;
      appendFigureData(panel->plot, panel->figure, static_cast<int>(r), *partial_[r], panel->shownRows[r]);
      panel->shownRows[r] = partial_[r]->recording.size();
    }
    panel->plot.xAxis->setRange(panel->keys);
    panel->plot.yAxis->setRange(panel->values);
  }
  return compose();
}

QImage AnimationRenderer::compose() {
  QImage frame(size_, QImage::Format_RGB32);
  frame.fill(Qt::white);
  QPainter painter(&frame);
  for (auto& panel : panels_) {
    // A figure narrower than its title and legend need is laid out wider and scaled down
    // into its cell, so that nothing is cut off (the text gets smaller instead).
    const QPixmap drawn = panel->plot.toPixmap(panel->plot.width(), panel->plot.height(), panel->scale);
    painter.drawPixmap(panel->cell.topLeft(), drawn, QRect(QPoint(0, 0), panel->cell.size()));
  }
  painter.end();
  return frame;
}

// ---------------------------------------------------------------------------------------

std::variant<AnimationPlan, AnimationOutcome> planAnimation(const std::vector<RunView>& runs,
                                                            const AnimationSettings& s, const QString& path) {
  AnimationOutcome refused;
  const QString shown = QDir::toNativeSeparators(path);
  auto fail = [&](const QString& why) {
    refused.ok = false;
    refused.error = Animation::tr("cannot write '%1': %2").arg(shown, why);
    return refused;
  };
  const auto format = animationFormatOf(path);
  if (!format) return fail(Animation::tr("an animation is a .gif or an .mp4 file"));
  if (!qobject_cast<QApplication*>(QCoreApplication::instance()))
    return fail(Animation::tr("drawing needs a QApplication"));
  const double duration = animationDuration(runs);
  if (duration <= 0) return fail(Animation::tr("there is no run to animate"));
  if (const auto problem = animationSettingsProblem(s, *format, duration)) return fail(problem->message);
  const QFileInfo target(path);
  if (!target.absoluteDir().exists())
    return fail(
        Animation::tr("the directory '%1' does not exist").arg(QDir::toNativeSeparators(target.absolutePath())));
  if (target.isDir()) return fail(Animation::tr("it is a directory"));

  AnimationPlan plan;
  plan.format = *format;
  plan.fps = effectiveFps(s, *format);
  plan.duration_s = duration;
  plan.shownPath = shown;
  plan.target = std::filesystem::path(QFile::encodeName(target.absoluteFilePath()).toStdString());
  plan.part = temporaryNameFor(plan.target);
  return plan;
}

AnimationFile::AnimationFile(const AnimationPlan& plan, QSize frameSize, const QImage& wholeRun, std::size_t runs)
    : target_(plan.target), part_(plan.part) {
  try {
    encoder_ = plan.format == AnimationFormat::Gif
                   ? openGifEncoder(part_, frameSize, plan.fps, wholeRun, exactColours(runs))
                   : openMp4Encoder(part_, frameSize, plan.fps);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(part_, ec);
    throw;
  }
}

AnimationFile::~AnimationFile() {
  encoder_.reset();
  if (committed_) return;
  std::error_code ec;
  std::filesystem::remove(part_, ec);
}

void AnimationFile::add(const QImage& frame) { encoder_->add(frame); }

void AnimationFile::commit() {
  encoder_->finish();
  encoder_.reset();
  std::error_code ec;
  std::filesystem::rename(part_, target_, ec);
  if (ec) throw OutputError("cannot write '" + part_.string() + "': " + ec.message());
  committed_ = true;
}

QString animationErrorText(const AnimationPlan& plan, const std::exception& e) {
  // The encoders name the file they write, the hidden temporary: name the one asked for.
  QString why = QString::fromStdString(e.what());
  const QString prefix = QStringLiteral("cannot write '%1': ").arg(QString::fromStdString(plan.part.string()));
  if (why.startsWith(prefix)) return Animation::tr("cannot write '%1': %2").arg(plan.shownPath, why.mid(prefix.size()));
  return why.replace(QString::fromStdString(plan.part.string()), plan.shownPath);
}

AnimationOutcome exportAnimation(const std::vector<RunView>& runs, const AnimationSettings& s, const QString& path,
                                 const AnimationProgress& progress, const std::atomic<bool>* stop) {
  auto planned = planAnimation(runs, s, path);
  if (auto* refused = std::get_if<AnimationOutcome>(&planned)) return *refused;
  const AnimationPlan& plan = std::get<AnimationPlan>(planned);
  AnimationOutcome out;
  out.fps = plan.fps;
  try {
    AnimationRenderer renderer(runs, s, out.fps);
    out.total = renderer.frameCount();
    out.size = renderer.frameSize();
    AnimationFile file(plan, out.size, renderer.wholeRun(), runs.size());
    for (std::int64_t k = 0; k < out.total; ++k) {
      if (stop && stop->load()) {
        out.stopped = true;
        break;
      }
      file.add(renderer.nextFrame());
      out.frames = k + 1;
      out.shownUpTo_s = animationFrameTime(k, plan.duration_s, s.speed, out.fps);
      if (progress) progress(out.frames, out.total);
    }
    if (out.frames == 0) return out;  // stopped before the first frame: no file
    file.commit();
  } catch (const OutputError& e) {
    out.ok = false;
    out.error = animationErrorText(plan, e);
    return out;
  }
  out.ok = true;
  return out;
}

}  // namespace fpi::ui
