#pragma once
// What the lockstep sweep (lockstep.h) and its kernels share. A kernel advances the runs
// of one batch, one run per lane of a pack (core/lane_numbers.h), with the cycle of the
// single run (core/lockstep_cycle.h); it is compiled once per instruction set (SSE2,
// AVX2, AVX-512) and reached only through this interface, so that the rest of the program
// calls none of its code.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/nominal_kind.h"
#include "core/scenario.h"
#include "core/window_filter.h"

namespace fpi::lockstep {

inline constexpr int kMaxLanes = 8;

// Why a lane stopped.
enum LaneStatus : int { kEmpty = -1, kRunning = 0, kOk = 1, kDiverged = 2 };
enum StopReason : int { kNone = 0, kBigQ, kNorm, kNonFinite };

// A run entering a lane: its scenario (read while it enters) and what the caller keeps
// for it while it runs.
struct LaneRun {
  const Scenario* scenario;
  std::int64_t totalCycles;
  const std::vector<Disturbance>* disturbance;  // null for none; outlives the run
  std::int64_t nextEvent;                       // the cycle of its first events; never: INT64_MAX
};

class Kernel {
 public:
  Kernel();  // out of line, as every member the kernels do not define: no copy of it is theirs
  virtual ~Kernel();
  // Starts `run` in `lane` (empty).
  virtual void enter(int lane, const LaneRun& run) = 0;
  // The parameters in force in `lane` changed (its events): from its next cycle on.
  virtual void setParameters(int lane, const Scenario& live) = 0;
  // Advances the running lanes by up to `cycles` cycles; returns early, after the cycle in
  // which a lane stopped (its status says why), or before a cycle in which a lane's events
  // are due (steps == nextEvent: the caller applies them first).
  virtual int advance(int cycles) = 0;

  int lanes = 0;
  int status[kMaxLanes] = {kEmpty, kEmpty, kEmpty, kEmpty, kEmpty, kEmpty, kEmpty, kEmpty};
  int reason[kMaxLanes] = {};
  std::int64_t steps[kMaxLanes] = {};
  std::int64_t nextEvent[kMaxLanes] = {};  // the cycle of the lane's next events; never: INT64_MAX
  double row[kMaxLanes][15] = {};  // the row of a cycle with a non-finite value, in channel order
  // The sums of the metrics (metrics.h), in the order of MetricsAccumulator::add.
  double count[kMaxLanes] = {}, sumE2[kMaxLanes] = {}, sumAbsE[kMaxLanes] = {}, maxAbsE[kMaxLanes] = {},
         sumU2[kMaxLanes] = {}, maxAbsU[kMaxLanes] = {};

  // The lanes' nominal for the next cycles, lane by lane: qᴺ, q̇ᴺ, q̈ᴺ (v = 0, 1, 2) of slot j
  // of lane k at nominalLanes[v][j][k], so that a cycle loads each as one pack. Every lane
  // reads slot nominalSlot in the same cycle; at kNominalBlock the running lanes are filled
  // again.
  alignas(64) double nominalLanes[3][kNominalBlock][kMaxLanes] = {};
  int nominalSlot = kNominalBlock;
  // Fills slots from … kNominalBlock − 1 of lane with the nominal at cycles i, i + 1, ….
  void (*refillNominal)(void* context, Kernel& kernel, int lane, std::int64_t i, int from) = nullptr;
  // Called after the running lanes were filled at the start of a block. It may set
  // nominalFrom: then every running lane reads the nominal of lane nominalFrom's slots (the
  // lanes share it), until the runner sets it back to −1.
  void (*nominalFilled)(void* context, Kernel& kernel) = nullptr;
  int nominalFrom = -1;
  void* context = nullptr;
};

// A kernel for the batch of `shape`'s shape (its L, delay lines, integrator, kinematic
// block, kinds, deformation and sigmoid, and whether it adapts), with the filter `basis`
// (kept alive by the caller). One per instruction set.
std::unique_ptr<Kernel> makeSse2Kernel(const Scenario& shape, const FilterBasis& basis);
std::unique_ptr<Kernel> makeAvx2Kernel(const Scenario& shape, const FilterBasis& basis);
std::unique_ptr<Kernel> makeAvx512Kernel(const Scenario& shape, const FilterBasis& basis);
// laneTanhFromExpm1Agrees (core/lane_numbers.h) through each kernel.
bool sse2TanhFromExpm1Agrees(const double* x, std::size_t n);
bool avx2TanhFromExpm1Agrees(const double* x, std::size_t n);
bool avx512TanhFromExpm1Agrees(const double* x, std::size_t n);
// laneSinAgrees (core/lane_numbers.h) through each kernel; inPack: whether its sin runs in
// the pack.
bool sse2SinAgrees(const double* x, std::size_t n, bool* inPack);
bool avx2SinAgrees(const double* x, std::size_t n, bool* inPack);
bool avx512SinAgrees(const double* x, std::size_t n, bool* inPack);

}  // namespace fpi::lockstep
