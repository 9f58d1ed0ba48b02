#pragma once
// --tune: the search of core/tune.h from the command line, with its outputs (README,
// "Tuning"): tune.csv, tune.json, best.json and the figure tune.<format>.

#include <atomic>
#include <filesystem>

#include "app/cli.h"

namespace fpi::app {

// Runs the tune of o.tune on o.scenario into `dir` (which exists), with progress on stderr.
// Returns 0, or 1 when a stop request ended it (what was found is written). Throws
// OutputError.
int runTuneExport(const Options& o, const std::filesystem::path& dir, const std::atomic<bool>* stop);

}  // namespace fpi::app
