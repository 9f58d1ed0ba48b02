// The progress reporter of headless jobs (app/progress.h) and the check of a trajectory
// CSV's size before a run (app/output_size.h), against a clock and a disk of the test's.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "app/output_size.h"
#include "app/progress.h"

namespace fpi::app {
namespace {

// What a Progress wrote, through a stream in memory.
struct Captured {
  char* buffer = nullptr;
  std::size_t size = 0;
  std::FILE* file = open_memstream(&buffer, &size);
  ~Captured() {
    std::fclose(file);
    std::free(buffer);
  }
  std::string text() {
    std::fflush(file);
    return std::string(buffer, size);
  }
};

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t begin = 0;
  for (std::size_t end; (end = text.find('\n', begin)) != std::string::npos; begin = end + 1)
    lines.push_back(text.substr(begin, end - begin));
  return lines;
}

TEST(Progress, DurationsRatesAndLinesReadAsTheIssueAsks) {
  EXPECT_EQ(formatDuration(0.4), "0 s");
  EXPECT_EQ(formatDuration(45), "45 s");
  EXPECT_EQ(formatDuration(172), "2 min 52 s");
  EXPECT_EQ(formatDuration(3 * 3600 + 5 * 60 + 20), "3 h 05 min");
  EXPECT_EQ(formatRate(5.1e6, "cycles"), "5.1 M cycles/s");
  EXPECT_EQ(formatRate(850e3, "cycles"), "850 k cycles/s");
  EXPECT_EQ(formatRate(12, "runs"), "12 runs/s");
  EXPECT_EQ(formatRate(0.4, "runs"), "0.4 runs/s");
  EXPECT_EQ(formatRate(2.5e9, "cycles"), "2.5 G cycles/s");
  // 120 M of 1000 M cycles in 23.53 s: 5.1 M cycles/s, 880 M left take 172.5 s.
  EXPECT_EQ(progressLine(120'000'000, 1'000'000'000, "cycles", 23.53),
            "12% (120000000 of 1000000000 cycles), 5.1 M cycles/s, 2 min 53 s left");
  EXPECT_EQ(progressLine(0, 10, "runs", 1.5), "0% (0 of 10 runs), time left unknown");
  EXPECT_EQ(progressLine(999, 1000, "runs", 10), "99% (999 of 1000 runs), 100 runs/s, 0 s left");
  EXPECT_EQ(progressLine(1000, 1000, "runs", 10), "100% (1000 of 1000 runs), 100 runs/s");
}

// Not a terminal: nothing in the first second, then at most one line a second.
TEST(Progress, LinesComeAfterTheFirstSecondAtMostOnceASecond) {
  Captured out;
  double now = 0;
  {
    Progress p(1000, "cycles", out.file, /*terminal=*/false, [&] { return now; });
    for (int i = 0; i <= 40; ++i) {  // an update every 0.1 s for 4 s
      now = 0.1 * i;
      p.update(static_cast<std::uint64_t>(25 * i));
    }
  }
  const auto lines = linesOf(out.text());
  ASSERT_EQ(lines.size(), 4u) << out.text();  // at 1.0, 2.0, 3.0 and 4.0 s
  EXPECT_EQ(lines[0], "25% (250 of 1000 cycles), 250 cycles/s, 3 s left");
  EXPECT_EQ(lines[3], "100% (1000 of 1000 cycles), 250 cycles/s");
}

TEST(Progress, AJobOfLessThanASecondShowsNothing) {
  for (bool terminal : {false, true}) {
    Captured out;
    double now = 0;
    {
      Progress p(100, "runs", out.file, terminal, [&] { return now; });
      for (int i = 0; i <= 100; ++i) {
        now = 0.009 * i;
        p.update(static_cast<std::uint64_t>(i));
      }
      p.finish();
    }
    EXPECT_EQ(out.text(), "") << terminal;
  }
}

// A terminal: the bar is redrawn in place (\r … erase to the end), at most ten times a
// second, and its line ends once, with the final state.
TEST(Progress, OnATerminalABarIsRedrawnInPlace) {
  Captured out;
  double now = 0;
  Progress p(200, "runs", out.file, /*terminal=*/true, [&] { return now; });
  for (int i = 0; i <= 200; ++i) {  // 100 updates a second for 2 s
    now = 0.01 * i;
    p.update(static_cast<std::uint64_t>(i) / 2);
  }
  p.finish();
  const std::string text = out.text();
  std::size_t draws = 0;
  for (char c : text) draws += c == '\r';
  EXPECT_GE(draws, 10u);
  EXPECT_LE(draws, 12u);  // 1.0 … 2.0 s at 10 per second, and the final state
  EXPECT_EQ(linesOf(text).size(), 1u);
  EXPECT_EQ(text.substr(text.rfind('\r')),
            "\r[###############...............] 50% (100 of 200 runs), 50 runs/s, 2 s left\033[K\n");
  // clear() erases the bar so that a line printed next stands alone.
  Captured second;
  Progress q(10, "runs", second.file, true, [] { return 5.0; });
  q.update(3);
  q.clear();
  EXPECT_EQ(second.text().substr(second.text().size() - 4), "\r\033[K");
}

TEST(OutputSize, BytesReadInDecimalUnits) {
  EXPECT_EQ(formatBytes(512), "512 bytes");
  EXPECT_EQ(formatBytes(30'100), "30.1 kB");
  EXPECT_EQ(formatBytes(2'000'000'000), "2.00 GB");
  EXPECT_EQ(formatBytes(29'800'000'000), "29.8 GB");
  EXPECT_EQ(formatBytes(999'600'000), "1.00 GB");
  EXPECT_EQ(formatBytes(123'456'789'012), "123 GB");
}

TEST(OutputSize, AboveTwoGigabytesNeedsYesAndBeyondTheFreeSpaceNothingHelps) {
  const CsvEstimate big{1, 100'000'000, 30'000'000'104};
  const auto refusal = csvSizeRefusal(big, false, 80'000'000'000, "/data/out");
  ASSERT_TRUE(refusal.has_value());
  EXPECT_EQ(*refusal,
            "trajectory.csv would be about 30.0 GB (100000000 rows); above 2.00 GB write fewer rows with --csv-stride N "
            "(every N-th cycle) or --csv-window START:STOP (only the rows with START <= t <= STOP), leave csv out of "
            "--formats, or add --yes");
  EXPECT_FALSE(csvSizeRefusal(big, true, 80'000'000'000, "/data/out").has_value());
  EXPECT_FALSE(csvSizeRefusal(big, true, std::nullopt, "/data/out").has_value()) << "no free figure: nothing to check";
  // Both figures named, whatever --yes says.
  for (bool yes : {false, true}) {
    const auto full = csvSizeRefusal(big, yes, 12'300'000'000, "/data/out");
    ASSERT_TRUE(full.has_value());
    EXPECT_NE(full->find("about 30.0 GB"), std::string::npos) << *full;
    EXPECT_NE(full->find("the 12.3 GB free on the file system of '/data/out'"), std::string::npos) << *full;
  }
  const CsvEstimate two{2, 2'000'000, 600'000'208};
  EXPECT_FALSE(csvSizeRefusal(two, false, 1'000'000'000, "out").has_value());
  const auto twoFull = csvSizeRefusal(two, false, 500'000'000, "out");
  ASSERT_TRUE(twoFull.has_value());
  EXPECT_EQ(twoFull->rfind("the 2 trajectory.csv files would be about 600 MB (2000000 rows in all), more than the 500 MB", 0),
            0u)
      << *twoFull;
  EXPECT_FALSE(csvSizeRefusal(CsvEstimate{}, false, 0, "out").has_value()) << "no CSV, nothing to refuse";
}

TEST(OutputSize, FreeSpaceIsThatOfTheNearestExistingAncestor) {
  const auto tmp = freeBytesFor("/tmp");
  ASSERT_TRUE(tmp.has_value());
  const auto deep = freeBytesFor("/tmp/fpi-does-not-exist/a/b/c");
  ASSERT_TRUE(deep.has_value());
  // The same file system, asked twice: equal up to what others wrote in between.
  EXPECT_NEAR(static_cast<double>(*deep), static_cast<double>(*tmp), 1e9);
  EXPECT_FALSE(freeBytesFor("/proc/fpi-out").has_value()) << "/proc reports no size";
}

}  // namespace
}  // namespace fpi::app
