#pragma once
// The presets of docs/method.md §8 (the seed paper's simulations), compiled in from
// resources/presets.json.

#include <string>
#include <string_view>
#include <vector>

#include "core/scenario.h"

namespace fpi {

struct Preset {
  std::string name;
  std::string figures;      // the seed paper's figure numbers
  std::string description;  // one line
  std::string scenarioJson; // overrides of the defaults
};

const std::vector<Preset>& presets();
const Preset* findPreset(std::string_view name);
// The preset's JSON; throws ScenarioError listing the valid names for an unknown one.
const std::string& presetJson(std::string_view name);
Scenario presetScenario(std::string_view name);

namespace detail {
extern const char* const kPresetsJson;
}

}  // namespace fpi
