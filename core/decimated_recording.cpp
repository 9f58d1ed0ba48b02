#include "core/decimated_recording.h"

#include <algorithm>

namespace fpi {
namespace {

// Marks in `keep` the first row of [first, last) and the rows at which a channel other
// than t, or the tracking error qᴺ − q that the error plot draws, is extreme. The first
// rows sample the run at a fixed stride, whatever its extremes do: in a periodic motion
// the extremes fall on the same few phases in every bucket, while the bucket starts move
// round the orbit, so the phase portrait of a long run shows the whole orbit.
template <typename Value>
void markExtremes(std::size_t first, std::size_t last, Value value, std::vector<char>& keep) {
  auto mark = [&](auto get) {
    std::size_t lo = first, hi = first;
    double vlo = get(first), vhi = vlo;
    for (std::size_t r = first + 1; r < last; ++r) {
      const double v = get(r);
      if (v < vlo) vlo = v, lo = r;
      if (v > vhi) vhi = v, hi = r;
    }
    keep[lo] = keep[hi] = 1;
  };
  keep[first] = 1;
  for (std::size_t c = 1; c < kChannelCount; ++c) mark([&](std::size_t r) { return value(r, c); });
  constexpr auto qN = static_cast<std::size_t>(Channel::qN), q = static_cast<std::size_t>(Channel::q);
  mark([&](std::size_t r) { return value(r, qN) - value(r, q); });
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
  std::vector<char> keep;
  while (kept_.size() > capacity_ / 2) {
    bucket_ *= 2;
    keep.assign(kept_.size(), 0);
    std::size_t first = 0;
    while (first < kept_.size()) {
      const std::int64_t b = keptCycle_[first] / bucket_;
      std::size_t last = first + 1;
      while (last < kept_.size() && keptCycle_[last] / bucket_ == b) ++last;
      markExtremes(first, last, [&](std::size_t r, std::size_t c) { return kept_[static_cast<Channel>(c)][r]; }, keep);
      first = last;
    }
    kept_.compact(keep);  // in place, column by column
    std::size_t out = 0;
    for (std::size_t r = 0; r < keep.size(); ++r)
      if (keep[r]) keptCycle_[out++] = keptCycle_[r];
    keptCycle_.resize(out);
  }
  ++generation_;
}

void DecimatedRecording::flush() {
  if (!open_.empty()) closeBucket();
}

}  // namespace fpi
