#include "core/lockstep.h"

#include <algorithm>
#include <array>
#include <bit>
#include <limits>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/channels.h"
#include "core/deformation_kinds.h"
#include "core/keys.h"
#include "core/lanes.h"
#include "core/lockstep_batch.h"
#include "core/nominal.h"
#include "core/simulation.h"
#include "core/window_filter.h"

namespace fpi::lockstep {

Kernel::Kernel() = default;
Kernel::~Kernel() = default;

static_assert(static_cast<std::size_t>(Channel::qdd) == 12 && static_cast<std::size_t>(Channel::phi) == 14 &&
                  kChannelCount == 15,
              "the kernel writes a row in the order of FPI_CHANNELS");

bool avx2Available() {
#if defined(__x86_64__) && defined(FPI_LOCKSTEP_AVX2)
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");  // its file has -mfma
#else
  return false;
#endif
}

bool avx512Available() {
#if defined(__x86_64__) && defined(FPI_LOCKSTEP_AVX512)
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
#else
  return false;
#endif
}

bool sinAgrees(Path path, std::span<const double> x, bool* inPack) {
  *inPack = false;
  switch (path) {
#if defined(FPI_LOCKSTEP_AVX512)
    case Path::Avx512: return avx512SinAgrees(x.data(), x.size(), inPack);
#endif
#if defined(FPI_LOCKSTEP_AVX2)
    case Path::Avx2: return avx2SinAgrees(x.data(), x.size(), inPack);
#endif
    case Path::Off: return true;
    default: return sse2SinAgrees(x.data(), x.size(), inPack);
  }
}

bool tanhFromExpm1Agrees(Path path, std::span<const double> x) {
  switch (path) {
#if defined(FPI_LOCKSTEP_AVX512)
    case Path::Avx512: return avx512TanhFromExpm1Agrees(x.data(), x.size());
#endif
#if defined(FPI_LOCKSTEP_AVX2)
    case Path::Avx2: return avx2TanhFromExpm1Agrees(x.data(), x.size());
#endif
    case Path::Off: return true;
    default: return sse2TanhFromExpm1Agrees(x.data(), x.size());
  }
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

bool eligible(const Scenario& s) {
  // An event that switches the adaptation would change the batch's shape.
  for (const Event& e : s.events)
    for (const Assignment& a : e.set)
      if (a.key == "controller.adaptive") return false;
  return true;
}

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
  DeformationValues choices{};  // the deformation's choices (RFPT's sigmoid): its lanes share them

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
  for (const DeformationParameter& p : deformationInfo(s.controller.deformation).parameters)
    if (!p.choices.empty())
      sh.choices[static_cast<std::size_t>(p.slot)] = s.controller.deformationValues()[static_cast<std::size_t>(p.slot)];
  return sh;
}

// A lane's events (docs/method.md §9.3), as the single run schedules and applies them:
// at the first cycle i with i·δt ≥ t_s, before its measurement; the events of one cycle
// in the order of the list.
struct LaneEvents {
  Scenario live;  // the parameters in force
  struct Scheduled {
    std::int64_t cycle;
    const Event* event;  // in live.events
  };
  std::vector<Scheduled> schedule;  // by cycle, then list order
  std::size_t next = 0;

  void start(const Scenario& s, std::int64_t total) {
    live = s;
    schedule.clear();
    next = 0;
    for (const Event& e : live.events) {
      const std::int64_t cycle = firstCycleAtOrAfter(e.t_s, s.cycleTime_s, total);
      if (cycle < total) schedule.push_back({cycle, &e});
    }
    std::stable_sort(schedule.begin(), schedule.end(),
                     [](const Scheduled& a, const Scheduled& b) { return a.cycle < b.cycle; });
  }
  std::int64_t nextCycle() const {
    return next < schedule.size() ? schedule[next].cycle : std::numeric_limits<std::int64_t>::max();
  }
  // Applies the events due at cycle i (== nextCycle()).
  void apply(std::int64_t i) {
    while (next < schedule.size() && schedule[next].cycle == i) {
      for (const Assignment& a : schedule[next].event->set) findKey(a.key, live)->assign(live, a.value);
      ++next;
    }
  }
};

}  // namespace

