#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/decimated_recording.h"
#include "core/run.h"

namespace fpi {
namespace {

Sample synthetic(std::int64_t i) {
  Sample s;
  s.t() = i * 1e-3;
  for (std::size_t c = 1; c < kChannelCount; ++c) s.data()[c] = std::sin(0.001 * i * (c + 1)) + 1e-3 * ((i * 7919 + c) % 13);
  if (i == 123456) s.u() = 1e6;  // a single spike
  return s;
}

}  // namespace

TEST(DecimatedRecording, KeepsEveryRowUpToItsCapacity) {
  DecimatedRecording rec(1000);
  for (int i = 0; i < 1000; ++i) rec.append(synthetic(i));
  rec.flush();
  ASSERT_EQ(rec.size(), 1000u);
  EXPECT_EQ(rec.bucketSize(), 1);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(rec.rows()[Channel::u][i], synthetic(i).u());
}

TEST(DecimatedRecording, StaysBoundedAndKeepsEveryChannelsExtremes) {
  const std::size_t cap = 4096;
  DecimatedRecording rec(cap);
  const std::int64_t n = 400000;
  std::array<double, kChannelCount> lo, hi;
  lo.fill(INFINITY);
  hi.fill(-INFINITY);
  for (std::int64_t i = 0; i < n; ++i) {
    const Sample s = synthetic(i);
    for (std::size_t c = 0; c < kChannelCount; ++c) lo[c] = std::min(lo[c], s.data()[c]), hi[c] = std::max(hi[c], s.data()[c]);
    rec.append(s);
    ASSERT_LE(rec.size(), cap + 2 * kChannelCount + 1);  // one bucket's rows over, at most
  }
  rec.flush();
  EXPECT_GT(rec.bucketSize(), 1);
  EXPECT_EQ(rec.cyclesSeen(), n);
  const auto& t = rec.rows()[Channel::t];
  EXPECT_TRUE(std::is_sorted(t.begin(), t.end()));
  for (std::size_t c = 1; c < kChannelCount; ++c) {
    const auto& col = rec.rows()[static_cast<Channel>(c)];
    EXPECT_EQ(*std::min_element(col.begin(), col.end()), lo[c]) << kChannels[c].csvName;
    EXPECT_EQ(*std::max_element(col.begin(), col.end()), hi[c]) << kChannels[c].csvName;
  }
  // So are the tracking error's, which the error plot draws.
  double eLo = INFINITY, eHi = -INFINITY, keptLo = INFINITY, keptHi = -INFINITY;
  for (std::int64_t i = 0; i < n; ++i) {
    const Sample s = synthetic(i);
    eLo = std::min(eLo, s.qN() - s.q()), eHi = std::max(eHi, s.qN() - s.q());
  }
  for (std::size_t k = 0; k < rec.size(); ++k) {
    const double e = rec.rows()[Channel::qN][k] - rec.rows()[Channel::q][k];
    keptLo = std::min(keptLo, e), keptHi = std::max(keptHi, e);
  }
  EXPECT_EQ(keptLo, eLo);
  EXPECT_EQ(keptHi, eHi);
  // The spike survives, with its own time.
  const auto& u = rec.rows()[Channel::u];
  const auto at = std::max_element(u.begin(), u.end()) - u.begin();
  EXPECT_EQ(rec.rows()[Channel::t][at], 123456 * 1e-3);
}

// Each closed bucket's first row is kept: a stride sample of the run that, in a periodic
// motion, moves round the orbit where the extremes would stay on the same few phases.
TEST(DecimatedRecording, KeepsTheFirstRowOfEveryBucket) {
  DecimatedRecording rec(2048);
  const std::int64_t n = 300000;
  for (std::int64_t i = 0; i < n; ++i) rec.append(synthetic(i));
  const std::int64_t b = rec.bucketSize();
  ASSERT_GT(b, 64);
  const auto& t = rec.rows()[Channel::t];
  std::size_t k = 0;
  for (std::int64_t first = 0; first + b <= n; first += b) {  // the closed buckets
    const double want = synthetic(first).t();
    while (k < t.size() && t[k] < want) ++k;
    ASSERT_LT(k, t.size()) << "bucket at cycle " << first;
    EXPECT_EQ(t[k], want) << "bucket at cycle " << first;
  }
}

// Kept rows are true rows of the run, so the phase portrait's (q, q̇) pairs are real.
TEST(DecimatedRecording, KeptRowsAreRowsOfTheRun) {
  Scenario s;
  s.duration_s = 20;
  DecimatedRecording rec(512);
  std::vector<Sample> all;
  runScenario(s, [&](const Sample& r) {
    rec.append(r);
    all.push_back(r);
  });
  rec.flush();
  ASSERT_LT(rec.size(), 600u);
  for (std::size_t k = 0; k < rec.size(); ++k) {
    const auto i = static_cast<std::size_t>(std::llround(rec.rows()[Channel::t][k] / 1e-3));
    ASSERT_LT(i, all.size());
    EXPECT_EQ(rec.rows()[Channel::q][k], all[i].q());
    EXPECT_EQ(rec.rows()[Channel::q_dot][k], all[i].q_dot());
  }
}

}  // namespace fpi
