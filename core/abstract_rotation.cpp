#include "core/abstract_rotation.h"

#include <cmath>

namespace fpi {

AbstractRotation::AbstractRotation(int length) : w_(length + 1) {}

// SPEC.md §3 with the loops fused: the augmented vectors are never stored. With
// B = [b; B_L], A = [a; A_L], X = [x; X_L] (B_L = √(R² − ‖b‖²), …):
//   e1 = B/R, c = e1·A/R, w = A/R − c·e1, e2 = w/‖w‖, x1 = e1·X, x2 = e2·X.
// w is formed component by component (as the spec writes it) because s = ‖w‖ is tiny
// when R is large, and 1 − c² would lose it to cancellation.
AbstractRotation::Result AbstractRotation::apply(const Eigen::VectorXd& b, const Eigen::VectorXd& a,
                                                 Eigen::VectorXd& x, double R, double lambda_a) {
  const Eigen::Index L = b.size();
  const double* pb = b.data();
  const double* pa = a.data();
  double* px = x.data();
  const double R2 = R * R;
  double bb = 0, aa = 0, xx = 0, ab = 0;
  for (Eigen::Index k = 0; k < L; ++k) {
    bb += pb[k] * pb[k];
    aa += pa[k] * pa[k];
    xx += px[k] * px[k];
    ab += pa[k] * pb[k];
  }
  if (!(bb < R2) || !(aa < R2) || !(xx < R2)) return {false, 0.0};
  const double invR = 1.0 / R;
  const double BL = std::sqrt(R2 - bb), AL = std::sqrt(R2 - aa), XL = std::sqrt(R2 - xx);
  const double c = (ab + AL * BL) * invR * invR;

  // w = â − c·e1; its norm and its products with X on the way.
  double* w = w_.data();
  double ww = 0, wx = 0, bx = 0;
  for (Eigen::Index k = 0; k < L; ++k) {
    w[k] = pa[k] * invR - c * (pb[k] * invR);
    ww += w[k] * w[k];
    wx += w[k] * px[k];
    bx += pb[k] * px[k];
  }
  w[L] = AL * invR - c * (BL * invR);
  ww += w[L] * w[L];
  wx += w[L] * XL;
  augmented_ = XL;
  const double s = std::sqrt(ww);
  if (s == 0.0) return {true, 0.0};
  const double phi = std::atan2(s, c);

  const double theta = lambda_a * phi;
  const double sinHalf = std::sin(0.5 * theta), cosHalf = std::cos(0.5 * theta);
  const double cosMinusOne = -2.0 * sinHalf * sinHalf;  // accurate when θ is tiny (large R)
  const double sinTheta = 2.0 * sinHalf * cosHalf;
  const double x1 = (bx + BL * XL) * invR;  // e1·X
  const double x2 = wx / s;                 // e2·X
  // X' = X + (cos θ − 1)(x1·e1 + x2·e2) + sin θ (x1·e2 − x2·e1); the first L components.
  const double along1 = (cosMinusOne * x1 - sinTheta * x2) * invR;  // per unit of B
  const double along2 = (cosMinusOne * x2 + sinTheta * x1) / s;     // per unit of w
  for (Eigen::Index k = 0; k < L; ++k) px[k] += along1 * pb[k] + along2 * w[k];
  augmented_ = XL + along1 * BL + along2 * w[L];
  return {true, phi};
}

}  // namespace fpi
