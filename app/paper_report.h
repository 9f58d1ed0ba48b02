#pragma once
// --paper-report: the seed paper's simulations (the twelve presets of docs/method.md §8), its
// figures 2–22 regrouped from them, a metrics table, each qualitative claim checked
// against these runs, and a stability map of L × λa — one self-contained index.html.

#include <atomic>

#include "app/cli.h"

namespace fpi::app {

// Once *stop is true the preset run in hand ends after its cycle and is written as
// stopped; nothing after it is run and no index.html is written (exit status 1).
int runPaperReport(const Options& options, const std::atomic<bool>* stop = nullptr);

}  // namespace fpi::app
