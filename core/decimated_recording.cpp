#include "core/decimated_recording.h"

#include <algorithm>

namespace fpi {
namespace {

// Marks in `keep` the rows of [first, last) at which a channel other than t is extreme.
template <typename Value>
void markExtremes(std::size_t first, std::size_t last, Value value, std::vector<char>& keep) {
  for (std::size_t c = 1; c < kChannelCount; ++c) {
    std::size_t lo = first, hi = first;
    for (std::size_t r = first + 1; r < last; ++r) {
      if (value(r, c) < value(lo, c)) lo = r;
      if (value(r, c) > value(hi, c)) hi = r;
    }
    keep[lo] = keep[hi] = 1;
  }
}

}  // namespace

DecimatedRecording::DecimatedRecording(std::size_t capacity) : capacity_(std::max<std::size_t>(capacity, 64)) {
  kept_.reserve(std::min<std::size_t>(capacity_, 1u << 14));
}

void DecimatedRecording::clear() {
  bucket_ = 1;
  seen_ = 0;
  ++generation_;
  kept_.clear();
  keptCycle_.clear();
  open_.clear();
}

void DecimatedRecording::append(const Sample& row) {
  open_.push_back(row);
  ++seen_;
  if (seen_ % bucket_ == 0) closeBucket();  // buckets are aligned to multiples of their size
}

void DecimatedRecording::closeBucket() {
  const std::int64_t firstCycle = seen_ - static_cast<std::int64_t>(open_.size());
  if (open_.size() <= 2) {
    for (std::size_t r = 0; r < open_.size(); ++r) {
      kept_.append(open_[r]);
      keptCycle_.push_back(firstCycle + static_cast<std::int64_t>(r));
    }
  } else {
    std::vector<char> keep(open_.size(), 0);
    markExtremes(0, open_.size(), [&](std::size_t r, std::size_t c) { return open_[r].data()[c]; }, keep);
    for (std::size_t r = 0; r < open_.size(); ++r)
      if (keep[r]) {
        kept_.append(open_[r]);
        keptCycle_.push_back(firstCycle + static_cast<std::int64_t>(r));
      }
  }
  open_.clear();
  if (kept_.size() > capacity_) coarsen();
}

// Doubles the bucket size until the kept rows fill at most half the capacity. The
// extremes of a merged bucket are among the extremes kept for its halves, so this is
// the same selection as decimating the whole run with the larger buckets.
void DecimatedRecording::coarsen() {
  while (kept_.size() > capacity_ / 2) {
    bucket_ *= 2;
    Recording merged;
    std::vector<std::int64_t> mergedCycle;
    std::vector<char> keep(kept_.size(), 0);
    std::size_t first = 0;
    while (first < kept_.size()) {
      const std::int64_t b = keptCycle_[first] / bucket_;
      std::size_t last = first + 1;
      while (last < kept_.size() && keptCycle_[last] / bucket_ == b) ++last;
      markExtremes(first, last, [&](std::size_t r, std::size_t c) { return kept_[static_cast<Channel>(c)][r]; }, keep);
      first = last;
    }
    for (std::size_t r = 0; r < kept_.size(); ++r)
      if (keep[r]) {
        merged.append(kept_.row(r));
        mergedCycle.push_back(keptCycle_[r]);
      }
    kept_ = std::move(merged);
    keptCycle_ = std::move(mergedCycle);
  }
  ++generation_;
}

void DecimatedRecording::flush() {
  if (!open_.empty()) closeBucket();
}

}  // namespace fpi
