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

// A controller of a comparison: the approximate model alone, the adaptive controller with
// the scenario's own deformation, or the adaptive controller with one deformation of the
// list (core/deformation_kinds.h): deformationChoice(kind), kind's value after Adaptive.
// AbstractRotation and Rfpt name the list's two for the code that means them.
enum class ControllerChoice : int {
  NonAdaptive,       // "nonadaptive": the approximate model alone
  Adaptive,          // "adaptive": the scenario's own deformation
  AbstractRotation,  // "abstract-rotation" = deformationChoice(DeformationKind::AbstractRotation)
  Rfpt               // "rfpt" = deformationChoice(DeformationKind::Rfpt)
};
constexpr ControllerChoice deformationChoice(DeformationKind k) {
  return static_cast<ControllerChoice>(static_cast<int>(ControllerChoice::Adaptive) + 1 + static_cast<int>(k));
}
static_assert(deformationChoice(DeformationKind::AbstractRotation) == ControllerChoice::AbstractRotation &&
              deformationChoice(DeformationKind::Rfpt) == ControllerChoice::Rfpt);

// The scenario with that controller. Switching the adaptation on or off is the twin of
// docs/method.md §9.3: controller.adaptive flips in every event too.
Scenario withController(const Scenario& s, ControllerChoice c);
std::string_view choiceName(ControllerChoice c);   // "nonadaptive", "abstract-rotation", …
std::string_view choiceLabel(ControllerChoice c);  // "non-adaptive", "abstract rotation", …
// "nonadaptive,abstract-rotation,rfpt" → the choices; throws ScenarioError naming a bad one.
std::vector<ControllerChoice> parseControllerList(std::string_view list);

// Every choice, in the order --compare's help lists them: non-adaptive, adaptive, then one
// per deformation of the list.
std::vector<ControllerChoice> allControllerChoices();
// The non-adaptive controller and one adaptive controller per deformation of the list.
std::vector<ControllerChoice> everyDeformation();
inline const std::vector<ControllerChoice> kControllerChoices = allControllerChoices();
// The adaptive controller with its non-adaptive twin.
inline const std::vector<ControllerChoice> kTwinChoices = {ControllerChoice::Adaptive, ControllerChoice::NonAdaptive};
// The three controllers of docs/method.md §9.
inline const std::vector<ControllerChoice> kThreeControllers = everyDeformation();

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
