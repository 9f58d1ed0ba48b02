#pragma once
// A whole run: the simulation loop with the metrics, handing each row to a consumer.

#include <atomic>

#include "core/metrics.h"
#include "core/simulation.h"

namespace fpi {

// Runs `s` to its end (or until *cancel becomes true: it stops after the cycle in hand),
// calling onRow(const Sample&) for every computed cycle. Returns the metrics with the
// run's outcome (status Running when cut short by *cancel).
template <typename OnRow>
Metrics runScenario(const Scenario& s, OnRow&& onRow, const std::atomic<bool>* cancel = nullptr) {
  Simulation sim(s);
  MetricsAccumulator metrics(s.metricsFrom_s, s.cycleTime_s);
  Sample row;
  while (sim.step(row)) {
    metrics.add(row);
    onRow(row);
    if (cancel && cancel->load(std::memory_order_relaxed)) break;
  }
  return metrics.finish(sim.outcome());
}

}  // namespace fpi
