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

#include "core/presets.h"
#include "core/scenario.h"
#include "test_support.h"

namespace {

struct Result {
  int exitCode = -1;
  QString out, err;
};

// Runs fpisim with a clean environment: no display, no platform plugin chosen, so the
// headless paths must manage on their own. Bounded by a timeout.
Result fpisim(const QStringList& args, const QString& workDir = {}, int timeoutMs = 120000) {
  QProcess p;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.remove("DISPLAY");
  env.remove("WAYLAND_DISPLAY");
  env.remove("QT_QPA_PLATFORM");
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

TEST(Cli, ListPresetsPrintsTheTwentyFourWithADescriptionEach) {
  const Result r = fpisim({"--list-presets"});
  ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
  const auto lines = r.out.trimmed().split('\n');
  ASSERT_EQ(lines.size(), 24);  // SPEC.md §8 and §9.5
  EXPECT_TRUE(lines[0].startsWith("paper-L5-nonadaptive "));
  EXPECT_TRUE(lines[12].startsWith("beyond-rfpt-L5 "));
  for (int i = 0; i < lines.size(); ++i) {
    EXPECT_GT(lines[i].simplified().split(' ').size(), 4) << lines[i].toStdString();
    EXPECT_EQ(lines[i].contains("(seed paper fig. "), i < 12) << lines[i].toStdString();
  }
}

TEST(Cli, HelpDescribesTheModes) {
  const Result r = fpisim({"--help"});
  ASSERT_EQ(r.exitCode, 0);
  EXPECT_TRUE(r.out.startsWith("Usage: fpisim [options]")) << r.out.toStdString();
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
  const char* scenarioFile = nullptr;  // written to @TMP@/s.json first
};

class CliBadInput : public ::testing::TestWithParam<BadInput> {};

// Status 2, one line on stderr naming the problem, nothing written.
TEST_P(CliBadInput, IsRefusedWithStatusTwoAndWritesNothing) {
  QTemporaryDir tmp;
  const BadInput& bad = GetParam();
  if (bad.scenarioFile) {
    QFile f(tmp.filePath("s.json"));
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(bad.scenarioFile);
  }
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
                 "cycle_time_s must be <= duration_s"},
        // SPEC.md §9: kinds, RFPT, disturbances, events, nominals, --compare lists.
        BadInput{"unknown plant kind", {"--headless", "--set", "plant.kind=rocket", "--out", "@OUT@"},
                 "plant.kind must be one of \"van-der-pol\""},
        BadInput{"key of another kind", {"--headless", "--set", "plant.k3=5", "--out", "@OUT@"},
                 "plant.k3 is not a parameter of van-der-pol"},
        BadInput{"model key of another kind", {"--headless", "--preset", "beyond-duffing-linear-model", "--set", "model.k3=5",
                                               "--out", "@OUT@"},
                 "model.k3 is not a parameter of mass-spring-damper"},
        BadInput{"unknown deformation", {"--headless", "--set", "controller.deformation=rotation", "--out", "@OUT@"},
                 "controller.deformation must be one of"},
        BadInput{"RFPT K zero", {"--headless", "--set", "controller.rfpt.K=0", "--out", "@OUT@"},
                 "controller.rfpt.K must be a finite number other than 0"},
        BadInput{"RFPT B beyond 1", {"--headless", "--set", "controller.rfpt.B=2", "--out", "@OUT@"},
                 "controller.rfpt.B must be a number from -1 to 1 other than 0"},
        BadInput{"pulse without width", {"--headless", "--set", R"(disturbance=[{"kind": "pulse", "amplitude": 1}])", "--out", "@OUT@"},
                 "disturbance[0].width_s is required"},
        BadInput{"disturbance not a list", {"--headless", "--set", "disturbance=5", "--out", "@OUT@"},
                 "disturbance must be a list"},
        BadInput{"event of the delay", {"--headless", "--scenario", "@TMP@/s.json", "--out", "@OUT@"},
                 "events[1].set.plant.tau_s: plant.tau_s cannot be changed by an event",
                 R"({"events": [{"t_s": 1, "set": {"plant.m": 2}}, {"t_s": 2, "set": {"plant.tau_s": 0.01}}]})"},
        BadInput{"event value out of range", {"--headless", "--scenario", "@TMP@/s.json", "--out", "@OUT@"},
                 "events[0].set.controller.lambda_a must be a number from 0 to 1, got 3",
                 R"({"events": [{"t_s": 1, "set": {"controller.lambda_a": 3}}]})"},
        BadInput{"event before t = 0", {"--headless", "--scenario", "@TMP@/s.json", "--out", "@OUT@"},
                 "events[0].t_s must be a finite number >= 0", R"({"events": [{"t_s": -2, "set": {"plant.m": 2}}]})"},
        BadInput{"multisine without terms", {"--headless", "--set", "nominal.kind=multisine", "--out", "@OUT@"},
                 "nominal.terms must have 1 to 8 terms, got 0"},
        BadInput{"key of another nominal", {"--headless", "--set", "nominal.kind=smooth-step", "--set",
                                            "nominal.amplitude=2", "--out", "@OUT@"},
                 "nominal.amplitude is not a key of the smooth-step nominal"},
        BadInput{"unknown controller to compare", {"--headless", "--compare", "nonadaptive,pid", "--out", "@OUT@"},
                 "unknown controller 'pid'"},
        BadInput{"controller compared twice", {"--headless", "--compare=rfpt,rfpt", "--out", "@OUT@"}, "names 'rfpt' twice"},
        BadInput{"twin and compare", {"--twin", "--compare", "rfpt"}, "--twin or --compare"}),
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

// --compare LIST: one directory per controller, the overlays, and metrics.json with the
// ratios to the non-adaptive controller; the twin flips controller.adaptive in the events.
TEST(Cli, CompareTakesAListOfControllers) {
  QTemporaryDir tmp;
  QFile f(tmp.filePath("s.json"));
  ASSERT_TRUE(f.open(QIODevice::WriteOnly));
  f.write(R"({"duration_s": 1.5, "noise_amplitude": 0.002,
             "events": [{"t_s": 1.0, "set": {"controller.adaptive": false}}],
             "disturbance": [{"kind": "pulse", "t_s": 0.5, "width_s": 0.05, "amplitude": 200}]})");
  f.close();
  const QString out = tmp.filePath("cmp");
  const Result r = fpisim({"--headless", "--scenario", f.fileName(), "--compare", "nonadaptive,abstract-rotation,rfpt",
                           "--out", out, "--formats", "csv,json,png"});
  ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
  EXPECT_TRUE(r.out.contains("rms_error RFPT / non-adaptive = ")) << r.out.toStdString();
  const auto m = readJson(out + "/metrics.json");
  EXPECT_EQ(m["baseline"], "nonadaptive");
  for (const char* tag : {"nonadaptive", "abstract-rotation", "rfpt"}) {
    SCOPED_TRACE(tag);
    const auto own = readJson(out + "/" + tag + "/metrics.json");
    EXPECT_EQ(m[tag]["rms_error"], own["rms_error"]);
    EXPECT_EQ(fpi::test::readCsv((out + "/" + tag + "/trajectory.csv").toStdString()).rows.size(), 1500u);
  }
  for (const char* tag : {"abstract-rotation", "rfpt"})
    EXPECT_DOUBLE_EQ(m["ratio_to_nonadaptive"][tag]["rms_error"].get<double>(),
                     m[tag]["rms_error"].get<double>() / m["nonadaptive"]["rms_error"].get<double>())
        << tag;
  EXPECT_FALSE(m["ratio_to_nonadaptive"].contains("nonadaptive"));
  for (const char* fig : {"trajectory", "phase", "accelerations", "control", "rotation", "error"})
    EXPECT_FALSE(QImage(out + "/compare-" + fig + ".png").isNull()) << fig;
  const auto plain = readJson(out + "/nonadaptive/scenario.json");
  EXPECT_EQ(plain["controller"]["adaptive"], false);
  EXPECT_EQ(plain["events"][0]["set"]["controller.adaptive"], true);  // the twin: flipped
  EXPECT_EQ(plain["disturbance"][0]["amplitude"], 200.0);
  const auto rfpt = readJson(out + "/rfpt/scenario.json");
  EXPECT_EQ(rfpt["controller"]["deformation"], "rfpt");
  EXPECT_EQ(rfpt["events"][0]["set"]["controller.adaptive"], false);
  // Every controller saw the same noise.
  const auto a = fpi::test::readCsv((out + "/abstract-rotation/trajectory.csv").toStdString());
  const auto b = fpi::test::readCsv((out + "/rfpt/trajectory.csv").toStdString());
  for (std::size_t i = 0; i < a.rows.size(); i += 37)
    ASSERT_NEAR(a.rows[i][6] - a.rows[i][4], b.rows[i][6] - b.rows[i][4], 1e-15) << "noise of cycle " << i;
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
  EXPECT_EQ(images, 1 + 2 * 21 + 2 * 12);  // the map, figures 2–22, and twelve overlays beyond the paper
  EXPECT_TRUE(page.contains("paper-L10-adaptive"));
  EXPECT_TRUE(page.contains("In one sentence:"));
  EXPECT_GE(page.count("<span class=ok>yes</span>"), 4);
  EXPECT_TRUE(QFileInfo::exists(out + "/stability-L-lambda_a.csv"));
  EXPECT_EQ(readJson(out + "/paper-L10-adaptive/metrics.json")["status"], "diverged");
  EXPECT_EQ(readJson(out + "/paper-L5-adaptive/metrics.json")["status"], "ok");
  // Beyond the paper (SPEC.md §9.5): every preset against its twin, with its finding.
  ASSERT_TRUE(page.contains("<h2 id=\"beyond\">Beyond the paper</h2>"));
  for (const auto& p : fpi::presets()) {
    if (!p.figures.empty()) continue;
    const QString name = QString::fromStdString(p.name);
    EXPECT_TRUE(page.contains("<figure id=\"" + name + "\">")) << p.name;
    EXPECT_TRUE(QFileInfo::exists(out + "/" + name + "/adaptive/metrics.json")) << p.name;
    EXPECT_TRUE(QFileInfo::exists(out + "/" + name + "/nonadaptive/trajectory.csv")) << p.name;
  }
  EXPECT_EQ(readJson(out + "/beyond-mass-drop/adaptive/metrics.json")["status"], "diverged");
  EXPECT_EQ(readJson(out + "/beyond-rfpt-L5-noise/adaptive/metrics.json")["status"], "diverged");
  EXPECT_EQ(readJson(out + "/beyond-rfpt-L5-noise-K1e7/adaptive/metrics.json")["status"], "ok");
  EXPECT_EQ(readJson(out + "/beyond-kick/nonadaptive/scenario.json")["disturbance"][0]["amplitude"], 400.0);
}
