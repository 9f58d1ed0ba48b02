#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QRegularExpression>
#include <QThread>

#include <nlohmann/json.hpp>

#include "core/scenario.h"
#include "test_support.h"

namespace {

struct Result {
  int exitCode = -1;
  QString out, err;
};

// The environment of every run: no display, no platform plugin chosen, so the headless
// paths must manage on their own.
QProcessEnvironment cleanEnvironment() {
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.remove("DISPLAY");
  env.remove("WAYLAND_DISPLAY");
  env.remove("QT_QPA_PLATFORM");
  return env;
}

// Runs fpisim in a clean environment, bounded by a timeout.
Result fpisim(const QStringList& args, const QString& workDir = {}, int timeoutMs = 120000,
              const QProcessEnvironment& env = cleanEnvironment()) {
  QProcess p;
  p.setProcessEnvironment(env);
  if (!workDir.isEmpty()) p.setWorkingDirectory(workDir);
  p.start(FPISIM_PATH, args);
  Result r;
  if (!p.waitForFinished(timeoutMs)) {
    p.kill();
    p.waitForFinished();
    r.err = "timed out";
    return r;
  }
  r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
  r.out = QString::fromUtf8(p.readAllStandardOutput());
  r.err = QString::fromUtf8(p.readAllStandardError());
  return r;
}

QString readText(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return QString::fromUtf8(f.readAll());
}

nlohmann::json readJson(const QString& path) { return nlohmann::json::parse(readText(path).toStdString()); }

}  // namespace

TEST(Cli, ListPresetsPrintsTheTwelveWithADescriptionEach) {
  const Result r = fpisim({"--list-presets"});
  ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
  const auto lines = r.out.trimmed().split('\n');
  ASSERT_EQ(lines.size(), 12);
  EXPECT_TRUE(lines[0].startsWith("paper-L5-nonadaptive "));
  for (const auto& l : lines) EXPECT_GT(l.simplified().split(' ').size(), 4) << l.toStdString();
}

TEST(Cli, HelpDescribesTheModes) {
  const Result r = fpisim({"--help"});
  ASSERT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.out.section('\n', 0, 0).toStdString(), "Usage: fpisim [options]");
  for (const char* word : {"--headless", "--preset", "--scenario", "--set", "--out", "--formats", "--screenshot",
                           "--compare", "--sweep", "--jobs", "--list-presets"})
    EXPECT_TRUE(r.out.contains(word)) << word;
}

// The headless CSV of a 2 s paper-L5-adaptive run is the reference trajectory, to the
// tolerance the core conformance test justifies (1e-9 of each channel's scale).
TEST(Cli, HeadlessExportMatchesTheReferenceTrajectory) {
  QTemporaryDir tmp;
  const QString out = tmp.filePath("run");
  const Result r = fpisim({"--headless", "--preset", "paper-L5-adaptive", "--set", "duration_s=2", "--out", out,
                           "--formats", "csv,json"});
  ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
  EXPECT_TRUE(r.out.contains(QFileInfo(out).absoluteFilePath())) << r.out.toStdString();
  EXPECT_EQ(QDir(out).entryList(QDir::Files, QDir::Name), (QStringList{"metrics.json", "scenario.json", "trajectory.csv"}));

  const QString csvText = readText(out + "/trajectory.csv");
  EXPECT_TRUE(csvText.startsWith("t,qN,qN_dot,qN_ddot,q,q_dot,q_meas,q_filt,q_filt_dot,qdd_des,qdd_def,qdd_obs,qdd,u,phi\n"));
  // 17 significant digits, as %.17g writes them.
  EXPECT_TRUE(csvText.contains("\n0.0030000000000000001,0.0059999640000647997,"));
  const auto got = fpi::test::readCsv((out + "/trajectory.csv").toStdString());
  const auto ref = fpi::test::readCsv(fpi::test::dataPath("paper-L5-adaptive-2s.trajectory.csv"));
  ASSERT_EQ(got.header, ref.header);
  ASSERT_EQ(got.rows.size(), ref.rows.size());
  for (std::size_t c = 0; c < ref.header.size(); ++c) {
    double scale = 0, worst = 0;
    for (std::size_t i = 0; i < ref.rows.size(); ++i) {
      scale = std::max(scale, std::abs(ref.rows[i][c]));
      worst = std::max(worst, std::abs(got.rows[i][c] - ref.rows[i][c]));
    }
    EXPECT_LE(worst, 1e-9 * scale) << ref.header[c];
  }
  const auto metrics = readJson(out + "/metrics.json");
  const auto refMetrics = nlohmann::json::parse(fpi::test::readFile(fpi::test::dataPath("paper-L5-adaptive-2s.metrics.json")));
  EXPECT_EQ(metrics["status"], "ok");
  EXPECT_EQ(metrics["steps"], 2000);
  EXPECT_NEAR(metrics["rms_error"].get<double>(), refMetrics["rms_error"].get<double>(), 1e-9);
}

