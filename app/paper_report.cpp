#include "app/paper_report.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>

#include <QCoreApplication>
#include <QString>

#include "app/progress.h"
#include "app/report_beyond.h"
#include "app/run_export.h"
#include "core/output_file.h"
#include "core/plant_kinds.h"
#include "core/presets.h"
#include "core/sweep.h"
#include "ui/figures.h"
#include "ui/language.h"
#include "ui/run_text.h"
#include "ui/sweep_figure.h"

namespace fpi::app {
namespace {

namespace fs = std::filesystem;

// How the paper pairs the plots of one run in a figure.
enum class Pair { TrajectoryPhase, AccelerationsControl, RotationError };

struct PaperFigure {
  int number;
  const char* preset;
  Pair pair;
};

// Figures 2–22 of the seed paper, each rebuilt from one preset (docs/method.md §8).
const PaperFigure kPaperFigures[] = {
    {2, "paper-L5-nonadaptive", Pair::TrajectoryPhase},
    {3, "paper-L5-nonadaptive", Pair::AccelerationsControl},
    {4, "paper-L5-adaptive", Pair::TrajectoryPhase},
    {5, "paper-L5-adaptive", Pair::AccelerationsControl},
    {6, "paper-L5-adaptive", Pair::RotationError},
    {7, "paper-L25-nonadaptive", Pair::TrajectoryPhase},
    {8, "paper-L25-adaptive", Pair::TrajectoryPhase},
    {9, "paper-L10-adaptive", Pair::TrajectoryPhase},
    {10, "paper-L10-nonadaptive", Pair::TrajectoryPhase},
    {11, "paper-L5-noise-nonadaptive", Pair::TrajectoryPhase},
    {12, "paper-L5-noise-adaptive", Pair::TrajectoryPhase},
    {13, "paper-L10-noise-nonadaptive", Pair::TrajectoryPhase},
    {14, "paper-L10-noise-adaptive", Pair::TrajectoryPhase},
    {15, "paper-L10-noise-adaptive", Pair::RotationError},
    {16, "paper-L10-noise-nonadaptive", Pair::AccelerationsControl},
    {17, "paper-L10-noise-adaptive", Pair::AccelerationsControl},
    {18, "paper-dt10ms-noise-adaptive", Pair::TrajectoryPhase},
    {19, "paper-dt10ms-noise-adaptive", Pair::AccelerationsControl},
    {20, "paper-dt10ms-noise-adaptive", Pair::RotationError},
    {21, "paper-dt10ms-noise-nonadaptive", Pair::TrajectoryPhase},
    {22, "paper-dt10ms-noise-nonadaptive", Pair::AccelerationsControl},
};

std::pair<const char*, const char*> plotsOf(Pair p) {
  switch (p) {
    case Pair::TrajectoryPhase: return {"trajectory", "phase"};
    case Pair::AccelerationsControl: return {"accelerations", "control"};
    case Pair::RotationError: return {"rotation", "error"};
  }
  return {"", ""};
}

const char* pairCaption(Pair p) {
  switch (p) {
    case Pair::TrajectoryPhase: return "position against the nominal, and the phase portrait";
    case Pair::AccelerationsControl: return "the accelerations (nominal, desired, deformed, realised) and the control force";
    case Pair::RotationError: return "the angle of the abstract rotation and the tracking error";
  }
  return "";
}

QString html(const std::string& s) { return QString::fromStdString(s).toHtmlEscaped(); }

QString num(const std::optional<double>& v, int digits = 4) {
  return v ? QString::number(*v, 'g', digits) : QString("—");
}

struct PresetRun {
  const Preset* preset;
  ExportedRun run;
  double accelGapDeformed = 0;  // rms(q̈ᴰᵉᶠ − q̈ᴰᵉˢ) for t ≥ 1 s
  double accelGapRealised = 0;  // rms(q̈ − q̈ᴰᵉˢ) for t ≥ 1 s
};

void accelerationGaps(PresetRun& p) {
  const Recording& r = p.run.record.recording;
  double def = 0, real = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (r[Channel::t][i] < 1.0) continue;
    const double des = r[Channel::qdd_des][i];
    def += std::pow(r[Channel::qdd_def][i] - des, 2);
    real += std::pow(r[Channel::qdd][i] - des, 2);
    ++n;
  }
  if (n) {
    p.accelGapDeformed = std::sqrt(def / n);
    p.accelGapRealised = std::sqrt(real / n);
  }
}

QString text(const char* english) { return QCoreApplication::translate("fpi::app::PaperReport", english); }

QString statusCell(const Metrics& m) {
  if (m.outcome.status != RunStatus::Diverged) return text(QT_TRANSLATE_NOOP("fpi::app::PaperReport", "ok"));
  return "<span class=bad>" +
         text(QT_TRANSLATE_NOOP("fpi::app::PaperReport", "diverged at t = %1 s"))
             .arg(QString::number(m.outcome.divergedAt_s.value_or(0), 'f', 3)) +
         "</span><br><small>" + ui::reasonText(m.outcome).toHtmlEscaped() + "</small>";
}

enum Verdict { No, Partly, Yes };
struct Claim {
  QString paper, shown;
  Verdict verdict;
};
Verdict verdictOf(bool agrees) { return agrees ? Yes : No; }

}  // namespace

