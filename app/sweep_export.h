#pragma once
// The export of a sweep (core/sweep.h): sweep.csv and its figures, or for --shard the
// part of one slice (app/sweep_shards.h).

#include <atomic>
#include <filesystem>

#include "app/cli.h"
#include "core/sweep.h"

namespace fpi::app {

// Writes a sweep's sweep.csv and its figures in the image formats asked for into `dir`.
// Throws OutputError.
void writeSweepOutputs(const Options& o, const std::filesystem::path& dir, const SweepPlan& plan,
                       const SweepResult& result);

// --sweep: every combination, in parallel; sweep.csv keeps the finished rows even when
// interrupted (a stop request starts no new combination and drops the running ones).
// Returns 0, or 1 when stopped. Throws OutputError.
int runSweepExport(const Options& o, const std::filesystem::path& dir, const SweepPlan& plan,
                   const std::atomic<bool>* stop);

}  // namespace fpi::app
