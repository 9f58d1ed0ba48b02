#include "ui/preset_match.h"

#include "core/presets.h"

namespace fpi::ui {

QString matchingPreset(const Scenario& current, const QString& selected, bool oneController,
                       const std::function<Scenario(Scenario)>& withMode) {
  // The preset equal to the current scenario; in the twin mode also one that differs only
  // in the controller it names. The selected preset wins a tie.
  auto matches = [&](const std::string& name, bool anyController) {
    try {
      const Scenario preset = presetScenario(name);
      return (anyController ? withMode(preset) : preset) == current;
    } catch (const ScenarioError&) {
      return false;
    }
  };
  QString name;
  for (bool anyController : {false, true}) {
    if (anyController && oneController) break;
    if (!selected.isEmpty() && matches(selected.toStdString(), anyController)) name = selected;
    for (const Preset& p : presets())
      if (name.isEmpty() && matches(p.name, anyController)) name = QString::fromStdString(p.name);
    if (!name.isEmpty()) break;
  }
  return name;
}

}  // namespace fpi::ui
