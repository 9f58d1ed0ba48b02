#include "core/buffer_replay.h"

#include <algorithm>
#include <cmath>
#include <span>

#include <Eigen/Core>

#include "core/abstract_rotation.h"

namespace fpi {

BufferReplay::BufferReplay() = default;
BufferReplay::~BufferReplay() = default;
BufferReplay::BufferReplay(BufferReplay&&) noexcept = default;
BufferReplay& BufferReplay::operator=(BufferReplay&&) noexcept = default;

std::optional<CycleBuffers> BufferReplay::at(const Scenario& s, std::int64_t cycle, const std::atomic<bool>* cancel) {
  if (cycle < 0) return std::nullopt;
  // Continue the last replay when it is of this scenario and not past the cycle.
  if (!sim_ || !scenario_ || !(*scenario_ == s) || sim_->cyclesDone() > cycle + 1) {
    sim_ = std::make_unique<Simulation>(s);
    scenario_ = s;
  }
  const std::int64_t kBlock = blockCycles(s);
  scratch_.resize(static_cast<std::size_t>(kBlock));
  while (sim_->cyclesDone() < cycle + 1) {
    if (cancel && cancel->load(std::memory_order_relaxed)) return std::nullopt;
    const std::int64_t want = std::min(kBlock, cycle + 1 - sim_->cyclesDone());
    const std::size_t n = sim_->run(std::span<Sample>(scratch_.data(), static_cast<std::size_t>(want)));
    if (n > 0) last_ = scratch_[n - 1];
    if (static_cast<std::int64_t>(n) < want) break;  // the run ended before the cycle
  }
  if (sim_->cyclesDone() != cycle + 1) return std::nullopt;
  // A replay that stopped at `cycle` has not attempted the next cycle, so a run that
  // diverges later shows the buffers that cycle left, not a half-computed one.
  return CycleBuffers{sim_->buffers(), last_};
}

std::int64_t BufferReplay::blockCycles(const Scenario& s) { return cancelBlockCycles(4096, cycleWork(s)); }

RotationPlane rotationPlane(const BufferSnapshot& b) {
  RotationPlane p;
  const std::size_t L = b.fitted.size();
  if (b.deformation != DeformationKind::AbstractRotation || L == 0 || b.desired.size() != L ||
      b.deformed.size() != L || !(b.R > 0.0))
    return p;
  const Eigen::Map<const Eigen::VectorXd> F(b.fitted.data(), static_cast<Eigen::Index>(L));
  const Eigen::Map<const Eigen::VectorXd> D(b.desired.data(), static_cast<Eigen::Index>(L));
  const Eigen::Map<const Eigen::VectorXd> X(b.deformed.data(), static_cast<Eigen::Index>(L));
  const double R2 = b.R * b.R;
  const double ff = F.squaredNorm(), dd = D.squaredNorm(), xx = X.squaredNorm();
  if (!(ff < R2) || !(dd < R2) || !(xx < R2)) return p;

  // φ exactly as the controller computes it: the same rotation applied to a copy.
  {
    Eigen::VectorXd f = F, d = D, x = X;
    AbstractRotation rotation(static_cast<int>(L));
    const auto r = rotation.apply(f, d, x, b.R, b.lambdaA);
    if (!r.exists) return p;
    p.phi = r.phi;
  }
  p.theta = b.lambdaA * p.phi;

  // e1, e2 and X's coordinates in their plane (docs/method.md §3), for the picture.
  Eigen::VectorXd e1(L + 1), a(L + 1), xa(L + 1);
  e1 << F, std::sqrt(R2 - ff);
  a << D, std::sqrt(R2 - dd);
  xa << X, std::sqrt(R2 - xx);
  e1 /= b.R;
  a /= b.R;
  xa /= b.R;
  const double c = e1.dot(a);
  const Eigen::VectorXd w = a - c * e1;
  const double s = w.norm();
  p.x1 = e1.dot(xa);
  p.x2 = s > 0.0 ? (w / s).dot(xa) : 0.0;
  p.exists = true;
  return p;
}

}  // namespace fpi
