// The lockstep kernel for AVX2: four lanes in one 256-bit register (core/CMakeLists.txt
// gives this file its instruction set; lockstep.cpp calls it where the processor has it).
#include <immintrin.h>

#include "core/lane_numbers.h"
#include "core/lockstep_cycle.h"

namespace fpi::lockstep {
namespace {
typedef double V __attribute__((vector_size(32)));
typedef long long M __attribute__((vector_size(32)));
typedef unsigned long long U __attribute__((vector_size(32)));
struct Avx2 {
  // For the library's sin in the pack (LaneNumbers::sinInPack): one rounding per lane, as
  // vfmadd…sd; the rows of four at base + index[k] (32-byte aligned) as four packs, by a
  // 4 × 4 transpose (gathers were slower).
  static V fma(V a, V b, V c) { return (V)_mm256_fmadd_pd((__m256d)a, (__m256d)b, (__m256d)c); }
  static void rows(const double* base, U index, V& a, V& b, V& c, V& d) {
    const __m256d r0 = _mm256_load_pd(base + index[0]), r1 = _mm256_load_pd(base + index[1]);
    const __m256d r2 = _mm256_load_pd(base + index[2]), r3 = _mm256_load_pd(base + index[3]);
    const __m256d t0 = _mm256_unpacklo_pd(r0, r1), t1 = _mm256_unpackhi_pd(r0, r1);
    const __m256d t2 = _mm256_unpacklo_pd(r2, r3), t3 = _mm256_unpackhi_pd(r2, r3);
    a = (V)_mm256_permute2f128_pd(t0, t2, 0x20);
    b = (V)_mm256_permute2f128_pd(t1, t3, 0x20);
    c = (V)_mm256_permute2f128_pd(t0, t2, 0x31);
    d = (V)_mm256_permute2f128_pd(t1, t3, 0x31);
  }
};
}  // namespace

std::unique_ptr<Kernel> makeAvx2Kernel(const Scenario& shape, const FilterBasis& basis) {
  return makeKernel<LaneNumbers<V, M, U, 4, Avx2>>(shape, basis);
}

bool avx2TanhFromExpm1Agrees(const double* x, std::size_t n) { return laneTanhFromExpm1Agrees<LaneNumbers<V, M, U, 4, Avx2>>(x, n); }

bool avx2SinAgrees(const double* x, std::size_t n, bool* inPack) {
  using N = LaneNumbers<V, M, U, 4, Avx2>;
  *inPack = N::sinRunsInPack();
  return laneSinAgrees<N>(x, n);
}

}  // namespace fpi::lockstep
