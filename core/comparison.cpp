#include "core/comparison.h"

#include <algorithm>

#include "core/deformation_kinds.h"

namespace fpi {
namespace {

Scenario adaptivity(const Scenario& s, bool adaptive) { return s.controller.adaptive == adaptive ? s : twinOf(s); }

// The deformation of a choice after Adaptive; -1 for NonAdaptive and Adaptive (or a value past
// the list).
int deformationIndexOf(ControllerChoice c) {
  const int k = static_cast<int>(c) - static_cast<int>(ControllerChoice::Adaptive) - 1;
  return k >= 0 && k < deformationCount() ? k : -1;
}
const DeformationInfo* deformationOf(ControllerChoice c) {
  const int k = deformationIndexOf(c);
  return k >= 0 ? &deformationInfo(static_cast<DeformationKind>(k)) : nullptr;
}

// `out`, then one adaptive controller per deformation of the list.
std::vector<ControllerChoice> thenEveryDeformation(std::vector<ControllerChoice> out) {
  for (int k = 0; k < deformationCount(); ++k) out.push_back(deformationChoice(static_cast<DeformationKind>(k)));
  return out;
}

}  // namespace

std::vector<ControllerChoice> allControllerChoices() {
  return thenEveryDeformation({ControllerChoice::NonAdaptive, ControllerChoice::Adaptive});
}

std::vector<ControllerChoice> everyDeformation() { return thenEveryDeformation({ControllerChoice::NonAdaptive}); }

Scenario withController(const Scenario& s, ControllerChoice c) {
  if (c == ControllerChoice::NonAdaptive) return adaptivity(s, false);
  Scenario a = adaptivity(s, true);
  if (const int k = deformationIndexOf(c); k >= 0) a.controller.deformation = static_cast<DeformationKind>(k);
  return a;
}

std::string_view choiceName(ControllerChoice c) {
  if (c == ControllerChoice::NonAdaptive) return "nonadaptive";
  if (c == ControllerChoice::Adaptive) return "adaptive";
  const DeformationInfo* d = deformationOf(c);
  return d ? d->name : "";
}

std::string_view choiceLabel(ControllerChoice c) {
  if (c == ControllerChoice::NonAdaptive) return "non-adaptive";
  if (c == ControllerChoice::Adaptive) return "adaptive";
  const DeformationInfo* d = deformationOf(c);
  return d ? d->label : "";
}

std::vector<ControllerChoice> parseControllerList(std::string_view list) {
  std::vector<ControllerChoice> out;
  std::string names;
  for (ControllerChoice c : kControllerChoices) names += (names.empty() ? "" : ", ") + std::string(choiceName(c));
  std::size_t begin = 0;
  for (;;) {
    const auto comma = list.find(',', begin);
    const std::string_view item = list.substr(begin, comma == std::string_view::npos ? std::string_view::npos : comma - begin);
    bool found = false;
    for (ControllerChoice c : kControllerChoices)
      if (item == choiceName(c)) {
        if (std::find(out.begin(), out.end(), c) != out.end())
          throw ScenarioError::about("--compare", "--compare names '" + std::string(item) + "' twice");
        out.push_back(c);
        found = true;
      }
    if (!found)
      throw ScenarioError::about("--compare", "--compare: unknown controller '" + std::string(item) + "' (valid: " +
                                                  names + ")");
    if (comma == std::string_view::npos) break;
    begin = comma + 1;
  }
  if (out.size() > kMaxVariants)
    throw ScenarioError::about("--compare", "--compare takes at most " + std::to_string(kMaxVariants) + " controllers");
  return out;
}

std::string controllerLabel(const Scenario& s) {
  if (!s.controller.adaptive) return "non-adaptive";
  // The list's first deformation is the scenario's default: "adaptive" alone names it.
  if (static_cast<int>(s.controller.deformation) == 0) return "adaptive";
  return "adaptive (" + std::string(deformationInfo(s.controller.deformation).label) + ")";
}

Comparison singleRun(const Scenario& s) {
  Comparison c;
  c.variants.push_back(Variant{s.controller.adaptive ? "adaptive" : "nonadaptive", controllerLabel(s), s});
  return c;
}

Comparison twinComparison(const Scenario& s) {
  return controllerComparison(s, {ControllerChoice::Adaptive, ControllerChoice::NonAdaptive});
}

Comparison controllerComparison(const Scenario& s, const std::vector<ControllerChoice>& choices) {
  Comparison c;
  for (ControllerChoice choice : choices) {
    if (choice == ControllerChoice::NonAdaptive) c.baseline = c.variants.size();
    c.variants.push_back(Variant{std::string(choiceName(choice)), std::string(choiceLabel(choice)),
                                 withController(s, choice)});
  }
  return c;
}

Comparison comparisonOf(const Scenario& s, const std::vector<ControllerChoice>& choices) {
  if (choices.size() == 1) return singleRun(withController(s, choices.front()));
  return controllerComparison(s, choices);
}

std::vector<Assignment> forVariant(const Scenario& base, const Variant& v, std::vector<Assignment> set) {
  if (v.scenario.controller.adaptive != base.controller.adaptive)
    for (Assignment& a : set)
      if (a.key == "controller.adaptive") a.value = !std::get<bool>(a.value);
  return set;
}

std::string choiceNames(const std::vector<ControllerChoice>& choices) {
  std::string out;
  for (ControllerChoice c : choices) out += (out.empty() ? "" : ",") + std::string(choiceName(c));
  return out;
}

}  // namespace fpi
