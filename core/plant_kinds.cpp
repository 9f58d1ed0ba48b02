#include "core/plant_kinds.h"

#include <array>
#include <string>

namespace fpi {
namespace {

template <class... Kinds>
constexpr auto infos(KindList<Kinds...>) {
  return std::array<const PlantKindInfo*, sizeof...(Kinds)>{&Kinds::kInfo...};
}
constexpr auto kKinds = infos(PlantKinds{});

}  // namespace

int plantKindCount() { return static_cast<int>(kKinds.size()); }
const PlantKindInfo& plantKind(int index) { return *kKinds[static_cast<std::size_t>(index)]; }

int findPlantKind(std::string_view name) {
  for (std::size_t k = 0; k < kKinds.size(); ++k)
    if (name == kKinds[k]->name) return static_cast<int>(k);
  return -1;
}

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
    for (const PlantKindInfo* k : kKinds) out += (out.empty() ? "" : ", ") + std::string(k->name);
    return out;
  }();
  return names;
}

}  // namespace fpi
