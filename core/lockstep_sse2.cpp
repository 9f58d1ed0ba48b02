// The lockstep kernel for SSE2, the x86-64 baseline: four lanes in two 128-bit registers
// (core/CMakeLists.txt gives this file its instruction set).
#include "core/lane_numbers.h"
#include "core/lockstep_cycle.h"

namespace fpi::lockstep {
namespace {
struct Sse2 {};
typedef double D2 __attribute__((vector_size(16)));
using M2 = decltype(D2{} < D2{});  // the vectors' comparison (GCC: of long, Clang: of long long)
typedef unsigned long long U2 __attribute__((vector_size(16)));
using V = Two<D2>;
using M = Two<M2>;
using U = Two<U2>;
}  // namespace

std::unique_ptr<Kernel> makeSse2Kernel(const Scenario& shape, const FilterBasis& basis) {
  return makeKernel<LaneNumbers<V, M, U, 4, Sse2>>(shape, basis);
}

bool sse2TanhFromExpm1Agrees(const double* x, std::size_t n) { return laneTanhFromExpm1Agrees<LaneNumbers<V, M, U, 4, Sse2>>(x, n); }

bool sse2SinAgrees(const double* x, std::size_t n, bool* inPack) {
  using N = LaneNumbers<V, M, U, 4, Sse2>;
  *inPack = N::sinRunsInPack();
  return laneSinAgrees<N>(x, n);
}

}  // namespace fpi::lockstep
