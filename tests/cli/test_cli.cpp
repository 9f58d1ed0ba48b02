#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QRegularExpression>
#include <QElapsedTimer>
#include <QThread>

#include <csignal>
#include <cmath>

#include <nlohmann/json.hpp>

#include "core/presets.h"
#include "core/scenario.h"
#include "cli_support.h"
#include "test_support.h"


TEST(Cli, ListPresetsPrintsTheTwentyFourWithADescriptionEach) {
  const Result r = fpisim({"--list-presets"});
  ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
  const auto lines = r.out.trimmed().split('\n');
  ASSERT_EQ(lines.size(), 24);  // docs/method.md §8 and §9.5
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
  EXPECT_TRUE(r.err.isEmpty()) << "a run of less than a second shows no progress: " << r.err.toStdString();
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
  // The buffer figure shows the last cycle computed, the one before the divergence.
  EXPECT_TRUE(QFileInfo::exists(out + "/buffer.png"));
}

TEST(Cli, ACsvOnlyExportWritesNoBufferFigure) {
  QTemporaryDir tmp;
  const QString out = tmp.filePath("csv");
  const Result r = fpisim({"--headless", "--preset", "paper-L5-adaptive", "--set", "duration_s=0.1", "--out", out,
                           "--formats", "csv"});
  ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
  EXPECT_FALSE(QFileInfo::exists(out + "/buffer.png"));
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
  // The buffer figure of the last cycle, in every image format (README "Buffer view").
  EXPECT_EQ(QImage(out + "/buffer.png").size(), QSize(800, 600));
  EXPECT_TRUE(readText(out + "/buffer.svg").contains("Buffers at cycle i = 999,"));
  EXPECT_TRUE(QFileInfo(out + "/buffer.pdf").size() > 1000);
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
        // docs/method.md §9: kinds, RFPT, disturbances, events, nominals, --compare lists.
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
        BadInput{"twin and compare", {"--twin", "--compare", "rfpt"}, "--twin or --compare"},
        BadInput{"stride 0", {"--headless", "--csv-stride", "0", "--out", "@OUT@"},
                 "--csv-stride must be an integer from 1 to 1000000000000, got '0'"},
        BadInput{"stride not a number", {"--headless", "--csv-stride", "2.5", "--out", "@OUT@"}, "got '2.5'"},
        BadInput{"window reversed", {"--headless", "--csv-window", "5:1", "--out", "@OUT@"},
                 "--csv-window 5:1: START must not be after STOP"},
        BadInput{"window not two numbers", {"--headless", "--csv-window", "1:x", "--out", "@OUT@"},
                 "--csv-window must be START:STOP, two finite times in seconds, got '1:x'"},
        BadInput{"window beyond the run", {"--headless", "--csv-window", "20:30", "--out", "@OUT@"},
                 "--csv-window 20:30 holds no cycle of the run (t = 0 to 9.999 s)"},
        BadInput{"stride without csv", {"--headless", "--csv-stride", "10", "--formats", "json", "--out", "@OUT@"},
                 "it needs csv in --formats"},
        BadInput{"window with a sweep", {"--headless", "--csv-window", "0:1", "--sweep", "seed=1,2", "--out", "@OUT@"},
                 "which --sweep does not write"},
        BadInput{"stride without headless", {"--csv-stride", "10"}, "--csv-stride needs --headless"},
        BadInput{"a 10^8-cycle CSV", {"--headless", "--set", "duration_s=100000", "--out", "@OUT@"},
                 "trajectory.csv would be about "},
        BadInput{"unknown language", {"--headless", "--lang", "de", "--out", "@OUT@"},
                 "--lang must be hu or en, got 'de'"},
        BadInput{"language given twice", {"--headless", "--lang", "hu", "--lang", "en", "--out", "@OUT@"},
                 "--lang given more than once"}),
    [](const auto& info) { return "case" + std::to_string(info.index); });

