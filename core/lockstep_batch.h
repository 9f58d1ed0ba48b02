#pragma once
// The state of kLanes runs advanced in lockstep (see lockstep.h): every per-run quantity is
// a Lanes, one double per run, so that one vector instruction advances all of them. Plain
// data only: the kernels that read it are compiled once per instruction set (SSE2, AVX2)
// and must share no inline function with the rest of the program, or the linker could
// keep the AVX2 copy of it for code that runs on any x86-64.

#include <cstddef>
#include <cstdint>

namespace fpi::lockstep {

inline constexpr int kLanes = 4;
inline constexpr int kNominalBlock = 64;  // nominal points handed to a lane at a time

struct alignas(32) Lanes {
  double lane[kLanes];
};

// What the runs of one batch share: the shape of their buffers and loops.
struct Shape {
  int L = 0;             // buffer length
  int paired = 0;        // lanes::pairedLength(L)
  int substeps = 1;
  int plantSlots = 1;    // n_τ + 1
  int modelSlots = 1;    // n̂ + 1
  bool semiImplicit = true;
  bool pid = true;
  bool adaptive = true;
};

// Why a lane stopped.
enum LaneStatus : int { kEmpty = -1, kRunning = 0, kOk = 1, kDiverged = 2 };
enum StopReason : int { kNone = 0, kBigQ, kNorm, kNonFinite };

struct Params {  // per run, set when a run enters its lane
  Lanes dt, invDt, invDt2, dt2, h, invM;
  Lanes plantK, plantA, plantB1, plantB2;
  Lanes modelM, modelK, modelA, modelB1, modelB2;
  Lanes Lambda, R, lambdaA, noise, metricsFrom, total;
};

struct State {  // per run, advanced every cycle
  Lanes i;      // the cycle index as a double (exact below 2⁵³)
  Lanes E, q, qDot;
  Lanes count, sumE2, sumAbsE, maxAbsE, sumU2, maxAbsU;
};

struct Batch {
  Shape shape;
  const double* p1 = nullptr;  // the filter's basis at s = 1…L
  const double* p2 = nullptr;
  double invNorm0 = 0, invNorm1 = 0, invNorm2 = 0;

  Params* params = nullptr;
  State* state = nullptr;
  // Buffers, one Lanes per component: W, F, D (L each), X (L), w (L + 1), the plant's delay
  // line (2·plantSlots: q, q̇ per slot) and the model's (2·modelSlots).
  Lanes *W = nullptr, *F = nullptr, *D = nullptr, *X = nullptr, *w = nullptr, *plantHistory = nullptr,
        *modelHistory = nullptr;
  std::size_t plantSlot = 0, modelSlot = 0;  // positions in the delay lines, shared by the lanes

  std::uint64_t rng[kLanes] = {};           // SplitMix64 states (docs/method.md §4)
  const double* nominal[kLanes] = {};       // kNominalBlock points (q, q̇, q̈) from cycle nominalFrom
  int nominalNext[kLanes] = {};             // the next point of the block to use
  // Fills lane's block with the nominal at cycles i … i + kNominalBlock − 1.
  void (*refillNominal)(void* context, int lane, std::int64_t i) = nullptr;
  void* context = nullptr;

  std::int64_t steps[kLanes] = {};
  int status[kLanes] = {kEmpty, kEmpty, kEmpty, kEmpty};
  int reason[kLanes] = {};
  double row[kLanes][15] = {};  // the row of a cycle with a non-finite value, in channel order
};

// Advances the running lanes by up to `cycles` cycles; returns early, after the cycle in
// which a lane stopped (its status says why). One kernel per instruction set.
int advanceSse2(Batch& b, int cycles);
int advanceAvx2(Batch& b, int cycles);

}  // namespace fpi::lockstep
