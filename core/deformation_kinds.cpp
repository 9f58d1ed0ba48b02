#include "core/deformation_kinds.h"

#include <string>

namespace fpi {
namespace {

// DeformationKind names the paper's two where the list has them.
constexpr bool named() {
  return std::string_view(DeformationKinds::infos[static_cast<std::size_t>(DeformationKind::AbstractRotation)]->name) ==
             "abstract-rotation" &&
         std::string_view(DeformationKinds::infos[static_cast<std::size_t>(DeformationKind::Rfpt)]->name) == "rfpt";
}
static_assert(named(), "DeformationKinds keeps the rotation and RFPT where DeformationKind names them");

}  // namespace

int deformationCount() { return static_cast<int>(DeformationKinds::size); }

const DeformationInfo& deformationInfo(DeformationKind kind) {
  return *DeformationKinds::infos[static_cast<std::size_t>(kind)];
}

std::string_view toString(DeformationKind d) { return deformationInfo(d).name; }

}  // namespace fpi