// --lang hu titles the figures in Hungarian; the data files are the same bytes in either
// language (no decimal commas, no translated keys).
TEST(Cli, LanguageChangesTheFiguresButNotTheFiles) {
  QTemporaryDir tmp;
  const QString hu = tmp.filePath("hu"), en = tmp.filePath("en");
  for (const auto& [lang, out] : {std::pair{"hu", hu}, std::pair{"en", en}}) {
    const Result r = fpisim({"--headless", "--lang", lang, "--preset", "paper-L5-adaptive", "--set", "duration_s=1",
                             "--formats", "csv,json,svg", "--out", out});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
  }
  for (const char* file : {"trajectory.csv", "metrics.json", "scenario.json"}) {
    const QString a = readText(hu + "/" + file), b = readText(en + "/" + file);
    EXPECT_FALSE(a.isEmpty()) << file;
    EXPECT_EQ(a, b) << file;
  }
  EXPECT_TRUE(readText(hu + "/phase.svg").contains(QString::fromUtf8("Fázisportré")));
  EXPECT_FALSE(readText(hu + "/phase.svg").contains("Phase portrait"));
  // The controller's name in the status line of the figures too ("adaptive — …" before).
  EXPECT_TRUE(readText(hu + "/phase.svg").contains(QString::fromUtf8("adaptív — "))) << "the controller's name";
  EXPECT_TRUE(readText(en + "/phase.svg").contains(QString::fromUtf8("adaptive — ")));
  EXPECT_TRUE(readText(en + "/phase.svg").contains("Phase portrait"));
  EXPECT_TRUE(readText(hu + "/control.svg").contains(QString::fromUtf8("Vezérlő erő")));

  // Without --lang the language is the system's; --lang overrides it.
  QProcessEnvironment hungarianSystem = cleanEnvironment();
  hungarianSystem.insert("LC_ALL", "hu_HU.UTF-8");
  const QString system = tmp.filePath("system"), overridden = tmp.filePath("overridden");
  const QStringList run = {"--headless", "--preset", "paper-L5-adaptive", "--set", "duration_s=1", "--formats", "svg"};
  ASSERT_EQ(fpisim(run + QStringList{"--out", system}, {}, 120000, hungarianSystem).exitCode, 0);
  ASSERT_EQ(fpisim(run + QStringList{"--lang", "en", "--out", overridden}, {}, 120000, hungarianSystem).exitCode, 0);
  EXPECT_TRUE(readText(system + "/phase.svg").contains(QString::fromUtf8("Fázisportré")));
  EXPECT_TRUE(readText(overridden + "/phase.svg").contains("Phase portrait"));
}

