#pragma once
// The parameters of one run (docs/method.md §6, §9): one immutable value, validated once. Which
// keys a scenario has, their rules, defaults, units and help texts are declared once, in
// the table of keys (core/keys.h); the JSON reader and writer, --set and the checks here
// walk that table.

#include <algorithm>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/deformation_kind.h"
#include "core/nominal_kind.h"
#include "core/plant_kind.h"

namespace fpi {

enum class Integrator { SemiImplicitEuler, ExplicitEuler };
enum class Kinematic { PID, PD };
// The index of a deformation in its list (core/deformation_kinds.h), as plant kinds are:
// the two of the paper's comparison are named; a deformation added to the list needs no name
// here.
enum class DeformationKind : int { AbstractRotation = 0, Rfpt = 1 };
enum class DisturbanceKind { Step, Pulse, Sine };

// The value of one key: true/false, a number, an integer (buffer_length, substeps, seed:
// all >= 0) or a name (kinds, integrator, kinematic).
using KeyValue = std::variant<bool, double, std::uint64_t, std::string>;

// A plant kind's parameters (docs/method.md §9.1): m and τ, which every kind has, and the kind's
// own values by slot (core/plant_kind.h). Slots the kind does not use hold 0.
struct PhysicalParams {
  int kind = 0;  // index into PlantKinds (core/plant_kinds.h); 0 is van der Pol
  double m = 0.0;
  double tau_s = 0.0;
  std::array<double, kMaxKindValues> values{};

  bool operator==(const PhysicalParams&) const = default;
};

// The exact plant (docs/method.md §1, §9.1); by default the van der Pol oscillator of §1.
struct PlantParams : PhysicalParams {
  PlantParams();
  double q0 = 0.0;
  double qdot0 = 0.0;
  Integrator integrator = Integrator::SemiImplicitEuler;
  int substeps = 1;

  bool operator==(const PlantParams&) const = default;
};

// The approximate model the controller believes in (hatted symbols).
struct ModelParams : PhysicalParams {
  ModelParams();
  bool operator==(const ModelParams&) const = default;
};

// Gives `p` kind `kind` with that kind's defaults: the exact plant's, or (model) the
// approximate model's.
void resetToKind(PhysicalParams& p, int kind, bool model);

struct ControllerParams {
  ControllerParams();  // every deformation's values at their defaults
  bool adaptive = true;
  Kinematic kinematic = Kinematic::PID;
  double Lambda_per_s = 2.0;
  double R = 1e4;
  double lambda_a = 0.9;
  DeformationKind deformation = DeformationKind::AbstractRotation;
  // Each deformation's values by slot (core/deformation_kind.h), indexed by its kind: the
  // chosen one's and the others' (controller.rfpt.* while the rotation is chosen). Slots a
  // deformation does not use hold 0.
  std::array<DeformationValues, kMaxDeformations> deformations{};

  const DeformationValues& deformationValues() const { return deformations[static_cast<std::size_t>(deformation)]; }

  bool operator==(const ControllerParams&) const = default;
};

struct MultisineTerm {
  double amplitude = 0.0;
  double omega_rad_per_s = 0.0;
  double phase_rad = 0.0;

  bool operator==(const MultisineTerm&) const = default;
};

// The nominal trajectory (docs/method.md §2, §9.4): its kind and the kind's values by slot
// (core/nominal_kind.h). Slots the kind does not use hold 0, and the terms are empty unless
// the kind takes them, so that two scenarios with the same nominal compare equal.
struct NominalParams {
  NominalParams();  // the first kind's defaults
  int kind = 0;     // index into NominalKinds (core/nominal_kinds.h); 0 is the sine
  std::array<double, kMaxNominalValues> values{};
  std::vector<MultisineTerm> terms;  // a kind that takes terms (the multisine): 1 to 8

  bool operator==(const NominalParams&) const = default;
};
// Gives `n` kind `kind` with that kind's defaults (and no terms).
void resetToNominalKind(NominalParams& n, int kind);
inline constexpr std::size_t kMaxMultisineTerms = 8;

// One force term of d(t) (docs/method.md §9.3). Fields a kind does not use stay 0.
struct Disturbance {
  DisturbanceKind kind = DisturbanceKind::Step;
  double t_s = 0.0;
  double amplitude = 0.0;
  double width_s = 0.0;          // pulse
  double omega_rad_per_s = 0.0;  // sine
  double phase_rad = 0.0;        // sine

  bool operator==(const Disturbance&) const = default;
};

// One key an event sets, and its value.
struct Assignment {
  std::string key;
  KeyValue value;

  bool operator==(const Assignment&) const = default;
};

// Changes of parameters during a run (docs/method.md §9.3): they take effect at the start of the
// first cycle i with i·δt ≥ t_s, in the order of the list.
struct Event {
  double t_s = 0.0;
  std::vector<Assignment> set;

