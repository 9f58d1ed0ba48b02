#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "core/output_file.h"
#include "core/run.h"
#include "core/trajectory_csv.h"

namespace fpi {
namespace {

namespace fs = std::filesystem;

// A fresh directory of its own under the system's temporary directory.
struct TempDir {
  fs::path path;
  TempDir() {
    char pattern[] = "/tmp/fpi-csv-test-XXXXXX";
    path = ::mkdtemp(pattern);
  }
  ~TempDir() { fs::remove_all(path); }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(path)) names.push_back(e.path().filename().string());
    return names;
  }
};

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A writer onto a full disk: the temporary file is created where it belongs (so that
// its removal can be seen), but every byte goes to /dev/full, whose writes fail with
// ENOSPC as those of a full file system do.
std::FILE* openOntoAFullDisk(const fs::path& temporary) {
  std::fclose(std::fopen(temporary.c_str(), "wb"));
  return std::fopen("/dev/full", "wb");
}

Sample rowAt(std::int64_t i, double dt) {
  Sample s;
  s[Channel::t] = static_cast<double>(i) * dt;
  s[Channel::q] = 0.5;
  return s;
}

// The t column of a CSV written by TrajectoryCsvWriter.
std::vector<double> timesOf(const fs::path& csv) {
  std::istringstream in(readFile(csv));
  std::string line;
  std::getline(in, line);  // header
  std::vector<double> t;
  while (std::getline(in, line)) t.push_back(std::stod(line.substr(0, line.find(','))));
  return t;
}

std::vector<double> written(const CsvRowSelection& sel, std::int64_t cycles, double dt, const fs::path& path) {
  TrajectoryCsvWriter w(path, sel, dt);
  for (std::int64_t i = 0; i < cycles; ++i) w.append(rowAt(i, dt));
  w.commit();
  return timesOf(path);
}

}  // namespace

TEST(OutputFile, AFullDiskFailsNamingTheFileAndTheCauseAndLeavesNothing) {
  TempDir dir;
  const fs::path target = dir.path / "trajectory.csv";
  {
    std::ofstream earlier(target);
    earlier << "an earlier complete file\n";
  }
  // A block larger than stdio's buffer fails in write(); a small one in commit's flush.
  for (std::size_t bytes : {std::size_t{1} << 20, std::size_t{100}}) {
    std::string message;
    try {
      OutputFile f(target, openOntoAFullDisk);
      ASSERT_EQ(dir.entries().size(), 2u) << "the temporary file exists while writing";
      f.write(std::string(bytes, 'x'));
      f.commit();
    } catch (const OutputError& e) {
      message = e.what();
    }
    EXPECT_NE(message.find("cannot write '" + target.string() + "'"), std::string::npos) << message;
    EXPECT_NE(message.find("No space left on device"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"trajectory.csv"}) << "no temporary left, after " << bytes;
    EXPECT_EQ(readFile(target), "an earlier complete file\n") << "the earlier file stays whole";
  }
}

TEST(TrajectoryCsvWriter, AFullDiskDuringARunFailsAndLeavesNothing) {
  TempDir dir;
  const fs::path target = dir.path / "trajectory.csv";
  Scenario s;
  s.duration_s = 20;  // 20 000 rows, about 6 MB: several blocks
  std::string message;
  std::int64_t rowsWhenItFailed = 0;
  try {
    TrajectoryCsvWriter csv(target, {}, s.cycleTime_s, openOntoAFullDisk);
    runScenario(s, [&](const Sample& row) {
      ++rowsWhenItFailed;
      csv.append(row);
    });
    csv.commit();
  } catch (const OutputError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("'" + target.string() + "': write failed: No space left on device"), std::string::npos)
      << message;
  EXPECT_LT(rowsWhenItFailed, 20000) << "the error stops the run at the first block";
  EXPECT_TRUE(dir.entries().empty());
}

TEST(TrajectoryCsvWriter, StrideWritesEveryNthCycleAndTheLast) {
  TempDir dir;
  const double dt = 1e-3;
  EXPECT_EQ(written({300}, 1000, dt, dir.path / "a.csv"), (std::vector<double>{0, 300 * dt, 600 * dt, 900 * dt, 999 * dt}));
  // The last cycle already a multiple: not twice.
  EXPECT_EQ(written({250}, 1001, dt, dir.path / "b.csv"), (std::vector<double>{0, 250 * dt, 500 * dt, 750 * dt, 1000 * dt}));
  EXPECT_EQ(written({5000}, 1000, dt, dir.path / "c.csv"), (std::vector<double>{0, 999 * dt}));
  EXPECT_EQ(written({1}, 3, dt, dir.path / "d.csv"), (std::vector<double>{0, dt, 2 * dt}));
}

