#pragma once
// A sweep in parts: each machine of a cluster (a Slurm array task, a Dask worker) runs one
// interleaved shard of the plan (SweepShard) and writes a part; the parts are joined back
// into the sweep.csv that the unsharded sweep writes, byte for byte.
//
// A part is sweep.csv's header and the shard's rows, in the format of sweepCsv, after one
// comment line with what the merge checks:
//   # fpisim sweep part {"shard":[K,N],"combinations":T,"axes":[...],"scenario":{...}}

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/scenario.h"
#include "core/sweep.h"

namespace fpi {

// Parts that cannot be read or joined; the message names the part (its file name or path).
class SweepMergeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "sweep.part-K-of-N.csv" (K from 0).
std::string sweepPartName(SweepShard shard);
// The number of the plan's T combinations that shard K of N holds (c < T with c mod N = K).
std::uint64_t shardSize(SweepShard shard, std::uint64_t combinations);

// The part of `shard`: its comment line, then sweepCsv(plan, result) (the rows it ran).
// `base` and `axes` are what the plan was made from.
std::string sweepPartCsv(const Scenario& base, const std::vector<SweepAxis>& axes, const SweepPlan& plan,
                         const SweepResult& result, SweepShard shard);

struct SweepPart {
  std::string name;  // for messages: the path the part was read from
  SweepShard shard;
  std::uint64_t combinations = 0;
  std::vector<SweepAxis> axes;
  Scenario base;
  std::string header;             // sweep.csv's header line, without '\n'
  std::vector<std::string> rows;  // its rows, without '\n', in combination order
};

// Reads a part; throws SweepMergeError naming `name` when the text is not one.
SweepPart parseSweepPart(std::string_view text, std::string name);

struct MergedSweep {
  Scenario base;
  SweepPlan plan;
  SweepResult result;  // every combination done
  std::string csv;     // sweep.csv, as the unsharded sweep writes it
};

// Joins the N parts of one sweep (in any order). Refuses, naming the parts: none given, a
// missing or duplicated part, parts of different sweeps (another N, scenario, key or
// value), and a part without all the rows of its shard (an interrupted run).
MergedSweep mergeSweepParts(const std::vector<SweepPart>& parts);

// The cells of one sweep.csv row of a plan with `axisCount` swept keys: the keys' values
// (unquoted), status, diverged_at_s, steps, the seven metrics, and the reason (the rest of
// the line). Throws SweepMergeError when the line has fewer cells.
std::vector<std::string> sweepCsvCells(std::string_view line, std::size_t axisCount);

}  // namespace fpi
