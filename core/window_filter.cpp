#include "core/window_filter.h"

#include "core/lanes.h"

namespace fpi {

using lanes::ConstPairMap;
using lanes::Pair;
using lanes::PairMap;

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

QuadraticWindowFilter::Fit QuadraticWindowFilter::fit(const double* w) const {
  const Eigen::Index L = p1_.size();
  const Eigen::Index paired = lanes::pairedLength(L);
  const double* p1 = p1_.data();
  const double* p2 = p2_.data();
  Pair m0 = Pair::Zero(), m1 = Pair::Zero(), m2 = Pair::Zero();  // projections on 1, p1, p2
  for (Eigen::Index k = 0; k < paired; k += 2) {
    const ConstPairMap vw(w + k);
    m0 += vw;
    m1 += ConstPairMap(p1 + k) * vw;
    m2 += ConstPairMap(p2 + k) * vw;
  }
  double s0 = m0[0] + m0[1], s1 = m1[0] + m1[1], s2 = m2[0] + m2[1];
  lanes::forEachSingle(L, [&](Eigen::Index k) {
    s0 += w[k];
    s1 += p1[k] * w[k];
    s2 += p2[k] * w[k];
  });
  return {s0 * invNorm0_, s1 * invNorm1_, s2 * invNorm2_};
}

void QuadraticWindowFilter::evaluate(Fit f, double* fitted, double* shifted) const {
  const Eigen::Index L = p1_.size();
  const Eigen::Index paired = lanes::pairedLength(L);
  const double* p1 = p1_.data();
  const double* p2 = p2_.data();
  const auto pairAt = [&](Eigen::Index k) -> Pair { return f.c0 + f.c1 * ConstPairMap(p1 + k) + f.c2 * ConstPairMap(p2 + k); };
  const auto single = [&](Eigen::Index k) { return f.c0 + f.c1 * p1[k] + f.c2 * p2[k]; };
  const double first = single(paired);  // the first single component, then the last
  const double last = single(L - 1);
  if (paired > 0) {
    Pair current = pairAt(0);
    for (Eigen::Index k = 0; k < paired; k += 2) {
      PairMap(fitted + k) = current;
      const Pair next = k + 2 < paired ? pairAt(k + 2) : Pair(first, 0.0);
      if (shifted) PairMap(shifted + k) = Pair(current[1], next[0]);
      current = next;
    }
  }
  fitted[paired] = first;
  if (L - paired == 2) {
    fitted[L - 1] = last;
    if (shifted) shifted[paired] = last;
  }
}

void QuadraticWindowFilter::apply(const Eigen::VectorXd& window, Eigen::VectorXd& fitted) const {
  evaluate(fit(window.data()), fitted.data());
}

}  // namespace fpi
