// fpisim --headless --animate: the frames a run's duration, --speed and --fps give, read
// back with giflib's decoder; bad values refused with exit status 2 naming the option;
// Ctrl+C while the frames are drawn keeps a shorter valid GIF, while the run computes
// leaves none.

#include <gtest/gtest.h>

#include <csignal>

#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>

#include "../ui/gif_reader.h"
#include "cli_support.h"

namespace {

const QStringList kShortRun = {"--headless", "--preset", "paper-L5-adaptive", "--set", "duration_s=2"};

QStringList filesIn(const QString& dir) { return QDir(dir).entryList(QDir::Files | QDir::Hidden); }

// 2 s at --speed 2 and --fps 10: 1 s of animation, 10 frames of 10 cs, within
// --animate-size; without --out nothing else is written.
TEST(CliAnimate, WritesTheFramesThatDurationSpeedAndFpsGive) {
  QTemporaryDir tmp;
  const QString gif = tmp.filePath("run.gif");
  const Result r = fpisim(kShortRun + QStringList{"--animate", gif, "--fps", "10", "--speed", "2", "--animate-size",
                                                  "320x240", "--plots", "trajectory,error,control"});
  ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
  EXPECT_TRUE(r.out.contains("animation: 10 frames of 320x240 at 10 frames/s")) << r.out.toStdString();
  const auto decoded = fpi::test::readGif(gif.toStdString());
  ASSERT_TRUE(decoded.ok) << decoded.error;
  EXPECT_EQ(decoded.width, 320);
  EXPECT_EQ(decoded.height, 240);
  ASSERT_EQ(decoded.frames.size(), 10u);
  for (int d : decoded.delaysCs) EXPECT_EQ(d, 10);
  EXPECT_NE(decoded.frames[0], decoded.frames[9]);
  EXPECT_EQ(filesIn(tmp.path()), QStringList{"run.gif"});
}

// With --out the run's usual outputs come too.
TEST(CliAnimate, WithOutTheRunsOutputsAreWrittenToo) {
  QTemporaryDir tmp;
  const QString gif = tmp.filePath("run.gif");
  const Result r = fpisim(kShortRun + QStringList{"--out", tmp.filePath("out"), "--formats", "json", "--animate", gif,
                                                  "--speed", "4", "--animate-size", "200x150"});
  ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
  EXPECT_EQ(readJson(tmp.filePath("out/metrics.json"))["status"], "ok");
  const auto decoded = fpi::test::readGif(gif.toStdString());
  ASSERT_TRUE(decoded.ok) << decoded.error;
  EXPECT_EQ(decoded.frames.size(), 8u);  // 2 s · 15 frames/s (the GIF default) / 4
}

TEST(CliAnimate, BadValuesAreRefusedWithStatusTwoNamingTheOption) {
  QTemporaryDir tmp;
  const QString gif = tmp.filePath("a.gif");
  const struct {
    QStringList args;
    const char* says;
  } cases[] = {
      {{"--animate", gif, "--fps", "0"}, "--fps"},
      {{"--animate", gif, "--fps", "ten"}, "--fps"},
      {{"--animate", gif, "--fps", "51"}, "--fps"},
      {{"--animate", gif, "--speed", "-1"}, "--speed"},
      {{"--animate", gif, "--speed", "0"}, "--speed"},
      {{"--animate", gif, "--speed", "fast"}, "--speed"},
      {{"--animate", gif, "--plots", "trajectory,orbit"}, "--plots"},
      {{"--animate", gif, "--plots", ""}, "--plots"},
      {{"--animate", gif, "--animate-size", "100x100"}, "--animate-size"},
      {{"--animate", gif, "--animate-size", "big"}, "--animate-size"},
      {{"--animate", tmp.filePath("a.bmp")}, "--animate"},
      {{"--animate", tmp.filePath("missing/a.gif")}, "--animate"},
      {{"--animate", gif, "--speed", "0.0001", "--fps", "50"}, "--speed and --fps"},
      {{"--animate", gif, "--sweep", "controller.lambda_a=0.1,0.2"}, "--sweep"},
      {{"--animate", gif, "--compare"}, "--compare"},
      {{"--animate", gif, "--formats", "csv"}, "--formats needs --out"},
      {{"--fps", "10", "--out", tmp.filePath("o")}, "--fps needs --animate"},
  };
  for (const auto& c : cases) {
    const Result r = fpisim(kShortRun + c.args);
    EXPECT_EQ(r.exitCode, 2) << c.args.join(' ').toStdString();
    EXPECT_TRUE(r.err.startsWith("fpisim: ") && r.err.contains(c.says))
        << c.args.join(' ').toStdString() << ": " << r.err.toStdString();
    EXPECT_EQ(r.err.count('\n'), 1) << r.err.toStdString();
  }
  const Result window = fpisim({"--animate", gif});
  EXPECT_EQ(window.exitCode, 2);
  EXPECT_TRUE(window.err.contains("--animate needs --headless")) << window.err.toStdString();
  EXPECT_TRUE(filesIn(tmp.path()).isEmpty()) << filesIn(tmp.path()).join(' ').toStdString();
}


// Ctrl+C after the first progress line of the frames: the frames drawn so far are a
// valid, shorter GIF in place, and no temporary file is left.
TEST(CliAnimate, InterruptWhileDrawingKeepsTheFramesSoFarAsAValidGif) {
  QTemporaryDir tmp;
  const QString gif = tmp.filePath("long.gif");
  // 200 s at 50 frames/s: 10 000 frames, far more than are drawn before the signal.
  Background run({"--headless", "--preset", "paper-L5-adaptive", "--set", "duration_s=200", "--animate", gif, "--fps",
                  "50", "--animate-size", "320x240"});
  ASSERT_TRUE(run.waitFor("animation: ")) << run.err.toStdString();
  EXPECT_EQ(run.finish(SIGINT), 1) << run.err.toStdString();
  const QStringList lines = run.err.split('\n', Qt::SkipEmptyParts);
  ASSERT_FALSE(lines.isEmpty());
  const QRegularExpression said(
      R"(^fpisim: interrupted: the first (\d+) of 10000 frames \(t = 0 to [0-9.]+ s\) are written to )");
  const auto m = said.match(lines.last());
  ASSERT_TRUE(m.hasMatch()) << run.err.toStdString();
  const auto decoded = fpi::test::readGif(gif.toStdString());
  ASSERT_TRUE(decoded.ok) << decoded.error;
  EXPECT_EQ(static_cast<qsizetype>(decoded.frames.size()), m.captured(1).toLongLong());
  EXPECT_GT(decoded.frames.size(), 0u);
  EXPECT_LT(decoded.frames.size(), 10000u);
  EXPECT_EQ(filesIn(tmp.path()), QStringList{"long.gif"});
}

// Ctrl+C while the run still computes: no animation at all (and no temporary file).
TEST(CliAnimate, InterruptWhileTheRunComputesWritesNoAnimation) {
  QTemporaryDir tmp;
  const QString gif = tmp.filePath("never.gif");
  // 10⁴ Euler substeps a cycle: some 30 µs a cycle, 10⁶ cycles.
  Background run({"--headless", "--set", "duration_s=1000", "--set", "plant.substeps=10000", "--animate", gif});
  ASSERT_TRUE(run.waitFor("")) << run.err.toStdString();  // the first progress line (cycles)
  EXPECT_EQ(run.finish(SIGINT), 1) << run.err.toStdString();
  EXPECT_TRUE(run.err.contains("no animation written")) << run.err.toStdString();
  EXPECT_TRUE(filesIn(tmp.path()).isEmpty()) << filesIn(tmp.path()).join(' ').toStdString();
}

}  // namespace
