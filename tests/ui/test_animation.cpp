// The animations of ui/animation.h, offscreen: how many frames a run's duration, the
// speed and the frame rate give, the GIF read back with giflib's own decoder (frames,
// delays, loop, size), frames that grow with the run on fixed axes, a stop that leaves a
// shorter valid file or none, refused values, and the MP4 read back with libavformat.

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>

#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>

#include <qcustomplot.h>

#include "core/presets.h"
#include "core/run.h"
#include "gif_reader.h"
#include "ui/animation.h"
#include "ui/plot_choice.h"

#ifdef FPI_TEST_FFMPEG
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}
#endif

namespace fpi::ui {
namespace {

// The paper's adaptive run, cut to `duration_s`, with every row recorded.
RunRecord paperRun(double duration_s) {
  RunRecord r;
  r.scenario = scenarioFromJson(presetJson("paper-L5-adaptive"));
  r.scenario.duration_s = duration_s;
  r.outcome = runScenario(r.scenario, [&](const Sample& row) { r.recording.append(row); }).outcome;
  return r;
}

AnimationSettings small(std::vector<Figure> plots, int fps, double speed) {
  AnimationSettings s;
  s.plots = std::move(plots);
  s.fps = fps;
  s.speed = speed;
  s.maxWidth = 481;  // made even: 480
  s.maxHeight = 270;
  return s;
}

int nonWhite(const QImage& image) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) n += (image.pixel(x, y) & 0xFFFFFFu) != 0xFFFFFFu;
  return n;
}

QStringList leftovers(const QString& dir) {
  return QDir(dir).entryList({QStringLiteral("*.part*")}, QDir::Files | QDir::Hidden);
}

TEST(Animation, FrameCountIsTheDurationTimesTheFrameRateOverTheSpeedRoundedUp) {
  EXPECT_EQ(animationFrameCount(2.0, 1.0, 10), 20);  // 2 s at 10 frames/s
  EXPECT_EQ(animationFrameCount(2.0, 4.0, 10), 5);   // four times faster: 0.5 s
  EXPECT_EQ(animationFrameCount(10.0, 1.0, 15), 150);
  EXPECT_EQ(animationFrameCount(1.0, 0.7, 15), 22);   // 21.43 frames: the last one partly shown
  EXPECT_EQ(animationFrameCount(0.3, 0.1, 10), 30);   // 0.3 · 10 / 0.1 = 30 (29.999… in doubles)
  EXPECT_EQ(animationFrameCount(0.001, 1.0, 25), 1);  // never none
  // Frame k shows the run up to (k + 1) · speed / fps; the last the whole run.
  EXPECT_DOUBLE_EQ(animationFrameTime(0, 2.0, 1.0, 10), 0.1);
  EXPECT_DOUBLE_EQ(animationFrameTime(21, 1.0, 0.7, 15), 1.0);
  EXPECT_EQ(animationGrid(1), QSize(1, 1));
  EXPECT_EQ(animationGrid(2), QSize(2, 1));
  EXPECT_EQ(animationGrid(3), QSize(2, 2));
  EXPECT_EQ(animationGrid(6), QSize(3, 2));
}

TEST(Animation, PlotListsNameFiguresOrAllAndRefuseWhatIsNoFigure) {
  const auto two = parseFigureList(QStringLiteral("trajectory,phase"));
  ASSERT_TRUE(two);
  EXPECT_EQ(*two, (std::vector<Figure>{Figure::Trajectory, Figure::Phase}));
  const auto spaced = parseFigureList(QStringLiteral(" Error , control"));
  ASSERT_TRUE(spaced);
  EXPECT_EQ(*spaced, (std::vector<Figure>{Figure::Error, Figure::Control}));
  const auto all = parseFigureList(QStringLiteral("all"));
  ASSERT_TRUE(all);
  EXPECT_EQ(all->size(), 6u);
  EXPECT_EQ(figureListText(*all), QStringLiteral("trajectory,phase,accelerations,control,rotation,error"));
  QString error;
  EXPECT_FALSE(parseFigureList(QStringLiteral("trajectory,foo"), &error));
  EXPECT_TRUE(error.contains(QStringLiteral("'foo'")) && error.contains(QStringLiteral("rotation"))) << error.toStdString();
  EXPECT_FALSE(parseFigureList(QStringLiteral("phase,phase"), &error));
  EXPECT_FALSE(parseFigureList(QStringLiteral("all,error"), &error));
  EXPECT_FALSE(parseFigureList(QStringLiteral(""), &error));
  EXPECT_FALSE(parseFigureList(QStringLiteral("trajectory,"), &error));
}

