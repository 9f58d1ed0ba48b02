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
#include "core/plants/van_der_pol.h"
#include "core/window_filter.h"

namespace fpi::lockstep {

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

Path chosenPath() {
#if defined(__x86_64__)
  const char* env = std::getenv("FPI_LOCKSTEP");
  const std::string_view choice = env ? env : "";
  if (choice == "off") return Path::Off;
  if (choice == "sse2") return Path::Sse2;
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
  }
  return "";
}

bool eligible(const Scenario& s) {
  return s.plant.kind == 0 && s.model.kind == 0 && s.controller.deformation == DeformationKind::AbstractRotation &&
         s.events.empty() && s.disturbance.empty();
}

namespace {

Shape shapeOf(const Scenario& s) {
  Shape sh;
  sh.L = s.bufferLength;
  sh.paired = static_cast<int>(lanes::pairedLength(s.bufferLength));
  sh.substeps = s.plant.substeps;
  // As DelayedPlant and FpiController size their delay lines.
  sh.plantSlots = static_cast<int>(std::llround(s.plant.tau_s / (s.cycleTime_s / s.plant.substeps))) + 1;
  sh.modelSlots = static_cast<int>(std::llround(s.model.tau_s / s.cycleTime_s)) + 1;
  sh.semiImplicit = s.plant.integrator == Integrator::SemiImplicitEuler;
  sh.pid = s.controller.kinematic == Kinematic::PID;
  sh.adaptive = s.controller.adaptive;
  return sh;
}

bool sameShape(const Shape& a, const Shape& b) {
  return a.L == b.L && a.substeps == b.substeps && a.plantSlots == b.plantSlots && a.modelSlots == b.modelSlots &&
         a.semiImplicit == b.semiImplicit && a.pid == b.pid && a.adaptive == b.adaptive;
}

void set(Lanes& l, int lane, double v) { l.lane[lane] = v; }

}  // namespace

struct Runner::Impl {
  Path path;
  Batch batch;
  Params params{};
  State state{};
  std::optional<QuadraticWindowFilter> filter;
  std::vector<Lanes> buffers;
  std::array<std::size_t, kLanes> ids{};
  std::array<double, kLanes> cycleTime{}, metricsFrom{};
  std::array<std::optional<NominalSource>, kLanes> nominal;
  std::array<std::array<double, 3 * kNominalBlock>, kLanes> nominalBlock{};
  std::size_t running = 0;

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

  void reshape(const Shape& sh) {
    batch.shape = sh;
    filter.emplace(sh.L);
    batch.p1 = filter->basis1().data();
    batch.p2 = filter->basis2().data();
    batch.invNorm0 = filter->invNorm0();
    batch.invNorm1 = filter->invNorm1();
    batch.invNorm2 = filter->invNorm2();
    const std::size_t L = static_cast<std::size_t>(sh.L);
    const std::size_t plant = 2 * static_cast<std::size_t>(sh.plantSlots), model = 2 * static_cast<std::size_t>(sh.modelSlots);
    buffers.assign(5 * L + 1 + plant + model, Lanes{});
    Lanes* p = buffers.data();
    batch.W = p;
    batch.F = p += L;
    batch.D = p += L;
    batch.X = p += L;
    batch.w = p += L;
    batch.plantHistory = p += L + 1;
    batch.modelHistory = p + plant;
    batch.plantSlot = 0;
    batch.modelSlot = 0;
  }
};

Runner::Runner(Path path) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  impl_->batch.params = &impl_->params;
  impl_->batch.state = &impl_->state;
  impl_->batch.refillNominal = &Impl::refill;
  impl_->batch.context = impl_.get();
}

Runner::~Runner() = default;

bool Runner::full() const { return impl_->running == kLanes; }
std::size_t Runner::running() const { return impl_->running; }

bool Runner::accepts(const Scenario& s) const {
  if (impl_->running == 0) return true;
  return !full() && sameShape(shapeOf(s), impl_->batch.shape);
}