struct Runner::Impl {
  Path path;
  Shape shape;
  std::optional<QuadraticWindowFilter> filter;
  std::unique_ptr<Kernel> kernel;
  std::array<std::size_t, kMaxLanes> ids{};
  std::array<double, kMaxLanes> cycleTime{}, metricsFrom{};
  std::array<std::optional<NominalSource>, kMaxLanes> nominal;
  std::array<NominalParams, kMaxLanes> nominalParams;
  std::array<std::vector<Disturbance>, kMaxLanes> disturbance;
  std::array<LaneEvents, kMaxLanes> events;
  std::size_t running = 0;

  int lanes() const {
    switch (path) {
      case Path::Avx512: return 8;
      default: return 4;
    }
  }

  // The cycle at which a lane's slots were last filled whole (from slot 0), while they still
  // hold its run's nominal; −1 for none.
  std::array<std::int64_t, kMaxLanes> filledFrom = noneFilled();
  static std::array<std::int64_t, kMaxLanes> noneFilled() {
    std::array<std::int64_t, kMaxLanes> a;
    a.fill(-1);
    return a;
  }

  // Whether the nominals of lanes j and k give the same bits at every cycle: the same kind,
  // values, terms and cycle time, bit for bit (−0 and 0 are not the same here).
  bool sameNominal(std::size_t j, std::size_t k) const {
    static_assert(sizeof(NominalParams) == sizeof(double) * (1 + kMaxNominalValues) + sizeof(std::vector<MultisineTerm>),
                  "a field added to NominalParams is compared here too");
    const NominalParams &a = nominalParams[j], &b = nominalParams[k];
    const auto same = [](double x, double y) { return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y); };
    if (a.kind != b.kind || !same(cycleTime[j], cycleTime[k]) || a.terms.size() != b.terms.size()) return false;
    for (std::size_t v = 0; v < a.values.size(); ++v)
      if (!same(a.values[v], b.values[v])) return false;
    for (std::size_t t = 0; t < a.terms.size(); ++t)
      if (!same(a.terms[t].amplitude, b.terms[t].amplitude) || !same(a.terms[t].omega_rad_per_s, b.terms[t].omega_rad_per_s) ||
          !same(a.terms[t].phase_rad, b.terms[t].phase_rad))
        return false;
    return true;
  }

  // The lane whose slots hold lane k's nominal: k itself, or (while the kernel's nominalFrom
  // names it) the lane it shares with.
  std::array<int, kMaxLanes> copyOf = identity();
  static std::array<int, kMaxLanes> identity() {
    std::array<int, kMaxLanes> a;
    for (int k = 0; k < kMaxLanes; ++k) a[static_cast<std::size_t>(k)] = k;
    return a;
  }

  // Gives every running lane that shares another's nominal its own copy of it, and ends the
  // sharing. A lane that does not run keeps nothing.
  void ownCopies(Kernel& kernel) {
    for (std::size_t k = 0; k < kMaxLanes; ++k) {
      const auto j = static_cast<std::size_t>(copyOf[k]);
      if (j == k) continue;
      if (kernel.status[k] == kRunning)
        for (auto& channel : kernel.nominalLanes)
          for (auto& slot : channel) slot[k] = slot[j];
      else
        filledFrom[k] = -1;
      copyOf[k] = static_cast<int>(k);
    }
    kernel.nominalFrom = -1;
  }

  // The kernel fills the running lanes in increasing order at the same cycle. A sweep's runs
  // mostly share their nominal and start together, so a lane whose nominal and cycle equal
  // those of a lane filled before it takes that lane's slots: the same values, made once
  // (NominalSource::at is a function of the cycle alone). When every running lane takes the
  // same lane's, the kernel reads them from there (nominalFilled); otherwise each gets a copy.
  static void refill(void* context, Kernel& kernel, int lane, std::int64_t i, int from) {
    Impl& m = *static_cast<Impl*>(context);
    const auto k = static_cast<std::size_t>(lane);
    if (from > 0 && kernel.nominalFrom >= 0) m.ownCopies(kernel);  // a lane enters mid-block
    if (from == 0) {
      for (std::size_t j = 0; j < k; ++j)
        if (m.copyOf[j] == static_cast<int>(j) && m.filledFrom[j] == i && m.sameNominal(j, k)) {
          m.copyOf[k] = static_cast<int>(j);
          m.filledFrom[k] = i;
          return;
        }
      m.filledFrom[k] = i;
    } else {
      m.filledFrom[k] = -1;
    }
    m.copyOf[k] = static_cast<int>(k);
    NominalSource& source = *m.nominal[k];
    for (int j = from; j < kNominalBlock; ++j) {
      const NominalPoint p = source.at(i + (j - from));
      kernel.nominalLanes[0][j][lane] = p.q;
      kernel.nominalLanes[1][j][lane] = p.qDot;
      kernel.nominalLanes[2][j][lane] = p.qDdot;
    }
  }

  static void filled(void* context, Kernel& kernel) {
    Impl& m = *static_cast<Impl*>(context);
    int from = -1;
    for (int k = 0; k < kernel.lanes; ++k)
      if (kernel.status[k] == kRunning) {
        const int j = m.copyOf[static_cast<std::size_t>(k)];
        if (from < 0) from = j;
        else if (j != from) {
          m.ownCopies(kernel);
          return;
        }
      }
    kernel.nominalFrom = from;
  }

  void reshape(const Scenario& s) {
    shape = shapeOf(s);
    kernel.reset();
    filter.emplace(s.bufferLength);
    const FilterBasis basis = filter->basis();
    switch (path) {
#if defined(FPI_LOCKSTEP_AVX512)
      case Path::Avx512: kernel = makeAvx512Kernel(s, basis); break;
#endif
#if defined(FPI_LOCKSTEP_AVX2)
      case Path::Avx2: kernel = makeAvx2Kernel(s, basis); break;
#endif
      default: kernel = makeSse2Kernel(s, basis); break;
    }
    kernel->refillNominal = &Impl::refill;
    kernel->nominalFilled = &Impl::filled;
    filledFrom = noneFilled();  // the new kernel's slots hold nothing yet
    copyOf = identity();
    kernel->context = this;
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
  m.nominalParams[lane] = s.nominal;
  m.filledFrom[lane] = -1;
  m.disturbance[lane] = s.disturbance;
  const std::int64_t total = s.cycleCount();
  std::int64_t nextEvent = std::numeric_limits<std::int64_t>::max();
  if (!s.events.empty()) {
    m.events[lane].start(s, total);
    nextEvent = m.events[lane].nextCycle();
  } else {
    m.events[lane].schedule.clear();
  }
  b.enter(k, LaneRun{&s, total, m.disturbance[lane].empty() ? nullptr : &m.disturbance[lane], nextEvent});
  ++m.running;
}

void Runner::advance(int cycles, const std::function<void(std::size_t, Metrics)>& done) {
  Impl& m = *impl_;
  if (m.running == 0) return;
  Kernel& b = *m.kernel;
  for (int k = 0; k < b.lanes; ++k)
    if (b.status[k] == kRunning && b.steps[k] == b.nextEvent[k]) {
      LaneEvents& e = m.events[static_cast<std::size_t>(k)];
      e.apply(b.steps[k]);
      b.setParameters(k, e.live);
      b.nextEvent[k] = e.nextCycle();
    }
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
