// Core throughput: control cycles per second, and a whole default run with metrics.
#include <benchmark/benchmark.h>

#include <array>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <memory>

#include "core/lockstep.h"
#include "core/presets.h"
#include "core/run.h"
#include "core/simulation.h"
#include "core/sweep.h"

namespace {

// A yardstick for the state of the machine: the latency of one double addition in a
// dependent chain (3–4 clock cycles on current x86-64). A virtual machine's cores run at
// different clocks, and share their execution units with other guests, from one minute
// to the next; dividing a figure by this one compares runs taken at different times.
void BM_ReferenceAddChain(benchmark::State& state) {
  double x = 1.0;
  const double y = 1e-300;
  for (auto _ : state) {
    for (int k = 0; k < 1000; ++k) x += y;  // strict IEEE order: 1000 dependent additions
    benchmark::DoNotOptimize(x);
  }
  state.SetItemsProcessed(state.iterations() * 1000);
}
BENCHMARK(BM_ReferenceAddChain);

// One control cycle of the adaptive or non-adaptive controller at δt = 1 ms: the default
// scenario with λa = 0.2, which converges for all three L (λa·L stays below the stability
// boundary, see the README). A run that diverged would time its blow-up, not the
// controller, so the benchmark refuses to report it.
void BM_ControlCycle(benchmark::State& state) {
  fpi::Scenario s;
  s.bufferLength = static_cast<int>(state.range(0));
  s.controller.adaptive = state.range(1) != 0;
  s.duration_s = 1e6;  // 10⁹ cycles: never ends inside the benchmark
  s.controller.lambda_a = 0.2;
  fpi::Simulation sim(s);
  // Blocks of cycles, one call into the engine each, as every loop of the program runs them.
  std::array<fpi::Sample, 64> rows;
  for (auto _ : state) {
    if (sim.run(rows) < rows.size()) break;
    benchmark::DoNotOptimize(rows);
  }
  state.SetItemsProcessed(sim.cyclesDone());
  state.SetLabel(s.controller.adaptive ? "adaptive" : "non-adaptive");
  if (!sim.running()) state.SkipWithError(("the run stopped early: " + sim.outcome().reason).c_str());
}
// A virtual machine shares its cores with other guests, so single figures wander by ±20 %:
// each case runs nine times and reports the mean, median and spread of the nine. Each
// iteration is a block of 64 cycles: the figure per item is the time of one cycle.
BENCHMARK(BM_ControlCycle)
    ->ArgNames({"L", "adaptive"})
    ->ArgsProduct({{5, 10, 25}, {1, 0}})
    ->Repetitions(9)
    ->ReportAggregatesOnly(true);

// A cycle beyond the paper (docs/method.md §9): the presets that differ from paper-L5-adaptive by
// a plant or model kind, events, a disturbance, RFPT or the nominal, against that preset.
// Their first 8 s are timed, again and again (a run restarts when it ends).
void BM_ControlCycleBeyond(benchmark::State& state, const char* preset) {
  fpi::Scenario s = fpi::presetScenario(preset);
  std::array<fpi::Sample, 64> rows;
  auto sim = std::make_unique<fpi::Simulation>(s);
  std::int64_t cycles = 0;
  for (auto _ : state) {
    if (sim->cyclesDone() >= 8000) {
      state.PauseTiming();
      cycles += sim->cyclesDone();
      sim = std::make_unique<fpi::Simulation>(s);
      state.ResumeTiming();
    }
    if (sim->run(rows) < rows.size()) {
      state.SkipWithError(("the run stopped early: " + sim->outcome().reason).c_str());
      break;
    }
    benchmark::DoNotOptimize(rows);
  }
  state.SetItemsProcessed(cycles + sim->cyclesDone());
}
BENCHMARK_CAPTURE(BM_ControlCycleBeyond, paper_L5_adaptive, "paper-L5-adaptive")->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_ControlCycleBeyond, duffing, "beyond-duffing")->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_ControlCycleBeyond, duffing_linear_model, "beyond-duffing-linear-model")
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_ControlCycleBeyond, mass_jump_event, "beyond-mass-jump")->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_ControlCycleBeyond, kick_disturbance, "beyond-kick")->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_ControlCycleBeyond, rfpt, "beyond-rfpt-L5")->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_ControlCycleBeyond, multisine, "beyond-multisine")->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_ControlCycleBeyond, pendulum_smooth_step, "beyond-pendulum-step")
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

