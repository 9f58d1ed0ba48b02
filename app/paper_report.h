#pragma once
// --paper-report: the seed paper's simulations (the twelve presets of SPEC.md §8), its
// figures 2–22 regrouped from them, a metrics table, each qualitative claim checked
// against these runs, and a stability map of L × λa — one self-contained index.html.

#include "app/cli.h"

namespace fpi::app {

int runPaperReport(const Options& options);

}  // namespace fpi::app
