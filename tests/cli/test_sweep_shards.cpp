// fpisim --shard K/N and --merge-sweep: parts that join into the unsharded sweep's sweep.csv
// byte for byte, and parts that are refused by name.

#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>

#include "cli_support.h"

namespace {

QByteArray readBytes(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void writeBytes(const QString& path, const QByteArray& bytes) {
  QFile f(path);
  ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
  f.write(bytes);
}

// 3 × 3 × 2 = 18 combinations; with controller.R = 0.5 most diverge (the buffer's norm reaches R).
const QStringList kSweep = {"--headless", "--preset", "paper-L5-noise-adaptive", "--set", "duration_s=0.5",
                            "--sweep", "buffer_length=3:7:2", "--sweep", "controller.lambda_a=0.5,0.9,1",
                            "--sweep", "controller.R=10000,0.5"};

class Shards : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(tmp_.isValid());
    const Result whole = fpisim(kSweep + QStringList{"--formats", "csv,png", "--out", path("whole")});
    ASSERT_EQ(whole.exitCode, 0) << whole.err.toStdString();
    // Three shards over two directories, as machines that write to different places.
    for (int k = 0; k < 3; ++k) {
      const Result part = fpisim(kSweep + QStringList{"--shard", QString("%1/3").arg(k), "--jobs", "1", "--out",
                                                   path(k == 1 ? "b" : "a")});
      ASSERT_EQ(part.exitCode, 0) << part.err.toStdString();
      // The part names itself and its file (18 combinations: 6 to each part).
      EXPECT_TRUE(part.out.startsWith(QString("sweep part %1 of 3: 6 of 6 runs").arg(k))) << part.out.toStdString();
      EXPECT_TRUE(part.out.contains(QDir(path(k == 1 ? "b" : "a")).filePath(QString("sweep.part-%1-of-3.csv").arg(k))))
          << part.out.toStdString();
    }
  }
  QString path(const QString& name) const { return tmp_.filePath(name); }
  Result merge(const QStringList& dirs, const QString& out) {
    return fpisim(QStringList{"--merge-sweep"} + dirs + QStringList{"--formats", "csv,png", "--out", path(out)});
  }

  QTemporaryDir tmp_;
};

TEST_F(Shards, ThreeMergedPartsAreTheUnshardedSweepByteForByte) {
  EXPECT_EQ(QDir(path("a")).entryList(QDir::Files), (QStringList{"sweep.part-0-of-3.csv", "sweep.part-2-of-3.csv"}));
  EXPECT_EQ(QDir(path("b")).entryList(QDir::Files), QStringList{"sweep.part-1-of-3.csv"});
  const Result r = merge({path("a"), path("b")}, "merged");
  ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
  const QByteArray whole = readBytes(path("whole/sweep.csv"));
  ASSERT_EQ(whole.count('\n'), 19);
  const auto diverged = whole.count(",diverged,");
  EXPECT_GT(diverged, 0) << "the sweep should hold diverged rows";
  EXPECT_TRUE(r.out.startsWith(QString("merged 3 parts: 18 runs, %1 diverged").arg(diverged))) << r.out.toStdString();
  EXPECT_EQ(readBytes(path("merged/sweep.csv")), whole);
  // The figure is drawn from the same data: the same picture.
  const QImage merged(path("merged/sweep.png")), unsharded(path("whole/sweep.png"));
  ASSERT_FALSE(merged.isNull());
  EXPECT_EQ(merged, unsharded);
}

TEST_F(Shards, APartHoldsTheRowsOfItsSliceAfterOneLineForTheMerge) {
  const QList<QByteArray> lines = readBytes(path("b/sweep.part-1-of-3.csv")).split('\n');
  ASSERT_GE(lines.size(), 3);
  EXPECT_TRUE(lines[0].startsWith("# fpisim sweep part {\"shard\":[1,3],\"combinations\":18,")) << lines[0].toStdString();
  const QList<QByteArray> whole = readBytes(path("whole/sweep.csv")).split('\n');
  EXPECT_EQ(lines[1], whole[0]);  // sweep.csv's header
  // Combinations 1, 4, 7, ...: rows 2, 5, 8, ... of sweep.csv.
  ASSERT_EQ(lines.size(), 2 + 6 + 1);
  for (int j = 0; j < 6; ++j) EXPECT_EQ(lines[2 + j], whole[1 + 1 + 3 * j]) << j;
}

TEST_F(Shards, AMissingPartIsRefusedByNameAndNothingIsWritten) {
  ASSERT_TRUE(QFile::remove(path("b/sweep.part-1-of-3.csv")));
  const Result r = merge({path("a"), path("b")}, "merged");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err.trimmed(), "fpisim: missing 1 of the 3 parts: sweep.part-1-of-3.csv");
  EXPECT_FALSE(QFileInfo::exists(path("merged")));
}

TEST_F(Shards, ADuplicatedPartIsRefusedByName) {
  ASSERT_TRUE(QFile::copy(path("b/sweep.part-1-of-3.csv"), path("a/sweep.part-1-of-3.csv")));
  const Result r = merge({path("a"), path("b")}, "merged");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err.trimmed(), "fpisim: sweep.part-1-of-3.csv is given twice: " + path("a/sweep.part-1-of-3.csv") + " and " +
                                 path("b/sweep.part-1-of-3.csv"));
  EXPECT_FALSE(QFileInfo::exists(path("merged")));
}

