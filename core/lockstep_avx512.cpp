// The lockstep kernel for AVX-512 (F, DQ, VL): eight lanes in one 512-bit register
// (core/CMakeLists.txt gives this file its instruction set; lockstep.cpp calls it where
// the processor has it).
#include "core/lane_numbers.h"
#include "core/lockstep_cycle.h"

namespace fpi::lockstep {
namespace {
struct Avx512 {};
typedef double V __attribute__((vector_size(64)));
typedef long long M __attribute__((vector_size(64)));
typedef unsigned long long U __attribute__((vector_size(64)));
}  // namespace

std::unique_ptr<Kernel> makeAvx512Kernel(const Scenario& shape, const FilterBasis& basis) {
  return makeKernel<LaneNumbers<V, M, U, 8, Avx512>>(shape, basis);
}

bool avx512TanhFromExpm1Agrees(const double* x, std::size_t n) { return laneTanhFromExpm1Agrees<LaneNumbers<V, M, U, 8, Avx512>>(x, n); }

}  // namespace fpi::lockstep