// scenario.json is the effective scenario: run from it again and get the same bytes.
TEST(Cli, EffectiveScenarioReproducesTheRunBitForBit) {
  QTemporaryDir tmp;
  const QString a = tmp.filePath("a"), b = tmp.filePath("b");
  ASSERT_EQ(fpisim({"--headless", "--preset", "paper-L5-noise-adaptive", "--set", "duration_s=1.5", "--set", "seed=7",
                    "--out", a, "--formats", "csv,json"}).exitCode, 0);
  const Result r = fpisim({"--headless", "--scenario", a + "/scenario.json", "--out", b, "--formats", "csv,json"});
  ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
  const QString csvA = readText(a + "/trajectory.csv");
  EXPECT_EQ(csvA.count('\n'), 1501);
  EXPECT_EQ(csvA, readText(b + "/trajectory.csv"));
  EXPECT_EQ(readText(a + "/metrics.json"), readText(b + "/metrics.json"));
  EXPECT_EQ(readJson(a + "/scenario.json")["seed"], 7);
}

TEST(Cli, DivergedRunExitsZeroAndSaysWhenAndWhy) {
  QTemporaryDir tmp;
  const QString out = tmp.filePath("l10");
  const Result r = fpisim({"--headless", "--preset", "paper-L10-adaptive", "--out", out, "--formats", "csv,json,png"});
  ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
  const auto m = readJson(out + "/metrics.json");
  ASSERT_EQ(m["status"], "diverged");
  EXPECT_FALSE(m["reason"].get<std::string>().empty());
  const auto steps = m["steps"].get<long>();
  EXPECT_NEAR(m["diverged_at_s"].get<double>(), steps * 1e-3, 1e-12);
  EXPECT_EQ(readText(out + "/trajectory.csv").count('\n'), steps + 1);
  EXPECT_TRUE(r.out.contains("diverged at t = "));
  EXPECT_TRUE(QFileInfo::exists(out + "/trajectory.png"));
}

TEST(Cli, ImageFormatsAreWrittenForEveryFigure) {
  QTemporaryDir tmp;
  const QString out = tmp.filePath("img");
  const Result r = fpisim({"--headless", "--preset", "paper-L5-adaptive", "--set", "duration_s=1", "--out", out,
                           "--formats", "png,svg,pdf", "--image-size", "800x600"});
  ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
  for (const char* fig : {"trajectory", "phase", "accelerations", "control", "rotation", "error"}) {
    const QImage png(out + "/" + fig + ".png");
    EXPECT_EQ(png.size(), QSize(800, 600)) << fig;
    EXPECT_TRUE(readText(out + "/" + fig + ".svg").contains("<svg")) << fig;
    QFile pdf(out + "/" + fig + ".pdf");
    ASSERT_TRUE(pdf.open(QIODevice::ReadOnly)) << fig;
    EXPECT_TRUE(pdf.read(5) == "%PDF-") << fig;
  }
  EXPECT_FALSE(QFileInfo::exists(out + "/trajectory.csv"));
  EXPECT_TRUE(QFileInfo::exists(out + "/scenario.json"));
  // No temporary file is left behind.
  EXPECT_TRUE(QDir(out).entryList({"*.part*"}, QDir::Files | QDir::Hidden).isEmpty());
}

