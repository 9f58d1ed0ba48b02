// Every refusal the command line can print, once in English and once with --lang hu: the
// same exit status, one line on stderr, nothing written, and with --lang hu none of the
// English words of its message (the parts that vary — a key, a path, a value — are kept).
// A row per message of app/cli.cpp, app/sweep_shards.cpp and app/headless.cpp's checks
// before the run, and per form of core's messages that reaches the command line
// (app/core_messages.cpp). Not here: --lang itself (an unknown --lang is refused in the
// system's language, tests/cli/test_cli.cpp), and QCommandLineParser's forms other than an
// unknown option (test_cli.cpp).
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

#include "cli_support.h"

namespace {

struct Message {
  const char* what;
  std::vector<const char*> args;  // @TMP@: a directory holding file, empty/, dir.png/, dir.gif/; @OUT@: @TMP@/out
  const char* english;            // words of the English message that a translation does not keep
  const char* kept = nullptr;     // a part of the message the same in both languages (a key, a value)
};

void PrintTo(const Message& m, std::ostream* os) { *os << m.what; }

class CliMessages : public ::testing::TestWithParam<Message> {};

TEST_P(CliMessages, AreRefusedInTheLanguageOfTheCommandLine) {
  const Message& m = GetParam();
  QTemporaryDir tmp;
  ASSERT_TRUE(tmp.isValid());
  for (const char* dir : {"empty", "dir.png", "dir.gif"}) ASSERT_TRUE(QDir(tmp.path()).mkdir(dir));
  {
    QFile f(tmp.filePath("file"));
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
  }
  const QStringList before = QDir(tmp.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot);
  QStringList args;
  for (const char* a : m.args)
    args << QString::fromUtf8(a).replace("@OUT@", tmp.filePath("out")).replace("@TMP@", tmp.path());

  const Result en = fpisim(args + QStringList{"--lang", "en"}, tmp.path());
  const Result hu = fpisim(args + QStringList{"--lang", "hu"}, tmp.path());
  EXPECT_EQ(en.exitCode, 2) << en.err.toStdString();
  EXPECT_EQ(hu.exitCode, 2) << hu.err.toStdString();
  for (const Result* r : {&en, &hu}) {
    EXPECT_TRUE(r->err.startsWith("fpisim: ")) << r->err.toStdString();
    EXPECT_EQ(r->err.trimmed().count('\n'), 0) << r->err.toStdString();
    EXPECT_TRUE(r->out.isEmpty()) << r->out.toStdString();
  }
  EXPECT_TRUE(en.err.contains(QString::fromUtf8(m.english))) << "English: " << en.err.toStdString();
  EXPECT_FALSE(hu.err.contains(QString::fromUtf8(m.english))) << "still English with --lang hu: " << hu.err.toStdString();
  if (m.kept) {
    EXPECT_TRUE(en.err.contains(QString::fromUtf8(m.kept))) << en.err.toStdString();
    EXPECT_TRUE(hu.err.contains(QString::fromUtf8(m.kept))) << hu.err.toStdString();
  }
  EXPECT_EQ(QDir(tmp.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot), before)
      << "a refusal writes nothing";
}

INSTANTIATE_TEST_SUITE_P(
    Refusals, CliMessages,
    ::testing::Values(
        // app/cli.cpp
        Message{"stray argument", {"--headless", "--out", "@OUT@", "stray"}, "unexpected argument", "stray"},
        Message{"unknown option", {"--frobnicate"}, "Unknown option", "frobnicate"},
        Message{"headless and screenshot", {"--headless", "--screenshot", "@TMP@/x.png"}, "exclude each other"},
        Message{"fps without animate", {"--headless", "--out", "@OUT@", "--fps", "10"}, "needs --animate"},
        Message{"animate without headless", {"--animate", "@TMP@/a.gif"}, "(in the window: File, Export animation)"},
        Message{"out without headless", {"--out", "@OUT@"}, "needs --headless"},
        Message{"layout with headless", {"--headless", "--out", "@OUT@", "--layout", "2"}, "is for the window"},
        Message{"plots with headless", {"--headless", "--out", "@OUT@", "--plots", "phase"}, "needs --animate with"},
        Message{"layout without presentation", {"--layout", "2"}, "needs --presentation"},
        Message{"screenshot size alone", {"--screenshot-size", "800x600"}, "needs --screenshot"},
        Message{"out twice", {"--headless", "--out", "@OUT@", "--out", "@TMP@/other"}, "given more than once"},
        Message{"preset and scenario", {"--preset", "paper-L5-adaptive", "--scenario", "x.json"}, "not both"},
        Message{"the same key swept twice",
                {"--headless", "--out", "@OUT@", "--sweep", "controller.lambda_a=0.1:0.5:0.1", "--sweep",
                 "controller.lambda_a=0.2,0.3"},
                "is given twice",
                "controller.lambda_a"},
        Message{"twin with headless", {"--headless", "--out", "@OUT@", "--twin"}, "is for the window; use"},
        Message{"twin and compare", {"--twin", "--compare"}, "give --twin or --compare"},
        Message{"presentation scale", {"--presentation", "9"}, "must be a scale from", "'9'"},
        Message{"layout value", {"--presentation", "1.5", "--layout", "3"}, "plots to a screen", "'3'"},
        Message{"unknown plot", {"--presentation", "1.5", "--plots", "nope"}, "unknown plot", "nope"},
        Message{"page beyond", {"--presentation", "1.5", "--page", "9"}, "must be a page from", "'9'"},
        Message{"screenshot size value", {"--screenshot", "@TMP@/x.png", "--screenshot-size", "10x10"},
                "must be WxH with", "10x10"},
        Message{"screenshot not png", {"--screenshot", "@TMP@/x.jpg"}, "needs a file name ending in", "x.jpg"},
        Message{"screenshot a directory", {"--screenshot", "@TMP@/dir.png"}, "is a directory", "dir.png"},
        Message{"screenshot directory missing", {"--screenshot", "@TMP@/none/x.png"}, "does not exist", "none"},
        Message{"screenshot unwritable", {"--screenshot", "/proc/fpi-test.png"}, "cannot write", "/proc/fpi-test.png"},
        Message{"animate excludes", {"--headless", "--animate", "@TMP@/a.gif", "--sweep", "seed=1,2"},
                "draws one run", "--sweep"},
        Message{"animate format", {"--headless", "--animate", "@TMP@/a.png"}, "is neither a .gif nor", "a.png"},
        Message{"animate a directory", {"--headless", "--animate", "@TMP@/dir.gif"}, "is a directory", "dir.gif"},
        Message{"animate directory missing", {"--headless", "--animate", "@TMP@/none/a.gif"}, "does not exist", "none"},
        Message{"animate unwritable", {"--headless", "--animate", "/proc/fpi-test.gif"}, "cannot write",
                "/proc/fpi-test.gif"},
        Message{"fps value", {"--headless", "--animate", "@TMP@/a.gif", "--fps", "0"}, "frames per second", "'0'"},
        Message{"speed value", {"--headless", "--animate", "@TMP@/a.gif", "--speed", "x"}, "must be a number", "'x'"},
        Message{"animate size value", {"--headless", "--animate", "@TMP@/a.gif", "--animate-size", "big"},
                "must be WxH in pixels", "big"},
        Message{"formats without out", {"--headless", "--animate", "@TMP@/a.gif", "--formats", "csv"}, "needs --out DIR"},
        Message{"headless without out", {"--headless"}, "needs --out DIR"},
        Message{"empty out", {"--headless", "--out", ""}, "needs a directory name"},
        Message{"out is a file", {"--headless", "--out", "@TMP@/file"}, "exists and is not a directory"},
        Message{"out under a file", {"--headless", "--out", "@TMP@/file/sub"}, "is not a directory", "file/sub"},
        Message{"out unwritable", {"--headless", "--out", "/proc/fpi-test/out"}, "cannot write in", "/proc"},
        Message{"unknown format", {"--headless", "--out", "@OUT@", "--formats", "gif"}, "unknown format", "gif"},
        Message{"image size", {"--headless", "--out", "@OUT@", "--image-size", "1x1"}, "must be WxH with", "1x1"},
        Message{"paper report with preset", {"--headless", "--out", "@OUT@", "--paper-report", "--preset", "paper-L5-adaptive"},
                "runs the presets of the paper"},
        Message{"compare and sweep", {"--headless", "--out", "@OUT@", "--compare", "--sweep", "seed=1,2"},
                "exclude each other"},
        Message{"csv stride with sweep", {"--headless", "--out", "@OUT@", "--sweep", "seed=1,2", "--csv-stride", "2"},
                "which --sweep does not write"},
        Message{"csv stride without csv", {"--headless", "--out", "@OUT@", "--formats", "json", "--csv-stride", "2"},
                "it needs csv in"},
        Message{"csv stride value", {"--headless", "--out", "@OUT@", "--csv-stride", "0"}, "must be an integer from 1 to",
                "'0'"},
        Message{"csv window form", {"--headless", "--out", "@OUT@", "--csv-window", "x"}, "two finite times", "'x'"},
        Message{"csv window order", {"--headless", "--out", "@OUT@", "--csv-window", "3:1"}, "must not be after", "3:1"},
        Message{"csv window beyond", {"--headless", "--out", "@OUT@", "--set", "duration_s=1", "--csv-window", "5:6"},
                "holds no cycle of the run", "5:6"},
        Message{"jobs without sweep", {"--headless", "--out", "@OUT@", "--jobs", "2"}, "needs --sweep"},
        Message{"jobs value", {"--headless", "--out", "@OUT@", "--sweep", "seed=1,2", "--jobs", "0"},
                "must be an integer from 1 to 256", "'0'"},
        // app/sweep_shards.cpp
        Message{"merge with preset", {"--merge-sweep", "@TMP@/empty", "--out", "@OUT@", "--preset", "paper-L5-adaptive"},
                "joins the parts' own sweep", "--preset"},
        Message{"shard without sweep", {"--headless", "--out", "@OUT@", "--shard", "0/2"}, "needs --sweep"},
        Message{"shard value", {"--headless", "--out", "@OUT@", "--sweep", "seed=1,2", "--shard", "3/2"},
                "must be K/N with", "3/2"},
        Message{"merge not a directory", {"--merge-sweep", "@TMP@/file", "--out", "@OUT@"}, "is not a directory", "file"},
        Message{"merge without parts", {"--merge-sweep", "@TMP@/empty", "--out", "@OUT@"}, "no sweep.part-K-of-N.csv in",
                "empty"},
        // app/headless.cpp, before the run
        Message{"sweep above 10000", {"--headless", "--out", "@OUT@", "--sweep", "seed=0:200:1", "--sweep", "buffer_length=3:100:1"},
                "add --yes to run more than", "19698"},
        Message{"trajectory.csv too large", {"--headless", "--out", "@OUT@", "--set", "duration_s=20000"},
                "would be about", "--csv-stride"},
        // core's messages (app/core_messages.cpp)
        Message{"unknown preset", {"--headless", "--out", "@OUT@", "--preset", "nope"}, "unknown preset", "paper-L5-adaptive"},
        Message{"unknown controller", {"--headless", "--out", "@OUT@", "--compare", "bogus"}, "unknown controller", "bogus"},
        Message{"controller twice", {"--headless", "--out", "@OUT@", "--compare", "rfpt,rfpt"}, "twice", "rfpt"},
        Message{"set without =", {"--headless", "--out", "@OUT@", "--set", "seed"}, "--set expects", "'seed'"},
        Message{"set with empty key", {"--headless", "--out", "@OUT@", "--set", "=1"}, "with a non-empty KEY", "'=1'"},
        Message{"unknown set key", {"--headless", "--out", "@OUT@", "--set", "controller.nope=1"}, "unknown key",
                "controller.nope"},
        Message{"set value out of range", {"--headless", "--out", "@OUT@", "--set", "buffer_length=2"}, "must be an integer",
                "buffer_length"},
        Message{"sweep without =", {"--headless", "--out", "@OUT@", "--sweep", "seed"}, "--sweep expects", "'seed'"},
        Message{"sweep range empty", {"--headless", "--out", "@OUT@", "--sweep", "controller.lambda_a=5:3:1"},
                "is empty", "5:3:1"},
        Message{"sweep step 0", {"--headless", "--out", "@OUT@", "--sweep", "controller.lambda_a=0:1:0"},
                "must not be 0", "STEP"},
        Message{"sweep range too long", {"--headless", "--out", "@OUT@", "--sweep", "seed=0:2000000:1"},
                "has more than 1000000 values", "0:2000000:1"},
        Message{"sweep range form", {"--headless", "--out", "@OUT@", "--sweep", "seed=1:2"}, "a range is", "'1:2'"},
        Message{"sweep range number", {"--headless", "--out", "@OUT@", "--sweep", "seed=x:2:1"},
                "must be a finite number", "'x'"},
        Message{"sweep no values", {"--headless", "--out", "@OUT@", "--sweep", "seed="}, "no values given", "seed"},
        Message{"sweep empty value", {"--headless", "--out", "@OUT@", "--sweep", "seed=1,,2"}, "empty value in", "1,,2"},
        Message{"sweep unknown key", {"--headless", "--out", "@OUT@", "--sweep", "controller.nope=1,2"},
                "unknown key", "controller.nope"},
        Message{"scenario file missing", {"--headless", "--out", "@OUT@", "--scenario", "@TMP@/none.json"},
                "cannot read scenario file", "none.json"},
        Message{"scenario file a directory", {"--headless", "--out", "@OUT@", "--scenario", "@TMP@/empty"},
                "cannot read scenario file", "empty"},
        // --tune: app/cli.cpp
        Message{"over without tune", {"--headless", "--out", "@OUT@", "--over", "plant.m=1,2"}, "needs --tune", "--over"},
        Message{"robust without over", {"--headless", "--out", "@OUT@", "--tune", "plant.m=1:2", "--robust", "mean"},
                "needs --over", "--robust"},
        Message{"tune excludes", {"--headless", "--out", "@OUT@", "--tune", "plant.m=1:2", "--sweep", "seed=1,2"},
                "excludes", "--sweep"},
        Message{"over twice", {"--headless", "--out", "@OUT@", "--tune", "plant.m=1:2", "--over", "seed=1,2", "--over",
                               "seed=3"},
                "is given twice", "seed"},
        Message{"budget value", {"--headless", "--out", "@OUT@", "--tune", "plant.m=1:2", "--budget", "0"},
                "must be an integer from 1 to", "'0'"},
        // --tune: core/tune.cpp and --over's axes
        Message{"tune without =", {"--headless", "--out", "@OUT@", "--tune", "plant.m"}, "--tune expects", "'plant.m'"},
        Message{"tune box form", {"--headless", "--out", "@OUT@", "--tune", "plant.m=1"}, "a box is", "'1'"},
        Message{"tune LO number", {"--headless", "--out", "@OUT@", "--tune", "plant.m=x:2"}, "must be a finite number", "'x'"},
        Message{"tune HI number", {"--headless", "--out", "@OUT@", "--tune", "plant.m=1:y"}, "must be a finite number", "'y'"},
        Message{"tune LO not below HI", {"--headless", "--out", "@OUT@", "--tune", "plant.m=2:1"}, "must be less than", "2:1"},
        Message{"tune not a number", {"--headless", "--out", "@OUT@", "--tune", "controller.adaptive=0:1"},
                "is not a number", "controller.adaptive"},
        Message{"tune the seed", {"--headless", "--out", "@OUT@", "--tune", "seed=1:3"}, "chooses the noise", "seed"},
        Message{"tune box holds 0", {"--headless", "--out", "@OUT@", "--tune", "controller.rfpt.K=-1:1"}, "holds 0",
                "controller.rfpt.K"},
        Message{"tune outside the rule", {"--headless", "--out", "@OUT@", "--tune", "controller.lambda_a=0.5:2"},
                "must be a number from", "controller.lambda_a"},
        Message{"tune twice", {"--headless", "--out", "@OUT@", "--tune", "plant.m=1:2", "--tune", "plant.m=2:3"},
                "given twice", "plant.m"},
        Message{"tune and over", {"--headless", "--out", "@OUT@", "--tune", "plant.m=1:2", "--over", "plant.m=1,2"},
                "also varied", "plant.m"},
        Message{"tune too many keys",
                {"--headless", "--out", "@OUT@", "--tune", "plant.m=1:2", "--tune", "plant.k=1:2", "--tune", "plant.a=1:2",
                 "--tune", "plant.b1=1:2", "--tune", "plant.b2=1:2", "--tune", "model.m=1:2", "--tune", "model.k=1:2",
                 "--tune", "model.a=1:2", "--tune", "model.b1=1:2", "--tune", "model.b2=1:2", "--tune", "controller.R=1:2"},
                "keys can be tuned at once", "10"},
        Message{"tune too many variants", {"--headless", "--out", "@OUT@", "--tune", "plant.m=1:2", "--over", "seed=0:2000:1"},
                "variants; at most", "2001"},
        Message{"tune objective", {"--headless", "--out", "@OUT@", "--tune", "plant.m=1:2", "--objective", "rms"},
                "unknown metric", "'rms'"},
        Message{"tune robust", {"--headless", "--out", "@OUT@", "--tune", "plant.m=1:2", "--over", "seed=1,2", "--robust", "max"},
                "must be worst or mean", "'max'"},
        Message{"tune corner", {"--headless", "--out", "@OUT@", "--tune", "cycle_time_s=0.001:11"}, "corner",
                "cycle_time_s=11"},
        Message{"tune corner of a variant",
                {"--headless", "--out", "@OUT@", "--tune", "cycle_time_s=0.001:5", "--over", "duration_s=10,4"}, "corner",
                "duration_s=4"},
        Message{"over without =", {"--headless", "--out", "@OUT@", "--tune", "plant.m=1:2", "--over", "seed"}, "--over expects",
                "'seed'"},
        Message{"over range empty", {"--headless", "--out", "@OUT@", "--tune", "plant.m=1:2", "--over", "seed=5:3:1"},
                "is empty", "5:3:1"},
        Message{"over combination", {"--headless", "--out", "@OUT@", "--tune", "controller.R=1:2", "--over", "plant.m=0,1"},
                "combination", "plant.m=0"}));

// The unknown key of --sweep is told with the valid keys, as for --set.
TEST(CliMessages, SweepOfAnUnknownKeyListsTheValidKeys) {
  QTemporaryDir tmp;
  const Result sweep = fpisim({"--headless", "--out", tmp.filePath("out"), "--sweep", "controller.nope=1,2"});
  EXPECT_EQ(sweep.exitCode, 2);
  EXPECT_TRUE(sweep.err.contains("valid keys in controller:")) << sweep.err.toStdString();
  EXPECT_TRUE(sweep.err.contains("lambda_a")) << sweep.err.toStdString();
}

// A kernel name that is none of FPI_LOCKSTEP's is refused, not taken for the default.
TEST(CliMessages, UnknownLockstepKernelIsRefused) {
  QTemporaryDir tmp;
  for (const char* lang : {"en", "hu"}) {
    QProcessEnvironment env = cleanEnvironment();
    env.insert("FPI_LOCKSTEP", "bogus");
    const Result r = fpisim({"--headless", "--out", tmp.filePath("out"), "--sweep", "seed=1,2", "--lang", lang}, {},
                            120000, env);
    EXPECT_EQ(r.exitCode, 2) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("FPI_LOCKSTEP")) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("'bogus'")) << r.err.toStdString();
    EXPECT_EQ(QString(lang) == "en", r.err.contains("must be off, sse2, avx2 or avx512")) << r.err.toStdString();
    EXPECT_FALSE(QFileInfo::exists(tmp.filePath("out")));
  }
  for (const char* kernel : {"off", "sse2", "avx2"}) {
    QProcessEnvironment env = cleanEnvironment();
    env.insert("FPI_LOCKSTEP", kernel);
    const Result r = fpisim({"--headless", "--out", tmp.filePath(kernel), "--set", "duration_s=0.1", "--sweep",
                             "seed=1,2", "--formats", "csv"},
                            {}, 120000, env);
    EXPECT_EQ(r.exitCode, 0) << kernel << ": " << r.err.toStdString();
  }
}

// The animation offers only the plots it can draw: the buffer view is not among them.
TEST(CliMessages, AnimationPlotsListOnlyWhatItDraws) {
  QTemporaryDir tmp;
  const Result unknown = fpisim({"--headless", "--animate", tmp.filePath("a.gif"), "--plots", "nope"});
  EXPECT_EQ(unknown.exitCode, 2);
  EXPECT_TRUE(unknown.err.contains("trajectory")) << unknown.err.toStdString();
  EXPECT_FALSE(unknown.err.contains("buffer")) << "offered, then refused: " << unknown.err.toStdString();
  const Result buffer = fpisim({"--headless", "--animate", tmp.filePath("a.gif"), "--plots", "buffer"});
  EXPECT_EQ(buffer.exitCode, 2);
  EXPECT_TRUE(buffer.err.contains("unknown plot 'buffer'")) << buffer.err.toStdString();
  EXPECT_FALSE(QFileInfo::exists(tmp.filePath("a.gif")));
}

}  // namespace
