#include "core/disturbance.h"

namespace fpi {

double disturbanceSum(const std::vector<Disturbance>& terms, double t) { return disturbanceAt(terms, t); }

}  // namespace fpi
