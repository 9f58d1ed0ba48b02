#pragma once
// The report's section "Beyond the paper": the twelve beyond-* presets of docs/method.md §9.5
// against their non-adaptive twins, their overlays, and one sentence each on what they
// show, checked against the runs.

#include <atomic>
#include <filesystem>
#include <optional>

#include <QString>

#include "app/cli.h"

namespace fpi::app {

class Progress;

// Runs the presets into dir/<preset>/ and returns the section's HTML; nothing when *stop
// became true (the runs finished so far stay). `progress` counts the runs. Throws OutputError.
std::optional<QString> beyondThePaper(const std::filesystem::path& dir, const Options& report,
                                      const std::atomic<bool>* stop = nullptr, Progress* progress = nullptr);

// The runs the section makes, for a progress count.
std::size_t beyondThePaperRuns();

}  // namespace fpi::app
