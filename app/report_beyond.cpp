#include "app/report_beyond.h"

#include <cmath>
#include <cstdio>

#include <QCoreApplication>

#include "app/compare_export.h"
#include "app/progress.h"
#include "app/run_export.h"
#include "core/comparison.h"
#include "core/output_file.h"
#include "core/plant_kinds.h"
#include "core/presets.h"
#include "ui/figures.h"
#include "ui/language.h"
#include "ui/run_text.h"

namespace fpi::app {
namespace {

namespace fs = std::filesystem;

QString html(const std::string& s) { return QString::fromStdString(s).toHtmlEscaped(); }
QString f(double v) { return QString::number(v, 'g', 3); }

// The rms of e = qᴺ − q over the computed cycles with t ≥ from_s (the recording holds every
// row of these 10 s runs).
double rmsErrorFrom(const RunRecord& r, double from_s) {
  const Recording& rec = r.recording;
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < rec.size(); ++i) {
    if (rec[Channel::t][i] < from_s) continue;
    const double e = rec[Channel::qN][i] - rec[Channel::q][i];
    sum += e * e;
    ++n;
  }
  return n ? std::sqrt(sum / static_cast<double>(n)) : NAN;
}

bool diverged(const ExportedRun& r) { return r.metrics.outcome.status == RunStatus::Diverged; }

// The unit of a run's position (and so of its tracking error): "m", "rad" for a pendulum;
// " rad" with the space before it, as the sentences put it after a number.
QString unitOf(const ExportedRun& r, std::string_view unit = "m") {
  return " " + QString::fromStdString(channelUnit(unit, r.record.scenario.plant.kind));
}

QString text(const char* english) { return QCoreApplication::translate("fpi::app::PaperReport", english); }

// How the run ended, for a cell of the table: in the language of --lang.
QString outcomeCell(const ExportedRun& r) {
  if (!diverged(r))
    return text(QT_TRANSLATE_NOOP("fpi::app::PaperReport", "rms error %1")).arg(f(r.metrics.rmsError.value_or(NAN)) + unitOf(r));
  return "<span class=bad>" +
         text(QT_TRANSLATE_NOOP("fpi::app::PaperReport", "diverged at t = %1 s (%2)"))
             .arg(QString::number(r.metrics.outcome.divergedAt_s.value_or(0), 'f', 3), ui::reasonText(r.metrics.outcome).toHtmlEscaped()) +
         "</span>";
}

// The same inside a finding's sentence (the sentences stay English; the reason follows --lang).
QString outcome(const ExportedRun& r) {
  if (!diverged(r)) return "rms error " + f(r.metrics.rmsError.value_or(NAN)) + unitOf(r);
  return "<span class=bad>diverged at t = " + QString::number(r.metrics.outcome.divergedAt_s.value_or(0), 'f', 3) +
         " s (" + ui::reasonText(r.metrics.outcome).toHtmlEscaped() + ")</span>";
}

// The first time something changes in the run (an event or a disturbance), or 0.
double firstChange(const Scenario& s) {
  double t = s.duration_s;
  for (const Event& e : s.events) t = std::min(t, e.t_s);
  for (const Disturbance& d : s.disturbance) t = std::min(t, d.t_s);
  return t < s.duration_s ? t : 0.0;
}

struct Finding {
  QString sentence;
  bool agrees;
};

// One sentence per preset on what it shows (docs/method.md §9.5), with the numbers of its runs.
Finding findingOf(const std::string& name, const ExportedRun& adaptive, const ExportedRun& twin,
                  const ExportedRun& rotation) {
  const Scenario& s = adaptive.record.scenario;
  const double change = firstChange(s);
  const double after = change > 0 ? change + 1.0 : 1.0;  // once the transient of the change is over
  const double a = rmsErrorFrom(adaptive.record, after), b = rmsErrorFrom(twin.record, after);
  const QString window = QString("for t ≥ %1 s").arg(f(after));
  const QString m = unitOf(adaptive), acc = unitOf(adaptive, "m/s²");  // the plant kind's units
  if (name == "beyond-rfpt-L5") {
    const double r = rmsErrorFrom(rotation.record, 0.0), q = rmsErrorFrom(adaptive.record, 0.0);
    return {"Without noise RFPT (A·K·|B| = 1 per cycle) tracks as the abstract rotation (λa = 0.9) does: rms error " +
                f(q) + m + " against " + f(r) + unitOf(rotation) + " for paper-L5-adaptive, and " +
                f(rmsErrorFrom(twin.record, 0.0)) + m + " without adaptation.",
            std::abs(q / r - 1.0) < 0.05};
  }
  if (name == "beyond-rfpt-L5-noise")
    return {"With noise 0.02 the estimated accelerations (divided by δt²) reach thousands of" + acc +
                ", no longer far below K = 1e5: the transformation stops contracting and RFPT " + outcome(adaptive) +
                "; the non-adaptive twin has rms error " + f(b) + m + " " + window +
                " (the table's figure is over the whole run).",
            diverged(adaptive)};
  if (name == "beyond-rfpt-L5-noise-K1e7")
    return {"With K = 1e7 (and A = 1e-7, so that A·K·|B| stays 1) K is again far above |q̈ᴰᵉᶠ| and RFPT tracks under the "
            "same noise: " +
                outcome(adaptive) + " " + window + " " + f(a) + m + ", against " + f(b) + m + " for the non-adaptive twin.",
            !diverged(adaptive) && a < b / 3};
  if (name == "beyond-mass-drop")
    return {"m falls to 0.5, below the model's m̂ = 1, at 5 s: the fixed point iteration is no longer a contraction and the "
            "adaptive run " +
                outcome(adaptive) + " — a limit of the method, not a fault; the non-adaptive twin goes on with rms error " +
                f(rmsErrorFrom(twin.record, 0.0)) + m + ".",
            diverged(adaptive) && adaptive.metrics.outcome.divergedAt_s.value_or(0) > change};
  QString what;
  if (name == "beyond-mass-jump") what = "The load quadruples at 5 s (m = 1.5 → 6)";
  else if (name == "beyond-damping-jump") what = "\"A finger on the axle\": the damping b₂ rises from 2.5 to 20 at 5 s";
  else if (name == "beyond-load-step") what = "A constant load of 50 N acts from 4 s on";
  else if (name == "beyond-kick") what = "A kick of 400 N for 50 ms hits the plant at 3 s";
  else if (name == "beyond-duffing") what = "A hardening-spring Duffing plant with a Duffing model";
  else if (name == "beyond-duffing-linear-model") what = "A Duffing plant with a linear model that lacks the cubic term";
  else if (name == "beyond-pendulum-step") what = "A pendulum swung from 0 to 1 rad";
  else what = "A two-tone nominal";
  const bool absorbs = !diverged(adaptive) && a < b / 3;
  return {what + ": the adaptive controller " + (absorbs ? "absorbs it" : "does not absorb it") + " (rms error " + window +
              " " + f(a) + m + ") where the non-adaptive one does not (" + f(b) + m + ", " + f(b / a) + " times larger).",
          absorbs};
}

}  // namespace

