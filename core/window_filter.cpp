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
  const Eigen::Index L = window.size();
  const double* w = window.data();
  const double* p1 = p1_.data();
  const double* p2 = p2_.data();
  double m0 = 0, m1 = 0, m2 = 0;  // the projections on the three basis polynomials
  for (Eigen::Index k = 0; k < L; ++k) {
    m0 += w[k];
    m1 += p1[k] * w[k];
    m2 += p2[k] * w[k];
  }
  const double c0 = m0 / norm0_, c1 = m1 / norm1_, c2 = m2 / norm2_;
  double* f = fitted.data();
  for (Eigen::Index k = 0; k < L; ++k) f[k] = c0 + c1 * p1[k] + c2 * p2[k];
}

}  // namespace fpi
