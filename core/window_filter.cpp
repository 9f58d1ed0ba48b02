#include "core/window_filter.h"

#include "core/lanes.h"

namespace fpi {

QuadraticWindowFilter::QuadraticWindowFilter(int length) : p1_(length), p2_(length) {
  const double centre = (length + 1) / 2.0;
  const double shift = (static_cast<double>(length) * length - 1.0) / 12.0;
  for (int s = 1; s <= length; ++s) {
    const double u = s - centre;
    p1_[s - 1] = u;
    p2_[s - 1] = u * u - shift;  // orthogonal to 1 and u over the grid
  }
  invNorm0_ = 1.0 / length;
  invNorm1_ = 1.0 / p1_.squaredNorm();
  invNorm2_ = 1.0 / p2_.squaredNorm();
}

void QuadraticWindowFilter::apply(const Eigen::VectorXd& window, Eigen::VectorXd& fitted) const {
  evaluate(fit(window.data()), fitted.data());
}

}  // namespace fpi
