#pragma once
// The command line (README, "The command line"), parsed and checked before anything is written.

#include <optional>
#include <string>
#include <vector>

#include <QString>
#include <QStringList>

#include "core/comparison.h"
#include "core/scenario.h"
#include "core/sweep.h"
#include "core/trajectory_csv.h"
#include "core/tune.h"
#include "ui/animation.h"

namespace fpi::app {

enum class Mode { Gui, Headless, Screenshot, ListPresets, Help, Version };

struct OutputFormats {
  bool csv = true, json = true, png = true, svg = false, pdf = false;
  bool anyImage() const { return png || svg || pdf; }
};

struct Options {
  Mode mode = Mode::Gui;
  Scenario scenario;          // the effective scenario (preset or file, with --set applied)
  bool scenarioGiven = false; // --preset or --scenario was given
  QString sourceDescription;  // "preset paper-L5-adaptive", "scenario run.json", "default scenario"
  QString outDir;
  OutputFormats formats;
  int imageWidth = 1200, imageHeight = 800;
  bool imageSizeGiven = false;  // --image-size was on the command line
  QString screenshotPath;
  bool compare = false;      // --compare: several controllers on the same noise and events
  bool compareList = false;  // … named in a list (else the adaptive/non-adaptive pair, as before lists)
  // The controllers of --compare (headless) or shown overlaid in the window (--twin,
  // --compare LIST); empty in the window: the scenario's own.
  std::vector<ControllerChoice> controllers;
  bool paperReport = false;
  std::vector<SweepAxis> sweeps;
  // --tune (with --over, --objective, --robust, --budget): the search of core/tune.h,
  // checked against the scenario (checkTune).
  std::optional<TuneSettings> tune;
  int jobs = 0;  // 0: the number of cores (of --sweep, or for the variants of a --tune point)
  std::optional<SweepShard> shard;  // --shard K/N: run that slice of the sweep and write its part
  QStringList mergeDirs;            // --merge-sweep: the directories of the parts to join
  bool yes = false;                 // more than 10000 combinations, or trajectory CSVs beyond 2 GB
  CsvRowSelection csvRows;          // --csv-stride, --csv-window
  QString language;                 // --lang: "hu", "en"; empty: the system's (or the window's saved choice)
  bool keepRows = false;            // exportRun keeps the rows for figures its caller draws (the report)
  QString animatePath;              // --animate FILE.gif|FILE.mp4 (with --headless; --out then optional)
  ui::AnimationSettings animation;  // --plots, --fps, --speed, --animate-size
  // --presentation SCALE (the window and --screenshot), with --layout, --plots, --page.
  std::optional<double> presentationScale;
  int plotsPerScreen = 4;
  QStringList plots;                // empty: all
  int page = 0;                     // from 0 (--page counts from 1)
  int screenshotWidth = 0, screenshotHeight = 0;  // --screenshot-size; 0: the default
};

struct ParseOutcome {
  std::optional<Options> options;  // set when the program should go on
  int exitCode = 0;                // otherwise: exit with this status
  QString output;                  // ... after printing this on stdout
  QString error;                   // ... or this on stderr (one line naming the problem)
};

// `args` without the program name.
ParseOutcome parseCommandLine(const QStringList& args);

// The text of --list-presets.
QString presetListing();

}  // namespace fpi::app
