#pragma once
// The metrics of docs/method.md §7 over the computed cycles with t ≥ metrics_from_s.

#include <cstdint>
#include <optional>
#include <string>

#include "core/channels.h"
#include "core/simulation.h"

namespace fpi {

struct Metrics {
  RunOutcome outcome;
  std::optional<double> rmsError, maxAbsError, iae, ise, rmsU, maxAbsU, controlEffort;
};

class MetricsAccumulator {
 public:
  MetricsAccumulator(double metricsFrom_s, double cycleTime_s) : from_s_(metricsFrom_s), dt_(cycleTime_s) {}

  void add(const Sample& row) {
    if (row.t() < from_s_) return;
    const double e = row.qN() - row.q();  // with the exact q
    ++count_;
    sumE2_ += e * e;
    sumAbsE_ += std::abs(e);
    maxAbsE_ = std::max(maxAbsE_, std::abs(e));
    sumU2_ += row.u() * row.u();
    maxAbsU_ = std::max(maxAbsU_, std::abs(row.u()));
  }

  Metrics finish(const RunOutcome& outcome) const;
  // The sums as another loop accumulated them, in the order of add() (the lockstep sweep).
  void setSums(std::int64_t count, double sumE2, double sumAbsE, double maxAbsE, double sumU2, double maxAbsU) {
    count_ = count;
    sumE2_ = sumE2;
    sumAbsE_ = sumAbsE;
    maxAbsE_ = maxAbsE;
    sumU2_ = sumU2;
    maxAbsU_ = maxAbsU;
  }
  std::int64_t count() const { return count_; }

 private:
  double from_s_, dt_;
  std::int64_t count_ = 0;
  double sumE2_ = 0, sumAbsE_ = 0, maxAbsE_ = 0, sumU2_ = 0, maxAbsU_ = 0;
};

// metrics.json (docs/method.md §7): keys in a fixed order, null where no cycle counted.
std::string metricsToJson(const Metrics& m);

std::string_view toString(RunStatus s);

}  // namespace fpi