// 2 s at 10 frames/s and speed 1: 20 frames of 10 cs, looping, 480 × 270; each frame
// shows more of the run than the one before, the last all of it.
TEST(Animation, GifHasTheFramesDelaysAndSizeOfItsSettings) {
  QTemporaryDir dir;
  const RunRecord run = paperRun(2.0);
  const QString path = dir.filePath(QStringLiteral("run.gif"));
  std::vector<std::int64_t> reported;
  const AnimationOutcome made =
      exportAnimation({RunView{&run, QStringLiteral("adaptive")}}, small({Figure::Trajectory, Figure::Phase}, 10, 1.0),
                      path, [&](std::int64_t done, std::int64_t total) {
                        reported.push_back(done);
                        EXPECT_EQ(total, 20);
                      });
  ASSERT_TRUE(made.ok) << made.error.toStdString();
  EXPECT_FALSE(made.stopped);
  EXPECT_EQ(made.frames, 20);
  EXPECT_EQ(reported.size(), 20u);
  EXPECT_EQ(reported.back(), 20);

  const auto gif = test::readGif(path.toStdString());
  ASSERT_TRUE(gif.ok) << gif.error;
  EXPECT_EQ(gif.width, 480);
  EXPECT_EQ(gif.height, 270);
  EXPECT_TRUE(gif.loops);
  ASSERT_EQ(gif.frames.size(), 20u);
  for (int d : gif.delaysCs) EXPECT_EQ(d, 10);
  for (std::size_t k = 0; k + 1 < gif.frames.size(); ++k)
    EXPECT_NE(gif.frames[k], gif.frames[k + 1]) << "frames " << k << " and " << k + 1 << " are the same";
  // The curves grow: the last frame has more ink than the first (the axes, grid and
  // labels are the same in both).
  EXPECT_GT(nonWhite(gif.frames.back()), nonWhite(gif.frames.front()) + 1000);
  // The palette keeps the figures' own colours exact: the grid's grey (215, 215, 215) and
  // the run's blue are there as drawn, not as a median cut's neighbour of them.
  int grid = 0, blue = 0;
  const QImage& last = gif.frames.back();
  for (int y = 0; y < last.height(); ++y)
    for (int x = 0; x < last.width(); ++x) {
      grid += (last.pixel(x, y) & 0xFFFFFFu) == 0xD7D7D7u;
      blue += (last.pixel(x, y) & 0xFFFFFFu) == (runColor(0).rgb() & 0xFFFFFFu);
    }
  EXPECT_GT(grid, 500);
  EXPECT_GT(blue, 20);
  EXPECT_TRUE(leftovers(dir.path()).isEmpty());
}