void Runner::add(std::size_t id, const Scenario& s) {
  Impl& m = *impl_;
  Batch& b = m.batch;
  if (m.running == 0 && (!m.filter || !sameShape(shapeOf(s), b.shape))) m.reshape(shapeOf(s));
  int k = 0;
  while (b.status[k] == kRunning) ++k;
  const auto lane = static_cast<std::size_t>(k);
  m.ids[lane] = id;
  m.cycleTime[lane] = s.cycleTime_s;
  m.metricsFrom[lane] = s.metricsFrom_s;
  // The numbers the single run's objects compute from the scenario, by the same expressions.
  Params& P = m.params;
  const double dt = s.cycleTime_s;
  set(P.dt, k, dt);
  set(P.invDt, k, 1.0 / dt);
  set(P.invDt2, k, 1.0 / (dt * dt));
  set(P.dt2, k, dt * dt);
  set(P.h, k, dt / s.plant.substeps);
  set(P.invM, k, 1.0 / s.plant.m);
  set(P.plantK, k, s.plant.values[VanDerPol::K]);
  set(P.plantA, k, s.plant.values[VanDerPol::A]);
  set(P.plantB1, k, s.plant.values[VanDerPol::B1]);
  set(P.plantB2, k, s.plant.values[VanDerPol::B2]);
  set(P.modelM, k, s.model.m);
  set(P.modelK, k, s.model.values[VanDerPol::K]);
  set(P.modelA, k, s.model.values[VanDerPol::A]);
  set(P.modelB1, k, s.model.values[VanDerPol::B1]);
  set(P.modelB2, k, s.model.values[VanDerPol::B2]);
  set(P.Lambda, k, s.controller.Lambda_per_s);
  set(P.R, k, s.controller.R);
  set(P.lambdaA, k, s.controller.lambda_a);
  set(P.noise, k, s.noiseAmplitude);
  set(P.metricsFrom, k, s.metricsFrom_s);
  set(P.total, k, static_cast<double>(s.cycleCount()));
  State& S = m.state;
  for (Lanes* l : {&S.i, &S.E, &S.count, &S.sumE2, &S.sumAbsE, &S.maxAbsE, &S.sumU2, &S.maxAbsU}) set(*l, k, 0.0);
  set(S.q, k, s.plant.q0);
  set(S.qDot, k, s.plant.qdot0);
  for (int j = 0; j < b.shape.plantSlots; ++j) {  // the history before t = 0: q0, q̇0
    set(b.plantHistory[2 * j], k, s.plant.q0);
    set(b.plantHistory[2 * j + 1], k, s.plant.qdot0);
  }
  b.rng[k] = s.seed;
  m.nominal[lane].emplace(s.nominal, s.cycleTime_s);
  b.nominal[k] = m.nominalBlock[lane].data();
  b.nominalNext[k] = kNominalBlock;  // filled at the first cycle
  b.steps[k] = 0;
  b.status[k] = kRunning;
  b.reason[k] = kNone;
  ++m.running;
}

void Runner::advance(int cycles, const std::function<void(std::size_t, Metrics)>& done) {
  Impl& m = *impl_;
  Batch& b = m.batch;
  if (m.running == 0) return;
  if (m.path == Path::Avx2) advanceAvx2(b, cycles);
  else advanceSse2(b, cycles);
  for (int k = 0; k < kLanes; ++k) {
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
    const State& S = m.state;
    MetricsAccumulator acc(m.metricsFrom[lane], m.cycleTime[lane]);
    acc.setSums(static_cast<std::int64_t>(S.count.lane[k]), S.sumE2.lane[k], S.sumAbsE.lane[k], S.maxAbsE.lane[k],
                S.sumU2.lane[k], S.maxAbsU.lane[k]);
    b.status[k] = kEmpty;
    --m.running;
    done(m.ids[lane], acc.finish(outcome));
  }
}

}  // namespace fpi::lockstep
