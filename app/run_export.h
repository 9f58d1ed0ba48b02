#pragma once
// The export of one run, as --headless writes it (docs/method.md §7): trajectory.csv,
// metrics.json, scenario.json, the six figures and the buffer figure. The comparison, the
// animation and the paper report export their runs through it.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "app/cli.h"
#include "core/metrics.h"
#include "core/recording.h"
#include "ui/figures.h"

namespace fpi::app {

class Progress;

// The reason in metrics.json and the figures of a run stopped by SIGINT or SIGTERM.
inline constexpr const char* kInterruptedReason = "interrupted";

struct ExportedRun {
  RunRecord record;
  Metrics metrics;
  bool stopped = false;  // cut short by a stop request: status "stopped" in metrics.json
};

// What a run of a longer job reports to and listens for.
struct RunHooks {
  const std::atomic<bool>* stop = nullptr;  // once true, the run ends after the cycle in hand
  Progress* progress = nullptr;             // advanced by this run's cycles
  std::uint64_t cyclesBefore = 0;           // the job's cycles before this run, for the progress
};

// Runs one scenario into `dir` as --headless does: trajectory.csv streamed while the run
// goes (when asked; the rows of o.csvRows), metrics.json, scenario.json and the six
// figures in the image formats asked for. `label` names the controller in the figures. A
// stopped run writes what it computed. Throws OutputError.
ExportedRun exportRun(const Scenario& s, const std::filesystem::path& dir, const Options& o, const QString& label,
                      const RunHooks& hooks = {});

// metrics.json of a run: as core writes it, or for a stopped run status "stopped",
// steps, reason "interrupted" and the metrics of the computed cycles.
std::string metricsJsonOf(const ExportedRun& run);

// One line on stdout: the run's status, cycles and main metrics, and where it went.
void printSummary(const QString& what, const ExportedRun& run, const std::filesystem::path& dir);

// The image formats of --formats, in the order the files are written.
std::vector<ui::ImageFormat> imageFormats(const OutputFormats& f);

// Creates `dir` (and parents); throws OutputError naming it.
void makeDirectory(const std::filesystem::path& dir);

// `dir` made absolute and normal, as the messages name it.
std::string absoluteText(const std::filesystem::path& dir);

}  // namespace fpi::app