struct BadInput {
  const char* what;
  QStringList args;
  const char* mustMention;
};

class CliBadInput : public ::testing::TestWithParam<BadInput> {};

// Status 2, one line on stderr naming the problem, nothing written.
TEST_P(CliBadInput, IsRefusedWithStatusTwoAndWritesNothing) {
  QTemporaryDir tmp;
  const BadInput& bad = GetParam();
  QStringList args;
  for (QString a : bad.args) args << a.replace("@OUT@", tmp.filePath("out")).replace("@TMP@", tmp.path());
  const Result r = fpisim(args, tmp.path());
  EXPECT_EQ(r.exitCode, 2) << bad.what << ": " << r.err.toStdString();
  EXPECT_EQ(r.err.trimmed().count('\n'), 0) << r.err.toStdString();
  EXPECT_TRUE(r.err.startsWith("fpisim: ")) << r.err.toStdString();
  EXPECT_TRUE(r.err.contains(bad.mustMention)) << bad.what << ": " << r.err.toStdString();
  EXPECT_FALSE(QFileInfo::exists(tmp.filePath("out"))) << bad.what;
}

INSTANTIATE_TEST_SUITE_P(
    Kinds, CliBadInput,
    ::testing::Values(
        BadInput{"unknown option", {"--headless", "--frobnicate", "--out", "@OUT@"}, "frobnicate"},
        BadInput{"unknown preset", {"--headless", "--preset", "paper-L7", "--out", "@OUT@"}, "valid presets: paper-L5-nonadaptive"},
        BadInput{"missing scenario file", {"--headless", "--scenario", "@TMP@/none.json", "--out", "@OUT@"}, "none.json"},
        BadInput{"scenario is a directory", {"--headless", "--scenario", "@TMP@", "--out", "@OUT@"}, "cannot read scenario file"},
        BadInput{"buffer too short", {"--headless", "--set", "buffer_length=2", "--out", "@OUT@"},
                 "buffer_length must be an integer >= 3, got 2"},
        BadInput{"unknown --set key", {"--headless", "--set", "controller.foo=1", "--out", "@OUT@"}, "controller.foo"},
        BadInput{"--set without =", {"--headless", "--set", "seed", "--out", "@OUT@"}, "KEY=VALUE"},
        BadInput{"lambda_a out of range", {"--headless", "--set", "controller.lambda_a=1.5", "--out", "@OUT@"},
                 "controller.lambda_a must be a number from 0 to 1"},
        BadInput{"NaN literal", {"--headless", "--set", "duration_s=NaN", "--out", "@OUT@"}, "duration_s"},
        BadInput{"bad integrator", {"--headless", "--set", "plant.integrator=rk4", "--out", "@OUT@"}, "plant.integrator"},
        BadInput{"unknown format", {"--headless", "--out", "@OUT@", "--formats", "csv,gif"}, "gif"},
        BadInput{"no --out", {"--headless", "--preset", "paper-L5-adaptive"}, "--out"},
        BadInput{"preset and scenario", {"--headless", "--preset", "paper-L5-adaptive", "--scenario", "x.json", "--out", "@OUT@"},
                 "not both"},
        BadInput{"screenshot not png", {"--screenshot", "@OUT@.jpg"}, ".png"},
        BadInput{"stray argument", {"--headless", "--out", "@OUT@", "extra"}, "extra"},
        BadInput{"seed 2^64", {"--headless", "--set", "seed=18446744073709551616", "--out", "@OUT@"}, "seed"},
        BadInput{"jobs without sweep", {"--headless", "--out", "@OUT@", "--jobs", "2"}, "--jobs"},
        BadInput{"cycle time above duration", {"--headless", "--set", "cycle_time_s=20", "--out", "@OUT@"},
                 "cycle_time_s must be <= duration_s"}),
    [](const auto& info) { return "case" + std::to_string(info.index); });

