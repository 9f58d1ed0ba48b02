#include "core/plant_kinds.h"

#include <string>

namespace fpi {

int plantKindCount() { return static_cast<int>(PlantKinds::size); }
const PlantKindInfo& plantKind(int index) { return *PlantKinds::infos[static_cast<std::size_t>(index)]; }
int findPlantKind(std::string_view name) { return PlantKinds::find(name); }

std::string channelUnit(std::string_view unit, int kind) {
  const PlantKindInfo& k = plantKind(kind);
  if (unit == "m") return k.positionUnit;
  if (unit == "m/s") return std::string(k.positionUnit) + "/s";
  if (unit == "m/s²") return std::string(k.positionUnit) + "/s²";
  if (unit == "N") return k.forceUnit;
  return std::string(unit);
}

std::string_view plantKindNames() {
  static const std::string names = [] {
    std::string out;
    for (const PlantKindInfo* k : PlantKinds::infos) out += (out.empty() ? "" : ", ") + std::string(k->name);
    return out;
  }();
  return names;
}

}  // namespace fpi
