#include "core/abstract_rotation.h"

#include <cmath>

#include "core/lanes.h"

namespace fpi {

namespace {

using lanes::ConstPairMap;
using lanes::Pair;
using lanes::PairMap;

// atan2(s, c) for s ≥ 0. With R much larger than the buffers (the usual case) the angle is
// tiny, and the series t − t³/3 + t⁵/5 of atan(t), t = s/c < 1e-3, is exact to far below
// an ulp (the first omitted term is t⁷/7 < 1.5e-19·t); otherwise the library's atan2.
double angleOf(double s, double c) {
  if (c > 0.0 && s < 1e-3 * c) {
    const double t = s / c, t2 = t * t;
    return t * (1.0 - t2 * (1.0 / 3.0 - t2 * 0.2));
  }
  return std::atan2(s, c);
}

// sin h and cos h; for |h| < 1e-3 by their series, exact to far below an ulp (the first
// omitted terms are h⁷/5040 and h⁶/720 < 1.4e-21), otherwise by the library.
void sinCos(double h, double& sinH, double& cosH) {
  if (std::abs(h) < 1e-3) {
    const double h2 = h * h;
    sinH = h * (1.0 - h2 * (1.0 / 6.0 - h2 * (1.0 / 120.0)));
    cosH = 1.0 - h2 * (0.5 - h2 * (1.0 / 24.0));
    return;
  }
  sinH = std::sin(h);
  cosH = std::cos(h);
}

}  // namespace

AbstractRotation::AbstractRotation(int length) : w_(length + 1) {}

// docs/method.md §3 with the loops fused: the augmented vectors are never stored. With
// B = [b; B_L], A = [a; A_L], X = [x; X_L] (B_L = √(R² − ‖b‖²), …):
//   e1 = B/R, c = e1·A/R, w = A/R − c·e1, e2 = w/‖w‖, x1 = e1·X, x2 = e2·X.
// w is formed component by component (as the spec writes it) because s = ‖w‖ is tiny
// when R is large, and 1 − c² would lose it to cancellation.
AbstractRotation::Result AbstractRotation::apply(const Eigen::VectorXd& b, const Eigen::VectorXd& a,
                                                 Eigen::VectorXd& x, double R, double lambda_a) {
  const Eigen::Index L = b.size();
  const Eigen::Index paired = lanes::pairedLength(L);
  const double* pb = b.data();
  const double* pa = a.data();
  double* px = x.data();
  const double R2 = R * R;
  Pair bb = Pair::Zero(), aa = Pair::Zero(), xx = Pair::Zero(), ab = Pair::Zero(), bx = Pair::Zero();
  for (Eigen::Index k = 0; k < paired; k += 2) {
    const ConstPairMap vb(pb + k), va(pa + k), vx(px + k);
    bb += vb * vb;
    aa += va * va;
    xx += vx * vx;
    ab += va * vb;
    bx += vb * vx;
  }
  double bbSum = bb[0] + bb[1], aaSum = aa[0] + aa[1], xxSum = xx[0] + xx[1], abSum = ab[0] + ab[1],
         bxSum = bx[0] + bx[1];
  lanes::forEachSingle(L, [&](Eigen::Index k) {
    bbSum += pb[k] * pb[k];
    aaSum += pa[k] * pa[k];
    xxSum += px[k] * px[k];
    abSum += pa[k] * pb[k];
    bxSum += pb[k] * px[k];
  });
  if (!(bbSum < R2) || !(aaSum < R2) || !(xxSum < R2)) return {false, 0.0};
  const double invR = 1.0 / R;
  const double BL = std::sqrt(R2 - bbSum), AL = std::sqrt(R2 - aaSum), XL = std::sqrt(R2 - xxSum);
  const double c = (abSum + AL * BL) * invR * invR;

  // w = â − c·e1; its norm and its product with X on the way.
  double* w = w_.data();
  Pair ww = Pair::Zero(), wx = Pair::Zero();
  for (Eigen::Index k = 0; k < paired; k += 2) {
    const ConstPairMap vb(pb + k), va(pa + k), vx(px + k);
    const Pair vw = va * invR - c * (vb * invR);
    PairMap(w + k) = vw;
    ww += vw * vw;
    wx += vw * vx;
  }
  double wwSum = ww[0] + ww[1], wxSum = wx[0] + wx[1];
  lanes::forEachSingle(L, [&](Eigen::Index k) {
    w[k] = pa[k] * invR - c * (pb[k] * invR);
    wwSum += w[k] * w[k];
    wxSum += w[k] * px[k];
  });
  w[L] = AL * invR - c * (BL * invR);
  augmented_ = XL;
  const double s = std::sqrt(wwSum + w[L] * w[L]);
  if (s == 0.0) return {true, 0.0};
  const double phi = angleOf(s, c);

  double sinHalf, cosHalf;
  sinCos(0.5 * lambda_a * phi, sinHalf, cosHalf);
  const double cosMinusOne = -2.0 * sinHalf * sinHalf;  // accurate when θ is tiny (large R)
  const double sinTheta = 2.0 * sinHalf * cosHalf;
  const double invS = 1.0 / s;
  const double x1 = (bxSum + BL * XL) * invR;    // e1·X
  const double x2 = (wxSum + w[L] * XL) * invS;  // e2·X
  // X' = X + (cos θ − 1)(x1·e1 + x2·e2) + sin θ (x1·e2 − x2·e1); the first L components.
  const double along1 = (cosMinusOne * x1 - sinTheta * x2) * invR;  // per unit of B
  const double along2 = (cosMinusOne * x2 + sinTheta * x1) * invS;  // per unit of w
  for (Eigen::Index k = 0; k < paired; k += 2)
    PairMap(px + k) += along1 * ConstPairMap(pb + k) + along2 * ConstPairMap(w + k);
  lanes::forEachSingle(L, [&](Eigen::Index k) { px[k] += along1 * pb[k] + along2 * w[k]; });
  augmented_ = XL + along1 * BL + along2 * w[L];
  return {true, phi};
}

}  // namespace fpi
