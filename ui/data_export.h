#pragma once
// The window's data export: a run whose rows the window decimated is computed again from its
// scenario (runs are deterministic, so these are the rows it had) and streamed to its CSV
// file, off the GUI thread, while a progress window with Cancel waits (ui/job_progress.h).

#include <cstdint>
#include <filesystem>
#include <vector>

#include <QString>

#include "core/scenario.h"

class QWidget;

namespace fpi::ui {

// A side of a run to compute again: its first `cycles` cycles, written to `target`.
struct Recompute {
  Scenario scenario;
  std::int64_t cycles = 0;
  std::filesystem::path target;
};

// Computes the sides on a background job and writes their CSV files (~1 s per 3 million
// cycles, plus the formatting) while a window-modal progress window waits in its own event
// loop. Returns the error, empty when every file was written; Cancel leaves no file behind.
QString writeRecomputed(QWidget* parent, const std::vector<Recompute>& sides);

}  // namespace fpi::ui