// --help and the command line's own messages follow the language as the figures do: --lang,
// else the system locale. The expected texts are the Hungarian entries of
// translations/fpilab_hu.ts for these options and messages.
TEST(Cli, HelpAndUsageErrorsFollowTheLanguage) {
  const Result hu = fpisim({"--help", "--lang", "hu"});
  ASSERT_EQ(hu.exitCode, 0) << hu.err.toStdString();
  EXPECT_TRUE(hu.out.startsWith(QString::fromUtf8("Használat: fpisim [kapcsolók]\n"))) << hu.out.left(200).toStdString();
  EXPECT_TRUE(hu.out.contains(QString::fromUtf8("Ennek a súgónak a kiírása, majd kilépés."))) << hu.out.toStdString();
  EXPECT_TRUE(hu.out.contains(QString::fromUtf8("Indulás a FILE forgatókönyvfájlból (JSON)."))) << hu.out.toStdString();
  EXPECT_TRUE(hu.out.contains(QString::fromUtf8("A --sweep szálainak száma"))) << hu.out.toStdString();
  EXPECT_TRUE(hu.out.contains("--scenario <FILE>")) << "option and value names stay as they are";
  EXPECT_FALSE(hu.out.contains("Show this help and exit."));
  EXPECT_FALSE(hu.out.contains("Start from the scenario file"));

  const Result en = fpisim({"--help", "--lang=en"});
  ASSERT_EQ(en.exitCode, 0) << en.err.toStdString();
  EXPECT_TRUE(en.out.startsWith("Usage: fpisim [options]\n"));
  EXPECT_TRUE(en.out.contains("Show this help and exit."));
  EXPECT_TRUE(en.out.contains("Start from the scenario file FILE (JSON)."));
  EXPECT_FALSE(en.out.contains(QString::fromUtf8("forgatókönyvfájlból")));

  // A usage error: exit status 2, nothing on stdout, the message in the chosen language.
  const QStringList badJobs = {"--headless", "--out", "unused", "--sweep", "controller.lambda_a=0.1,0.2", "--jobs", "0"};
  const Result jobsHu = fpisim(badJobs + QStringList{"--lang", "hu"});
  EXPECT_EQ(jobsHu.exitCode, 2);
  EXPECT_TRUE(jobsHu.out.isEmpty());
  EXPECT_TRUE(jobsHu.err.contains(QString::fromUtf8("a --jobs 1 és 256 közötti egész szám legyen, a megadott érték '0'")))
      << jobsHu.err.toStdString();
  const Result jobsEn = fpisim(badJobs + QStringList{"--lang", "en"});
  EXPECT_EQ(jobsEn.exitCode, 2);
  EXPECT_TRUE(jobsEn.err.contains("--jobs must be an integer from 1 to 256, got '0'")) << jobsEn.err.toStdString();
  // QCommandLineParser's own message, with the hint after it.
  const Result unknown = fpisim({"--no-such-option", "--lang", "hu"});
  EXPECT_EQ(unknown.exitCode, 2);
  EXPECT_TRUE(unknown.err.contains(QString::fromUtf8("Ismeretlen kapcsoló: 'no-such-option'. (lásd: 'fpisim --help')")))
      << unknown.err.toStdString();

  // An unknown --lang is still refused (in the system's language, here English).
  const Result badLang = fpisim({"--headless", "--out", "unused", "--lang", "de"});
  EXPECT_EQ(badLang.exitCode, 2);
  EXPECT_TRUE(badLang.err.contains("--lang must be hu or en, got 'de'")) << badLang.err.toStdString();
  EXPECT_TRUE(badLang.out.isEmpty());

  // Without --lang: the system locale (QLocale reads LC_ALL even where the locale is not
  // installed); --lang overrides it; LANGUAGE outranks LC_ALL=C.UTF-8 in Qt's choice.
  QProcessEnvironment hungarianSystem = cleanEnvironment();
  hungarianSystem.insert("LC_ALL", "hu_HU.UTF-8");
  const Result system = fpisim({"--help"}, {}, 120000, hungarianSystem);
  EXPECT_EQ(system.exitCode, 0);
  EXPECT_TRUE(system.out.contains(QString::fromUtf8("Ennek a súgónak a kiírása"))) << system.out.left(300).toStdString();
  const Result overridden = fpisim({"--help", "--lang", "en"}, {}, 120000, hungarianSystem);
  EXPECT_TRUE(overridden.out.contains("Show this help and exit."));
  QProcessEnvironment hungarianLanguage = cleanEnvironment();
  hungarianLanguage.insert("LANGUAGE", "hu");
  EXPECT_TRUE(fpisim({"--help"}, {}, 120000, hungarianLanguage).out.contains(QString::fromUtf8("Használat: fpisim")));
  EXPECT_TRUE(fpisim({"--help"}).out.startsWith("Usage: fpisim [options]\n")) << "the tests' own environment is English";
}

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
    // Refused before the window opens (the destination is checked first): bad input, status 2.
    const Result r = fpisim({"--screenshot", "/proc/fpisim-cannot-be-here/shot.png", "--set", "duration_s=0.2"}, {}, 60000, env);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err.toStdString(), "fpisim: --screenshot: the directory '/proc/fpisim-cannot-be-here' does not exist\n")
        << "XDG_RUNTIME_DIR=" << env.value("XDG_RUNTIME_DIR", "(unset)").toStdString();
  }
}

