#pragma once
// A comparison: the same scenario with several controllers, the same noise (the seed) and
// the same events and disturbances, one of them the baseline that the others' metrics are
// divided by. The worker, the window's overlays, its metrics table, --compare and the
// report all take their variants from here.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "core/scenario.h"

namespace fpi {

enum class ControllerChoice {
  NonAdaptive,       // "nonadaptive": the approximate model alone
  Adaptive,          // "adaptive": the scenario's own deformation
  AbstractRotation,  // "abstract-rotation": adaptive, the seed paper's rotation
  Rfpt               // "rfpt": adaptive, the Robust Fixed Point Transformation
};

// The scenario with that controller. Switching the adaptation on or off is the twin of
// docs/method.md §9.3: controller.adaptive flips in every event too.
Scenario withController(const Scenario& s, ControllerChoice c);
std::string_view choiceName(ControllerChoice c);   // "nonadaptive", "abstract-rotation", …
std::string_view choiceLabel(ControllerChoice c);  // "non-adaptive", "abstract rotation", …
// "nonadaptive,abstract-rotation,rfpt" → the choices; throws ScenarioError naming a bad one.
std::vector<ControllerChoice> parseControllerList(std::string_view list);

// The adaptive controller with its non-adaptive twin; the three controllers of docs/method.md §9.
// Every choice, in the order --compare's help lists them.
inline const std::vector<ControllerChoice> kControllerChoices = {ControllerChoice::NonAdaptive, ControllerChoice::Adaptive,
                                                                 ControllerChoice::AbstractRotation, ControllerChoice::Rfpt};
inline const std::vector<ControllerChoice> kTwinChoices = {ControllerChoice::Adaptive, ControllerChoice::NonAdaptive};
inline const std::vector<ControllerChoice> kThreeControllers = {
    ControllerChoice::NonAdaptive, ControllerChoice::AbstractRotation, ControllerChoice::Rfpt};

struct Variant {
  std::string tag;    // directory and file names: "adaptive", "nonadaptive", "rfpt"
  std::string label;  // legends and table headers: "adaptive", "non-adaptive", "RFPT"
  Scenario scenario;
};

inline constexpr std::size_t kMaxVariants = 4;

struct Comparison {
  std::vector<Variant> variants;
  std::size_t baseline = 0;  // ratios are variant ÷ baseline
  bool hasBaseline() const { return variants.size() > 1; }
};

// One run, labelled by its controller ("adaptive", "non-adaptive", "adaptive (RFPT)").
Comparison singleRun(const Scenario& s);
// The scenario and its twin: adaptive, then non-adaptive (the baseline).
Comparison twinComparison(const Scenario& s);
// The listed controllers (distinct, at most kMaxVariants); the baseline is the
// non-adaptive one when listed, else the first.
Comparison controllerComparison(const Scenario& s, const std::vector<ControllerChoice>& choices);

// One choice: that controller alone (singleRun); more: controllerComparison.
Comparison comparisonOf(const Scenario& s, const std::vector<ControllerChoice>& choices);
// "adaptive,nonadaptive"
std::string choiceNames(const std::vector<ControllerChoice>& choices);

// An event's keys as variant `v` of a comparison of `base` takes them: its twin flips
// controller.adaptive (docs/method.md §9.3).
std::vector<Assignment> forVariant(const Scenario& base, const Variant& v, std::vector<Assignment> set);

// The label of a scenario's own controller, as singleRun gives it.
std::string controllerLabel(const Scenario& s);

}  // namespace fpi