int runPaperReport(const Options& o, const std::atomic<bool>* stop) {
  const fs::path dir = o.outDir.toStdString();
  // The stability map: the default (paper-L5-adaptive) scenario over L × λa.
  const Scenario base = scenarioFromJson(presetJson("paper-L5-adaptive"));
  const std::vector<SweepAxis> axes = {parseSweepAxis("buffer_length=3:25:1"),
                                       parseSweepAxis("controller.lambda_a=0.1:1:0.1")};
  const SweepPlan plan = planSweep(base, axes);
  // Progress in two parts, each with a rate of its own: a preset run is mostly the drawing
  // of its figures, a run of the map a thousandth of that.
  std::optional<Progress> progress;
  std::size_t paperPresets = 0;
  for (const auto& p : presets()) paperPresets += p.figures.empty() ? 0 : 1;
  progress.emplace(paperPresets, "runs", "presets");
  auto interrupted = [&](const char* what) {
    progress->finish();
    std::fprintf(stderr, "fpisim: interrupted during %s: no index.html written; the preset runs finished so far are in %s\n",
                 what, fs::absolute(dir).lexically_normal().string().c_str());
    return 1;
  };
  try {
    makeDirectory(dir);
    Options perRun = o;
    perRun.formats = OutputFormats{true, true, true, false, false};
    // The page shows two figures side by side, about 580 px wide each: drawn at 800 × 530
    // their labels stay readable there (at the usual 1200 × 800 they would shrink to half).
    if (!o.imageSizeGiven) {
      perRun.imageWidth = 800;
      perRun.imageHeight = 530;
    }
    std::map<std::string, PresetRun> runs;
    std::size_t presetsDone = 0;
    for (const auto& p : presets()) {
      if (p.figures.empty()) continue;  // beyond the paper: its own section
      const Scenario s = scenarioFromJson(p.scenarioJson);
      makeDirectory(dir / p.name);
      PresetRun pr{&p, exportRun(s, dir / p.name, perRun, s.controller.adaptive ? "adaptive" : "non-adaptive",
                                 RunHooks{stop, nullptr, 0})};
      accelerationGaps(pr);
      const auto& m = pr.run.metrics;
      progress->clear();
      std::printf("%-32s %s%s\n", p.name.c_str(), pr.run.stopped ? "stopped" : std::string(toString(m.outcome.status)).c_str(),
                  m.rmsError ? (", rms_error " + QString::number(*m.rmsError, 'g', 4).toStdString()).c_str() : "");
      std::fflush(stdout);
      if (pr.run.stopped) return interrupted(p.name.c_str());
      progress->update(++presetsDone);
      runs.emplace(p.name, std::move(pr));
    }

    progress->finish();
    progress.emplace(plan.size(), "runs", "stability map");
    const SweepResult map = runSweep(plan, 0, [&](std::size_t done, std::size_t) { progress->update(done); }, stop);
    if (map.cancelled) return interrupted("the stability map");
    progress->finish();
    writeFileAtomically(dir / "stability-L-lambda_a.csv", sweepCsv(plan, map));
    QString error;
    if (!ui::saveSweepFigure(plan, map, ui::ImageFormat::Png, QString::fromStdString((dir / "stability-L-lambda_a.png").string()),
                             1100, 800, &error))
      throw OutputError(error.toStdString());
    // The largest L that converges for each λa, for the report's sentence.
    std::vector<std::pair<std::string, int>> largestStable;
    for (std::size_t j = 0; j < axes[1].values.size(); ++j) {
      int best = 0;
      for (std::size_t c = 0; c < plan.size(); ++c)
        if (plan.valueIndex(c, 1) == j && map.metrics[c].outcome.status == RunStatus::Ok)
          best = std::max(best, plan.scenario(c).bufferLength);
      largestStable.emplace_back(axes[1].values[j], best);
    }
    auto stableAt = [&](double lambda) {
      for (std::size_t j = 0; j < axes[1].values.size(); ++j)
        if (std::abs(std::stod(axes[1].values[j]) - lambda) < 1e-9) return largestStable[j].second;
      return 0;
    };

    auto m = [&](const char* name) -> const Metrics& { return runs.at(name).run.metrics; };
    auto rms = [&](const char* name) { return m(name).rmsError.value_or(NAN); };
    auto rmsU = [&](const char* name) { return m(name).rmsU.value_or(NAN); };
    auto diverged = [&](const char* name) { return m(name).outcome.status == RunStatus::Diverged; };
    auto f = [](double v) { return QString::number(v, 'g', 3); };

    // The units of a run's plant kind ("m", "N"; "rad", "N·m" for a pendulum), with the
    // space the sentences put before them.
    auto unit = [&](const char* name, std::string_view u) {
      return " " + QString::fromStdString(channelUnit(u, runs.at(name).run.record.scenario.plant.kind));
    };
    auto U = [&](const char* name) { return unit(name, "m"); };
    auto F = [&](const char* name) { return unit(name, "N"); };
    std::vector<Claim> claims;
    claims.push_back({"With the imprecise model, the non-adaptive controller tracks poorly (figs. 2, 3).",
                      "paper-L5-nonadaptive: rms error " + f(rms("paper-L5-nonadaptive")) + U("paper-L5-nonadaptive") +
                          " on a nominal of amplitude 1" + U("paper-L5-nonadaptive") + ", against " +
                          f(rms("paper-L5-adaptive")) + U("paper-L5-adaptive") + " for its adaptive twin (" +
                      f(rms("paper-L5-nonadaptive") / rms("paper-L5-adaptive")) + " times larger).",
                      verdictOf(rms("paper-L5-nonadaptive") > 3 * rms("paper-L5-adaptive"))});
    const PresetRun& l5 = runs.at("paper-L5-adaptive");
    claims.push_back({"The adaptive controller tracks well and realises the desired acceleration, although the deformed "
                      "acceleration differs strongly from the desired one (figs. 4–6).",
                      "paper-L5-adaptive, t ≥ 1 s: the realised acceleration stays within " + f(l5.accelGapRealised) +
                          unit("paper-L5-adaptive", "m/s²") +
                          " (rms) of the desired one, while the deformed acceleration that achieves this departs from "
                          "it by " + f(l5.accelGapDeformed) + unit("paper-L5-adaptive", "m/s²") +
                          " (rms); the rms tracking error is " + f(rms("paper-L5-adaptive")) + U("paper-L5-adaptive") +
                          ".",
                      verdictOf(l5.accelGapRealised < 0.1 * l5.accelGapDeformed)});
    claims.push_back({"L = 25 is too long for both controllers (figs. 7, 8).",
                      QString("paper-L25-adaptive ") + (diverged("paper-L25-adaptive") ? "diverges" : "converges") +
                      " (" + ui::reasonText(m("paper-L25-adaptive").outcome).toHtmlEscaped() +
                      "); paper-L25-nonadaptive has rms error " + f(rms("paper-L25-nonadaptive")) +
                      U("paper-L25-nonadaptive") + ", against " + f(rms("paper-L5-nonadaptive")) + U("paper-L5-nonadaptive") +
                      " with L = 5: without noise the quadratic fit follows this smooth motion closely for any L up to 25, "
                      "so the non-adaptive controller is hardly affected by the buffer length.",
                      !diverged("paper-L25-adaptive") ? No
                      : std::abs(rms("paper-L25-nonadaptive") - rms("paper-L5-nonadaptive")) > 0.1 * rms("paper-L5-nonadaptive")
                          ? Yes
                          : Partly});
    claims.push_back({"L = 10 gives a rather acceptable result for the adaptive controller, and the non-adaptive one stays "
                      "inappropriate (figs. 9, 10).",
                      QString("paper-L10-adaptive ") + (diverged("paper-L10-adaptive")
                                                            ? "diverges at t = " + f(*m("paper-L10-adaptive").outcome.divergedAt_s) +
                                                                  " s (" +
                                                                  ui::reasonText(m("paper-L10-adaptive").outcome).toHtmlEscaped() +
                                                                  ")"
                                                            : "converges") +
                      " under the rules of the spec: with λa = 0.9 the largest buffer that converges is L = " +
                      QString::number(stableAt(0.9)) + " (see the stability map); with λa = 0.7 L = 10 converges.",
                      verdictOf(!diverged("paper-L10-adaptive"))});
    claims.push_back({"With noise 0.02 and L = 5 the non-adaptive controller is inappropriate while the adaptive one "
                      "behaves well (figs. 11, 12).",
                      "rms error " + f(rms("paper-L5-noise-nonadaptive")) + U("paper-L5-noise-nonadaptive") +
                          " (non-adaptive) against " +
                      f(rms("paper-L5-noise-adaptive")) + U("paper-L5-noise-adaptive") + " (adaptive).",
                      verdictOf(rms("paper-L5-noise-nonadaptive") > 3 * rms("paper-L5-noise-adaptive"))});
    claims.push_back({"With noise and L = 10 the adaptive controller is more precise than the non-adaptive one (figs. 13–17).",
                      QString("paper-L10-noise-adaptive ") +
                          (diverged("paper-L10-noise-adaptive")
                               ? "diverges at t = " + f(*m("paper-L10-noise-adaptive").outcome.divergedAt_s) + " s, as the "
                                 "noise-free L = 10 run does"
                               : "has rms error " + f(rms("paper-L10-noise-adaptive")) + U("paper-L10-noise-adaptive")) +
                          "; the non-adaptive twin has rms error " + f(rms("paper-L10-noise-nonadaptive")) +
                          U("paper-L10-noise-nonadaptive") + ".",
                      verdictOf(!diverged("paper-L10-noise-adaptive") &&
                                rms("paper-L10-noise-adaptive") < rms("paper-L10-noise-nonadaptive"))});
    claims.push_back({"Measurement noise makes the control force of the adaptive controller fluctuate strongly at "
                      "δt = 1 ms (the division by δt² in the estimated accelerations).",
                      "rms control force of paper-L5-noise-adaptive " + f(rmsU("paper-L5-noise-adaptive")) +
                          F("paper-L5-noise-adaptive") + ", against " + f(rmsU("paper-L5-adaptive")) + F("paper-L5-adaptive") +
                          " without noise and " + f(rmsU("paper-L5-noise-nonadaptive")) + F("paper-L5-noise-nonadaptive") +
                          " for the non-adaptive twin with the same noise.",
                      verdictOf(rmsU("paper-L5-noise-adaptive") > 10 * rmsU("paper-L5-adaptive"))});
    claims.push_back({"A coarser cycle time δt = 10 ms keeps the control force far lower, and the adaptive controller stays "
                      "more precise than the non-adaptive one (figs. 18–22).",
                      "rms control force " + f(rmsU("paper-dt10ms-noise-adaptive")) + F("paper-dt10ms-noise-adaptive") +
                          " at δt = 10 ms against " + f(rmsU("paper-L5-noise-adaptive")) + F("paper-L5-noise-adaptive") +
                          " at 1 ms; rms error " + f(rms("paper-dt10ms-noise-adaptive")) + U("paper-dt10ms-noise-adaptive") +
                          " (adaptive) against " + f(rms("paper-dt10ms-noise-nonadaptive")) +
                          U("paper-dt10ms-noise-nonadaptive") + " (non-adaptive).",
                      verdictOf(rmsU("paper-dt10ms-noise-adaptive") < 0.1 * rmsU("paper-L5-noise-adaptive") &&
                                rms("paper-dt10ms-noise-adaptive") < rms("paper-dt10ms-noise-nonadaptive"))});

    QString page;
    page += R"(<!DOCTYPE html>
<html lang="@LANG@"><head><meta charset="utf-8"><title>@TITLE@</title>
<style>
body{font-family:"DejaVu Sans",Helvetica,Arial,sans-serif;max-width:1180px;margin:2em auto;padding:0 1em;color:#222;line-height:1.45}
h1{font-size:1.6em}h2{margin-top:2em;border-bottom:1px solid #ccc}
table{border-collapse:collapse;font-size:0.9em}td,th{border:1px solid #ccc;padding:4px 8px;text-align:right}
th{background:#f0f0f0}td:first-child,th:first-child{text-align:left}
.claims td:nth-child(2),.claims th:nth-child(2){text-align:left}
.bad{color:#b03a00;font-weight:bold}.part{color:#8a6d00;font-weight:bold}.ok{color:#006e3a;font-weight:bold}
figure{margin:1.5em 0;border:1px solid #ddd;padding:0.5em;background:#fafafa}
figure img{width:49.5%}figcaption{font-size:0.9em;color:#444}
.map img{width:100%;max-width:1100px}
</style></head><body>
<h1>@H1@</h1>
<p>This report was written by <code>fpisim --headless --paper-report</code>. It runs the twelve presets of the
seed paper — <em>Multiple Components Fixed Point Iteration in the Adaptive Control of Single Variable 2nd Order
Systems</em> (J.&nbsp;K.&nbsp;Tar's school, Óbuda University) — with the rules of this program's specification,
rebuilds the paper's figures 2–22 from them, and checks each qualitative claim of the paper against these runs;
then it goes <a href="#beyond">beyond the paper</a> with twelve more presets.
Each preset's data (trajectory.csv, metrics.json, scenario.json) is in the folder of the same name.</p>
)";
    // The report's fixed texts are in the language of --lang (its headings and table heads).
    const QString title = text(QT_TRANSLATE_NOOP("fpi::app::PaperReport", "FPI Lab — reproduction of the seed paper"));
    const QString heading =
        text(QT_TRANSLATE_NOOP("fpi::app::PaperReport", "Reproduction of the seed paper's simulations"));
    page.replace("@LANG@", ui::currentLanguage()).replace("@TITLE@", title).replace("@H1@", heading);
    page += "<h2>" + text(QT_TRANSLATE_NOOP("fpi::app::PaperReport", "Metrics of every preset")) + "</h2>\n<table><tr>";
    for (const char* head :
         {QT_TRANSLATE_NOOP("fpi::app::PaperReport", "preset"),
          QT_TRANSLATE_NOOP("fpi::app::PaperReport", "seed figures"),
          QT_TRANSLATE_NOOP("fpi::app::PaperReport", "controller"), "L", "δt (s)",
          QT_TRANSLATE_NOOP("fpi::app::PaperReport", "noise"), QT_TRANSLATE_NOOP("fpi::app::PaperReport", "status"),
          QT_TRANSLATE_NOOP("fpi::app::PaperReport", "rms error (m)"), "max |e| (m)", "rms u (N)", "max |u| (N)",
          QT_TRANSLATE_NOOP("fpi::app::PaperReport", "control effort (N²s)")})
      page += "<th>" + text(head) + "</th>";
    page += "</tr>\n";
    for (const auto& p : presets()) {
      if (p.figures.empty()) continue;
      const PresetRun& pr = runs.at(p.name);
      const Scenario& s = pr.run.record.scenario;
      const Metrics& mm = pr.run.metrics;
      page += QString("<tr><td><a href=\"%1/\">%1</a></td><td>%2</td><td>%3</td><td>%4</td><td>%5</td><td>%6</td><td>%7</td>"
                      "<td>%8</td><td>%9</td><td>%10</td><td>%11</td><td>%12</td></tr>\n")
                  .arg(html(p.name), html(p.figures), s.controller.adaptive ? "adaptive" : "non-adaptive")
                  .arg(s.bufferLength)
                  .arg(s.cycleTime_s)
                  .arg(s.noiseAmplitude)
                  .arg(statusCell(mm), num(mm.rmsError), num(mm.maxAbsError), num(mm.rmsU), num(mm.maxAbsU),
                       num(mm.controlEffort));
    }
    page += "</table>\n<p>Metrics are taken over the computed cycles (all of them: metrics_from_s = 0); a diverged run's "
            "metrics cover the cycles before it stopped.</p>\n";

    page += "<h2>" + text(QT_TRANSLATE_NOOP("fpi::app::PaperReport", "The paper's claims and what these runs show")) +
            "</h2>\n<table class=claims><tr><th>" + text(QT_TRANSLATE_NOOP("fpi::app::PaperReport", "the paper says")) +
            "</th><th>" + text(QT_TRANSLATE_NOOP("fpi::app::PaperReport", "these runs show")) + "</th><th>" +
            text(QT_TRANSLATE_NOOP("fpi::app::PaperReport", "agrees?")) + "</th></tr>\n";
    const QString yes = text(QT_TRANSLATE_NOOP("fpi::app::PaperReport", "yes"));
    const QString partly = text(QT_TRANSLATE_NOOP("fpi::app::PaperReport", "partly"));
    const QString no = text(QT_TRANSLATE_NOOP("fpi::app::PaperReport", "no"));
    for (const auto& c : claims)
      page += "<tr><td style=\"text-align:left\">" + c.paper.toHtmlEscaped() + "</td><td style=\"text-align:left\">" +
              c.shown + "</td><td>" +
              (c.verdict == Yes      ? "<span class=ok>" + yes + "</span>"
               : c.verdict == Partly ? "<span class=part>" + partly + "</span>"
                                     : "<span class=bad>" + no + "</span>") +
              "</td></tr>\n";
    page += "</table>\n";

    page += "<h2>" +
            text(QT_TRANSLATE_NOOP("fpi::app::PaperReport", "Why some presets diverge: the stability map of L × λa")) +
            "</h2>\n<div class=map><img src=\"stability-L-lambda_a.png\" "
            "alt=\"heat map of the rms error over L and lambda_a\"></div>\n";
    QString boundary;
    for (const auto& [lambda, best] : largestStable)
      boundary += QString("λa = %1: L ≤ %2; ").arg(QString::number(std::stod(lambda), 'g', 6)).arg(best);
    page += "<p><strong>In one sentence:</strong> each cycle the rotation adds about λa times the gap between the desired "
            "and the observed buffer to the deformed buffer, so the deformed acceleration is corrected like an integrator; "
            "a longer buffer reports the acceleration later (the quadratic fit over L samples lags by about (L−1)/2 "
            "cycles), and an integrator that acts on stale information over-corrects — so the longer the buffer, the "
            "smaller λa must be, and beyond the boundary the deformed buffer grows until it leaves the sphere of "
            "radius R and the rotation no longer exists.</p>\n<p>The map runs the default scenario (paper-L5-adaptive, "
            "10 s) for L = 3…25 and λa = 0.1…1.0; crossed cells diverged. The largest converging buffer for each λa: " +
            boundary.toHtmlEscaped() + "the presets with λa = 0.9 and L = 10 or 25 lie beyond the boundary, L = 5 inside "
            "it. Data: <a href=\"stability-L-lambda_a.csv\">stability-L-lambda_a.csv</a>.</p>\n";

    page += "<h2>" + text(QT_TRANSLATE_NOOP("fpi::app::PaperReport", "Figures 2–22 of the paper, rebuilt")) +
            "</h2>\n<p>Each figure shows the two plots the paper pairs, from the "
            "preset named in its caption.</p>\n";
    for (const auto& pf : kPaperFigures) {
      const auto [left, right] = plotsOf(pf.pair);
      const PresetRun& pr = runs.at(pf.preset);
      QString status = pr.run.metrics.outcome.status == RunStatus::Diverged
                           ? " <span class=bad>" +
                                 text(QT_TRANSLATE_NOOP("fpi::app::PaperReport", "This run diverged at t = %1 s (%2)."))
                                     .arg(QString::number(pr.run.metrics.outcome.divergedAt_s.value_or(0), 'f', 3),
                                          ui::reasonText(pr.run.metrics.outcome).toHtmlEscaped()) +
                                 "</span>"
                           : QString();
      page += QString(
                  "<figure id=\"fig%1\"><img src=\"%2/%3.png\" alt=\"%3\"><img src=\"%2/%4.png\" alt=\"%4\">"
                  "<figcaption><strong>%9</strong> — %5: %6 (%7).%8</figcaption></figure>\n")
                  .arg(pf.number)
                  .arg(html(pf.preset), left, right, ui::coreText(pr.preset->description).toHtmlEscaped(),
                       pairCaption(pf.pair), html(pf.preset), status,
                       text(QT_TRANSLATE_NOOP("fpi::app::PaperReport", "Figure %1")).arg(pf.number));
    }
    progress.emplace(beyondThePaperRuns(), "runs", "beyond the paper");
    const std::optional<QString> beyond = beyondThePaper(dir, perRun, stop, &*progress);
    if (!beyond) return interrupted("the section beyond the paper");
    progress->finish();
    page += *beyond;
    page += "</body></html>\n";
    writeFileAtomically(dir / "index.html", page.toStdString());
    std::printf("paper report written to %s\n", fs::absolute(dir / "index.html").lexically_normal().string().c_str());
  } catch (const OutputError& e) {
    std::fprintf(stderr, "fpisim: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace fpi::app
