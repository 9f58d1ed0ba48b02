// fpisim --tune (README, "Tuning"): its outputs, best.json against a run of it, the same
// bytes for the same command, robust tunes against single runs of the variants, and bad
// input refused with status 2 and nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <cstdio>

#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <nlohmann/json.hpp>

#include "cli_support.h"

namespace {

// A cheap tune: 1 s runs (1000 cycles), 30 points.
const QStringList kCheap = {"--headless",
                            "--preset",
                            "paper-L5-noise-adaptive",
                            "--set",
                            "duration_s=1",
                            "--tune",
                            "controller.lambda_a=0.1:1",
                            "--tune",
                            "controller.Lambda_per_s=0.5:20",
                            "--budget",
                            "30"};

std::string digits17(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// The rms_error of one fpisim run (metrics.json).
double runRmsError(const QStringList& args, const QString& out) {
  const Result r = fpisim(QStringList{"--headless", "--formats", "json", "--out", out} + args);
  EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
  return readJson(out + "/metrics.json")["rms_error"].get<double>();
}

}  // namespace

TEST(CliTune, WritesItsFilesAndBestJsonReproducesTheBestObjective) {
  QTemporaryDir tmp;
  const QString out = tmp.filePath("tune");
  const Result r = fpisim(kCheap + QStringList{"--out", out});
  ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
  EXPECT_TRUE(r.out.startsWith("tune: 30 points (30 runs")) << r.out.toStdString();
  EXPECT_EQ(QDir(out).entryList(QDir::Files | QDir::Hidden, QDir::Name),
            (QStringList{"best.json", "tune.csv", "tune.json", "tune.png"}));
  EXPECT_EQ(QImage(out + "/tune.png").size(), QSize(1200, 800));
  const auto tune = readJson(out + "/tune.json");
  EXPECT_EQ(tune["objective"], "rms_error");
  EXPECT_EQ(tune["evaluations"], 30);
  EXPECT_EQ(tune["runs"], 30);
  EXPECT_EQ(tune["stop_reason"], "budget");
  const auto& best = tune["best"];
  const double objective = best["objective"].get<double>();
  // The preset's own values are the first point, and nothing is worse than where it began.
  EXPECT_EQ(tune["start"]["values"]["controller.lambda_a"].get<double>(), 0.9);
  EXPECT_LE(objective, tune["start"]["objective"].get<double>());

  // best.json is the preset with the best values, and its run gives the objective exactly.
  const auto scenario = readJson(out + "/best.json");
  EXPECT_EQ(scenario["controller"]["lambda_a"], best["values"]["controller.lambda_a"]);
  EXPECT_EQ(scenario["controller"]["Lambda_per_s"], best["values"]["controller.Lambda_per_s"]);
  EXPECT_EQ(scenario["noise_amplitude"].get<double>(), 0.02);
  EXPECT_EQ(runRmsError({"--scenario", out + "/best.json"}, tmp.filePath("again")), objective);
  EXPECT_EQ(readJson(tmp.filePath("again/metrics.json")), best["variants"][0]["metrics"]);

  // tune.csv: a row per point in order; the best's row holds the objective to 17 digits.
  const QStringList rows = readText(out + "/tune.csv").trimmed().split('\n');
  ASSERT_EQ(rows.size(), 31);
  EXPECT_EQ(rows[0], "evaluation,phase,controller.lambda_a,controller.Lambda_per_s,objective,rms_error,status");
  EXPECT_TRUE(rows[1].startsWith("1,start,0.9,2,")) << rows[1].toStdString();
  const QStringList row = rows[best["evaluation"].get<int>()].split(',');
  EXPECT_EQ(row[4].toStdString(), digits17(objective));
  EXPECT_EQ(row[6], "ok");
}

TEST(CliTune, TheSameCommandWritesTheSameBytesForAnyNumberOfJobs) {
  QTemporaryDir tmp;
  const QStringList robust = kCheap + QStringList{"--over", "plant.m=1.5,3", "--formats", "csv,json"};
  ASSERT_EQ(fpisim(robust + QStringList{"--jobs", "1", "--out", tmp.filePath("a")}).exitCode, 0);
  ASSERT_EQ(fpisim(robust + QStringList{"--jobs", "2", "--out", tmp.filePath("b")}).exitCode, 0);
  ASSERT_EQ(fpisim(robust + QStringList{"--jobs", "2", "--out", tmp.filePath("c")}).exitCode, 0);
  const QString csv = readText(tmp.filePath("a/tune.csv"));
  EXPECT_EQ(csv.count('\n'), 31);
  EXPECT_EQ(csv, readText(tmp.filePath("b/tune.csv")));
  EXPECT_EQ(csv, readText(tmp.filePath("c/tune.csv")));
  EXPECT_EQ(readText(tmp.filePath("a/tune.json")), readText(tmp.filePath("b/tune.json")));
}

// With --over the point's objective is its worst variant's: the variants at the best point
// and at the preset's own values are checked against single runs with --set.
TEST(CliTune, ARobustTuneNamesTheWorstVariantAndBeatsThePresetsWorst) {
  QTemporaryDir tmp;
  const QString out = tmp.filePath("tune");
  const Result r = fpisim(kCheap + QStringList{"--over", "plant.m=1.5,3,6", "--formats", "csv,json", "--out", out});
  ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
  const auto tune = readJson(out + "/tune.json");
  EXPECT_EQ(tune["robust"], "worst");
  EXPECT_EQ(tune["runs"], 90);
  const char* masses[] = {"1.5", "3", "6"};
  auto worstOfSingleRuns = [&](const QStringList& set, const QString& tag, std::string* worstName) {
    double worst = -1;
    for (const char* m : masses) {
      const double e = runRmsError(set + QStringList{"--set", QString("plant.m=") + m}, tmp.filePath(tag + m));
      if (e > worst) {
        worst = e;
        *worstName = std::string("plant.m=") + m;
      }
    }
    return worst;
  };
  std::string startWorst, bestWorst;
  const double atPreset =
      worstOfSingleRuns({"--preset", "paper-L5-noise-adaptive", "--set", "duration_s=1"}, "p", &startWorst);
  const double atBest = worstOfSingleRuns({"--scenario", out + "/best.json"}, "b", &bestWorst);
  EXPECT_EQ(tune["start"]["objective"].get<double>(), atPreset);
  EXPECT_EQ(tune["start"]["worst_variant"], startWorst);
  EXPECT_EQ(tune["best"]["objective"].get<double>(), atBest);
  EXPECT_EQ(tune["best"]["worst_variant"], bestWorst);
  EXPECT_LE(atBest, atPreset);
  EXPECT_TRUE(r.out.contains(QString::fromStdString("worst variant there: " + bestWorst))) << r.out.toStdString();
  EXPECT_TRUE(readText(out + "/tune.csv")
                  .startsWith("evaluation,phase,controller.lambda_a,controller.Lambda_per_s,objective,worst,"
                              "rms_error[plant.m=1.5],status[plant.m=1.5],rms_error[plant.m=3],status[plant.m=3],"
                              "rms_error[plant.m=6],status[plant.m=6]\n"));
}

// An integer key stays an integer in every output.
TEST(CliTune, IntegerKeysStayIntegers) {
  QTemporaryDir tmp;
  const QString out = tmp.filePath("tune");
  ASSERT_EQ(fpisim({"--headless", "--set", "duration_s=0.5", "--tune", "buffer_length=3:9", "--budget", "12",
                    "--formats", "csv,json", "--out", out})
                .exitCode,
            0);
  const QStringList rows = readText(out + "/tune.csv").trimmed().split('\n');
  ASSERT_EQ(rows.size(), 1 + 7) << "seven integers, each run once";
  for (int i = 1; i < rows.size(); ++i) {
    bool ok = false;
    const int L = rows[i].section(',', 2, 2).toInt(&ok);
    EXPECT_TRUE(ok && L >= 3 && L <= 9) << rows[i].toStdString();
  }
  EXPECT_TRUE(readJson(out + "/tune.json")["best"]["values"]["buffer_length"].is_number_integer());
  EXPECT_TRUE(readJson(out + "/best.json")["buffer_length"].is_number_integer());
}

TEST(CliTune, CtrlCWritesWhatWasFoundAndExitsOne) {
  QTemporaryDir tmp;
  const QString out = tmp.filePath("tune");
  Background run({"--headless", "--tune", "controller.lambda_a=0.1:1", "--over", "seed=1:40:1", "--budget", "1000000",
                  "--formats", "csv,json", "--out", out});
  ASSERT_TRUE(run.waitFor("")) << run.err.toStdString();  // the first progress line
  // A sweep's progress line, counting points, with the best objective so far.
  EXPECT_TRUE(run.err.contains(QRegularExpression("^\\d+% \\(\\d+ of 1000000 points\\), .*, best rms_error 0\\.\\d+",
                                                  QRegularExpression::MultilineOption)))
      << run.err.toStdString();
  EXPECT_EQ(run.finish(SIGINT), 1) << run.err.toStdString();
  const auto tune = readJson(out + "/tune.json");
  EXPECT_EQ(tune["stop_reason"], "interrupted");
  EXPECT_GT(tune["evaluations"].get<int>(), 0);
  EXPECT_EQ(readText(out + "/tune.csv").count('\n'), 1 + tune["evaluations"].get<int>());
  EXPECT_TRUE(QFileInfo::exists(out + "/best.json"));
}

struct BadTune {
  const char* what;
  QStringList args;
  const char* mustMention;
};

void PrintTo(const BadTune& b, std::ostream* os) { *os << b.what; }

class TuneBadInput : public ::testing::TestWithParam<BadTune> {};

TEST_P(TuneBadInput, IsRefusedWithStatusTwoAndWritesNothing) {
  QTemporaryDir tmp;
  const BadTune& bad = GetParam();
  const Result r = fpisim(QStringList{"--headless", "--out", tmp.filePath("out")} + bad.args, tmp.path());
  EXPECT_EQ(r.exitCode, 2) << bad.what << ": " << r.err.toStdString();
  EXPECT_EQ(r.err.trimmed().count('\n'), 0) << r.err.toStdString();
  EXPECT_TRUE(r.err.startsWith("fpisim: ")) << r.err.toStdString();
  EXPECT_TRUE(r.err.contains(bad.mustMention)) << bad.what << ": " << r.err.toStdString();
  EXPECT_TRUE(r.out.isEmpty()) << r.out.toStdString();
  EXPECT_FALSE(QFileInfo::exists(tmp.filePath("out"))) << bad.what;
}

INSTANTIATE_TEST_SUITE_P(
    Kinds, TuneBadInput,
    ::testing::Values(
        BadTune{"unknown key", {"--tune", "controller.nope=1:2"}, "unknown key 'controller.nope'"},
        BadTune{"key of another kind", {"--tune", "plant.k3=1:2"}, "plant.k3 is not a parameter of van-der-pol"},
        BadTune{"not a number", {"--tune", "controller.kinematic=0:1"}, "controller.kinematic is not a number"},
        BadTune{"the seed", {"--tune", "seed=1:5"}, "cannot be tuned (vary it with --over)"},
        BadTune{"LO = HI", {"--tune", "controller.lambda_a=0.5:0.5"}, "LO must be less than HI, got 0.5:0.5"},
        BadTune{"LO > HI", {"--tune", "controller.R=10:1"}, "LO must be less than HI, got 10:1"},
        BadTune{"outside the rule", {"--tune", "controller.lambda_a=0.5:1.5"}, "must be a number from 0 to 1, got 1.5"},
        BadTune{"integer key, fraction", {"--tune", "buffer_length=3:7.5"}, "must be an integer >= 3, got 7.5"},
        BadTune{"box holds 0", {"--tune", "controller.rfpt.K=-1:1"}, "the box -1:1 holds 0"},
        BadTune{"corner breaks δt <= T", {"--tune", "cycle_time_s=0.001:11"}, "--tune corner cycle_time_s=11"},
        BadTune{"no box", {"--tune", "controller.lambda_a"}, "--tune expects KEY=LO:HI"},
        BadTune{"not a number LO", {"--tune", "controller.lambda_a=a:1"}, "LO must be a finite number, got 'a'"},
        BadTune{"budget 0", {"--tune", "controller.lambda_a=0.1:1", "--budget", "0"}, "--budget must be an integer"},
        BadTune{"budget text", {"--tune", "controller.lambda_a=0.1:1", "--budget", "many"}, "got 'many'"},
        BadTune{
            "unknown objective", {"--tune", "controller.lambda_a=0.1:1", "--objective", "rms"}, "unknown metric 'rms'"},
        BadTune{"unknown robust",
                {"--tune", "controller.lambda_a=0.1:1", "--over", "plant.m=1,2", "--robust", "max"},
                "--robust must be worst or mean, got 'max'"},
        BadTune{"robust without over",
                {"--tune", "controller.lambda_a=0.1:1", "--robust", "mean"},
                "--robust needs --over"},
        BadTune{"over without tune", {"--over", "plant.m=1,2"}, "--over needs --tune"},
        BadTune{"budget without tune", {"--budget", "5"}, "--budget needs --tune"},
        BadTune{"bad over value",
                {"--tune", "controller.lambda_a=0.1:1", "--over", "plant.m=0,2"},
                "--over combination plant.m=0"},
        BadTune{"over twice",
                {"--tune", "controller.lambda_a=0.1:1", "--over", "plant.m=1,2", "--over", "plant.m=3"},
                "--over plant.m is given twice"},
        BadTune{"tuned and varied", {"--tune", "plant.m=1:2", "--over", "plant.m=1,2"}, "also varied by --over"},
        BadTune{"tuned twice", {"--tune", "plant.m=1:2", "--tune", "plant.m=2:3"}, "given twice"},
        BadTune{"with sweep", {"--tune", "plant.m=1:2", "--sweep", "seed=1,2"}, "--tune excludes --sweep"}));
