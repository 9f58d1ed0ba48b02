// The lockstep kernel for SSE2, the x86-64 baseline: two lanes in one 128-bit register
// (core/CMakeLists.txt gives this file its instruction set).
#include "core/lane_numbers.h"
#include "core/lockstep_cycle.h"

namespace fpi::lockstep {
namespace {
struct Sse2 {};
typedef double V __attribute__((vector_size(16)));
typedef long long M __attribute__((vector_size(16)));
typedef unsigned long long U __attribute__((vector_size(16)));
}  // namespace

std::unique_ptr<Kernel> makeSse2Kernel(const Scenario& shape, const FilterBasis& basis) {
  return makeKernel<LaneNumbers<V, M, U, 2, Sse2>>(shape, basis);
}

}  // namespace fpi::lockstep
