#include "core/comparison.h"

#include <algorithm>

namespace fpi {
namespace {

constexpr ControllerChoice kChoices[] = {ControllerChoice::NonAdaptive, ControllerChoice::Adaptive,
                                         ControllerChoice::AbstractRotation, ControllerChoice::Rfpt};

Scenario adaptivity(const Scenario& s, bool adaptive) { return s.controller.adaptive == adaptive ? s : twinOf(s); }

}  // namespace

Scenario withController(const Scenario& s, ControllerChoice c) {
  switch (c) {
    case ControllerChoice::NonAdaptive: return adaptivity(s, false);
    case ControllerChoice::Adaptive: return adaptivity(s, true);
    case ControllerChoice::AbstractRotation: {
      Scenario a = adaptivity(s, true);
      a.controller.deformation = DeformationKind::AbstractRotation;
      return a;
    }
    case ControllerChoice::Rfpt: {
      Scenario a = adaptivity(s, true);
      a.controller.deformation = DeformationKind::Rfpt;
      return a;
    }
  }
  return s;
}

std::string_view choiceName(ControllerChoice c) {
  switch (c) {
    case ControllerChoice::NonAdaptive: return "nonadaptive";
    case ControllerChoice::Adaptive: return "adaptive";
    case ControllerChoice::AbstractRotation: return "abstract-rotation";
    case ControllerChoice::Rfpt: return "rfpt";
  }
  return {};
}

std::string_view choiceLabel(ControllerChoice c) {
  switch (c) {
    case ControllerChoice::NonAdaptive: return "non-adaptive";
    case ControllerChoice::Adaptive: return "adaptive";
    case ControllerChoice::AbstractRotation: return "abstract rotation";
    case ControllerChoice::Rfpt: return "RFPT";
  }
  return {};
}

std::vector<ControllerChoice> parseControllerList(std::string_view list) {
  std::vector<ControllerChoice> out;
  std::string names;
  for (ControllerChoice c : kChoices) names += (names.empty() ? "" : ", ") + std::string(choiceName(c));
  std::size_t begin = 0;
  for (;;) {
    const auto comma = list.find(',', begin);
    const std::string_view item = list.substr(begin, comma == std::string_view::npos ? std::string_view::npos : comma - begin);
    bool found = false;
    for (ControllerChoice c : kChoices)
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
  return s.controller.deformation == DeformationKind::Rfpt ? "adaptive (RFPT)" : "adaptive";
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