TEST(Cli, MalformedScenarioFileNamesLineAndColumn) {
  QTemporaryDir tmp;
  QFile f(tmp.filePath("bad.json"));
  ASSERT_TRUE(f.open(QIODevice::WriteOnly));
  f.write("{\n  \"buffer_length\": 5,\n  \"seed\": oops\n}\n");
  f.close();
  const Result r = fpisim({"--headless", "--scenario", f.fileName(), "--out", tmp.filePath("out")});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(r.err.contains("line 3, column")) << r.err.toStdString();
  EXPECT_TRUE(r.err.contains("bad.json")) << r.err.toStdString();
  EXPECT_FALSE(QFileInfo::exists(tmp.filePath("out")));
}

TEST(Cli, OutputThatIsAFileIsBadInput) {
  QTemporaryDir tmp;
  QFile f(tmp.filePath("taken"));
  ASSERT_TRUE(f.open(QIODevice::WriteOnly));
  f.write("keep me");
  f.close();
  const Result r = fpisim({"--headless", "--out", f.fileName()});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(r.err.contains("not a directory"));
  EXPECT_EQ(readText(f.fileName()), "keep me");
}

// Qt's start-up warnings about the runtime directory (unset, as in CI and as root without a
// session; or with other permissions, as under sudo) and the offscreen platform's size
// hints say nothing about the run: a failing screenshot prints its own line only.
TEST(Cli, FailingRunPrintsOnlyItsOwnLine) {
  QTemporaryDir tmp;
  const QString runtimeDir = tmp.filePath("runtime");
  ASSERT_TRUE(QDir().mkdir(runtimeDir));
  ASSERT_TRUE(QFile::setPermissions(runtimeDir, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner |
                                                    QFileDevice::ReadGroup | QFileDevice::ExeGroup));
  QProcessEnvironment unset = cleanEnvironment(), otherPermissions = cleanEnvironment();
  unset.remove("XDG_RUNTIME_DIR");
  otherPermissions.insert("XDG_RUNTIME_DIR", runtimeDir);
  for (const auto& env : {unset, otherPermissions}) {
    const Result r = fpisim({"--screenshot", "/proc/fpisim-cannot-be-here/shot.png", "--set", "duration_s=0.2"}, {}, 60000, env);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(r.err.toStdString(), "fpisim: cannot write screenshot '/proc/fpisim-cannot-be-here/shot.png': No such file or directory\n")
        << "XDG_RUNTIME_DIR=" << env.value("XDG_RUNTIME_DIR", "(unset)").toStdString();
  }
}

// A directory that cannot be created is a failure to write: status 1, the path named.
TEST(Cli, UnwritableOutputIsStatusOneAndNamesThePath) {
  const Result r = fpisim({"--headless", "--set", "duration_s=0.1", "--out", "/proc/fpisim-cannot-be-here/out"});
  EXPECT_EQ(r.exitCode, 1) << r.err.toStdString();
  EXPECT_TRUE(r.err.contains("/proc/fpisim-cannot-be-here/out")) << r.err.toStdString();
}