// At 15 frames/s a frame is 6⅔ cs: the delays alternate so that they add up to the
// animation's length, here 1 s / 0.5 = 2 s.
TEST(Animation, GifDelaysAddUpToTheDurationOverTheSpeed) {
  QTemporaryDir dir;
  const RunRecord run = paperRun(1.0);
  const QString path = dir.filePath(QStringLiteral("fast.gif"));
  const AnimationOutcome made = exportAnimation({RunView{&run, {}}}, small({Figure::Error}, 0, 0.5), path);
  ASSERT_TRUE(made.ok) << made.error.toStdString();
  EXPECT_EQ(made.fps, kDefaultGifFps);
  const auto gif = test::readGif(path.toStdString());
  ASSERT_TRUE(gif.ok) << gif.error;
  ASSERT_EQ(gif.frames.size(), 30u);  // 1 s · 15 / 0.5
  int sum = 0;
  for (int d : gif.delaysCs) {
    EXPECT_TRUE(d == 6 || d == 7) << d;
    sum += d;
  }
  EXPECT_EQ(sum, 200);
}

// The axes of every frame are those of the whole run's figure.
TEST(Animation, AxesKeepTheRangesOfTheWholeRun) {
  const RunRecord run = paperRun(2.0);
  QCustomPlot whole;
  whole.resize(480, 270);
  setupFigure(whole, Figure::Trajectory, {QString()});
  setFigureData(whole, Figure::Trajectory, 0, run);
  AnimationRenderer renderer({RunView{&run, {}}}, small({Figure::Trajectory}, 10, 1.0), 10);
  ASSERT_EQ(renderer.frameCount(), 20);
  for (int k = 0; k < 20; ++k) {
    renderer.nextFrame();
    EXPECT_EQ(renderer.plot(0).xAxis->range(), whole.xAxis->range()) << "frame " << k;
    EXPECT_EQ(renderer.plot(0).yAxis->range(), whole.yAxis->range()) << "frame " << k;
  }
  // The first frame shows 0.1 s of the run: the rows with t ≤ 0.1 s.
  AnimationRenderer first({RunView{&run, {}}}, small({Figure::Trajectory}, 10, 1.0), 10);
  first.nextFrame();
  const QCPGraph* q = first.plot(0).graph(0);
  ASSERT_GT(q->dataCount(), 0);
  EXPECT_LE((q->data()->constEnd() - 1)->key, 0.1 + 1e-12);
  EXPECT_GT((q->data()->constEnd() - 1)->key, 0.09);
}

// A stop after the third frame: a valid GIF of those three frames, renamed into place.
TEST(Animation, AStopKeepsTheFramesSoFarAsAValidShorterGif) {
  QTemporaryDir dir;
  const RunRecord run = paperRun(2.0);
  const QString path = dir.filePath(QStringLiteral("stopped.gif"));
  std::atomic<bool> stop{false};
  const AnimationOutcome made = exportAnimation(
      {RunView{&run, {}}}, small({Figure::Trajectory}, 10, 1.0), path,
      [&](std::int64_t done, std::int64_t) { stop = done >= 3; }, &stop);
  EXPECT_TRUE(made.ok);
  EXPECT_TRUE(made.stopped);
  EXPECT_EQ(made.frames, 3);
  EXPECT_EQ(made.total, 20);
  EXPECT_DOUBLE_EQ(made.shownUpTo_s, 0.3);
  const auto gif = test::readGif(path.toStdString());
  ASSERT_TRUE(gif.ok) << gif.error;
  EXPECT_EQ(gif.frames.size(), 3u);
  EXPECT_TRUE(leftovers(dir.path()).isEmpty());
}

// A stop before the first frame: no file at all, and an earlier file of the name stays.
TEST(Animation, AStopBeforeTheFirstFrameLeavesNoFile) {
  QTemporaryDir dir;
  const RunRecord run = paperRun(1.0);
  std::atomic<bool> stop{true};
  const QString path = dir.filePath(QStringLiteral("none.gif"));
  const AnimationOutcome made = exportAnimation({RunView{&run, {}}}, small({Figure::Phase}, 10, 1.0), path, {}, &stop);
  EXPECT_FALSE(made.ok);
  EXPECT_TRUE(made.stopped);
  EXPECT_EQ(made.frames, 0);
  EXPECT_FALSE(QFileInfo::exists(path));
  EXPECT_TRUE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).isEmpty());
}

