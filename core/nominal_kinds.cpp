#include "core/nominal_kinds.h"

namespace fpi {

int nominalKindCount() { return NominalKinds::size; }
const NominalKindInfo& nominalKind(int index) { return *NominalKinds::infos[static_cast<std::size_t>(index)]; }

int findNominalKind(std::string_view name) {
  for (std::size_t k = 0; k < NominalKinds::infos.size(); ++k)
    if (name == NominalKinds::infos[k]->name) return static_cast<int>(k);
  return -1;
}

}  // namespace fpi
