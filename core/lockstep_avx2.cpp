// The lockstep kernel for AVX2: four lanes in one 256-bit register (core/CMakeLists.txt
// gives this file its instruction set; lockstep.cpp calls it where the processor has it).
#include "core/lane_numbers.h"
#include "core/lockstep_cycle.h"

namespace fpi::lockstep {
namespace {
struct Avx2 {};
typedef double V __attribute__((vector_size(32)));
typedef long long M __attribute__((vector_size(32)));
typedef unsigned long long U __attribute__((vector_size(32)));
}  // namespace

std::unique_ptr<Kernel> makeAvx2Kernel(const Scenario& shape, const FilterBasis& basis) {
  return makeKernel<LaneNumbers<V, M, U, 4, Avx2>>(shape, basis);
}

bool avx2TanhFromExpm1Agrees(const double* x, std::size_t n) { return laneTanhFromExpm1Agrees<LaneNumbers<V, M, U, 4, Avx2>>(x, n); }

}  // namespace fpi::lockstep
