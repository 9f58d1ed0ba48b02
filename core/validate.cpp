#include "core/scenario.h"

// A scenario checked as a whole: every key against its row of the table, the list keys by
// their own checks (core/list_keys.cpp), and the limits between keys.

#include <cmath>

#include "core/json_values.h"
#include "core/keys.h"
#include "core/list_keys.h"
#include "core/plant_kinds.h"

namespace fpi {

using json::fail;

void validate(const Scenario& s) {
  if (s.plant.kind < 0 || s.plant.kind >= plantKindCount() || s.model.kind < 0 || s.model.kind >= plantKindCount())
    fail("plant.kind and model.kind must be one of " + std::string(plantKindNames()));
  for (const KeyRow* row : keysOf(s))
    if (row->type != ValueType::List) checkedValue(*row, row->get(s));
  if (s.cycleTime_s > s.duration_s)
    throw ScenarioError::about("cycle_time_s", "cycle_time_s must be <= duration_s (" + formatNumber(s.duration_s) +
                                                   "), got " + formatNumber(s.cycleTime_s));

  for (const KeyRow& row : keyTable())  // nominal.terms, disturbance, events (core/list_keys.cpp)
    if (row.list) row.list->check(s);
  const double cycles = std::round(s.duration_s / s.cycleTime_s);
  if (!(cycles <= static_cast<double>(kMaxCycles)))
    fail("duration_s / cycle_time_s would need " + formatNumber(cycles) + " control cycles; at most " +
         formatNumber(static_cast<double>(kMaxCycles)) + " are supported");
  const double h = s.cycleTime_s / s.plant.substeps;
  const double plantDelay = std::round(s.plant.tau_s / h);
  if (!(plantDelay <= static_cast<double>(kMaxDelaySteps)))
    fail("plant.tau_s needs a delay line of " + formatNumber(plantDelay) + " integration steps; at most " +
         formatNumber(static_cast<double>(kMaxDelaySteps)) + " are supported");
  const double modelDelay = std::round(s.model.tau_s / s.cycleTime_s);
  if (!(modelDelay <= static_cast<double>(kMaxDelaySteps)))
    fail("model.tau_s needs a delay line of " + formatNumber(modelDelay) + " control cycles; at most " +
         formatNumber(static_cast<double>(kMaxDelaySteps)) + " are supported");
}

}  // namespace fpi