// A killed export never leaves a truncated file under a final name: the CSV is written
// under a hidden temporary name and renamed only when complete, so the complete file of
// an earlier export into the same directory stays intact.
TEST(Cli, KilledExportLeavesEarlierOutputsIntact) {
  QTemporaryDir tmp;
  const QString out = tmp.filePath("kill");
  ASSERT_EQ(fpisim({"--headless", "--set", "duration_s=0.5", "--out", out, "--formats", "csv,json"}).exitCode, 0);
  const QString before = readText(out + "/trajectory.csv");
  ASSERT_EQ(before.count('\n'), 501);

  QProcess p;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.remove("DISPLAY");
  p.setProcessEnvironment(env);
  // 5 million cycles: ~1.5 GB of CSV, far more than can be written before the kill.
  p.start(FPISIM_PATH, {"--headless", "--set", "duration_s=5000", "--out", out, "--formats", "csv,json"});
  ASSERT_TRUE(p.waitForStarted(10000));
  // Wait until the temporary CSV exists and has grown, then kill without warning.
  QString part;
  for (int i = 0; i < 200 && part.isEmpty(); ++i) {
    QThread::msleep(25);
    const auto found = QDir(out).entryList({".trajectory.*.part.csv"}, QDir::Files | QDir::Hidden);
    if (!found.isEmpty() && QFileInfo(out + "/" + found.first()).size() > (1 << 20)) part = found.first();
  }
  ASSERT_FALSE(part.isEmpty()) << "the export never started writing";
  p.kill();
  ASSERT_TRUE(p.waitForFinished(10000));
  EXPECT_EQ(p.exitStatus(), QProcess::CrashExit);

  EXPECT_EQ(readText(out + "/trajectory.csv"), before) << "the earlier complete CSV was touched";
  EXPECT_EQ(readJson(out + "/metrics.json")["steps"], 500);
  const QFileInfo leftover(out + "/" + part);
  EXPECT_TRUE(leftover.isHidden());
  std::printf("[kill test] killed after %lld bytes of the temporary %s; trajectory.csv still holds the earlier %lld bytes\n",
              static_cast<long long>(leftover.size()), part.toUtf8().constData(), static_cast<long long>(before.size()));
}

// --compare: both controllers with one noise sequence, overlay figures and both metric sets.
TEST(Cli, CompareRunsBothControllersWithTheSameNoise) {
  QTemporaryDir tmp;
  const QString out = tmp.filePath("cmp");
  const Result r = fpisim({"--headless", "--preset", "paper-L5-noise-adaptive", "--set", "duration_s=1", "--compare",
                           "--out", out, "--formats", "csv,json,png"});
  ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
  const auto a = fpi::test::readCsv((out + "/adaptive/trajectory.csv").toStdString());
  const auto b = fpi::test::readCsv((out + "/nonadaptive/trajectory.csv").toStdString());
  ASSERT_EQ(a.rows.size(), 1000u);
  ASSERT_EQ(b.rows.size(), 1000u);
  bool differ = false;
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    ASSERT_NEAR(a.rows[i][6] - a.rows[i][4], b.rows[i][6] - b.rows[i][4], 1e-15) << "noise of cycle " << i;  // q_meas − q
    differ = differ || a.rows[i][4] != b.rows[i][4];
  }
  EXPECT_TRUE(differ);
  for (const char* fig : {"trajectory", "phase", "accelerations", "control", "rotation", "error"})
    EXPECT_EQ(QImage(out + "/compare-" + fig + ".png").size(), QSize(1200, 800)) << fig;
  const auto m = readJson(out + "/metrics.json");
  EXPECT_EQ(m["adaptive"]["status"], "ok");
  EXPECT_EQ(m["nonadaptive"]["status"], "ok");
  EXPECT_DOUBLE_EQ(m["ratio_adaptive_to_nonadaptive"]["rms_error"].get<double>(),
                   m["adaptive"]["rms_error"].get<double>() / m["nonadaptive"]["rms_error"].get<double>());
  EXPECT_EQ(readJson(out + "/adaptive/scenario.json")["controller"]["adaptive"], true);
  EXPECT_EQ(readJson(out + "/nonadaptive/scenario.json")["controller"]["adaptive"], false);
}

