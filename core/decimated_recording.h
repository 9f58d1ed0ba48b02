#pragma once
// A recording of bounded size for plots of runs of any length. Up to `capacity` rows it
// keeps every row. Beyond that it splits the run into buckets of b consecutive cycles
// (b a power of two, doubled as the run grows) and keeps, per bucket, only its first row
// and the rows at which some channel takes its minimum or its maximum over the bucket.
// Peaks of every channel therefore stay visible at any zoom level, and since whole rows
// are kept, pairs such as (q, q̇) of the phase portrait stay true points of the run.

#include <array>
#include <cstdint>
#include <vector>

#include "core/channels.h"
#include "core/recording.h"

namespace fpi {

class DecimatedRecording {
 public:
  explicit DecimatedRecording(std::size_t capacity = kDefaultCapacity);

  static constexpr std::size_t kDefaultCapacity = 1u << 17;

  void append(const Sample& row);
  void clear();

  // Closes the bucket being filled (at the end of a run).
  void flush();

  // The kept rows of the closed buckets, in time order; at most bucketSize() − 1 of the
  // latest cycles are not there yet (flush() adds them).
  const Recording& rows() const { return kept_; }
  std::size_t size() const { return kept_.size(); }
  std::int64_t cyclesSeen() const { return seen_; }
  std::int64_t bucketSize() const { return bucket_; }
  // Incremented whenever kept rows are merged into coarser buckets: a consumer that has
  // drawn rows[0, n) must redraw from the start when it changes.
  std::uint64_t generation() const { return generation_; }

 private:
  void closeBucket();
  void coarsen();

  std::size_t capacity_;
  std::int64_t bucket_ = 1;  // cycles per bucket
  std::int64_t seen_ = 0;
  std::uint64_t generation_ = 0;
  Recording kept_;                       // closed buckets' rows
  std::vector<std::int64_t> keptCycle_;  // their cycle numbers
  std::vector<Sample> open_;             // the bucket being filled
};

}  // namespace fpi
