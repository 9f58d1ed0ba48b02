#pragma once
// The controller's buffers at any cycle of a run (the window's buffer view, the headless
// buffer figure): runs are deterministic for their scenario (with the events added while
// they ran), so the buffers of cycle k are those of the scenario run anew to cycle k.
// A replay costs what the run's first k+1 cycles cost (a 10⁴-cycle run: about a
// millisecond); a replay to a later cycle of the same scenario continues the last one.
//
// Also the geometry the view draws: the rotation's plane (e1, e2) of docs/method.md §3.

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/channels.h"
#include "core/scenario.h"
#include "core/simulation.h"

namespace fpi {

// The buffers after one cycle, with that cycle's recorded channels (q̈ᴰᵉˢ, q̈ᴰᵉᶠ, φ, …).
struct CycleBuffers {
  BufferSnapshot buffers;
  Sample row;
};

class BufferReplay {
 public:
  BufferReplay();
  ~BufferReplay();
  BufferReplay(BufferReplay&&) noexcept;
  BufferReplay& operator=(BufferReplay&&) noexcept;

  // The buffers after cycle `cycle` (0-based) of the run of `s` (a valid scenario);
  // nullopt when the run ends (all cycles done, or diverged) before computing that cycle.
  // The cycle that diverged is never shown: the last one is the cycle before it.
  // `cancel` (looked at every blockCycles(s) cycles) gives up early, also with nullopt; a
  // later call continues from where this one stopped.
  std::optional<CycleBuffers> at(const Scenario& s, std::int64_t cycle, const std::atomic<bool>* cancel = nullptr);

  // The cycles replayed between two looks at `cancel`: cancelBlockCycles of 4096 (fewer for
  // a long buffer or many substeps: the window waits for them when another cycle is chosen).
  static std::int64_t blockCycles(const Scenario& s);

 private:
  std::optional<Scenario> scenario_;  // of sim_
  std::unique_ptr<Simulation> sim_;
  Sample last_{};                      // the row of sim_'s last cycle
  std::vector<Sample> scratch_;
};

// The rotation of docs/method.md §3 seen in its plane: e1 = B/R along the augmented observed
// buffer O = F, e2 the unit vector of the augmented desired buffer's component orthogonal
// to e1. The desired buffer lies at the angle φ from e1; the deformed buffer is turned by
// λa·φ in this plane. `x` are X's coordinates (x1, x2)/R in it.
struct RotationPlane {
  bool exists = false;  // ‖F‖, ‖D‖ and ‖X‖ < R, and D is not along F (then φ = 0)
  double phi = 0.0;     // the angle between the augmented F and D (rad)
  double theta = 0.0;   // λa·φ, the angle of the rotation applied to X (rad)
  double x1 = 0.0, x2 = 0.0;
};

// From the snapshot's F, D, X, R and λa; φ is computed as the controller computes it
// (core/abstract_rotation.h), so it equals the recorded φ of an adaptive cycle. Not
// `exists` for RFPT, for a snapshot without D and X, or when the rotation does not exist.
RotationPlane rotationPlane(const BufferSnapshot& b);

}  // namespace fpi
