#pragma once
// --headless: run without a window and export (SPEC.md §7).

#include "app/cli.h"

namespace fpi::app {

// Returns the exit status: 0 when the run was made (also when it diverged), 1 when an
// output could not be written (the message names the path).
int runHeadless(const Options& options);

}  // namespace fpi::app
