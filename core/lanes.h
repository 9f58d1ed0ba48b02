#pragma once
// Two-lane arithmetic for the per-cycle loops over a buffer (the window filter, the
// abstract rotation). Components [0, pairedLength(L)) are processed two at a time in one
// SSE2/NEON register; the last one or two, always including the newest (L − 1), one at a
// time. Sums run in two lanes (even and odd components) that are added at the end, then
// the single components in index order: the order is fixed by the source, so a vectorised
// and a scalar build give the same bits (no -ffast-math needed), and the chain of
// dependent additions is half as long as one running sum.
//
// Every buffer that a cycle writes and reads is written and read with this same split.
// The newest sample is stored on its own a moment before it is read; a 16-byte load
// spanning it and its neighbour could not be forwarded from the store buffer and would
// stall the cycle (this is what made L = 6, 9, 10 slower than L = 7, 8 before).

#include <Eigen/Core>

namespace fpi::lanes {

using Pair = Eigen::Array2d;
using ConstPairMap = Eigen::Map<const Pair>;
using PairMap = Eigen::Map<Pair>;

constexpr Eigen::Index pairedLength(Eigen::Index length) { return length <= 1 ? 0 : (length - 1) & ~Eigen::Index{1}; }

// Calls f(k) for the one or two components after the paired ones, in index order. Written
// out rather than as a loop, which the compiler would turn back into a 16-byte access.
template <class F>
inline void forEachSingle(Eigen::Index length, F&& f) {
  const Eigen::Index paired = pairedLength(length);
  if (length - paired == 2) f(paired);
  f(length - 1);
}

}  // namespace fpi::lanes
