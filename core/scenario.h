#pragma once
// The parameters of one run (SPEC.md §6): one immutable value, validated once.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace fpi {

enum class Integrator { SemiImplicitEuler, ExplicitEuler };
enum class Kinematic { PID, PD };
enum class NominalKind { Sine };

// The exact plant (P) of SPEC.md §1.
struct PlantParams {
  double k = 150.0;
  double m = 1.5;
  double tau_s = 6e-3;
  double a = 1.2;
  double b1 = 1.5;
  double b2 = 2.5;
  double q0 = 0.0;
  double qdot0 = 0.0;
  Integrator integrator = Integrator::SemiImplicitEuler;
  int substeps = 1;

  bool operator==(const PlantParams&) const = default;
};

// The approximate model the controller believes in (hatted symbols).
struct ModelParams {
  double k = 100.0;
  double m = 1.0;
  double tau_s = 10e-3;
  double a = 1.0;
  double b1 = 1.0;
  double b2 = 2.0;

  bool operator==(const ModelParams&) const = default;
};

struct ControllerParams {
  bool adaptive = true;
  Kinematic kinematic = Kinematic::PID;
  double Lambda_per_s = 2.0;
  double R = 1e4;
  double lambda_a = 0.9;

  bool operator==(const ControllerParams&) const = default;
};

struct NominalParams {
  NominalKind kind = NominalKind::Sine;
  double amplitude = 1.0;
  double omega_rad_per_s = 2.0;
  double offset = 0.0;

  bool operator==(const NominalParams&) const = default;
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

  bool operator==(const Scenario&) const = default;

  // N = round(T/δt), SPEC.md §2.
  std::int64_t cycleCount() const;
};

// Upper limits the program sets where SPEC.md gives none, so that no value can make a
// run allocate without bound or overflow a counter (documented in the README).
inline constexpr int kMaxBufferLength = 100000;
inline constexpr int kMaxSubsteps = 1000000;
inline constexpr std::int64_t kMaxCycles = 1'000'000'000'000LL;
inline constexpr std::int64_t kMaxDelaySteps = 10'000'000LL;
inline constexpr std::uintmax_t kMaxScenarioFileBytes = 1u << 20;  // a scenario is < 2 KiB

// Raised for any invalid scenario: the message names the key and the rule.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Checks every rule of SPEC.md §6 (and the limits above); throws ScenarioError.
void validate(const Scenario& s);

// JSON text → validated scenario. Missing keys take the defaults; unknown keys, wrong
// types, out-of-range values and malformed JSON (with line and column) are refused.
Scenario scenarioFromJson(std::string_view jsonText);

// The whole effective scenario as JSON (every key); loads back to an equal scenario.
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

// Applies overrides to a scenario given as JSON text (a file's or a preset's), then
// validates the result as a whole.
Scenario scenarioWithOverrides(std::string_view baseJson, const std::vector<Override>& overrides);
Scenario applyOverrides(const Scenario& base, const std::vector<Override>& overrides);

// Names of every settable leaf key, dotted ("controller.lambda_a").
const std::vector<std::string>& scenarioKeys();

std::string_view toString(Integrator i);
std::string_view toString(Kinematic k);
std::string_view toString(NominalKind n);

}  // namespace fpi