TEST(Animation, BadValuesAreRefusedNamingThemAndWriteNothing) {
  QTemporaryDir dir;
  const RunRecord run = paperRun(1.0);
  const std::vector<RunView> runs{RunView{&run, {}}};
  struct Case {
    AnimationSettings settings;
    const char* file;
    const char* says;
  };
  AnimationSettings noPlots = small({}, 10, 1.0);
  const Case cases[] = {
      {small({Figure::Phase}, 51, 1.0), "a.gif", "frame rate"},
      {small({Figure::Phase}, -3, 1.0), "a.gif", "frame rate"},
      {small({Figure::Phase}, 10, 0.0), "a.gif", "speed"},
      {small({Figure::Phase}, 10, -1.0), "a.gif", "speed"},
      {small({Figure::Phase}, 10, std::nan("")), "a.gif", "speed"},
      {noPlots, "a.gif", "no plot"},
      {small({Figure::Phase}, 10, 1.0), "a.bmp", ".gif"},
      {small({Figure::Phase}, 50, 1e-4), "a.gif", "frames"},  // 500 000 frames
      {[] {
         AnimationSettings s = small({Figure::Phase}, 10, 1.0);
         s.maxWidth = 100;
         return s;
       }(),
       "a.gif", "size"},
  };
  for (const Case& c : cases) {
    const AnimationOutcome made = exportAnimation(runs, c.settings, dir.filePath(QString::fromLatin1(c.file)));
    EXPECT_FALSE(made.ok) << c.says;
    EXPECT_TRUE(made.error.contains(QString::fromLatin1(c.says))) << made.error.toStdString();
  }
  EXPECT_TRUE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).isEmpty());
  const AnimationOutcome missing =
      exportAnimation(runs, small({Figure::Phase}, 10, 1.0), dir.filePath(QStringLiteral("no/such/dir/a.gif")));
  EXPECT_FALSE(missing.ok);
  EXPECT_TRUE(missing.error.contains(QStringLiteral("does not exist"))) << missing.error.toStdString();
}

#ifdef FPI_TEST_FFMPEG
struct DecodedVideo {
  int width = 0, height = 0, pixelFormat = -1, packets = 0;
  std::vector<std::vector<uint8_t>> luma;  // the Y plane of each decoded frame
};

// The video stream of `path` decoded by libavformat and libavcodec.
DecodedVideo decodeVideo(const QString& path) {
  DecodedVideo out;
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, path.toLocal8Bit().constData(), nullptr, nullptr) != 0) return out;
  const int video = avformat_find_stream_info(format, nullptr) >= 0
                        ? av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0)
                        : -1;
  if (video < 0) {
    avformat_close_input(&format);
    return out;
  }
  const AVCodecParameters* par = format->streams[video]->codecpar;
  out.width = par->width;
  out.height = par->height;
  out.pixelFormat = par->format;
  const AVCodec* codec = avcodec_find_decoder(par->codec_id);
  AVCodecContext* decoder = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(decoder, par);
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  auto receive = [&] {
    while (avcodec_receive_frame(decoder, frame) == 0) {
      std::vector<uint8_t> y;
      for (int row = 0; row < frame->height; ++row)
        y.insert(y.end(), frame->data[0] + row * frame->linesize[0],
                 frame->data[0] + row * frame->linesize[0] + frame->width);
      out.luma.push_back(std::move(y));
    }
  };
  if (codec && avcodec_open2(decoder, codec, nullptr) == 0) {
    while (av_read_frame(format, packet) >= 0) {
      if (packet->stream_index == video) {
        ++out.packets;
        while (avcodec_send_packet(decoder, packet) == AVERROR(EAGAIN)) receive();  // make room
        receive();
      }
      av_packet_unref(packet);
    }
    avcodec_send_packet(decoder, nullptr);
    receive();
  }
  av_frame_free(&frame);
  av_packet_free(&packet);
  avcodec_free_context(&decoder);
  avformat_close_input(&format);
  return out;
}

