#include "core/presets.h"

#include <nlohmann/json.hpp>

namespace fpi {

const std::vector<Preset>& presets() {
  static const std::vector<Preset> list = [] {
    std::vector<Preset> out;
    const auto root = nlohmann::ordered_json::parse(detail::kPresetsJson);
    for (const auto& p : root)
      out.push_back(Preset{p.at("name").get<std::string>(), p.at("figures").get<std::string>(),
                           p.at("description").get<std::string>(), p.at("scenario").dump(2)});
    return out;
  }();
  return list;
}

const Preset* findPreset(std::string_view name) {
  for (const auto& p : presets())
    if (p.name == name) return &p;
  return nullptr;
}

const std::string& presetJson(std::string_view name) {
  if (const Preset* p = findPreset(name)) return p->scenarioJson;
  std::string names;
  for (const auto& p : presets()) names += (names.empty() ? "" : ", ") + p.name;
  throw ScenarioError("unknown preset '" + std::string(name) + "' (valid presets: " + names + ")");
}

Scenario presetScenario(std::string_view name) { return scenarioFromJson(presetJson(name)); }

}  // namespace fpi
