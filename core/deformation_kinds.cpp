#include "core/deformation_kinds.h"

namespace fpi {
namespace {

// The list's infos are in the order of DeformationKind: the kind's value is its index.
constexpr bool inOrder() {
  for (std::size_t k = 0; k < DeformationKinds::infos.size(); ++k)
    if (static_cast<std::size_t>(DeformationKinds::infos[k].kind) != k) return false;
  return true;
}
static_assert(inOrder(), "DeformationKinds lists the deformations in the order of DeformationKind");

}  // namespace

int deformationCount() { return DeformationKinds::size; }

const DeformationInfo& deformationInfo(DeformationKind kind) {
  return DeformationKinds::infos[static_cast<std::size_t>(kind)];
}

std::string_view toString(DeformationKind d) { return deformationInfo(d).name; }

}  // namespace fpi
