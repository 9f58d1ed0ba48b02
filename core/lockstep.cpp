#include "core/lockstep.h"

#include <array>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/channels.h"
#include "core/lanes.h"
#include "core/lockstep_batch.h"
#include "core/nominal.h"
#include "core/window_filter.h"

namespace fpi::lockstep {

Kernel::Kernel() = default;
Kernel::~Kernel() = default;

static_assert(static_cast<std::size_t>(Channel::qdd) == 12 && static_cast<std::size_t>(Channel::phi) == 14 &&
                  kChannelCount == 15,
              "the kernel writes a row in the order of FPI_CHANNELS");

bool avx2Available() {
#if defined(__x86_64__) && defined(FPI_LOCKSTEP_AVX2)
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

bool avx512Available() {
#if defined(__x86_64__) && defined(FPI_LOCKSTEP_AVX2)
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
#else
  return false;
#endif
}

Path chosenPath() {
#if defined(__x86_64__)
  const char* env = std::getenv("FPI_LOCKSTEP");
  const std::string_view choice = env ? env : "";
  if (choice == "off") return Path::Off;
  if (choice == "sse2") return Path::Sse2;
  if (choice == "avx2") return avx2Available() ? Path::Avx2 : Path::Sse2;
  if (avx512Available()) return Path::Avx512;  // FPI_LOCKSTEP=avx512, or not set
  return avx2Available() ? Path::Avx2 : Path::Sse2;
#else
  return Path::Off;
#endif
}

const char* name(Path p) {
  switch (p) {
    case Path::Off: return "off";
    case Path::Sse2: return "sse2";
    case Path::Avx2: return "avx2";
    case Path::Avx512: return "avx512";
  }
  return "";
}

bool eligible(const Scenario& s) { return s.events.empty(); }

namespace {

// What the runs of a batch share: the shape of their buffers and loops, their kinds.
struct Shape {
  int L = 0;
  int substeps = 1;
  long long plantSlots = 1;  // n_τ + 1
  long long modelSlots = 1;  // n̂ + 1
  Integrator integrator = Integrator::SemiImplicitEuler;
  Kinematic kinematic = Kinematic::PID;
  bool adaptive = true;
  int plantKind = 0, modelKind = 0;
  DeformationKind deformation = DeformationKind::AbstractRotation;
  Sigmoid sigmoid = Sigmoid::Tanh;

  bool operator==(const Shape&) const = default;
};

Shape shapeOf(const Scenario& s) {
  Shape sh;
  sh.L = s.bufferLength;
  sh.substeps = s.plant.substeps;
  // As DelayedPlant and FpiController size their delay lines.
  sh.plantSlots = std::llround(s.plant.tau_s / (s.cycleTime_s / s.plant.substeps)) + 1;
  sh.modelSlots = std::llround(s.model.tau_s / s.cycleTime_s) + 1;
  sh.integrator = s.plant.integrator;
  sh.kinematic = s.controller.kinematic;
  sh.adaptive = s.controller.adaptive;
  sh.plantKind = s.plant.kind;
  sh.modelKind = s.model.kind;
  sh.deformation = s.controller.deformation;
  sh.sigmoid = s.controller.rfpt.sigmoid;
  return sh;
}

}  // namespace

struct Runner::Impl {
  Path path;
  Shape shape;
  std::optional<QuadraticWindowFilter> filter;
  std::unique_ptr<Kernel> kernel;
  std::array<std::size_t, kMaxLanes> ids{};
  std::array<double, kMaxLanes> cycleTime{}, metricsFrom{};
  std::array<std::optional<NominalSource>, kMaxLanes> nominal;
  std::array<std::vector<Disturbance>, kMaxLanes> disturbance;
  std::array<std::array<double, 3 * kNominalBlock>, kMaxLanes> nominalBlock{};
  std::size_t running = 0;

  int lanes() const {
    switch (path) {
      case Path::Avx512: return 8;
      case Path::Avx2: return 4;
      default: return 2;
    }
  }

  static void refill(void* context, int lane, std::int64_t i) {
    auto& self = *static_cast<Impl*>(context);
    double* out = self.nominalBlock[static_cast<std::size_t>(lane)].data();
    for (int j = 0; j < kNominalBlock; ++j) {
      const NominalPoint p = self.nominal[static_cast<std::size_t>(lane)]->at(i + j);
      out[3 * j] = p.q;
      out[3 * j + 1] = p.qDot;
      out[3 * j + 2] = p.qDdot;
    }
  }

  void reshape(const Scenario& s) {
    shape = shapeOf(s);
    kernel.reset();
    filter.emplace(s.bufferLength);
    const FilterBasis basis = filter->basis();
    switch (path) {
#if defined(FPI_LOCKSTEP_AVX2)
      case Path::Avx512: kernel = makeAvx512Kernel(s, basis); break;
      case Path::Avx2: kernel = makeAvx2Kernel(s, basis); break;
#endif
      default: kernel = makeSse2Kernel(s, basis); break;
    }
    kernel->refillNominal = &Impl::refill;
    kernel->context = this;
    for (int k = 0; k < kMaxLanes; ++k) kernel->nominal[k] = nominalBlock[static_cast<std::size_t>(k)].data();
  }
};

Runner::Runner(Path path) : impl_(std::make_unique<Impl>()) { impl_->path = path; }

Runner::~Runner() = default;

bool Runner::full() const { return impl_->running == static_cast<std::size_t>(impl_->lanes()); }
std::size_t Runner::running() const { return impl_->running; }

bool Runner::accepts(const Scenario& s) const {
  if (impl_->running == 0) return true;
  return !full() && shapeOf(s) == impl_->shape;
}

void Runner::add(std::size_t id, const Scenario& s) {
  Impl& m = *impl_;
  if (m.running == 0 && (!m.kernel || !(shapeOf(s) == m.shape))) m.reshape(s);
  Kernel& b = *m.kernel;
  int k = 0;
  while (b.status[k] == kRunning) ++k;
  const auto lane = static_cast<std::size_t>(k);
  m.ids[lane] = id;
  m.cycleTime[lane] = s.cycleTime_s;
  m.metricsFrom[lane] = s.metricsFrom_s;
  m.nominal[lane].emplace(s.nominal, s.cycleTime_s);
  m.disturbance[lane] = s.disturbance;
  b.enter(k, LaneRun{&s, s.cycleCount(), m.disturbance[lane].empty() ? nullptr : &m.disturbance[lane]});
  ++m.running;
}

void Runner::advance(int cycles, const std::function<void(std::size_t, Metrics)>& done) {
  Impl& m = *impl_;
  if (m.running == 0) return;
  Kernel& b = *m.kernel;
  b.advance(cycles);
  for (int k = 0; k < b.lanes; ++k) {
    if (b.status[k] == kRunning || b.status[k] == kEmpty) continue;
    const auto lane = static_cast<std::size_t>(k);
    RunOutcome outcome;
    outcome.steps = b.steps[k];
    if (b.status[k] == kOk) {
      outcome.status = RunStatus::Ok;
    } else {
      outcome.status = RunStatus::Diverged;
      outcome.divergedAt_s = static_cast<double>(outcome.steps) * m.cycleTime[lane];
      if (b.reason[k] == kBigQ) setStopCause(outcome, StopCause::QLimit);
      else if (b.reason[k] == kNorm) setStopCause(outcome, StopCause::BufferNorm);
      else
        for (std::size_t c = 0; c < kChannelCount; ++c)
          if (!std::isfinite(b.row[k][c])) {
            setStopCause(outcome, StopCause::NonFinite, static_cast<int>(c));
            break;
          }
    }
    MetricsAccumulator acc(m.metricsFrom[lane], m.cycleTime[lane]);
    acc.setSums(static_cast<std::int64_t>(b.count[k]), b.sumE2[k], b.sumAbsE[k], b.maxAbsE[k], b.sumU2[k], b.maxAbsU[k]);
    b.status[k] = kEmpty;
    --m.running;
    done(m.ids[lane], acc.finish(outcome));
  }
}

}  // namespace fpi::lockstep
