#pragma once
// The export of a comparison (core/comparison.h): its runs, one noise sequence and the
// same events for all, each exported as a single run into DIR/<tag>/; for --compare also
// the overlays and the ratios to the baseline.

#include <filesystem>
#include <functional>
#include <vector>

#include "app/cli.h"
#include "app/run_export.h"
#include "core/comparison.h"

namespace fpi::app {

// Exports the variants of `c` in order into dir/<tag>/ (created) with exportRun, the
// figures naming each controller in the figures' language. The hooks' progress counts on
// over the runs; `afterEach` is called after each run. A stopped run is the last: the
// variants after it are not started. Throws OutputError.
std::vector<ExportedRun> exportVariants(const Comparison& c, const std::filesystem::path& dir, const Options& o,
                                        const RunHooks& hooks,
                                        const std::function<void(const ExportedRun&)>& afterEach = {});

// --compare: the variants of o.controllers exported as exportVariants does, plus overlay
// figures DIR/compare-<plot>.<fmt> and DIR/metrics.json with the ratios to the baseline
// (the non-adaptive controller). A stop request ends the run in hand; the others are then
// not started, and there are no overlays or ratios. Returns 0, or 1 when stopped. Throws
// OutputError.
int runCompare(const Options& o, const std::filesystem::path& dir, const RunHooks& hooks);

}  // namespace fpi::app
