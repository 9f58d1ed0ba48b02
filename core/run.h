#pragma once
// A whole run: the simulation loop with the metrics, handing each row to a consumer.

#include <array>
#include <atomic>

#include "core/metrics.h"
#include "core/simulation.h"

namespace fpi {

// Runs `s` to its end (or until *cancel becomes true: it stops within the block of 256
// cycles in hand, a few tens of microseconds),
// calling onRow(const Sample&) for every computed cycle. Returns the metrics with the
// run's outcome (status Running when cut short by *cancel).
template <typename OnRow>
Metrics runScenario(const Scenario& s, OnRow&& onRow, const std::atomic<bool>* cancel = nullptr) {
  Simulation sim(s);
  MetricsAccumulator metrics(s.metricsFrom_s, s.cycleTime_s);
  std::array<Sample, 256> rows;  // computed a block at a time: one call into the engine per block
  for (;;) {
    const std::size_t n = sim.run(rows);
    for (std::size_t k = 0; k < n; ++k) {
      metrics.add(rows[k]);
      onRow(rows[k]);
    }
    if (n < rows.size()) break;
    if (cancel && cancel->load(std::memory_order_relaxed)) break;
  }
  return metrics.finish(sim.outcome());
}

}  // namespace fpi
