#pragma once
// Sweeps in lockstep: the runs of a sweep advanced together, one run per lane of a pack of
// numbers (core/lane_numbers.h), so that one vector instruction advances all of them, each
// row equal to the single run's bit for bit: the kernel is the single run's cycle
// (controller.h, delayed_plant.h, the plant kinds, the deformations) instantiated for the
// pack (core/lockstep_cycle.h). It covers every plant and model kind, both deformations,
// disturbances and events (each lane its own), every nominal, kinematic block, integrator
// and noise; runs with an event that switches the adaptation run singly. The runs of a batch share the shape of their loops (L, substeps, the delay lines,
// the integrator, PID or PD, adaptive or not, the kinds, the deformation and its sigmoid);
// a run that stops leaves its lane to the next run of that shape.

#include <cstddef>
#include <functional>
#include <memory>
#include <span>

#include "core/metrics.h"
#include "core/scenario.h"

namespace fpi::lockstep {

enum class Path { Off, Sse2, Avx2, Avx512 };

// Whether the processor runs the AVX2 kernel (AVX2 and FMA), the AVX-512 kernel (F, DQ and
// VL).
bool avx2Available();
bool avx512Available();
// The kernel sweeps use: FPI_LOCKSTEP=off, sse2, avx2 or avx512 when set (each where the
// processor has it, else the widest below it that it has), otherwise AVX-512 (8 lanes)
// where the processor has it, else AVX2 (4 lanes), else SSE2 (4 lanes in two registers);
// off on processors other than x86-64.
Path chosenPath();
const char* name(Path p);

// Whether the kernel of `path` computes the library's tanh around its expm1 bit for bit on x
// (for the tests; its size a multiple of 8). A kernel does so where that agreed at its first
// use (core/lane_numbers.h), and calls tanh lane by lane elsewhere.
bool tanhFromExpm1Agrees(Path path, std::span<const double> x);
// Whether the kernel of `path` computes the library's sin bit for bit on x (the same), and
// in `inPack` whether it does so in the pack: AVX2 and AVX-512 do where that agreed at their
// first use (core/lane_numbers.h); elsewhere they call sin lane by lane.
bool sinAgrees(Path path, std::span<const double> x, bool* inPack);

// Whether `s` runs in lockstep (no event sets controller.adaptive).
bool eligible(const Scenario& s);

// One batch of the kernel's lanes: runs enter while a lane is free and the shape matches.
class Runner {
 public:
  explicit Runner(Path path);  // path must not be Off
  ~Runner();
  Runner(const Runner&) = delete;
  Runner& operator=(const Runner&) = delete;

  // Whether `s` (eligible) may enter now: a lane is free and its shape is the batch's (any
  // shape when the batch is empty).
  bool accepts(const Scenario& s) const;
  bool full() const;
  std::size_t running() const;
  void add(std::size_t id, const Scenario& s);
  // Advances the running lanes by up to `cycles` cycles, returning early when runs stop;
  // hands each finished run to done(id, metrics).
  void advance(int cycles, const std::function<void(std::size_t, Metrics)>& done);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fpi::lockstep
