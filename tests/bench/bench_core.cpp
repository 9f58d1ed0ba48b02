// Core throughput: control cycles per second, and a whole default run with metrics.
#include <benchmark/benchmark.h>

#include "core/run.h"
#include "core/simulation.h"
#include "core/sweep.h"

namespace {

// One control cycle of the adaptive or non-adaptive controller at δt = 1 ms.
void BM_ControlCycle(benchmark::State& state) {
  fpi::Scenario s;
  s.bufferLength = static_cast<int>(state.range(0));
  s.controller.adaptive = state.range(1) != 0;
  s.duration_s = 1e6;  // never ends inside the benchmark
  s.controller.lambda_a = 0.5;
  s.controller.R = 1e4;
  fpi::Simulation sim(s);
  fpi::Sample row;
  std::int64_t cycles = 0;
  for (auto _ : state) {
    if (!sim.step(row)) {
      state.PauseTiming();
      sim = fpi::Simulation(s);
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(row);
    ++cycles;
  }
  state.SetItemsProcessed(cycles);
  state.SetLabel(s.controller.adaptive ? "adaptive" : "non-adaptive");
  if (!sim.running()) state.SkipWithError("the run stopped early");
}
BENCHMARK(BM_ControlCycle)->ArgNames({"L", "adaptive"})->ArgsProduct({{5, 10, 25}, {1, 0}});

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

// A 10 × 10 sweep of the default scenario on 1 and 2 threads.
void BM_Sweep10x10(benchmark::State& state) {
  const auto plan = fpi::planSweep(fpi::Scenario{}, {fpi::parseSweepAxis("buffer_length=3:12:1"),
                                                     fpi::parseSweepAxis("controller.lambda_a=0.1:1:0.1")});
  for (auto _ : state) {
    auto r = fpi::runSweep(plan, static_cast<unsigned>(state.range(0)), {});
    benchmark::DoNotOptimize(r);
  }
  state.SetLabel(std::to_string(plan.scenarios.size()) + " runs");
}
BENCHMARK(BM_Sweep10x10)->ArgName("jobs")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
