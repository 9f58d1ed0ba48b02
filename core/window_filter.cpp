#include "core/window_filter.h"

namespace fpi {

QuadraticWindowFilter::QuadraticWindowFilter(int length) : p1_(length), p2_(length) {
  const double centre = (length + 1) / 2.0;
  const double shift = (static_cast<double>(length) * length - 1.0) / 12.0;
  for (int s = 1; s <= length; ++s) {
    const double u = s - centre;
    p1_[s - 1] = u;
    p2_[s - 1] = u * u - shift;  // orthogonal to 1 and u over the grid
  }
  norm0_ = length;
  norm1_ = p1_.squaredNorm();
  norm2_ = p2_.squaredNorm();
}

void QuadraticWindowFilter::apply(const Eigen::VectorXd& window, Eigen::VectorXd& fitted) const {
  const double c0 = window.sum() / norm0_;
  const double c1 = p1_.dot(window) / norm1_;
  const double c2 = p2_.dot(window) / norm2_;
  fitted.array() = c0 + c1 * p1_.array() + c2 * p2_.array();
}

}  // namespace fpi
