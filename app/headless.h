#pragma once
// --headless: run without a window and export (docs/method.md §7). This file only refuses
// what cannot be written and dispatches: a run's export is app/run_export.h, a
// comparison's app/compare_export.h, a sweep's app/sweep_export.h, the others in their
// files (animate, paper_report, sweep_shards, tune_export).

#include "app/cli.h"

namespace fpi::app {

// Returns the exit status: 0 when the run was made (also when it diverged), 2 for bad
// input (also a trajectory CSV too large; nothing written), 1 when an output could not be
// written (the message names the path) or the job was stopped by SIGINT/SIGTERM.
int runHeadless(const Options& options);

}  // namespace fpi::app