TEST_F(Shards, PartsOfAnotherSweepAreRefusedByName) {
  // Another scenario (--set), another split (4 parts), other values: each refused, naming the part.
  const Result other = fpisim(QStringList(kSweep).replaceInStrings("duration_s=0.5", "duration_s=0.4") +
                           QStringList{"--shard", "1/3", "--out", path("other")});
  ASSERT_EQ(other.exitCode, 0) << other.err.toStdString();
  Result r = merge({path("a"), path("other")}, "merged");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(r.err.contains(path("other/sweep.part-1-of-3.csv") + " is a part of another sweep than " +
                             path("a/sweep.part-0-of-3.csv") + " (its scenario differs)"))
      << r.err.toStdString();

  ASSERT_EQ(fpisim(kSweep + QStringList{"--shard", "1/4", "--out", path("four")}).exitCode, 0);
  r = merge({path("a"), path("four")}, "merged");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(r.err.contains(path("four/sweep.part-1-of-4.csv") + " is one of 4 parts")) << r.err.toStdString();

  const Result values = fpisim(QStringList(kSweep).replaceInStrings("controller.R=10000,0.5", "controller.R=10000,0.25") +
                            QStringList{"--shard", "1/3", "--out", path("values")});
  ASSERT_EQ(values.exitCode, 0);
  r = merge({path("a"), path("values")}, "merged");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(r.err.contains(path("values/sweep.part-1-of-3.csv") + " is a part of another sweep than " +
                             path("a/sweep.part-0-of-3.csv") + " (its swept keys or values differ)"))
      << r.err.toStdString();
  EXPECT_FALSE(QFileInfo::exists(path("merged")));
}

TEST_F(Shards, AnIncompleteOrEditedPartIsRefusedByName) {
  const QString part = path("b/sweep.part-1-of-3.csv");
  const QByteArray text = readBytes(part);
  // The last row cut off, as an interrupted run leaves its part.
  writeBytes(part, text.left(text.lastIndexOf('\n', text.size() - 2) + 1));
  Result r = merge({path("a"), path("b")}, "merged");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(r.err.contains(part + " has 5 of the 6 rows of its shard")) << r.err.toStdString();
  // A swept value changed: combination 1 has buffer_length 3, not 5.
  QByteArray edited = text;
  const int row = edited.indexOf('\n', edited.indexOf('\n') + 1) + 1;
  ASSERT_EQ(edited.mid(row, 2), "3,");
  edited[row] = '5';
  writeBytes(part, edited);
  r = merge({path("a"), path("b")}, "merged");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(r.err.contains(part + ", row 1: not the row of combination 1 ")) << r.err.toStdString();
  // A file named as another part.
  writeBytes(part, text);
  ASSERT_TRUE(QFile::rename(part, path("b/sweep.part-2-of-3.csv")));
  r = merge({path("b")}, "merged");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(r.err.contains(path("b/sweep.part-2-of-3.csv") + " holds sweep.part-1-of-3.csv")) << r.err.toStdString();
  EXPECT_FALSE(QFileInfo::exists(path("merged")));
}

TEST(ShardOptions, BadShardsAndMergesAreRefusedWithStatusTwo) {
  QTemporaryDir tmp;
  const QString out = tmp.filePath("out");
  const std::pair<QStringList, QString> cases[] = {
      {{"--headless", "--sweep", "buffer_length=3,4", "--shard", "2/2", "--out", out},
       "--shard must be K/N with N >= 1 and 0 <= K < N (K counts from 0), got '2/2'"},
      {{"--headless", "--sweep", "buffer_length=3,4", "--shard", "0/0", "--out", out}, "got '0/0'"},
      {{"--headless", "--sweep", "buffer_length=3,4", "--shard", "1", "--out", out}, "got '1'"},
      {{"--headless", "--sweep", "buffer_length=3,4", "--shard", "-1/2", "--out", out}, "got '-1/2'"},
      {{"--headless", "--shard", "0/2", "--out", out}, "--shard needs --sweep"},
      {{"--merge-sweep", tmp.path(), "--preset", "paper-L5-adaptive", "--out", out}, "give it no --preset"},
      {{"--merge-sweep", tmp.path()}, "--merge-sweep needs --out DIR"},
      {{"--merge-sweep", tmp.filePath("nowhere"), "--out", out}, "'" + tmp.filePath("nowhere") + "' is not a directory"},
      {{"--merge-sweep", tmp.path(), "--out", out}, "no sweep.part-K-of-N.csv in " + tmp.path()},
      {{"--headless", "--sweep", "buffer_length=3,4", "--out", out, "stray"}, "unexpected argument 'stray'"},
  };
  for (const auto& [args, message] : cases) {
    const Result r = fpisim(args);
    EXPECT_EQ(r.exitCode, 2) << message.toStdString();
    EXPECT_TRUE(r.err.contains(message)) << r.err.toStdString();
    EXPECT_FALSE(QFileInfo::exists(out)) << message.toStdString();
  }
}

}  // namespace