// A directory that cannot be created is bad input, found before any cycle is computed:
// status 2, the path named, nothing written.
TEST(Cli, UnwritableOutputIsRefusedBeforeTheRunAndNamesThePath) {
  const Result r = fpisim({"--headless", "--set", "duration_s=0.1", "--out", "/proc/fpisim-cannot-be-here/out"});
  EXPECT_EQ(r.exitCode, 2) << r.err.toStdString();
  EXPECT_TRUE(r.err.contains("/proc/fpisim-cannot-be-here/out")) << r.err.toStdString();
  EXPECT_TRUE(r.out.isEmpty()) << "no run was made: " << r.out.toStdString();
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


// "12% (120000000 of 1000000000 cycles), 5.1 M cycles/s, 2 min 52 s left"
bool isProgressLine(const QString& line) {
  static const QRegularExpression progress(R"(^\d+% \(\d+ of \d+ cycles\), [0-9.]+ (k |M |G )?cycles/s(, .+ left)?$)");
  return progress.match(line).hasMatch();
}

// A run slow enough to be stopped (10⁴ Euler substeps a cycle: some 30 µs a cycle here,
// 10⁶ cycles) that keeps the scenario's behaviour; its CSV would be about 300 MB.
const QStringList kSlowRun = {"--headless", "--set", "duration_s=1000", "--set", "plant.substeps=10000"};

// Not a terminal: plain lines, at most one a second; each says how many of the cycles
// are done, the rate and the time left, and they advance. SIGTERM stops the run.
TEST(Cli, ProgressLinesAppearForALongRunWhenStderrIsNotATerminal) {
  QTemporaryDir tmp;
  Background run(kSlowRun + QStringList{"--out", tmp.filePath("out"), "--formats", "json"});
  ASSERT_TRUE(run.waitForLines(2)) << run.err.toStdString();
  EXPECT_EQ(run.finish(SIGTERM), 1) << run.err.toStdString();
  const QRegularExpression line(R"(^(\d+)% \((\d+) of 1000000 cycles\), [0-9.]+ (k |M )?cycles/s, .+ left$)");
  const QStringList lines = run.lines();
  ASSERT_GE(lines.size(), 3);
  std::uint64_t previous = 0;
  for (int i = 0; i < 2; ++i) {
    const auto m = line.match(lines[i]);
    ASSERT_TRUE(m.hasMatch()) << lines[i].toStdString();
    const std::uint64_t done = m.captured(2).toULongLong();
    EXPECT_EQ(m.captured(1).toULongLong(), done * 100 / 1000000) << lines[i].toStdString();
    EXPECT_GT(done, previous);
    previous = done;
  }
  EXPECT_TRUE(lines.last().startsWith("fpisim: interrupted: the ")) << lines.last().toStdString();
  const auto metrics = readJson(tmp.filePath("out/metrics.json"));
  EXPECT_EQ(metrics["status"], "stopped");
  EXPECT_GE(metrics["steps"].get<std::uint64_t>(), previous);
}

// Ctrl+C after the first progress line: the cycles computed are written — CSV, figures,
// and metrics.json with status "stopped", reason "interrupted", steps and the metrics of
// exactly those cycles (recomputed here from the CSV) — atomically; exit status 1.
TEST(Cli, InterruptAfterTheFirstProgressLineWritesWhatWasComputed) {
  QTemporaryDir tmp;
  const QString out = tmp.filePath("out");
  Background run(kSlowRun + QStringList{"--out", out, "--formats", "csv,json,png"});
  ASSERT_TRUE(run.waitForLines(1)) << run.err.toStdString();
  EXPECT_EQ(run.finish(SIGINT), 1) << run.err.toStdString();
  EXPECT_TRUE(run.lines().last().startsWith("fpisim: interrupted: the ")) << run.err.toStdString();

  const auto metrics = readJson(out + "/metrics.json");
  EXPECT_EQ(metrics["status"], "stopped");
  EXPECT_EQ(metrics["reason"], "interrupted");
  const auto steps = metrics["steps"].get<std::int64_t>();
  EXPECT_GT(steps, 0);
  EXPECT_LT(steps, 1000000);
  const auto csv = fpi::test::readCsv((out + "/trajectory.csv").toStdString());
  ASSERT_EQ(static_cast<std::int64_t>(csv.rows.size()), steps);
  EXPECT_EQ(csv.rows.back()[0], static_cast<double>(steps - 1) * 1e-3);
  double sumE2 = 0;
  for (const auto& row : csv.rows) sumE2 += (row[1] - row[4]) * (row[1] - row[4]);  // e = qN − q
  EXPECT_NEAR(metrics["rms_error"].get<double>(), std::sqrt(sumE2 / static_cast<double>(steps)), 1e-12);
  for (const char* fig : {"trajectory", "phase", "accelerations", "control", "rotation", "error"})
    EXPECT_EQ(QImage(out + "/" + fig + ".png").size(), QSize(1200, 800)) << fig;
  EXPECT_TRUE(QDir(out).entryList({"*.part*"}, QDir::Files | QDir::Hidden).isEmpty());
}

// --compare stopped during its first run: that run is written as stopped, the second is
// not started, and the comparison's metrics.json says so.
TEST(Cli, InterruptedCompareKeepsTheRunInHandAndStartsNoOther) {
  QTemporaryDir tmp;
  const QString out = tmp.filePath("out");
  Background run(kSlowRun + QStringList{"--compare", "--out", out, "--formats", "json"});
  ASSERT_TRUE(run.waitForLines(1)) << run.err.toStdString();
  EXPECT_TRUE(run.lines().first().contains(" of 2000000 cycles)")) << run.err.toStdString();
  EXPECT_EQ(run.finish(SIGINT), 1) << run.err.toStdString();
  const auto metrics = readJson(out + "/metrics.json");
  EXPECT_EQ(metrics["status"], "stopped");
  EXPECT_EQ(metrics["adaptive"]["status"], "stopped");
  EXPECT_FALSE(metrics.contains("nonadaptive"));
  EXPECT_EQ(readJson(out + "/adaptive/metrics.json")["status"], "stopped");
  EXPECT_FALSE(QFileInfo::exists(out + "/nonadaptive"));
}

// 10⁸ cycles would write about 29.8 GB (a real run's file): refused before any cycle is
// computed — the output directory is never made — with the estimate and the ways out.
TEST(Cli, AHundredMillionCycleCsvIsRefusedBeforeComputing) {
  QTemporaryDir tmp;
  QElapsedTimer timer;
  timer.start();
  const Result r = fpisim({"--headless", "--set", "duration_s=100000", "--out", tmp.filePath("out")});
  EXPECT_LT(timer.elapsed(), 30000);  // generous; computing the run would take minutes
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_FALSE(QFileInfo::exists(tmp.filePath("out")));
  const auto size = QRegularExpression(R"(about ([0-9.]+) GB \(100000000 rows\))").match(r.err);
  ASSERT_TRUE(size.hasMatch()) << r.err.toStdString();
  EXPECT_NEAR(size.captured(1).toDouble(), 29.8, 0.05 * 29.8);
  for (const char* way : {"--csv-stride N", "--csv-window START:STOP", "--yes"})
    EXPECT_TRUE(r.err.contains(way)) << way;
}

// --csv-stride keeps cycles 0, N, 2N, … and the last; --csv-window the rows within it;
// the metrics are those of every cycle either way.
TEST(Cli, CsvStrideAndWindowWriteTheRowsAsked) {
  QTemporaryDir tmp;
  auto run = [&](const QString& name, const QStringList& extra, const char* preset = "paper-L5-adaptive") {
    const Result r = fpisim(QStringList{"--headless", "--preset", preset, "--set", "duration_s=1", "--out",
                                        tmp.filePath(name), "--formats", "csv,json"} + extra);
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    std::vector<double> t;
    for (const auto& row : fpi::test::readCsv(tmp.filePath(name + "/trajectory.csv").toStdString()).rows)
      t.push_back(row[0]);
    return t;
  };
  const double dt = 1e-3;
  const auto all = run("all", {});
  ASSERT_EQ(all.size(), 1000u);
  EXPECT_EQ(run("stride", {"--csv-stride", "300"}), (std::vector<double>{all[0], all[300], all[600], all[900], all[999]}));
  EXPECT_EQ(readText(tmp.filePath("stride/metrics.json")), readText(tmp.filePath("all/metrics.json")));
  const auto window = run("window", {"--csv-window", "0.25:0.5"});
  ASSERT_EQ(window.size(), 251u);
  EXPECT_EQ(window.front(), 250 * dt);
  EXPECT_EQ(window.back(), 500 * dt);
  EXPECT_EQ(readText(tmp.filePath("window/metrics.json")), readText(tmp.filePath("all/metrics.json")));
  EXPECT_EQ(run("both", {"--csv-window", "0.25:0.55", "--csv-stride", "100"}),
            (std::vector<double>{all[300], all[400], all[500], all[550]}));
  // A diverged run keeps its last computed row.
  const auto diverged = run("diverged", {"--csv-stride", "100"}, "paper-L10-adaptive");
  const auto steps = readJson(tmp.filePath("diverged/metrics.json"))["steps"].get<std::int64_t>();
  ASSERT_GT(steps % 100, 1);
  EXPECT_EQ(static_cast<std::int64_t>(diverged.size()), (steps + 99) / 100 + 1);
  EXPECT_EQ(diverged.back(), static_cast<double>(steps - 1) * dt);
}

// Any write error while the CSV streams (here the file-size limit of `ulimit -f`, whose
// writes fail with EFBIG): one line naming the file and the cause, status 1, and neither
// a partial file under the final name nor a temporary.
TEST(Cli, AWriteErrorDuringTheCsvFailsCleanly) {
  QTemporaryDir tmp;
  const QString out = tmp.filePath("out");
  QProcess p;
  p.setProcessEnvironment(cleanEnvironment());
  // SIGXFSZ ignored (an ignored signal stays ignored across exec), 256 KiB at most a file.
  p.start("bash", QStringList{"-c", "trap '' XFSZ; ulimit -f 256; exec \"$0\" \"$@\"", FPISIM_PATH, "--headless",
                              "--out", out, "--formats", "csv,json"});
  ASSERT_TRUE(p.waitForFinished(60000));
  const QString err = QString::fromUtf8(p.readAllStandardError());
  EXPECT_EQ(p.exitCode(), 1) << err.toStdString();
  const QStringList lines = err.split('\n', Qt::SkipEmptyParts);
  ASSERT_FALSE(lines.isEmpty());
  EXPECT_EQ(lines.last().toStdString(), "fpisim: cannot write '" + out.toStdString() + "/trajectory.csv': write failed: File too large");
  for (int i = 0; i + 1 < lines.size(); ++i) EXPECT_TRUE(isProgressLine(lines[i])) << lines[i].toStdString();
  EXPECT_TRUE(QDir(out).entryList(QDir::Files | QDir::Hidden).isEmpty()) << QDir(out).entryList(QDir::Files | QDir::Hidden).join(" ").toStdString();
}

// A file system that fills up while the CSV is written: a small tmpfs, mounted in a mount
// namespace of its own (root, or an unprivileged user namespace where the system allows
// one). fpisim is paused once its CSV has started, the rest of the tmpfs is filled, and it
// goes on: its next block meets ENOSPC. Before that, a CSV larger than the tmpfs is
// refused (status 2) naming both figures.
TEST(Cli, AFullFileSystemFailsCleanly) {
  QTemporaryDir tmp;
  const QString mountPoint = tmp.filePath("disk");
  ASSERT_TRUE(QDir().mkdir(mountPoint));
  const QString script = R"sh(
set -u
disk=$1; fpisim=$2; logs=$3
mount -t tmpfs -o size=16m fpi-test-disk "$disk" || exit 77
"$fpisim" --headless --set duration_s=100 --out "$disk/big" --formats csv,json 2> "$logs/big.err"
echo "big=$?"
[ -e "$disk/big" ] && echo "big directory made"
"$fpisim" --headless --set duration_s=10000 --csv-stride 200 --out "$disk/full" --formats csv,json 2> "$logs/full.err" &
pid=$!
for i in $(seq 1 3000); do
  part=$(ls -A "$disk/full" 2>/dev/null | grep 'part' | head -n 1)
  [ -n "$part" ] && [ -s "$disk/full/$part" ] && break
  sleep 0.01
done
kill -STOP $pid
dd if=/dev/zero of="$disk/filler" bs=64k 2>/dev/null
kill -CONT $pid
wait $pid
echo "full=$?"
echo "left: $(ls -A "$disk/full" | tr '\n' ' ')"
)sh";
  QProcess p;
  p.setProcessEnvironment(cleanEnvironment());
  const QStringList scriptArgs = {"bash", "-c", script, "fpi-full-disk", mountPoint, FPISIM_PATH, tmp.path()};
  p.start("unshare", QStringList{"--mount", "--propagation", "private"} + scriptArgs);
  if (!p.waitForFinished(120000) || p.exitCode() != 0) {
    // Not root: an unprivileged user namespace, where the system allows one.
    p.start("unshare", QStringList{"--user", "--map-root-user", "--mount", "--propagation", "private"} + scriptArgs);
    if (!p.waitForFinished(120000) || p.exitCode() != 0)
      GTEST_SKIP() << "cannot mount a tmpfs here (needs root or user namespaces): "
                   << QString::fromUtf8(p.readAllStandardError()).toStdString();
  }
  const QString report = QString::fromUtf8(p.readAllStandardOutput());
  EXPECT_TRUE(report.contains("big=2\n")) << report.toStdString();
  EXPECT_FALSE(report.contains("big directory made"));
  const QString big = readText(tmp.filePath("big.err"));
  EXPECT_TRUE(big.contains("trajectory.csv would be about 30.0 MB (100000 rows), more than the 16.8 MB free on the file "
                           "system of '" + mountPoint + "/big'")) << big.toStdString();
  EXPECT_TRUE(report.contains("full=1\n")) << report.toStdString();
  EXPECT_TRUE(report.contains("left: \n")) << "no partial file, no temporary: " << report.toStdString();
  // The error is stderr's one line besides progress lines (a slow build prints some first).
  const QStringList lines = readText(tmp.filePath("full.err")).split('\n', Qt::SkipEmptyParts);
  ASSERT_FALSE(lines.isEmpty());
  EXPECT_EQ(lines.last().toStdString(),
            "fpisim: cannot write '" + mountPoint.toStdString() + "/full/trajectory.csv': write failed: No space left on device");
  for (int i = 0; i + 1 < lines.size(); ++i) EXPECT_TRUE(isProgressLine(lines[i])) << lines[i].toStdString();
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

// docs/method.md §7: 0.3:0.9:0.3 is 0.3, 0.6 and 0.9 exactly — in sweep.csv and in the runs,
// whose rows equal single runs with --set controller.lambda_a=0.9 (the double nearest 0.9).
TEST(Cli, SweepRangesAreTheDecimalsTypedInTheCsvAndTheRuns) {
  QTemporaryDir tmp;
  const Result r = fpisim({"--headless", "--set", "duration_s=0.5", "--sweep", "controller.lambda_a=0.3:0.9:0.3", "--out",
                           tmp.filePath("sweep"), "--formats", "csv"});
  ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
  const QStringList rows = readText(tmp.filePath("sweep/sweep.csv")).trimmed().split('\n');
  ASSERT_EQ(rows.size(), 4);
  QStringList values;
  for (int i = 1; i < rows.size(); ++i) values << rows[i].section(',', 0, 0);
  EXPECT_EQ(values, (QStringList{"0.3", "0.6", "0.9"}));
  ASSERT_EQ(fpisim({"--headless", "--set", "duration_s=0.5", "--set", "controller.lambda_a=0.9", "--out",
                    tmp.filePath("single"), "--formats", "json"}).exitCode, 0);
  const auto single = readJson(tmp.filePath("single/metrics.json"));
  char expected[64];
  std::snprintf(expected, sizeof expected, "%.17g", single["rms_error"].get<double>());
  EXPECT_EQ(rows[3].section(',', 4, 4).toStdString(), expected) << rows[3].toStdString();
}

// Three keys: one heat map per value of the third; beyond twelve maps no image, and
// stderr says so (the run itself is made: status 0, sweep.csv complete).
TEST(Cli, SweepsOfThreeKeysDrawSmallMultiplesOrSayWhyNot) {
  QTemporaryDir tmp;
  const QStringList common = {"--headless", "--set", "duration_s=0.2", "--sweep", "buffer_length=3,5", "--sweep",
                              "controller.lambda_a=0.5,0.9", "--formats", "csv,png"};
  const Result three = fpisim(common + QStringList{"--sweep", "noise_amplitude=0,0.01,0.02", "--out", tmp.filePath("three")});
  ASSERT_EQ(three.exitCode, 0) << three.err.toStdString();
  EXPECT_TRUE(three.err.isEmpty()) << three.err.toStdString();
  EXPECT_EQ(QImage(tmp.filePath("three/sweep.png")).size(), QSize(1200, 800));
  EXPECT_EQ(readText(tmp.filePath("three/sweep.csv")).count('\n'), 1 + 12);

  const Result many = fpisim(common + QStringList{"--sweep", "seed=1:13:1", "--out", tmp.filePath("many")});
  ASSERT_EQ(many.exitCode, 0) << many.err.toStdString();
  EXPECT_EQ(many.err.toStdString(),
            "fpisim: no sweep figure written: 13 maps, one per value of seed, would be too many for one figure (at most "
            "12); the results are in sweep.csv\n");
  EXPECT_EQ(QDir(tmp.filePath("many")).entryList(QDir::Files | QDir::Hidden), QStringList{"sweep.csv"});
  EXPECT_EQ(readText(tmp.filePath("many/sweep.csv")).count('\n'), 1 + 52);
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

// The pendulum's finding and table row give its errors in rad (its position is an angle),
// where the van der Pol presets' are in m.
void expectPendulumUnits(const QString& page) {
  const qsizetype figure = page.indexOf("<figure id=\"beyond-pendulum-step\">");
  ASSERT_GE(figure, 0);
  const QString caption = page.mid(figure, page.indexOf("</figure>", figure) - figure);
  const QRegularExpression metres("\\d m\\b"), radians("\\d rad\\b");
  EXPECT_TRUE(caption.contains(radians)) << caption.toStdString();
  EXPECT_FALSE(caption.contains(metres)) << caption.toStdString();
  const qsizetype row = page.indexOf("<tr><td><a href=\"#beyond-pendulum-step\">");
  ASSERT_GE(row, 0);
  const QString cells = page.mid(row, page.indexOf("</tr>", row) - row);
  EXPECT_TRUE(cells.contains(radians)) << cells.toStdString();
  EXPECT_FALSE(cells.contains(metres)) << cells.toStdString();
  // A van der Pol preset keeps metres.
  const qsizetype kick = page.indexOf("<figure id=\"beyond-kick\">");
  ASSERT_GE(kick, 0);
  EXPECT_TRUE(page.mid(kick, page.indexOf("</figure>", kick) - kick).contains(metres));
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
  // Beyond the paper (docs/method.md §9.5): every preset against its twin, with its finding.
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
  expectPendulumUnits(page);
}

// --lang hu: the report says why runs diverged in Hungarian (RFPT's and the rotation's
// reasons alike), and its status cells too; the data files keep the English reason.
TEST(Cli, PaperReportInHungarianSaysWhyRunsDivergedInHungarian) {
  QTemporaryDir tmp;
  const QString out = tmp.filePath("report");
  const Result r = fpisim({"--headless", "--lang", "hu", "--paper-report", "--out", out}, {}, 280000);
  ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
  const QString page = readText(out + "/index.html");
  ASSERT_FALSE(page.isEmpty());
  // The explanations stay English; the reasons in them, and the tables' cells, do not.
  for (const char* english : {"buffer norm", "non-finite"}) EXPECT_FALSE(page.contains(english)) << english;
  EXPECT_TRUE(page.contains("puffernorma ≥ R"));
  auto rowOf = [&](const QString& start) {
    const qsizetype at = page.indexOf(start);
    return at < 0 ? QString() : page.mid(at, page.indexOf("</tr>", at) - at);
  };
  for (const QString& row : {rowOf("<tr><td><a href=\"paper-L10-adaptive/\">"),
                             rowOf("<tr><td><a href=\"#beyond-rfpt-L5-noise\">"),
                             rowOf("<tr><td><a href=\"#beyond-mass-drop\">")}) {
    ASSERT_FALSE(row.isEmpty());
    EXPECT_TRUE(row.contains("divergált: t =")) << row.toStdString();
    EXPECT_FALSE(row.contains("diverged")) << row.toStdString();
  }
  EXPECT_TRUE(rowOf("<tr><td><a href=\"paper-L5-adaptive/\">").contains("<td>rendben</td>"));
  EXPECT_EQ(readJson(out + "/paper-L10-adaptive/metrics.json")["reason"], "buffer norm ≥ R");
  expectPendulumUnits(page);
}
