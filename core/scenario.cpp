#include "core/scenario.h"

#include <cmath>

#include "core/deformation_kinds.h"
#include "core/nominal_kinds.h"
#include "core/plant_kinds.h"

namespace fpi {

// ---- errors --------------------------------------------------------------------------

ScenarioError::ScenarioError(std::string key, std::string rule, std::string got, std::string detail,
                             std::string context)
    : std::runtime_error(context.empty() ? detail : context + ": " + detail),
      key_(std::move(key)),
      rule_(std::move(rule)),
      got_(std::move(got)),
      detail_(std::move(detail)),
      context_(std::move(context)) {}

ScenarioError::ScenarioError(const std::string& message) : ScenarioError({}, {}, {}, message, {}) {}

ScenarioError::ScenarioError(std::string key, std::string rule, std::string got)
    : ScenarioError(key, rule, got, key + " must be " + rule + ", got " + got, {}) {}

ScenarioError ScenarioError::about(std::string key, const std::string& message) {
  return ScenarioError(std::move(key), {}, {}, message, {});
}

ScenarioError ScenarioError::within(const std::string& context) const {
  return ScenarioError(key_, rule_, got_, detail_, context_.empty() ? context : context + ": " + context_);
}

// ---- kinds and names -----------------------------------------------------------------

void resetToKind(PhysicalParams& p, int kind, bool model) {
  p = PhysicalParams{};
  p.kind = kind;
  for (const PlantParameter& row : plantKind(kind).parameters) {
    const double v = model ? row.modelDefault : row.exactDefault;
    if (row.slot == kMassSlot) p.m = v;
    else if (row.slot == kDelaySlot) p.tau_s = v;
    else p.values[static_cast<std::size_t>(row.slot)] = v;
  }
}

PlantParams::PlantParams() { resetToKind(*this, 0, false); }
ModelParams::ModelParams() { resetToKind(*this, 0, true); }

void resetToNominalKind(NominalParams& n, int kind) {
  n.kind = kind;
  n.values = {};
  n.terms.clear();
  for (const NominalParameter& row : nominalKind(kind).parameters)
    n.values[static_cast<std::size_t>(row.slot)] = row.defaultValue;
}

NominalParams::NominalParams() { resetToNominalKind(*this, 0); }

ControllerParams::ControllerParams() {
  for (std::size_t k = 0; k < DeformationKinds::size; ++k)
    for (const DeformationParameter& p : DeformationKinds::infos[k]->parameters)
      deformations[k][static_cast<std::size_t>(p.slot)] = p.defaultValue;
}

std::string_view toString(Integrator i) {
  return i == Integrator::ExplicitEuler ? "explicit-euler" : "semi-implicit-euler";
}
std::string_view toString(Kinematic k) { return k == Kinematic::PD ? "PD" : "PID"; }
std::string_view toString(DisturbanceKind d) {
  switch (d) {
    case DisturbanceKind::Step: return "step";
    case DisturbanceKind::Pulse: return "pulse";
    case DisturbanceKind::Sine: return "sine";
  }
  return {};
}

std::int64_t Scenario::cycleCount() const {
  const double n = std::round(duration_s / cycleTime_s);
  if (!(n >= 0.0)) return 0;
  if (n > static_cast<double>(kMaxCycles)) return kMaxCycles + 1;
  return static_cast<std::int64_t>(n);
}

Override parseOverride(std::string_view spec) {
  const auto eq = spec.find('=');
  if (eq == std::string_view::npos) throw ScenarioError("--set expects KEY=VALUE, got '" + std::string(spec) + "'");
  Override o{std::string(spec.substr(0, eq)), std::string(spec.substr(eq + 1))};
  if (o.key.empty()) throw ScenarioError("--set expects KEY=VALUE with a non-empty KEY, got '" + std::string(spec) + "'");
  return o;
}


Scenario twinOf(const Scenario& s) {
  Scenario twin = s;
  twin.controller.adaptive = !s.controller.adaptive;
  for (Event& e : twin.events)
    for (Assignment& a : e.set)
      if (a.key == "controller.adaptive") a.value = !std::get<bool>(a.value);
  return twin;
}

}  // namespace fpi