TEST(Cli, SweepCsvIsTheSameForAnyNumberOfJobs) {
  QTemporaryDir tmp;
  const QStringList common = {"--headless", "--set", "duration_s=1", "--sweep", "buffer_length=3:12:1", "--sweep",
                              "controller.lambda_a=0.5,0.9", "--formats", "csv,png"};
  const Result one = fpisim(common + QStringList{"--jobs", "1", "--out", tmp.filePath("j1")});
  const Result two = fpisim(common + QStringList{"--jobs", "2", "--out", tmp.filePath("j2")});
  ASSERT_EQ(one.exitCode, 0) << one.err.toStdString();
  ASSERT_EQ(two.exitCode, 0) << two.err.toStdString();
  const QString csv = readText(tmp.filePath("j1/sweep.csv"));
  EXPECT_EQ(csv, readText(tmp.filePath("j2/sweep.csv")));
  EXPECT_EQ(csv.count('\n'), 21);
  EXPECT_TRUE(csv.startsWith("buffer_length,controller.lambda_a,status,diverged_at_s,steps,rms_error,"));
  EXPECT_TRUE(csv.contains("\n3,0.5,ok,,1000,"));
  EXPECT_EQ(QImage(tmp.filePath("j1/sweep.png")).size(), QSize(1200, 800));
  // A sweep row equals the single run with the same values.
  ASSERT_EQ(fpisim({"--headless", "--set", "duration_s=1", "--set", "buffer_length=3", "--set", "controller.lambda_a=0.5",
                    "--out", tmp.filePath("single"), "--formats", "json"}).exitCode, 0);
  const auto single = readJson(tmp.filePath("single/metrics.json"));
  const QString row = csv.split('\n')[1];
  EXPECT_EQ(row.split(',')[5].toDouble(), single["rms_error"].get<double>()) << row.toStdString();
}

TEST(Cli, BadSweepsAreRefusedWithStatusTwo) {
  QTemporaryDir tmp;
  const QString out = tmp.filePath("out");
  const std::pair<QStringList, const char*> cases[] = {
      {{"--sweep", "controller.nope=1:2:1"}, "unknown key 'controller.nope'"},
      {{"--sweep", "buffer_length=3:9:0"}, "STEP must not be 0"},
      {{"--sweep", "buffer_length=9:3:1"}, "is empty"},
      {{"--sweep", "buffer_length=1:4:1"}, "buffer_length must be an integer >= 3"},
      {{"--sweep", "seed=1:200:1", "--sweep", "buffer_length=3:102:1"}, "add --yes"},
  };
  for (const auto& [args, message] : cases) {
    const Result r = fpisim(QStringList{"--headless", "--out", out} + args);
    EXPECT_EQ(r.exitCode, 2) << message;
    EXPECT_TRUE(r.err.contains(message)) << r.err.toStdString();
    EXPECT_FALSE(QFileInfo::exists(out)) << message;
  }
}

TEST(Cli, PaperReportHasEveryPresetTheClaimsAndTheStabilityMap) {
  QTemporaryDir tmp;
  const QString out = tmp.filePath("report");
  const Result r = fpisim({"--headless", "--paper-report", "--out", out}, {}, 280000);
  ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
  const QString page = readText(out + "/index.html");
  ASSERT_FALSE(page.isEmpty());
  for (int fig = 2; fig <= 22; ++fig) EXPECT_TRUE(page.contains(QString("id=\"fig%1\"").arg(fig))) << fig;
  // Every image the page shows exists.
  QRegularExpression img("<img src=\"([^\"]+)\"");
  int images = 0;
  for (auto it = img.globalMatch(page); it.hasNext(); ++images) {
    const QString src = it.next().captured(1);
    EXPECT_FALSE(QImage(out + "/" + src).isNull()) << src.toStdString();
  }
  EXPECT_EQ(images, 1 + 2 * 21);
  EXPECT_TRUE(page.contains("paper-L10-adaptive"));
  EXPECT_TRUE(page.contains("In one sentence:"));
  EXPECT_GE(page.count("<span class=ok>yes</span>"), 4);
  EXPECT_TRUE(QFileInfo::exists(out + "/stability-L-lambda_a.csv"));
  EXPECT_EQ(readJson(out + "/paper-L10-adaptive/metrics.json")["status"], "diverged");
  EXPECT_EQ(readJson(out + "/paper-L5-adaptive/metrics.json")["status"], "ok");
}