// The default 10 s run (10 000 cycles) including the metrics.
void BM_DefaultRun(benchmark::State& state) {
  const fpi::Scenario s;
  for (auto _ : state) {
    auto m = fpi::runScenario(s, [](const fpi::Sample&) {});
    benchmark::DoNotOptimize(m);
  }
  state.SetItemsProcessed(state.iterations() * s.cycleCount());
}
BENCHMARK(BM_DefaultRun)->Unit(benchmark::kMillisecond);

// The 10 × 10 sweep of the default scenario: L = 3…12 × λa = 0.1…1.
fpi::SweepPlan sweep10x10() {
  return fpi::planSweep(fpi::Scenario{}, {fpi::parseSweepAxis("buffer_length=3:12:1"),
                                         fpi::parseSweepAxis("controller.lambda_a=0.1:1:0.1")});
}

// A 10 × 10 sweep of the default scenario on 1 and 2 threads.
void BM_Sweep10x10(benchmark::State& state) {
  const auto plan = sweep10x10();
  for (auto _ : state) {
    auto r = fpi::runSweep(plan, static_cast<unsigned>(state.range(0)), {});
    benchmark::DoNotOptimize(r);
  }
  state.SetLabel(std::to_string(plan.size()) + " runs");
}
BENCHMARK(BM_Sweep10x10)->ArgName("jobs")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The speed-up of 2 jobs over 1 on the same sweep, timed back to back in each iteration so
// that both see the same state of the (shared) machine; reported as the counter
// "speedup" = Σ time(1 job) / Σ time(2 jobs), with both times in milliseconds.
void BM_Sweep10x10Speedup(benchmark::State& state) {
  using Clock = std::chrono::steady_clock;
  const auto plan = sweep10x10();
  double one = 0.0, two = 0.0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    auto r1 = fpi::runSweep(plan, 1, {});
    const auto t1 = Clock::now();
    auto r2 = fpi::runSweep(plan, 2, {});
    const auto t2 = Clock::now();
    benchmark::DoNotOptimize(r1);
    benchmark::DoNotOptimize(r2);
    one += std::chrono::duration<double, std::milli>(t1 - t0).count();
    two += std::chrono::duration<double, std::milli>(t2 - t1).count();
    state.SetIterationTime(std::chrono::duration<double>(t2 - t0).count());
  }
  const auto n = static_cast<double>(state.iterations());
  state.counters["ms_1_job"] = one / n;
  state.counters["ms_2_jobs"] = two / n;
  state.counters["speedup"] = one / two;
}
BENCHMARK(BM_Sweep10x10Speedup)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime()
    ->Iterations(10)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

// This thread's CPU time: a sweep on one job runs in the calling thread.
double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Sweeps in lockstep against single runs, side by side in each iteration: the same sweep of
// 16 runs of 2 s (32 000 cycles) on one job, first with FPI_LOCKSTEP=off (each run alone,
// as sweeps ran before), then in lockstep (the kernel FPI_LOCKSTEP chooses: run the program
// with FPI_LOCKSTEP=sse2 for the SSE2 kernel; AVX2 by default where the processor has it). Counters, in
// CPU time of the one core: ns per cycle of each, the cycles per second of each, and
// "ratio" = lockstep cycles per second / single-run cycles per second.
// The sweep of 16 seeds of `base` (2 s each) alone and in lockstep, as described above.
void lockstepSweepRate(benchmark::State& state, fpi::Scenario base) {
  base.duration_s = 2.0;
  const auto plan = fpi::planSweep(base, {fpi::parseSweepAxis("seed=1:16:1")});
  const double cycles = 16.0 * static_cast<double>(base.cycleCount());
  double single = 0.0, lockstep = 0.0;
  const fpi::lockstep::Path path = fpi::lockstep::chosenPath();  // as FPI_LOCKSTEP is set for the program
  const char* given = std::getenv("FPI_LOCKSTEP");
  const std::string choice = given ? given : "";
  for (auto _ : state) {
    setenv("FPI_LOCKSTEP", "off", 1);
    const double t0 = threadCpuSeconds();
    auto r1 = fpi::runSweep(plan, 1, {});
    const double t1 = threadCpuSeconds();
    if (given) setenv("FPI_LOCKSTEP", choice.c_str(), 1);
    else unsetenv("FPI_LOCKSTEP");
    auto r2 = fpi::runSweep(plan, 1, {});
    const double t2 = threadCpuSeconds();
    benchmark::DoNotOptimize(r1);
    benchmark::DoNotOptimize(r2);
    if (r1.metrics[0].outcome.status != fpi::RunStatus::Ok || r2.metrics[0].rmsError != r1.metrics[0].rmsError)
      state.SkipWithError("the runs did not end as expected");
    single += t1 - t0;
    lockstep += t2 - t1;
  }
  const auto n = static_cast<double>(state.iterations());
  state.counters["single_ns_per_cycle"] = 1e9 * single / (n * cycles);
  state.counters["lockstep_ns_per_cycle"] = 1e9 * lockstep / (n * cycles);
  state.counters["single_cycles_per_s"] = n * cycles / single;
  state.counters["lockstep_cycles_per_s"] = n * cycles / lockstep;
  state.counters["ratio"] = single / lockstep;
  state.SetLabel(std::string("per core, lockstep ") + fpi::lockstep::name(path));
}