TEST(TrajectoryCsvWriter, WindowWritesTheRowsWithinItsBoundsAsTyped) {
  TempDir dir;
  const double dt = 1e-3;
  // 0.25 and 0.5 are i·δt for i = 250 and 500 to within rounding: both are kept.
  const auto rows = written({1, 0.25, 0.5}, 1000, dt, dir.path / "a.csv");
  ASSERT_EQ(rows.size(), 251u);
  EXPECT_EQ(rows.front(), 250 * dt);
  EXPECT_EQ(rows.back(), 500 * dt);
  // With a stride: the multiples in the window and the window's last row.
  EXPECT_EQ(written({100, 0.25, 0.55}, 1000, dt, dir.path / "b.csv"),
            (std::vector<double>{300 * dt, 400 * dt, 500 * dt, 550 * dt}));
  // In binary 7·0.1 is 0.7000000000000001, above 0.7: the tolerance keeps the cycle typed.
  EXPECT_EQ(written({1, 0.3, 0.7}, 10, 0.1, dir.path / "t.csv"), (std::vector<double>{3 * 0.1, 4 * 0.1, 5 * 0.1, 6 * 0.1, 7 * 0.1}));
  // A window past the end keeps the rows up to the end.
  EXPECT_EQ(written({1, 0.998, 50}, 1000, dt, dir.path / "c.csv"), (std::vector<double>{998 * dt, 999 * dt}));
}

// The estimate's row count is the writer's, for strides and windows of every kind.
TEST(TrajectoryCsvWriter, RowCountIsWhatTheWriterWrites) {
  TempDir dir;
  int n = 0;
  for (double dt : {1e-3, 0.01, 0.0007})
    for (std::int64_t cycles : {1, 2, 999, 1000, 1001})
      for (std::int64_t stride : {1, 2, 7, 100, 1000, 5000})
        for (auto [start, stop] : std::initializer_list<std::pair<double, double>>{
                 {-1e300, 1e300}, {0, 0}, {0.25, 0.5}, {0.3, 0.3001}, {0.7, 5}, {2, 3}, {-1, 0.0005}}) {
          const CsvRowSelection sel{stride, start, stop};
          const auto rows = written(sel, cycles, dt, dir.path / ("r" + std::to_string(n++) + ".csv"));
          ASSERT_EQ(csvRowCount(sel, cycles, dt), static_cast<std::int64_t>(rows.size()))
              << "dt " << dt << ", " << cycles << " cycles, stride " << stride << ", window " << start << ":" << stop;
        }
  EXPECT_EQ(csvRowCount({}, 100'000'000, 1e-3), 100'000'000);
  EXPECT_EQ(csvRowCount({1000}, 100'000'000, 1e-3), 100'000 + 1);
}

// 300 bytes a row is what trajectory.csv holds for adaptive runs (docs/method.md §7's 17 digits):
// the estimate is never below a real file, and at most 10 % above it (non-adaptive runs
// print φ = 0 as one character, about 20 bytes a row less).
TEST(TrajectoryCsvWriter, SizeEstimateIsCloseToTheRealFile) {
  TempDir dir;
  for (bool adaptive : {true, false})
    for (double noise : {0.0, 0.02}) {
      Scenario s;
      s.controller.adaptive = adaptive;
      s.noiseAmplitude = noise;
      const fs::path path = dir.path / "run.csv";
      TrajectoryCsvWriter csv(path, {}, s.cycleTime_s);
      const Metrics m = runScenario(s, [&](const Sample& row) { csv.append(row); });
      csv.commit();
      const double real = static_cast<double>(fs::file_size(path));
      const double estimate = static_cast<double>(csvSizeEstimate(m.outcome.steps));
      EXPECT_GE(estimate, real * 0.999) << adaptive << " " << noise;
      EXPECT_LE(estimate, real * 1.10) << adaptive << " " << noise;
    }
}

}  // namespace fpi
