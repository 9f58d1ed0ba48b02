#pragma once
// A sweep spread over machines: --shard K/N runs one interleaved slice of the plan and
// writes DIR/sweep.part-K-of-N.csv; --merge-sweep DIR... joins the parts into the sweep.csv
// and the figures of the unsharded sweep.

#include <filesystem>
#include <optional>

#include <QCommandLineParser>
#include <QString>

#include "app/cli.h"
#include "core/sweep.h"

namespace fpi::app {

// The options --shard and --merge-sweep, for parseCommandLine's parser.
QList<QCommandLineOption> shardOptions();

// Reads --shard and --merge-sweep (and the extra directories of --merge-sweep given as
// arguments) into `o` after the other options; returns the usage error, if any.
std::optional<QString> readShardOptions(const QCommandLineParser& parser, Options& o);

// --shard: writes the shard's part (no figures: the merge draws them). Throws OutputError.
void writeSweepPart(const Options& o, const std::filesystem::path& dir, const SweepPlan& plan,
                    const SweepResult& result);

// --merge-sweep: 0 when merged, 2 when the parts are refused (nothing written), 1 when an
// output cannot be written.
int runMergeSweep(const Options& o);

}  // namespace fpi::app