void BM_LockstepSweepRate(benchmark::State& state) {
  fpi::Scenario base;
  base.bufferLength = static_cast<int>(state.range(0));
  base.controller.lambda_a = 0.2;  // converges for the three L, as in BM_ControlCycle
  base.noiseAmplitude = 1e-3;
  lockstepSweepRate(state, base);
}
BENCHMARK(BM_LockstepSweepRate)->ArgName("L")->Arg(5)->Arg(10)->Arg(25)->Iterations(5)->Unit(benchmark::kMillisecond);

// The same for presets beyond the paper (docs/method.md §9): other plant and model kinds,
// RFPT, an event, a disturbance, another nominal; 16 seeds of each, 2 s.
void BM_LockstepSweepRateBeyond(benchmark::State& state, const char* preset) {
  lockstepSweepRate(state, fpi::presetScenario(preset));
}
BENCHMARK_CAPTURE(BM_LockstepSweepRateBeyond, duffing, "beyond-duffing")->Iterations(5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LockstepSweepRateBeyond, duffing_linear_model, "beyond-duffing-linear-model")
    ->Iterations(5)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LockstepSweepRateBeyond, rfpt_noise_K1e7, "beyond-rfpt-L5-noise-K1e7")
    ->Iterations(5)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LockstepSweepRateBeyond, mass_jump_event, "beyond-mass-jump")->Iterations(5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LockstepSweepRateBeyond, kick_disturbance, "beyond-kick")->Iterations(5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LockstepSweepRateBeyond, multisine, "beyond-multisine")->Iterations(5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LockstepSweepRateBeyond, pendulum_smooth_step, "beyond-pendulum-step")
    ->Iterations(5)
    ->Unit(benchmark::kMillisecond);

// The window's stability map at 50 × 50 cells of the default 10 s run (L = 3…52 × λa =
// 0.02…1), on 2 jobs, wall clock: in lockstep (lockstep:1) and each run alone (lockstep:0).
void BM_StabilityMap50x50(benchmark::State& state) {
  const auto plan = fpi::planSweep(fpi::Scenario{}, {fpi::parseSweepAxis("buffer_length=3:52:1"),
                                                    fpi::parseSweepAxis("controller.lambda_a=0.02:1:0.02")});
  if (state.range(0) == 0) setenv("FPI_LOCKSTEP", "off", 1);
  for (auto _ : state) {
    auto r = fpi::runSweep(plan, 2, {});
    benchmark::DoNotOptimize(r);
  }
  unsetenv("FPI_LOCKSTEP");
  state.SetLabel(std::to_string(plan.size()) + " runs, " + fpi::lockstep::name(state.range(0) ? fpi::lockstep::chosenPath() : fpi::lockstep::Path::Off));
}
BENCHMARK(BM_StabilityMap50x50)->ArgName("lockstep")->Arg(1)->Arg(0)->Iterations(1)->Repetitions(3)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
