#pragma once
// --headless: run without a window and export (SPEC.md §7).

#include <filesystem>

#include "app/cli.h"
#include "core/metrics.h"
#include "core/recording.h"
#include "core/sweep.h"

namespace fpi::app {

struct ExportedRun {
  RunRecord record;
  Metrics metrics;
};

// Runs one scenario into `dir` as --headless does: trajectory.csv streamed while the run
// goes (when asked), metrics.json, scenario.json and the six figures in the image formats
// asked for. `label` names the controller in the figures. Throws OutputError.
ExportedRun exportRun(const Scenario& s, const std::filesystem::path& dir, const Options& o, const QString& label);

// Writes a sweep's sweep.csv and its figures in the image formats asked for into `dir`.
// Throws OutputError.
void writeSweepOutputs(const Options& o, const std::filesystem::path& dir, const SweepPlan& plan,
                       const SweepResult& result);

// Creates `dir` (and parents); throws OutputError naming it.
void makeDirectory(const std::filesystem::path& dir);

// Returns the exit status: 0 when the run was made (also when it diverged), 1 when an
// output could not be written (the message names the path).
int runHeadless(const Options& options);

}  // namespace fpi::app
