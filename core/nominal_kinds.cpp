#include "core/nominal_kinds.h"

namespace fpi {

int nominalKindCount() { return static_cast<int>(NominalKinds::size); }
const NominalKindInfo& nominalKind(int index) { return *NominalKinds::infos[static_cast<std::size_t>(index)]; }
int findNominalKind(std::string_view name) { return NominalKinds::find(name); }

}  // namespace fpi
