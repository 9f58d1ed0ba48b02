// The lockstep kernel for SSE2 (core/CMakeLists.txt gives this file its instruction set).
#include <cmath>
#include <cstdint>

#include "core/lockstep_batch.h"

#define FPI_LOCKSTEP_PAIRS 1  // two registers of two lanes
namespace fpi::lockstep::sse2 {
#include "core/lockstep_kernel.inc"
}  // namespace fpi::lockstep::sse2

int fpi::lockstep::advanceSse2(Batch& b, int cycles) { return sse2::advance(b, cycles); }
