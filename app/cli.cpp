#include "app/cli.h"

#include <cmath>
#include <limits>

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QTemporaryFile>

#include "app/core_messages.h"
#include "app/sweep_shards.h"
#include "core/comparison.h"
#include "core/keys.h"
#include "core/presets.h"
#include "ui/plot_choice.h"
#include "ui/plot_list.h"
#include "ui/presentation.h"

namespace fpi::app {
namespace {

// Appended to a message of the parser (translated where it is used).
const char* const kUsageHint = QT_TRANSLATE_NOOP("fpi::app", " (see 'fpisim --help')");

// The texts of QCommandLineParser itself (its usage line and its errors), so that they
// follow the language even where Qt's own translations (qtbase_hu.qm) are not installed.
[[maybe_unused]] const char* const kParserTexts[] = {
    QT_TRANSLATE_NOOP("QCommandLineParser", "Usage: %1"),
    QT_TRANSLATE_NOOP("QCommandLineParser", "[options]"),
    QT_TRANSLATE_NOOP("QCommandLineParser", "Options:"),
    QT_TRANSLATE_NOOP("QCommandLineParser", "Unknown option '%1'."),
    QT_TRANSLATE_NOOP("QCommandLineParser", "Unknown options: %1."),
    QT_TRANSLATE_NOOP("QCommandLineParser", "Missing value after '%1'."),
    QT_TRANSLATE_NOOP("QCommandLineParser", "Unexpected value after '%1'."),
};

ParseOutcome usageError(const QString& message) {
  ParseOutcome r;
  r.exitCode = 2;
  r.error = "fpisim: " + message;
  return r;
}

bool parseSize(const QString& text, int& w, int& h) {
  const auto parts = text.toLower().split('x');
  if (parts.size() != 2) return false;
  bool okW = false, okH = false;
  w = parts[0].toInt(&okW);
  h = parts[1].toInt(&okH);
  return okW && okH && w >= 200 && h >= 150 && w <= 10000 && h <= 10000;
}

// Why no file can be made in the directory `dir`; nullopt when one can. A probe file is made
// and removed: permissions alone do not tell (root may write anywhere but on a read-only file
// system), and a run must not compute for minutes to find out at the end.
std::optional<QString> unwritableDirectory(const QString& dir) {
  QTemporaryFile probe(QDir(dir).filePath(QStringLiteral(".fpisim-probe-XXXXXX")));
  if (probe.open()) return std::nullopt;
  return probe.errorString();
}

// The nearest directory of `path` (itself or an ancestor) that exists.
QString nearestExistingDirectory(const QString& path) {
  QFileInfo at(QFileInfo(path).absoluteFilePath());
  while (!at.exists() && !at.isRoot()) at = QFileInfo(at.absolutePath());
  return at.absoluteFilePath();
}

// The context of this file's translations.
class Cli {
  Q_DECLARE_TR_FUNCTIONS(fpisim)
};

// --animate FILE and the options that shape it; the message names the option at fault.
std::optional<QString> readAnimationOptions(const QCommandLineParser& parser, Options& o) {
  o.animatePath = parser.value("animate");
  const QString& path = o.animatePath;
  for (const char* other : {"sweep", "paper-report", "merge-sweep", "shard", "compare", "compare-list"})
    if (parser.isSet(other))
      return Cli::tr("--animate draws one run; it excludes --%1").arg(QString(other) == "compare-list" ? "compare" : other);
  const auto format = ui::animationFormatOf(path);
  if (!format) return Cli::tr("--animate: '%1' is neither a .gif nor an .mp4 file").arg(path);
  const QFileInfo target(path);
  if (target.isDir()) return Cli::tr("--animate: '%1' is a directory").arg(path);
  if (!target.absoluteDir().exists())
    return Cli::tr("--animate: the directory '%1' does not exist").arg(QDir::toNativeSeparators(target.absolutePath()));
  if (const auto why = unwritableDirectory(target.absolutePath()))
    return Cli::tr("--animate: cannot write '%1': %2").arg(QDir::toNativeSeparators(path), *why);
  ui::AnimationSettings& a = o.animation;
  if (parser.isSet("plots")) {
    QString error;
    const auto chosen = ui::parseFigureList(parser.value("plots"), &error);
    if (!chosen) return "--plots: " + error;
    a.plots = *chosen;
  }
  if (parser.isSet("fps")) {
    bool ok = false;
    a.fps = parser.value("fps").toInt(&ok);
    if (!ok || a.fps < 1)
      return Cli::tr("--fps must be a whole number of frames per second, at least 1, got '%1'").arg(parser.value("fps"));
  }
  if (parser.isSet("speed")) {
    bool ok = false;
    a.speed = parser.value("speed").toDouble(&ok);
    if (!ok) return Cli::tr("--speed must be a number (simulated seconds per second), got '%1'").arg(parser.value("speed"));
  }
  if (parser.isSet("animate-size")) {
    const auto parts = parser.value("animate-size").toLower().split('x');
    bool okW = false, okH = false;
    if (parts.size() == 2) a.maxWidth = parts[0].toInt(&okW), a.maxHeight = parts[1].toInt(&okH);
    if (!okW || !okH) return Cli::tr("--animate-size must be WxH in pixels, got '%1'").arg(parser.value("animate-size"));
  }
  if (const auto problem = ui::animationSettingsProblem(a, *format, o.scenario.duration_s)) {
    using F = ui::AnimationProblem::Field;
    const char* option = "--animate";
    switch (problem->field) {
      case F::Format: option = "--animate"; break;
      case F::Plots: option = "--plots"; break;
      case F::Fps: option = "--fps"; break;
      case F::Speed: option = "--speed"; break;
      case F::Size: option = "--animate-size"; break;
      case F::Frames: return Cli::tr("--speed and --fps: %1").arg(problem->message);
    }
    return QString(option) + ": " + problem->message;
  }
  return std::nullopt;
}

}  // namespace

QString presetListing() {
  QString out;
  int width = 0;
  for (const auto& p : presets()) width = std::max(width, static_cast<int>(p.name.size()));
  for (const auto& p : presets())
    out += QString::fromStdString(p.name).leftJustified(width + 2) + QString::fromStdString(p.description) +
           (p.figures.empty() ? QString() : " (seed paper fig. " + QString::fromStdString(p.figures) + ")") + "\n";
  return out;
}

ParseOutcome parseCommandLine(const QStringList& args) {
  // lupdate files the tr() of this namespace under "fpi::app": the same context here.
  auto tr = [](const char* text) { return QCoreApplication::translate("fpi::app", text); };
  QCommandLineParser parser;
  parser.setApplicationDescription(tr(
      "FPI Lab: the fixed point iteration-based adaptive controller (abstract rotation of a buffer of "
      "filtered positions) controlling a time-delayed van der Pol oscillator through an imprecise model."));
  parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
  const QCommandLineOption help({"h", "help"}, tr("Show this help and exit."));
  const QCommandLineOption version("version", tr("Show the version and exit."));
  const QCommandLineOption preset("preset", tr("Start from the preset NAME (see --list-presets)."), "NAME");
  const QCommandLineOption scenario("scenario", tr("Start from the scenario file FILE (JSON)."), "FILE");
  const QCommandLineOption set("set", tr("Override one scenario key, e.g. controller.lambda_a=0.5 (repeatable)."),
                               "KEY=VALUE");
  const QCommandLineOption headless("headless", tr("Run without a window and export into --out."));
  const QCommandLineOption out("out", tr("Output directory of --headless (created if missing)."), "DIR");
  const QCommandLineOption formats("formats", tr("Comma-separated outputs of --headless: csv,json,png,svg,pdf "
                                              "(default csv,json,png). Each image format writes the six plots and "
                                              "buffer.<format>, the controller's buffers at the last cycle."), "LIST");
  const QCommandLineOption imageSize("image-size", tr("Size of exported figures in pixels (default 1200x800)."), "WxH");
  const QCommandLineOption listPresets("list-presets", tr("List the presets with a line of description each."));
  const QCommandLineOption screenshot("screenshot", tr("Open the window, let the run finish, save the window to FILE.png, "
                                                    "exit."), "FILE.png");
  const QCommandLineOption twin("twin", tr("The window: start with the adaptive controller and its non-adaptive twin "
                                        "overlaid (same noise)."));
  const QCommandLineOption compare(
      "compare", tr("Run several controllers on the same noise and events: adaptive and non-adaptive, or the list "
                    "given after it, e.g. --compare nonadaptive,abstract-rotation,rfpt (choices: %1). With "
                    "--headless one subdirectory each, overlays and ratios; in the window, the controllers "
                    "overlaid.")
                     .arg(QString::fromStdString(choiceNames(kControllerChoices)).replace(',', QStringLiteral(", "))));
  QCommandLineOption compareList("compare-list", "", "LIST");
  compareList.setFlags(QCommandLineOption::HiddenFromHelp);
  const QCommandLineOption sweep("sweep", tr("With --headless: sweep KEY=START:STOP:STEP or KEY=V1,V2,... "
                                          "(repeatable: every combination)."), "SPEC");
  const QCommandLineOption jobs("jobs", tr("Threads of --sweep, and for the variants of a --tune point (default: the "
                                          "number of cores)."), "N");
  const QCommandLineOption tune(
      "tune", Cli::tr("With --headless: tune KEY=LO:HI (repeatable): search the box for the values with the smallest "
                      "--objective; writes tune.csv, tune.json, best.json and tune.png."),
      "SPEC");
  const QCommandLineOption over(
      "over", Cli::tr("With --tune: vary KEY=V1,V2,... or KEY=START:STOP:STEP (repeatable: every combination is a "
                      "variant, run at each point)."),
      "SPEC");
  const QCommandLineOption objective(
      "objective", Cli::tr("With --tune: the metric of metrics.json to minimise: rms_error (default), max_abs_error, "
                           "iae, ise, rms_u, max_abs_u or control_effort."),
      "NAME");
  const QCommandLineOption robust(
      "robust", Cli::tr("With --over: a point's objective is its worst variant's (worst, the default) or the variants' "
                        "mean (mean)."),
      "HOW");
  const QCommandLineOption budget(
      "budget", Cli::tr("With --tune: at most N points evaluated, each one run per variant (default 300)."), "N");
  const QCommandLineOption yes("yes", tr("Allow a sweep of more than 10000 combinations, and a trajectory.csv of more "
                                      "than 2 GB."));
  const QCommandLineOption csvStride("csv-stride", tr("With --headless: write every N-th cycle to trajectory.csv (and "
                                                   "always the last row); the metrics use every cycle."), "N");
  const QCommandLineOption csvWindow("csv-window", tr("With --headless: write only the rows with START <= t <= STOP (s) "
                                                   "to trajectory.csv."), "START:STOP");
  const QCommandLineOption lang("lang", tr("The language of the window, the figures and the report: hu or en "
                                        "(default: the system's, or the one the window's menu chose)."), "LANG");
  const QCommandLineOption paperReport("paper-report", tr("With --headless: run the twelve presets of the seed paper and "
                                                       "write a reproduction report DIR/index.html."));
  const QCommandLineOption presentation(
      "presentation", tr("The window or --screenshot: start in presentation mode (full screen; F11 in the window) with "
                         "every font and line of the plots and panels scaled by SCALE, from 1 to 3 (e.g. 1.5 or 2)."),
      "SCALE");
  const QCommandLineOption layout("layout", tr("With --presentation: N plots to a screen, 1, 2, 4 or 6 (default 4); "
                                               "more plots than fit go on pages (Page Down, Page Up)."), "N");
  const QCommandLineOption plots(
      "plots", tr("With --presentation: the plots shown, comma-separated, of %1 (default all). With --animate: the "
                  "figures animated, of the same names or all (default trajectory,phase).")
                   .arg(fpi::ui::plotNames().join(", ")),
      "LIST");
  const QCommandLineOption page("page", tr("With --presentation: start on page N of the plots (from 1)."), "N");
  const QCommandLineOption screenshotSize("screenshot-size",
                                          tr("With --screenshot: the window's size in pixels (default 1600x1000)."), "WxH");
  const QCommandLineOption animate(
      "animate", Cli::tr("With --headless: write the run as it unfolds to FILE.gif (or FILE.mp4 when built with "
                         "FFmpeg); --out is then optional."),
      "FILE");
  const QCommandLineOption fps(
      "fps", Cli::tr("With --animate: frames per second (default 15 for GIF, 25 for MP4; GIF at most 50)."), "N");
  const QCommandLineOption speed(
      "speed", Cli::tr("With --animate: simulated seconds per second of animation (default 1)."), "X");
  const QCommandLineOption animateSize(
      "animate-size", Cli::tr("With --animate: the frame size in pixels, at most 3840x2160 (default 960x540)."), "WxH");
  parser.addOptions({help, version, preset, scenario, set, headless, out, formats, imageSize, listPresets, screenshot,
                     screenshotSize, presentation, layout, plots, page, compare, compareList, sweep, jobs, yes, csvStride,
                     csvWindow, paperReport, twin, lang, animate, fps, speed, animateSize, tune, over, objective, robust,
                     budget});
  parser.addOptions(shardOptions());

  // --compare takes an optional list: "--compare LIST" and "--compare=LIST" name it.
  QStringList argv = args;
  for (int i = 0; i < argv.size(); ++i) {
    if (argv[i] == "--compare" && i + 1 < argv.size() && !argv[i + 1].startsWith('-')) argv[i] = "--compare-list";
    else if (argv[i].startsWith("--compare=")) argv[i] = "--compare-list=" + argv[i].mid(10);
  }

  if (!parser.parse(QStringList{"fpisim"} + argv)) return usageError(parser.errorText() + tr(kUsageHint));
  if (!parser.positionalArguments().isEmpty() && !parser.isSet("merge-sweep"))  // --merge-sweep DIR DIR...
    return usageError(tr("unexpected argument '%1'").arg(parser.positionalArguments().first()) + tr(kUsageHint));

  ParseOutcome r;
  if (parser.isSet(help)) {
    // QCommandLineParser takes the program's name from QCoreApplication, which does not
    // exist yet here, and so writes "<executable_name>".
    // QCommandLineParser names the program by the path it was started with (or, without a
    // QCoreApplication, "<executable_name>"): the usage line names it "fpisim".
    QString text = parser.helpText();
    text.replace(0, text.indexOf('\n'),
                 QCoreApplication::translate("QCommandLineParser", "Usage: %1")
                     .arg("fpisim " + QCoreApplication::translate("QCommandLineParser", "[options]")));
    r.output = text +
               tr("\nExit status: 0 when the run was made (also when it diverged), 2 for bad input "
                  "(nothing is written), 1 for anything else (also a run stopped by Ctrl+C or SIGTERM, which writes "
                  "what it computed).\n") +
               tr("\nIn the window: Ctrl+Z and Ctrl+Shift+Z undo and redo every parameter change (a slider drag, a "
                  "loaded preset or file is one step; Edit menu); F11 switches presentation mode (View menu: scale, "
                  "plots per screen, plots shown; Page Down and Page Up flip pages).\n") +
               tr("\nScenario keys (for --set KEY=VALUE, --sweep and scenario files; keys marked with a kind exist "
                  "for that plant or model kind only):\n") +
               QString::fromStdString(keyListing());
    return r;
  }
  if (parser.isSet(version)) {
    r.output = "fpisim " FPI_VERSION "\n";
    return r;
  }
  if (parser.isSet(listPresets)) {
    r.output = presetListing();
    return r;
  }

  Options o;
  const bool isHeadless = parser.isSet(headless) || parser.isSet("merge-sweep");  // a merge draws without a window
  const bool isScreenshot = parser.isSet(screenshot);
  if (isHeadless && isScreenshot) return usageError(tr("--headless and --screenshot exclude each other"));
  o.mode = isHeadless ? Mode::Headless : isScreenshot ? Mode::Screenshot : Mode::Gui;

  // Options that belong to --headless only.
  for (const auto* opt : {&fps, &speed, &animateSize})
    if (!parser.isSet(animate) && parser.isSet(*opt))
      return usageError(Cli::tr("--%1 needs --animate").arg(opt->names().constLast()));
  if (parser.isSet(animate) && !isHeadless)
    return usageError(Cli::tr("--animate needs --headless (in the window: File, Export animation)"));
  for (const auto* opt : {&out, &formats, &sweep, &jobs, &yes, &imageSize, &paperReport, &csvStride, &csvWindow, &tune,
                          &over, &objective, &robust, &budget})
    if (!isHeadless && parser.isSet(*opt))
      return usageError(tr("--%1 needs --headless").arg(opt->names().constLast()));
  for (const auto* opt : {&presentation, &layout, &page, &screenshotSize})
    if (isHeadless && parser.isSet(*opt))
      return usageError(tr("--%1 is for the window and --screenshot, not --headless").arg(opt->names().constLast()));
  if (isHeadless && parser.isSet(plots) && !parser.isSet(animate))
    return usageError(Cli::tr("--plots needs --animate with --headless (or --presentation in the window)"));
  for (const auto* opt : {&layout, &page})
    if (!parser.isSet(presentation) && parser.isSet(*opt))
      return usageError(tr("--%1 needs --presentation").arg(opt->names().constLast()));
  if (!isHeadless && parser.isSet(plots) && !parser.isSet(presentation))
    return usageError(tr("--%1 needs --presentation").arg(plots.names().constLast()));
  if (parser.isSet(screenshotSize) && !isScreenshot) return usageError(tr("--screenshot-size needs --screenshot"));
  for (const auto* opt : {&preset, &scenario, &out, &formats, &screenshot, &jobs, &imageSize, &csvStride, &csvWindow,
                          &presentation, &layout, &plots, &page, &screenshotSize, &lang, &animate, &fps, &speed,
                          &animateSize, &objective, &robust, &budget})
    if (parser.values(*opt).size() > 1) return usageError(tr("--%1 given more than once").arg(opt->names().constLast()));
  if (parser.isSet(preset) && parser.isSet(scenario)) return usageError(tr("give --preset or --scenario, not both"));
  // The sweeps' kernel (core/lockstep.h): a misspelt choice would silently be the default.
  if (qEnvironmentVariableIsSet("FPI_LOCKSTEP")) {
    const QString kernel = qEnvironmentVariable("FPI_LOCKSTEP");
    if (kernel != "off" && kernel != "sse2" && kernel != "avx2" && kernel != "avx512")
      return usageError(Cli::tr("the environment variable FPI_LOCKSTEP must be off, sse2, avx2 or avx512, got '%1'").arg(kernel));
  }
  if (parser.isSet(lang)) {
    o.language = parser.value(lang);
    if (o.language != "hu" && o.language != "en")
      return usageError(tr("--lang must be hu or en, got '%1'").arg(o.language));
  }

  try {
    std::vector<Override> overrides;
    for (const auto& s : parser.values(set)) overrides.push_back(parseOverride(s.toStdString()));
    if (parser.isSet(preset)) {
      const std::string name = parser.value(preset).toStdString();
      o.scenario = scenarioWithOverrides(presetJson(name), overrides);
      o.sourceDescription = "preset " + parser.value(preset);
      o.scenarioGiven = true;
    } else if (parser.isSet(scenario)) {
      const Scenario fromFile = loadScenarioFile(parser.value(scenario).toStdString());
      o.scenario = applyOverrides(fromFile, overrides);
      o.sourceDescription = "scenario " + QFileInfo(parser.value(scenario)).fileName();
      o.scenarioGiven = true;
    } else {
      o.scenario = applyOverrides(Scenario{}, overrides);
      o.sourceDescription = "default scenario";
      o.scenarioGiven = !overrides.empty();
    }
    for (const auto& s : parser.values(sweep)) o.sweeps.push_back(parseSweepAxis(s.toStdString()));
    if (parser.isSet(tune)) {
      TuneSettings t;
      for (const auto& s : parser.values(tune)) t.axes.push_back(parseTuneAxis(s.toStdString()));
      for (const auto& s : parser.values(over)) t.over.push_back(parseSweepAxis(s.toStdString(), "--over"));
      if (parser.isSet(objective)) t.objective = parseTuneObjective(parser.value(objective).toStdString());
      if (parser.isSet(robust)) t.robust = parseTuneRobust(parser.value(robust).toStdString());
      o.tune = std::move(t);
    }
  } catch (const ScenarioError& e) {
    return usageError(coreMessage(e.what()));
  }
  // Two axes of one key would be two columns of one name, and combinations that are not.
  for (std::size_t a = 0; a < o.sweeps.size(); ++a)
    for (std::size_t b = a + 1; b < o.sweeps.size(); ++b)
      if (o.sweeps[a].key == o.sweeps[b].key)
        return usageError(Cli::tr("--sweep %1 is given twice: give all its values in one --sweep")
                              .arg(QString::fromStdString(o.sweeps[a].key)));

  // --tune and the options that shape it.
  for (const auto* opt : {&over, &objective, &budget})
    if (!parser.isSet(tune) && parser.isSet(*opt))
      return usageError(Cli::tr("--%1 needs --tune").arg(opt->names().constLast()));
  if (parser.isSet(robust) && !parser.isSet(over)) return usageError(Cli::tr("--robust needs --over"));
  for (const char* other : {"sweep", "compare", "compare-list", "paper-report", "animate", "shard", "merge-sweep",
                            "csv-stride", "csv-window"})
    if (parser.isSet(tune) && parser.isSet(other))
      return usageError(Cli::tr("--tune excludes --%1").arg(QString(other) == "compare-list" ? "compare" : other));
  for (std::size_t a = 0; o.tune && a < o.tune->over.size(); ++a)
    for (std::size_t b = a + 1; b < o.tune->over.size(); ++b)
      if (o.tune->over[a].key == o.tune->over[b].key)
        return usageError(Cli::tr("--over %1 is given twice: give all its values in one --over")
                              .arg(QString::fromStdString(o.tune->over[a].key)));
  if (o.tune && parser.isSet(budget)) {
    bool ok = false;
    const qlonglong n = parser.value(budget).toLongLong(&ok);
    if (!ok || n < 1 || n > static_cast<qlonglong>(kMaxTuneBudget))
      return usageError(Cli::tr("--budget must be an integer from 1 to %1, got '%2'")
                            .arg(QString::number(kMaxTuneBudget), parser.value(budget)));
    o.tune->budget = static_cast<std::size_t>(n);
  }
  if (o.tune) {
    try {
      checkTune(o.scenario, *o.tune);
    } catch (const ScenarioError& e) {
      return usageError(coreMessage(e.what()));
    }
  }

  if (parser.isSet(twin) && isHeadless) return usageError(tr("--twin is for the window; use --compare with --headless"));
  if (parser.isSet(twin) && (parser.isSet(compare) || parser.isSet(compareList)))
    return usageError(tr("give --twin or --compare, not both"));
  o.compare = parser.isSet(compare) || parser.isSet(compareList);
  o.compareList = parser.isSet(compareList);
  if (parser.values(compareList).size() > 1) return usageError(tr("--%1 given more than once").arg("compare"));
  try {
    if (o.compareList) o.controllers = parseControllerList(parser.value(compareList).toStdString());
    else if (o.compare || parser.isSet(twin)) o.controllers = {ControllerChoice::Adaptive, ControllerChoice::NonAdaptive};
  } catch (const ScenarioError& e) {
    return usageError(coreMessage(e.what()));
  }
  if (parser.isSet(presentation)) {
    bool ok = false;
    const double scale = parser.value(presentation).toDouble(&ok);
    if (!ok || !(scale >= fpi::ui::kMinPresentationScale && scale <= fpi::ui::kMaxPresentationScale))
      return usageError(tr("--presentation must be a scale from %1 to %2, got '%3'")
                            .arg(fpi::ui::kMinPresentationScale)
                            .arg(fpi::ui::kMaxPresentationScale)
                            .arg(parser.value(presentation)));
    o.presentationScale = scale;
  }
  if (parser.isSet(layout)) {
    bool ok = false;
    o.plotsPerScreen = parser.value(layout).toInt(&ok);
    if (!ok || !fpi::ui::isPlotsPerScreen(o.plotsPerScreen))
      return usageError(tr("--layout must be 1, 2, 4 or 6 plots to a screen, got '%1'").arg(parser.value(layout)));
  }
  if (parser.isSet(plots) && parser.isSet(presentation)) {  // --animate reads its own (readAnimationOptions)
    QString why;
    const auto list = fpi::ui::parsePlotList(parser.value(plots), &why);
    if (!list) return usageError(tr("--plots: %1").arg(why));
    o.plots = *list;
  }
  if (parser.isSet(page)) {
    bool ok = false;
    const int n = parser.value(page).toInt(&ok);
    const int chosen = static_cast<int>(o.plots.isEmpty() ? fpi::ui::plotNames().size() : o.plots.size());
    const int pages = (chosen + o.plotsPerScreen - 1) / o.plotsPerScreen;
    if (!ok || n < 1 || n > pages)
      return usageError(tr("--page must be a page from 1 to %1 (%2 plots, %3 to a screen), got '%4'")
                            .arg(pages)
                            .arg(chosen)
                            .arg(o.plotsPerScreen)
                            .arg(parser.value(page)));
    o.page = n - 1;
  }
  if (parser.isSet(screenshotSize) &&
      !parseSize(parser.value(screenshotSize), o.screenshotWidth, o.screenshotHeight))
    return usageError(tr("--screenshot-size must be WxH with 200 <= W, 150 <= H, both <= 10000, got '%1'")
                          .arg(parser.value(screenshotSize)));
  if (isScreenshot) {
    o.screenshotPath = parser.value(screenshot);
    if (!o.screenshotPath.endsWith(".png", Qt::CaseInsensitive))
      return usageError(tr("--screenshot needs a file name ending in .png, got '%1'").arg(o.screenshotPath));
    const QFileInfo target(o.screenshotPath);
    if (target.isDir()) return usageError(Cli::tr("--screenshot: '%1' is a directory").arg(o.screenshotPath));
    if (!target.absoluteDir().exists())
      return usageError(Cli::tr("--screenshot: the directory '%1' does not exist")
                            .arg(QDir::toNativeSeparators(target.absolutePath())));
    if (const auto why = unwritableDirectory(target.absolutePath()))
      return usageError(Cli::tr("--screenshot: cannot write '%1': %2").arg(o.screenshotPath, *why));
  }

  if (isHeadless && parser.isSet(animate)) {
    if (const auto error = readAnimationOptions(parser, o)) return usageError(*error);
    if (!parser.isSet(out)) {
      for (const auto* opt : {&formats, &imageSize, &csvStride, &csvWindow})
        if (parser.isSet(*opt)) return usageError(Cli::tr("--%1 needs --out DIR").arg(opt->names().constLast()));
      o.formats = OutputFormats{false, false, false, false, false};
    }
  }
  if (isHeadless && !(parser.isSet(animate) && !parser.isSet(out))) {
    if (!parser.isSet(out))
      return usageError(tr("%1 needs --out DIR").arg(parser.isSet("merge-sweep") ? "--merge-sweep" : "--headless"));
    o.outDir = parser.value(out);
    if (o.outDir.isEmpty()) return usageError(tr("--out needs a directory name"));
    const QFileInfo outInfo(o.outDir);
    if (outInfo.exists() && !outInfo.isDir()) return usageError(tr("--out '%1' exists and is not a directory").arg(o.outDir));
    // Made (if missing) only after the checks of the run; it must be possible before any cycle.
    const QString existing = nearestExistingDirectory(o.outDir);
    if (!QFileInfo(existing).isDir())
      return usageError(Cli::tr("--out '%1': '%2' is not a directory").arg(o.outDir, existing));
    if (const auto why = unwritableDirectory(existing))
      return usageError(Cli::tr("--out '%1': cannot write in '%2': %3").arg(o.outDir, existing, *why));
    if (parser.isSet(formats)) {
      o.formats = OutputFormats{false, false, false, false, false};
      const auto list = parser.value(formats).split(',');
      for (const auto& raw : list) {
        const QString f = raw.trimmed().toLower();
        if (f == "csv") o.formats.csv = true;
        else if (f == "json") o.formats.json = true;
        else if (f == "png") o.formats.png = true;
        else if (f == "svg") o.formats.svg = true;
        else if (f == "pdf") o.formats.pdf = true;
        else return usageError(tr("--formats: unknown format '%1' (valid: csv, json, png, svg, pdf)").arg(raw));
      }
    }
    if (parser.isSet(imageSize) && !parseSize(parser.value(imageSize), o.imageWidth, o.imageHeight))
      return usageError(tr("--image-size must be WxH with 200 <= W, 150 <= H, both <= 10000, got '%1'")
                            .arg(parser.value(imageSize)));
    o.imageSizeGiven = parser.isSet(imageSize);
    o.paperReport = parser.isSet(paperReport);
    if (o.paperReport && (o.compare || !o.sweeps.empty() || o.scenarioGiven || parser.isSet(csvStride) ||
                          parser.isSet(csvWindow)))
      return usageError(tr("--paper-report runs the presets of the paper: give it no --preset, --scenario, --set, "
                           "--compare, --sweep, --csv-stride or --csv-window"));
    o.yes = parser.isSet(yes);
    if (o.compare && !o.sweeps.empty()) return usageError(tr("--compare and --sweep exclude each other"));
    for (const auto* opt : {&csvStride, &csvWindow}) {
      if (!parser.isSet(*opt)) continue;
      const QString name = "--" + opt->names().constLast();
      if (!o.sweeps.empty()) return usageError(tr("%1 selects rows of trajectory.csv, which --sweep does not write").arg(name));
      if (!o.formats.csv) return usageError(tr("%1 selects rows of trajectory.csv: it needs csv in --formats").arg(name));
    }
    if (parser.isSet(csvStride)) {
      bool ok = false;
      const qlonglong stride = parser.value(csvStride).toLongLong(&ok);
      if (!ok || stride < 1 || stride > kMaxCycles)
        return usageError(tr("--csv-stride must be an integer from 1 to %1, got '%2'")
                              .arg(QString::number(kMaxCycles), parser.value(csvStride)));
      o.csvRows.stride = stride;
    }
    if (parser.isSet(csvWindow)) {
      const QString text = parser.value(csvWindow);
      const QStringList parts = text.split(':');
      bool okStart = false, okStop = false;
      const double start = parts.size() == 2 ? parts[0].toDouble(&okStart) : 0.0;
      const double stop = parts.size() == 2 ? parts[1].toDouble(&okStop) : 0.0;
      if (!okStart || !okStop || !std::isfinite(start) || !std::isfinite(stop))
        return usageError(tr("--csv-window must be START:STOP, two finite times in seconds, got '%1'").arg(text));
      if (start > stop) return usageError(tr("--csv-window %1: START must not be after STOP").arg(text));
      o.csvRows.windowStart_s = start;
      o.csvRows.windowStop_s = stop;
      const std::int64_t cycles = o.scenario.cycleCount();
      if (csvRowCount(CsvRowSelection{1, start, stop}, cycles, o.scenario.cycleTime_s) == 0)
        return usageError(tr("--csv-window %1 holds no cycle of the run (t = 0 to %2 s)")
                              .arg(text, QString::number(static_cast<double>(cycles - 1) * o.scenario.cycleTime_s,
                                                         'g', 10)));
    }
    if (parser.isSet(jobs)) {
      if (o.sweeps.empty() && !o.tune) return usageError(Cli::tr("--jobs needs --sweep or --tune"));
      bool ok = false;
      o.jobs = parser.value(jobs).toInt(&ok);
      if (!ok || o.jobs < 1 || o.jobs > 256) return usageError(
                                                 tr("--jobs must be an integer from 1 to 256, got '%1'").arg(parser.value(jobs)));
    }
  }
  if (const auto error = readShardOptions(parser, o)) return usageError(*error);
  r.options = std::move(o);
  return r;
}

}  // namespace fpi::app
