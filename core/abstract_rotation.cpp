#include "core/abstract_rotation.h"

namespace fpi {

AbstractRotation::AbstractRotation(int length) : w_(length + 1) {}

}  // namespace fpi
