// The command line of presentation mode: --presentation SCALE, --layout N, --plots LIST,
// --page N and --screenshot-size WxH, in the screenshot mode and refused when wrong.

#include <gtest/gtest.h>

#include <QColor>
#include <QImage>
#include <QSet>
#include <QTemporaryDir>

#include "cli_support.h"

namespace {

// How many distinct colours a band of rows holds: a blank image has one or two.
int colours(const QImage& image) {
  QSet<QRgb> seen;
  for (int y = 0; y < image.height(); y += 3)
    for (int x = 0; x < image.width(); x += 3) seen.insert(image.pixel(x, y));
  return static_cast<int>(seen.size());
}

}  // namespace

TEST(CliPresentation, ScreenshotTakesPresentationModeAtTheGivenSize) {
  QTemporaryDir tmp;
  const QString normal = tmp.filePath("normal.png"), shown = tmp.filePath("presentation.png");
  Result r = fpisim({"--screenshot", normal, "--screenshot-size", "1600x1000", "--preset", "paper-L5-adaptive"});
  ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
  r = fpisim({"--screenshot", shown, "--screenshot-size", "1600x1000", "--preset", "paper-L5-adaptive", "--presentation",
              "2", "--layout", "1", "--plots", "phase,error", "--page", "2"});
  ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
  const QImage a(normal), b(shown);
  ASSERT_FALSE(a.isNull());
  ASSERT_FALSE(b.isNull());
  EXPECT_EQ(a.size(), QSize(1600, 1000));
  EXPECT_EQ(b.size(), QSize(1600, 1000));
  EXPECT_GT(colours(b), 20);  // drawn, not blank
  EXPECT_NE(a, b);
}

TEST(CliPresentation, HelpNamesTheOptionsAndTheShortcuts) {
  const Result r = fpisim({"--help"});
  ASSERT_EQ(r.exitCode, 0);
  for (const char* text : {"--presentation <SCALE>", "--layout <N>", "--plots <LIST>", "--page <N>",
                           "--screenshot-size <WxH>", "trajectory, phase,",
                           "Ctrl+Z", "F11"})
    EXPECT_TRUE(r.out.contains(text)) << text;
}

struct BadPresentation {
  QStringList args;
  const char* mustMention;
};

class CliBadPresentation : public ::testing::TestWithParam<BadPresentation> {};

TEST_P(CliBadPresentation, IsRefusedWithStatusTwo) {
  QTemporaryDir tmp;
  QStringList args;
  for (QString a : GetParam().args) args << a.replace("@TMP@", tmp.path());
  const Result r = fpisim(args, tmp.path());
  EXPECT_EQ(r.exitCode, 2) << r.err.toStdString();
  EXPECT_TRUE(r.err.startsWith("fpisim: ")) << r.err.toStdString();
  EXPECT_EQ(r.err.trimmed().count('\n'), 0) << r.err.toStdString();
  EXPECT_TRUE(r.err.contains(GetParam().mustMention)) << r.err.toStdString();
  EXPECT_FALSE(QFileInfo::exists(tmp.filePath("s.png")));
}

INSTANTIATE_TEST_SUITE_P(
    Kinds, CliBadPresentation,
    ::testing::Values(
        BadPresentation{{"--screenshot", "@TMP@/s.png", "--presentation", "0.5"},
                        "--presentation must be a scale from 1 to 3, got '0.5'"},
        BadPresentation{{"--screenshot", "@TMP@/s.png", "--presentation", "big"}, "got 'big'"},
        BadPresentation{{"--screenshot", "@TMP@/s.png", "--presentation", "2", "--layout", "3"},
                        "--layout must be 1, 2, 4 or 6 plots to a screen, got '3'"},
        BadPresentation{{"--screenshot", "@TMP@/s.png", "--presentation", "2", "--plots", "phase,buffers"},
                        "unknown plot 'buffers' (valid: trajectory, phase"},
        BadPresentation{{"--screenshot", "@TMP@/s.png", "--presentation", "2", "--plots", "phase,,error"},
                        "empty plot name"},
        BadPresentation{{"--screenshot", "@TMP@/s.png", "--presentation", "2", "--plots", "phase,Phase"},
                        "plot 'phase' named twice"},
        BadPresentation{{"--screenshot", "@TMP@/s.png", "--presentation", "2", "--layout", "2", "--plots",
                         "phase,error,control", "--page", "3"},
                        "--page must be a page from 1 to 2 (3 plots, 2 to a screen), got '3'"},
        BadPresentation{{"--screenshot", "@TMP@/s.png", "--layout", "2"}, "--layout needs --presentation"},
        BadPresentation{{"--screenshot", "@TMP@/s.png", "--plots", "phase"}, "--plots needs --presentation"},
        BadPresentation{{"--headless", "--out", "@TMP@/out", "--presentation", "2"},
                        "--presentation is for the window and --screenshot, not --headless"},
        BadPresentation{{"--presentation", "2", "--screenshot-size", "800x600"}, "--screenshot-size needs --screenshot"},
        BadPresentation{{"--screenshot", "@TMP@/s.png", "--screenshot-size", "100x100"},
                        "--screenshot-size must be WxH with 200 <= W"}),
    [](const auto& info) { return "case" + std::to_string(info.index); });
