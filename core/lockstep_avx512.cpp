// The lockstep kernel for AVX-512 (F, DQ, VL): eight lanes in one 512-bit register
// (core/CMakeLists.txt gives this file its instruction set; lockstep.cpp calls it where
// the processor has it).
#include <immintrin.h>

#include "core/lane_numbers.h"
#include "core/lockstep_cycle.h"

namespace fpi::lockstep {
namespace {
typedef double V __attribute__((vector_size(64)));
typedef long long M __attribute__((vector_size(64)));
typedef unsigned long long U __attribute__((vector_size(64)));
struct Avx512 {
  // For the library's sin in the pack (LaneNumbers::sinInPack): one rounding per lane, as
  // vfmadd…sd; the rows of four at base + index[k] as four packs, by four gathers.
  static V fma(V a, V b, V c) { return (V)_mm512_fmadd_pd((__m512d)a, (__m512d)b, (__m512d)c); }
  static void rows(const double* base, U index, V& a, V& b, V& c, V& d) {
    a = (V)_mm512_i64gather_pd((__m512i)index, base, 8);
    b = (V)_mm512_i64gather_pd((__m512i)index, base + 1, 8);
    c = (V)_mm512_i64gather_pd((__m512i)index, base + 2, 8);
    d = (V)_mm512_i64gather_pd((__m512i)index, base + 3, 8);
  }
};
}  // namespace

std::unique_ptr<Kernel> makeAvx512Kernel(const Scenario& shape, const FilterBasis& basis) {
  return makeKernel<LaneNumbers<V, M, U, 8, Avx512>>(shape, basis);
}

bool avx512TanhFromExpm1Agrees(const double* x, std::size_t n) { return laneTanhFromExpm1Agrees<LaneNumbers<V, M, U, 8, Avx512>>(x, n); }

bool avx512SinAgrees(const double* x, std::size_t n, bool* inPack) {
  using N = LaneNumbers<V, M, U, 8, Avx512>;
  *inPack = N::sinRunsInPack();
  return laneSinAgrees<N>(x, n);
}

}  // namespace fpi::lockstep
