#pragma once
// --headless: run without a window and export (docs/method.md §7).

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <string>

#include "app/cli.h"
#include "core/metrics.h"
#include "core/recording.h"
#include "core/sweep.h"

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

// Writes a sweep's sweep.csv and its figures in the image formats asked for into `dir`.
// Throws OutputError.
void writeSweepOutputs(const Options& o, const std::filesystem::path& dir, const SweepPlan& plan,
                       const SweepResult& result);

// Creates `dir` (and parents); throws OutputError naming it.
void makeDirectory(const std::filesystem::path& dir);

// Returns the exit status: 0 when the run was made (also when it diverged), 2 for bad
// input (also a trajectory CSV too large; nothing written), 1 when an output could not be
// written (the message names the path) or the job was stopped by SIGINT/SIGTERM.
int runHeadless(const Options& options);

}  // namespace fpi::app