std::size_t beyondThePaperRuns() {
  std::size_t n = 1;  // paper-L5-adaptive, for RFPT's comparison
  for (const Preset& p : presets()) n += p.figures.empty() ? 2 : 0;
  return n;
}

std::optional<QString> beyondThePaper(const fs::path& dir, const Options& report, const std::atomic<bool>* stop,
                                      Progress* progress) {
  const RunHooks hooks{stop, nullptr, 0};
  std::size_t runsDone = 0;
  auto ran = [&](const ExportedRun&) {
    if (progress) progress->update(++runsDone);
  };
  Options perRun = report;
  perRun.formats = OutputFormats{true, true, false, false, false};  // the page shows the overlays
  perRun.keepRows = true;
  QString rows, figures;
  int agreeing = 0, count = 0;
  ExportedRun rotation;  // paper-L5-adaptive, for RFPT's comparison
  {
    const fs::path d = dir / "beyond-reference";
    makeDirectory(d);
    rotation = exportRun(presetScenario("paper-L5-adaptive"), d, perRun, "abstract rotation", hooks);
    ran(rotation);
    if (rotation.stopped) return std::nullopt;
  }
  for (const Preset& p : presets()) {
    if (!p.figures.empty()) continue;  // the paper's own
    // The twins as --compare runs them (without its overlays and ratios: the page draws its own).
    const Comparison c = twinComparison(presetScenario(p.name));
    const fs::path d = dir / p.name;
    const std::vector<ExportedRun> twins = exportVariants(c, d, perRun, hooks, ran);
    if (twins.size() < 2 || twins.back().stopped) return std::nullopt;
    const ExportedRun& a = twins[0];
    const ExportedRun& b = twins[1];
    for (ui::Figure figure : {ui::Figure::Trajectory, ui::Figure::Error}) {
      const QString path = QString::fromStdString((d / ("compare-" + std::string(ui::figureName(figure)) + ".png")).string());
      QString error;
      if (!ui::saveFigure(figure, {ui::RunView{&a.record, "adaptive"}, ui::RunView{&b.record, "non-adaptive"}},
                          ui::ImageFormat::Png, path, perRun.imageWidth, perRun.imageHeight, &error))
        throw OutputError(error.toStdString());
    }
    const Finding finding = findingOf(p.name, a, b, rotation);
    agreeing += finding.agrees;
    ++count;
    if (progress) progress->clear();
    std::printf("%-32s %s / %s\n", p.name.c_str(), std::string(toString(a.metrics.outcome.status)).c_str(),
                std::string(toString(b.metrics.outcome.status)).c_str());
    const double ratio = a.metrics.rmsError && b.metrics.rmsError ? *a.metrics.rmsError / *b.metrics.rmsError : NAN;
    rows += QString("<tr><td><a href=\"#%1\">%1</a></td><td>%2</td><td>%3</td><td>%4</td><td>%5</td><td>%6</td></tr>\n")
                .arg(html(p.name), ui::coreText(p.description).toHtmlEscaped(), outcomeCell(a), outcomeCell(b),
                     diverged(a) ? "—" : f(ratio),
                     "<span class=" + QString(finding.agrees ? "ok>" : "bad>") +
                         (finding.agrees ? QCoreApplication::translate("fpi::app::PaperReport", "yes")
                                         : QCoreApplication::translate("fpi::app::PaperReport", "no")) +
                         "</span>");
    figures += QString("<figure id=\"%1\"><img src=\"%1/compare-trajectory.png\" alt=\"trajectory\"><img "
                       "src=\"%1/compare-error.png\" alt=\"tracking error\"><figcaption><strong>%1</strong> — %2 "
                       "(data: <a href=\"%1/adaptive/\">adaptive</a>, <a href=\"%1/nonadaptive/\">non-adaptive</a>)"
                       "</figcaption></figure>\n")
                   .arg(html(p.name), finding.sentence);
  }
  // The headings, table heads and cells in the language of --lang; the explanations stay English.
  QString heads;
  for (const char* head : {QT_TRANSLATE_NOOP("fpi::app::PaperReport", "preset"),
                           QT_TRANSLATE_NOOP("fpi::app::PaperReport", "what it shows"),
                           QT_TRANSLATE_NOOP("fpi::app::PaperReport", "adaptive"),
                           QT_TRANSLATE_NOOP("fpi::app::PaperReport", "non-adaptive twin"),
                           QT_TRANSLATE_NOOP("fpi::app::PaperReport", "rms error ratio"),
                           QT_TRANSLATE_NOOP("fpi::app::PaperReport", "as expected?")})
    heads += "<th>" + text(head) + "</th>";
  QString page = "<h2 id=\"beyond\">" + text(QT_TRANSLATE_NOOP("fpi::app::PaperReport", "Beyond the paper")) +
                 "</h2>\n<p>Twelve presets that ask the method new questions "
                 "(docs/method.md §9.5): the single-variable RFPT deformation that the rotation generalises, plants that change "
                 "while they run (events), disturbance forces the model does not know, other plants and models, and "
                 "other nominal motions. Each starts from paper-L5-adaptive (10 s) and runs against its non-adaptive "
                 "twin with the same noise and the same events; the dotted lines in the figures mark the events and "
                 "disturbances. " +
                 QString("%1 of %2 findings as expected.").arg(agreeing).arg(count) +
                 "</p>\n<table class=claims><tr>" + heads + "</tr>\n" +
                 rows + "</table>\n" + figures;
  return page;
}

}  // namespace fpi::app