  bool operator==(const Event&) const = default;
};

struct Scenario {
  double duration_s = 10.0;
  double cycleTime_s = 1e-3;
  int bufferLength = 5;
  double noiseAmplitude = 0.0;
  std::uint64_t seed = 1;
  double metricsFrom_s = 0.0;
  ControllerParams controller;
  PlantParams plant;
  ModelParams model;
  NominalParams nominal;
  std::vector<Disturbance> disturbance;
  std::vector<Event> events;

  bool operator==(const Scenario&) const = default;

  // N = round(T/δt), docs/method.md §2.
  std::int64_t cycleCount() const;
};

// Upper limits the program sets where docs/method.md gives none, so that no value can make a
// run allocate without bound or overflow a counter (documented in the README).
inline constexpr int kMaxBufferLength = 100000;
inline constexpr int kMaxSubsteps = 1000000;
inline constexpr std::int64_t kMaxCycles = 1'000'000'000'000LL;
inline constexpr std::int64_t kMaxDelaySteps = 10'000'000LL;
inline constexpr std::uintmax_t kMaxScenarioFileBytes = 1u << 20;  // a scenario is a few KiB
inline constexpr std::size_t kMaxListEntries = 10000;             // events, disturbance terms

// What one control cycle of `s` costs, in buffer entries: O(L) for the buffers and the
// rotation, and about 32 entries for each of the plant's substeps.
inline std::int64_t cycleWork(const Scenario& s) {
  return std::max<std::int64_t>(s.bufferLength, 0) + 32 * std::max<std::int64_t>(s.plant.substeps, 1);
}
// The cycles a loop computes between two looks at a cancel flag: `most`, fewer where a
// cycle costs more than 128 entries (`work`: cycleWork, summed over the runs the loop
// advances together), so that a cancel is answered within about the same time for any L and
// any number of substeps (with L = 100 000, 4096 cycles took seconds).
inline std::int64_t cancelBlockCycles(std::int64_t most, std::int64_t work) {
  return std::clamp<std::int64_t>(most * 128 / std::max<std::int64_t>(work, 1), 1, most);
}

// Raised for any invalid scenario. what() is the whole message ("--set plant.m=0: plant.m
// must be a finite number > 0, got 0"); the parts let each front end word it its own way.
class ScenarioError : public std::runtime_error {
 public:
  // A message that is not about one value's rule (malformed JSON, a file that can't be read).
  explicit ScenarioError(const std::string& message);
  // "KEY must be RULE, got GOT".
  ScenarioError(std::string key, std::string rule, std::string got);
  // Any other message about KEY.
  static ScenarioError about(std::string key, const std::string& message);

  const std::string& key() const { return key_; }      // the dotted key, empty when none
  const std::string& rule() const { return rule_; }    // "a finite number > 0"; empty when not a rule
  const std::string& got() const { return got_; }      // the refused value, as written
  const std::string& detail() const { return detail_; }  // the message without its context
  const std::string& context() const { return context_; }
  // The same error as seen from where the value came from ("--set KEY=VALUE").
  ScenarioError within(const std::string& context) const;
  // The same error without any context (to be given another).
  ScenarioError withoutContext() const { return ScenarioError(key_, rule_, got_, detail_, {}); }

 private:
  ScenarioError(std::string key, std::string rule, std::string got, std::string detail, std::string context);
  std::string key_, rule_, got_, detail_, context_;
};

// Checks every rule of docs/method.md §6 and §9 (and the limits above); throws ScenarioError.
void validate(const Scenario& s);

// JSON text → validated scenario. Missing keys take the defaults; unknown keys, wrong
// types, out-of-range values and malformed JSON (with line and column) are refused.
Scenario scenarioFromJson(std::string_view jsonText);

// The whole effective scenario as JSON (every key of its kinds); loads back to an equal
// scenario.
std::string scenarioToJson(const Scenario& s);

// Reads a scenario file; names the path when it cannot be read.
Scenario loadScenarioFile(const std::string& path);

// One `--set KEY=VALUE` override (dotted key, JSON value or else a string).
struct Override {
  std::string key;
  std::string value;
};
// Parses "KEY=VALUE"; throws ScenarioError naming the problem.
Override parseOverride(std::string_view spec);

// Applies overrides in order with the typed setters of the table of keys (a kind set
// first gives its defaults to the keys after it), then validates the result as a whole.
// A refusal names the override ("--set KEY=VALUE: ...").
Scenario applyOverrides(const Scenario& base, const std::vector<Override>& overrides);
// The same over a scenario given as JSON text (a file's or a preset's).
Scenario scenarioWithOverrides(std::string_view baseJson, const std::vector<Override>& overrides);

// The scenario with the other controller (docs/method.md §4, §9.3): controller.adaptive flipped
// in the scenario and in every event that sets it; the same seed, so the same noise.
Scenario twinOf(const Scenario& s);

std::string_view toString(Integrator i);
std::string_view toString(Kinematic k);
std::string_view toString(DeformationKind d);
std::string_view toString(DisturbanceKind d);

}  // namespace fpi
