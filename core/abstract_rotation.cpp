#include "core/abstract_rotation.h"

#include <cmath>

namespace fpi {

AbstractRotation::AbstractRotation(int length) : e1_(length + 1), e2_(length + 1), X_(length + 1) {}

AbstractRotation::Result AbstractRotation::apply(const Eigen::VectorXd& b, const Eigen::VectorXd& a,
                                                 Eigen::VectorXd& x, double R, double lambda_a) {
  const auto L = b.size();
  const double R2 = R * R;
  const double bb = b.squaredNorm(), aa = a.squaredNorm(), xx = x.squaredNorm();
  if (!(bb < R2) || !(aa < R2) || !(xx < R2)) return {false, 0.0};

  // e1 = B/R and (in e2_ for now) â = A/R, each with the buffer dimension appended.
  e1_.head(L) = b / R;
  e1_[L] = std::sqrt(R2 - bb) / R;
  e2_.head(L) = a / R;
  e2_[L] = std::sqrt(R2 - aa) / R;
  const double c = e1_.dot(e2_);
  e2_ -= c * e1_;  // w = â − c·e1
  const double s = e2_.norm();
  if (s == 0.0) {
    augmented_ = std::sqrt(R2 - xx);
    return {true, 0.0};
  }
  const double phi = std::atan2(s, c);
  e2_ /= s;

  X_.head(L) = x;
  X_[L] = std::sqrt(R2 - xx);
  const double theta = lambda_a * phi;
  const double sinHalf = std::sin(0.5 * theta);
  const double cosMinusOne = -2.0 * sinHalf * sinHalf;  // accurate when θ is tiny (large R)
  const double sinTheta = std::sin(theta);
  const double x1 = e1_.dot(X_), x2 = e2_.dot(X_);
  // X' = X + (cos θ − 1)(x1·e1 + x2·e2) + sin θ (x1·e2 − x2·e1), first L components kept.
  const double along1 = cosMinusOne * x1 - sinTheta * x2, along2 = cosMinusOne * x2 + sinTheta * x1;
  x += along1 * e1_.head(L) + along2 * e2_.head(L);
  augmented_ = X_[L] + along1 * e1_[L] + along2 * e2_[L];
  return {true, phi};
}

}  // namespace fpi
