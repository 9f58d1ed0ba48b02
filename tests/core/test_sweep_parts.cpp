#include <gtest/gtest.h>

#include <algorithm>

#include "core/sweep.h"
#include "core/sweep_parts.h"

namespace fpi {
namespace {

Scenario shortScenario() {
  Scenario s;
  s.duration_s = 0.2;
  return s;
}

std::vector<SweepAxis> axes() {
  return {parseSweepAxis("buffer_length=3:6:1"), parseSweepAxis("controller.lambda_a=0.5,1"),
          parseSweepAxis("controller.R=10000,0.5")};
}

std::string part(const SweepPlan& plan, SweepShard shard) {
  return sweepPartCsv(shortScenario(), axes(), plan, runSweep(plan, 1, {}, nullptr, shard), shard);
}

}  // namespace

TEST(SweepParts, ErrorsOfSweptValuesCarryTheirKeyAndDetail) {
  try {
    parseSweepAxis("buffer_length=3:9:0");
    FAIL() << "not refused";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.key(), "buffer_length");
    EXPECT_EQ(e.detail(), "STEP must not be 0");
    EXPECT_EQ(e.context(), "--sweep buffer_length");
    EXPECT_STREQ(e.what(), "--sweep buffer_length: STEP must not be 0");
  }
}

TEST(SweepParts, ShardSizesAddUpToThePlan) {
  EXPECT_EQ(shardSize({0, 3}, 16), 6u);
  EXPECT_EQ(shardSize({1, 3}, 16), 5u);
  EXPECT_EQ(shardSize({2, 3}, 16), 5u);
  EXPECT_EQ(shardSize({4, 5}, 3), 0u);
  EXPECT_EQ(shardSize({0, 1}, 7), 7u);
  EXPECT_EQ(sweepPartName({2, 16}), "sweep.part-2-of-16.csv");
}

TEST(SweepParts, PartsInAnyOrderMergeIntoTheUnshardedSweepCsv) {
  const SweepPlan plan = planSweep(shortScenario(), axes());
  const std::string whole = sweepCsv(plan, runSweep(plan, 2, {}));
  for (std::uint64_t n : {1u, 3u, 5u, 20u}) {  // 20 > 16 combinations: some parts are empty
    std::vector<SweepPart> parts;
    for (std::uint64_t k = n; k-- > 0;) parts.push_back(parseSweepPart(part(plan, {k, n}), std::to_string(k)));
    const MergedSweep merged = mergeSweepParts(parts);
    EXPECT_EQ(merged.csv, whole) << n << " parts";
    EXPECT_EQ(sweepCsv(merged.plan, merged.result), whole);
    EXPECT_EQ(merged.result.completed, 16u);
  }
}

TEST(SweepParts, MergeRefusesMissingDuplicatedAndForeignParts) {
  const SweepPlan plan = planSweep(shortScenario(), axes());
  std::vector<SweepPart> parts;
  for (std::uint64_t k = 0; k < 4; ++k) parts.push_back(parseSweepPart(part(plan, {k, 4}), "p" + std::to_string(k)));
  auto refusal = [](const std::vector<SweepPart>& ps) -> std::string {
    try {
      mergeSweepParts(ps);
    } catch (const SweepMergeError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(refusal({}), "no sweep parts given");
  EXPECT_EQ(refusal({parts[0], parts[2]}), "missing 2 of the 4 parts: sweep.part-1-of-4.csv, sweep.part-3-of-4.csv");
  EXPECT_EQ(refusal({parts[0], parts[1], parts[2], parts[3], parts[1]}), "sweep.part-1-of-4.csv is given twice: p1 and p1");
  SweepPart other = parts[3];
  other.base.seed = 2;
  other.name = "other";
  EXPECT_EQ(refusal({parts[0], parts[1], parts[2], other}), "other is a part of another sweep than p0 (its scenario differs)");
  other = parts[3];
  other.rows.pop_back();
  other.name = "cut";
  EXPECT_EQ(refusal({parts[0], parts[1], parts[2], other}),
            "cut has 3 of the 4 rows of its shard (was its run interrupted?)");
  EXPECT_THROW(parseSweepPart("buffer_length,status\n", "plain.csv"), SweepMergeError);
}

TEST(SweepParts, CellsOfARowUnquoteSweptValues) {
  const auto cells = sweepCsvCells("\"a,\"\"b\"\",c\",ok,,10,1,2,3,4,5,6,7,why, this", 1);
  ASSERT_EQ(cells.size(), 12u);
  EXPECT_EQ(cells[0], "a,\"b\",c");
  EXPECT_EQ(cells[1], "ok");
  EXPECT_EQ(cells[2], "");
  EXPECT_EQ(cells[11], "why, this");
  EXPECT_THROW(sweepCsvCells("3,ok,,10", 1), SweepMergeError);
}

}  // namespace fpi
