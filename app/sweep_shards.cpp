#include "app/sweep_shards.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <QCoreApplication>
#include <QRegularExpression>

#include "app/core_messages.h"
#include "app/run_export.h"
#include "app/sweep_export.h"
#include "core/output_file.h"
#include "core/sweep_parts.h"

namespace fpi::app {

namespace fs = std::filesystem;

// lupdate files the tr() of this namespace under "fpi::app", as in cli.cpp.
namespace {
QString tr(const char* text) { return QCoreApplication::translate("fpi::app", text); }
}  // namespace

QList<QCommandLineOption> shardOptions() {
  return {QCommandLineOption("shard",
                             tr("With --sweep: run only the K-th of N interleaved slices of the combinations (K from 0 "
                             "to N-1) and write DIR/sweep.part-K-of-N.csv; --merge-sweep joins the parts."),
                             "K/N"),
          QCommandLineOption("merge-sweep",
                             tr("Join the parts sweep.part-K-of-N.csv found in DIR (and in any further directories "
                             "given as arguments) into --out DIR: sweep.csv, as the unsharded sweep writes it, and "
                             "its figures."),
                             "DIR")};
}

std::optional<QString> readShardOptions(const QCommandLineParser& parser, Options& o) {
  if (parser.isSet("merge-sweep")) {
    for (const char* other : {"preset", "scenario", "set", "sweep", "compare", "paper-report", "shard", "jobs", "yes",
                              "screenshot", "twin"})
      if (parser.isSet(other))
        return tr("--merge-sweep joins the parts' own sweep: give it no --%1").arg(QString::fromLatin1(other));
    o.mergeDirs = parser.values("merge-sweep") + parser.positionalArguments();
  }
  if (parser.isSet("shard")) {
    if (o.sweeps.empty()) return tr("--shard needs --sweep");
    const QString text = parser.value("shard");
    static const QRegularExpression form(QStringLiteral("^([0-9]{1,18})/([0-9]{1,18})$"));
    const auto match = form.match(text);
    const std::uint64_t k = match.hasMatch() ? match.captured(1).toULongLong() : 0;
    const std::uint64_t n = match.hasMatch() ? match.captured(2).toULongLong() : 0;
    if (!match.hasMatch() || n < 1 || k >= n)
      return tr("--shard must be K/N with N >= 1 and 0 <= K < N (K counts from 0), got '%1'").arg(text);
    o.shard = SweepShard{k, n};
  }
  return std::nullopt;
}

void writeSweepPart(const Options& o, const fs::path& dir, const SweepPlan& plan, const SweepResult& result) {
  writeFileAtomically(dir / sweepPartName(*o.shard), sweepPartCsv(o.scenario, o.sweeps, plan, result, *o.shard));
}

namespace {

// The parts in `dir`, in name order; throws SweepMergeError naming what cannot be read.
void readParts(const fs::path& dir, std::vector<SweepPart>& parts) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw SweepMergeError(tr("--merge-sweep: '%1' is not a directory").arg(QString::fromStdString(dir.string())).toStdString());
  static const QRegularExpression partName(QStringLiteral("^sweep\\.part-([0-9]+)-of-([0-9]+)\\.csv$"));
  std::vector<fs::path> found;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (partName.match(QString::fromStdString(entry.path().filename().string())).hasMatch()) found.push_back(entry.path());
  if (ec)
    throw SweepMergeError(tr("--merge-sweep: cannot list '%1': %2")
                              .arg(QString::fromStdString(dir.string()), QString::fromStdString(ec.message()))
                              .toStdString());
  std::sort(found.begin(), found.end());
  for (const fs::path& path : found) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in || in.bad())
      throw SweepMergeError(tr("cannot read '%1'").arg(QString::fromStdString(path.string())).toStdString());
    SweepPart part = parseSweepPart(text.str(), path.string());
    if (sweepPartName(part.shard) != path.filename().string())
      throw SweepMergeError(tr("%1 holds %2, not the part its name says")
                                .arg(QString::fromStdString(path.string()), QString::fromStdString(sweepPartName(part.shard)))
                                .toStdString());
    parts.push_back(std::move(part));
  }
}

}  // namespace

int runMergeSweep(const Options& o) {
  std::vector<SweepPart> parts;
  MergedSweep merged;
  try {
    QString dirs;
    for (const QString& d : o.mergeDirs) {
      readParts(d.toStdString(), parts);
      dirs += (dirs.isEmpty() ? "" : ", ") + d;
    }
    if (parts.empty()) throw SweepMergeError(tr("--merge-sweep: no sweep.part-K-of-N.csv in %1").arg(dirs).toStdString());
    merged = mergeSweepParts(parts);
  } catch (const SweepMergeError& e) {
    std::fprintf(stderr, "fpisim: %s\n", coreMessage(e.what()).toLocal8Bit().constData());
    return 2;
  }
  const fs::path out = o.outDir.toStdString();
  try {
    makeDirectory(out);
    writeSweepOutputs(o, out, merged.plan, merged.result);
  } catch (const OutputError& e) {
    std::fprintf(stderr, "fpisim: %s\n", e.what());
    return 1;
  }
  std::size_t diverged = 0;
  for (const Metrics& m : merged.result.metrics)
    if (m.outcome.status == RunStatus::Diverged) ++diverged;
  std::printf("merged %zu parts: %zu runs, %zu diverged\n  written to %s\n", parts.size(), merged.result.completed,
              diverged, fs::absolute(out).lexically_normal().string().c_str());
  return 0;
}

}  // namespace fpi::app
