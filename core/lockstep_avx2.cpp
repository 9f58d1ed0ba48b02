// The lockstep kernel for AVX2 (core/CMakeLists.txt gives this file its instruction set).
#include <cmath>
#include <cstdint>

#include "core/lockstep_batch.h"

namespace fpi::lockstep::avx2 {
#include "core/lockstep_kernel.inc"
}  // namespace fpi::lockstep::avx2

int fpi::lockstep::advanceAvx2(Batch& b, int cycles) { return avx2::advance(b, cycles); }
