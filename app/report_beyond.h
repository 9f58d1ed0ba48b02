#pragma once
// The report's section "Beyond the paper": the twelve beyond-* presets of SPEC.md §9.5
// against their non-adaptive twins, their overlays, and one sentence each on what they
// show, checked against the runs.

#include <filesystem>

#include <QString>

#include "app/cli.h"

namespace fpi::app {

// Runs the presets into dir/<preset>/ and returns the section's HTML. Throws OutputError.
QString beyondThePaper(const std::filesystem::path& dir, const Options& report);

}  // namespace fpi::app
