// Exports onto a file system too small for them: a tmpfs of a few hundred kilobytes that the
// test mounts (root only: skipped otherwise). The failure names its cause and the file the
// user asked for, never a hidden temporary; the small files that say what ran come first.
#include <gtest/gtest.h>

#include <QDir>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>

#include <unistd.h>

#include "cli_support.h"

namespace {

class FullDisk : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(tmp_.isValid());
    if (::geteuid() != 0) GTEST_SKIP() << "mounting a tmpfs needs root";
    mnt_ = tmp_.filePath("small");
    ASSERT_TRUE(QDir().mkpath(mnt_));
    // 400 kB: the JSON files and a short run's CSV fit, its figures in three formats do not.
    if (QProcess::execute("mount", {"-t", "tmpfs", "-o", "size=400k", "tmpfs", mnt_}) != 0)
      GTEST_SKIP() << "cannot mount a tmpfs here";
    mounted_ = true;
  }
  void TearDown() override {
    if (mounted_) QProcess::execute("umount", {mnt_});
  }
  QStringList hidden(const QString& dir) const {
    QStringList out;
    for (const QString& name : QDir(dir).entryList(QDir::Files | QDir::Hidden))
      if (name.startsWith('.')) out << name;
    return out;
  }

  QTemporaryDir tmp_;
  QString mnt_;
  bool mounted_ = false;
};

TEST_F(FullDisk, AFailedExportNamesTheCauseAndKeepsWhatRan) {
  const QString out = QDir(mnt_).filePath("out");
  const Result r = fpisim({"--headless", "--preset", "paper-L5-adaptive", "--set", "duration_s=0.5", "--formats",
                           "csv,json,png,svg,pdf", "--out", out});
  EXPECT_EQ(r.exitCode, 1) << r.out.toStdString() << r.err.toStdString();
  EXPECT_TRUE(r.err.contains("No space left on device")) << r.err.toStdString();
  EXPECT_FALSE(r.err.contains(".part")) << "names a temporary: " << r.err.toStdString();
  EXPECT_TRUE(r.err.contains(out + "/")) << r.err.toStdString();
  // What ran, and what it gave, are there; no temporary is left behind.
  ASSERT_TRUE(QFileInfo::exists(out + "/scenario.json")) << QDir(out).entryList().join(' ').toStdString();
  ASSERT_TRUE(QFileInfo::exists(out + "/metrics.json"));
  EXPECT_EQ(readJson(out + "/metrics.json").at("status"), "ok");
  EXPECT_EQ(readJson(out + "/scenario.json").at("duration_s"), 0.5);
  EXPECT_TRUE(hidden(out).isEmpty()) << hidden(out).join(' ').toStdString();
}

TEST_F(FullDisk, AFailedAnimationNamesTheFileAskedFor) {
  const QString gif = QDir(mnt_).filePath("run.gif");
  const Result r = fpisim({"--headless", "--preset", "paper-L5-adaptive", "--set", "duration_s=4", "--animate", gif,
                           "--animate-size", "960x540"});
  EXPECT_EQ(r.exitCode, 1) << r.out.toStdString() << r.err.toStdString();
  EXPECT_TRUE(r.err.contains("cannot write '" + gif + "': ")) << r.err.toStdString();
  // giflib's own word for it, or the system's.
  EXPECT_TRUE(r.err.contains("disk full") || r.err.contains("No space left on device")) << r.err.toStdString();
  EXPECT_FALSE(r.err.contains(".part")) << r.err.toStdString();
  EXPECT_FALSE(QFileInfo::exists(gif));
  EXPECT_TRUE(hidden(mnt_).isEmpty()) << hidden(mnt_).join(' ').toStdString();
}

}  // namespace
