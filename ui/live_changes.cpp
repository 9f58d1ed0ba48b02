#include "ui/live_changes.h"

#include "core/keys.h"

namespace fpi::ui {

bool LiveChanges::request(RunWorker& worker, std::uint64_t generation, const Comparison& comparison, const Scenario& run,
                          const Scenario& edited) {
  const auto changes = eventableChanges(inForce_, edited);
  if (!changes) return false;
  LiveChange change;
  change.baseSet = *changes;
  for (const Variant& v : comparison.variants) change.set.push_back(forVariant(run, v, *changes));
  worker.applyLive(generation, std::move(change));
  inForce_ = edited;
  return true;
}

LiveChange LiveChanges::kick(double amplitude, double width_s) {
  LiveChange change;
  Disturbance pulse;
  pulse.kind = DisturbanceKind::Pulse;
  pulse.amplitude = amplitude;
  pulse.width_s = width_s;
  change.disturbance = pulse;
  return change;
}

bool LiveChanges::record(const std::vector<AppliedChange>& applied, Scenario& run) {
  for (const AppliedChange& a : applied) {
    if (!a.change.baseSet.empty()) run.events.push_back(Event{a.t_s, a.change.baseSet});
    if (a.change.disturbance) run.disturbance.push_back(*a.change.disturbance);
  }
  inForce_.events = run.events;
  inForce_.disturbance = run.disturbance;
  return !applied.empty();
}

}  // namespace fpi::ui