// The MP4 read back: one video stream of the frame size, yuv420p, as many packets and
// decoded frames as the settings give, and frames that differ.
TEST(Animation, Mp4HoldsTheFramesOfItsSettings) {
  ASSERT_TRUE(mp4Available());
  QTemporaryDir dir;
  const RunRecord run = paperRun(2.0);
  const QString path = dir.filePath(QStringLiteral("run.mp4"));
  const AnimationOutcome made =
      exportAnimation({RunView{&run, {}}}, small({Figure::Trajectory, Figure::Control}, 10, 1.0), path);
  ASSERT_TRUE(made.ok) << made.error.toStdString();
  EXPECT_EQ(made.frames, 20);
  EXPECT_EQ(made.fps, 10);
  const DecodedVideo v = decodeVideo(path);
  EXPECT_EQ(v.width, 480);
  EXPECT_EQ(v.height, 270);
  EXPECT_EQ(v.pixelFormat, AV_PIX_FMT_YUV420P);
  EXPECT_EQ(v.packets, 20);
  ASSERT_EQ(v.luma.size(), 20u);
  EXPECT_NE(v.luma.front(), v.luma.back());
  EXPECT_NE(v.luma[9], v.luma[10]);
}

// A stop after four frames: the encoder is flushed and the file closed, a playable
// video of those four frames.
TEST(Animation, AStoppedMp4IsAValidShorterVideo) {
  QTemporaryDir dir;
  const RunRecord run = paperRun(2.0);
  const QString path = dir.filePath(QStringLiteral("stopped.mp4"));
  std::atomic<bool> stop{false};
  const AnimationOutcome made = exportAnimation(
      {RunView{&run, {}}}, small({Figure::Phase}, 0, 1.0), path,
      [&](std::int64_t done, std::int64_t) { stop = done >= 4; }, &stop);
  ASSERT_TRUE(made.ok) << made.error.toStdString();
  EXPECT_TRUE(made.stopped);
  EXPECT_EQ(made.fps, kDefaultMp4Fps);
  EXPECT_EQ(made.total, 50);  // 2 s at 25 frames/s
  EXPECT_EQ(made.frames, 4);
  EXPECT_EQ(decodeVideo(path).luma.size(), 4u);
  EXPECT_TRUE(leftovers(dir.path()).isEmpty());
}
#endif

}  // namespace
}  // namespace fpi::ui

namespace fpi::ui {
namespace {

// A run that diverges ends its animation where its rows end: the frames after the
// divergence would all be the same.
TEST(Animation, ADivergedRunIsAnimatedUpToItsLastRow) {
  RunRecord r;
  r.scenario = scenarioFromJson(presetJson("beyond-rfpt-L5-noise"));
  r.outcome = runScenario(r.scenario, [&](const Sample& row) { r.recording.append(row); }).outcome;
  ASSERT_EQ(r.outcome.status, RunStatus::Diverged);
  const double last = r.recording[Channel::t].back();
  ASSERT_LT(last, r.scenario.duration_s / 2);
  const std::vector<RunView> runs{RunView{&r, {}}};
  EXPECT_EQ(animationDuration(runs), last);
  QTemporaryDir dir;
  const AnimationOutcome made = exportAnimation(runs, small({Figure::Trajectory}, 20, 0.5), dir.filePath("d.gif"));
  ASSERT_TRUE(made.ok) << made.error.toStdString();
  EXPECT_EQ(made.frames, static_cast<std::int64_t>(std::ceil(last * 20 / 0.5 - 1e-9)));
  const auto gif = test::readGif(dir.filePath("d.gif").toStdString());
  ASSERT_TRUE(gif.ok) << gif.error;
  EXPECT_EQ(static_cast<std::int64_t>(gif.frames.size()), made.frames);
}

}  // namespace
}  // namespace fpi::ui
