#pragma once
// The abstract rotation Rot(b → a; R, λa) of docs/method.md §3: the generalised Rodrigues
// formula with one extra "buffer dimension" that makes ‖B‖ = ‖A‖ = R, so that the
// observed buffer b can be rotated onto the desired buffer a. The same rotation, scaled
// to the angle λa·φ, is applied to the deformed buffer x. O(L), no (L+1)×(L+1) matrix.

#include <Eigen/Core>

#include "core/lanes.h"
#include "core/numbers.h"

namespace fpi {

template <class N>
struct RotationOf {
  typename N::Mask failed;    // ‖b‖, ‖a‖ or ‖x‖ ≥ R: no rotation exists
  typename N::T phi;          // the angle between B and A (0 when no rotation was made)
  typename N::T augmented;    // the buffer-dimension component of the rotated X'
};

// docs/method.md §3 with the loops fused: the augmented vectors are never stored. With
// B = [b; B_L], A = [a; A_L], X = [x; X_L] (B_L = √(R² − ‖b‖²), …):
//   e1 = B/R, c = e1·A/R, w = A/R − c·e1, e2 = w/‖w‖, x1 = e1·X, x2 = e2·X.
// w is formed component by component (as the method writes it) because s = ‖w‖ is tiny
// when R is large, and 1 − c² would lose it to cancellation. x ← the first L components
// of the rotated X; w (L + 1 components) is scratch. Where `early` (the buffer does not
// hold L real samples yet) x ← a and nothing fails. No allocation.
template <class N>
inline RotationOf<N> rotate(const typename N::T* b, const typename N::T* a, typename N::T* x, typename N::T* w,
                            Eigen::Index L, typename N::T R, typename N::T lambda_a, typename N::Mask early) {
  using T = typename N::T;
  using Mask = typename N::Mask;
  using Pair = typename N::Pair;
  const Eigen::Index paired = lanes::pairedLength(L);
  const T R2 = R * R;
  Pair bb = N::zero2(), aa = N::zero2(), xx = N::zero2(), ab = N::zero2(), bx = N::zero2();
  for (Eigen::Index k = 0; k < paired; k += 2) {
    const Pair vb = N::load2(b + k), va = N::load2(a + k), vx = N::load2(x + k);
    bb += vb * vb;
    aa += va * va;
    xx += vx * vx;
    ab += va * vb;
    bx += vb * vx;
  }
  T bbSum = N::sum2(bb), aaSum = N::sum2(aa), xxSum = N::sum2(xx), abSum = N::sum2(ab), bxSum = N::sum2(bx);
  lanes::forEachSingle(L, [&](Eigen::Index k) {
    bbSum += b[k] * b[k];
    aaSum += a[k] * a[k];
    xxSum += x[k] * x[k];
    abSum += a[k] * b[k];
    bxSum += b[k] * x[k];
  });
  const Mask failed = (!early) & !((bbSum < R2) & (aaSum < R2) & (xxSum < R2));
  if (N::all(failed)) return {failed, N::splat(0.0), N::splat(0.0)};
  const T invR = 1.0 / R;
  const T BL = N::sqrt(R2 - bbSum), AL = N::sqrt(R2 - aaSum), XL = N::sqrt(R2 - xxSum);
  const T c = (abSum + AL * BL) * invR * invR;

  // w = â − c·e1; its norm and its product with X on the way.
  Pair ww = N::zero2(), wx = N::zero2();
  for (Eigen::Index k = 0; k < paired; k += 2) {
    const Pair vb = N::load2(b + k), va = N::load2(a + k), vx = N::load2(x + k);
    const Pair vw = va * invR - c * (vb * invR);
    N::store2(w + k, vw);
    ww += vw * vw;
    wx += vw * vx;
  }
  T wwSum = N::sum2(ww), wxSum = N::sum2(wx);
  lanes::forEachSingle(L, [&](Eigen::Index k) {
    w[k] = a[k] * invR - c * (b[k] * invR);
    wwSum += w[k] * w[k];
    wxSum += w[k] * x[k];
  });
  w[L] = AL * invR - c * (BL * invR);
  const T s = N::sqrt(wwSum + w[L] * w[L]);
  const Mask rotates = (!early) & (s != 0.0);
  if (!N::any(rotates)) {
    if constexpr (N::kLanes > 1)
      if (N::any(early))
        for (Eigen::Index k = 0; k < L; ++k) x[k] = N::select(early, a[k], x[k]);
    return {failed, N::splat(0.0), XL};
  }

  // φ = atan2(s, c) for s ≥ 0. With R much larger than the buffers (the usual case) the
  // angle is tiny, and the series t − t³/3 + t⁵/5 of atan(t), t = s/c < 1e-3, is exact to
  // far below an ulp (the first omitted term is t⁷/7 < 1.5e-19·t); otherwise the library's.
  const Mask series = (c > 0.0) & (s < 1e-3 * c);
  const T t = s / c, t2 = t * t;
  T phi = t * (1.0 - t2 * (1.0 / 3.0 - t2 * 0.2));
  if (N::any(rotates & !series)) phi = N::atan2Where(rotates & !series, s, c, phi);

  // sin h and cos h of h = θ/2 = 0.5·λa·φ; for |h| < 1e-3 by their series, exact to far
  // below an ulp (the first omitted terms are h⁷/5040 and h⁶/720 < 1.4e-21), otherwise
  // by the library.
  const T h = 0.5 * lambda_a * phi;
  const T h2 = h * h;
  T sinHalf = h * (1.0 - h2 * (1.0 / 6.0 - h2 * (1.0 / 120.0)));
  T cosHalf = 1.0 - h2 * (0.5 - h2 * (1.0 / 24.0));
  const Mask small = N::abs(h) < 1e-3;
  if (N::any(rotates & !small)) N::sinCosWhere(rotates & !small, h, sinHalf, cosHalf);

  const T cosMinusOne = -2.0 * sinHalf * sinHalf;  // accurate when θ is tiny (large R)
  const T sinTheta = 2.0 * sinHalf * cosHalf;
  const T invS = 1.0 / s;
  const T x1 = (bxSum + BL * XL) * invR;    // e1·X
  const T x2 = (wxSum + w[L] * XL) * invS;  // e2·X
  // X' = X + (cos θ − 1)(x1·e1 + x2·e2) + sin θ (x1·e2 − x2·e1); the first L components.
  const T along1 = (cosMinusOne * x1 - sinTheta * x2) * invR;  // per unit of B
  const T along2 = (cosMinusOne * x2 + sinTheta * x1) * invS;  // per unit of w
  if constexpr (N::kLanes == 1) {
    for (Eigen::Index k = 0; k < paired; k += 2)
      N::store2(x + k, N::load2(x + k) + (along1 * N::load2(b + k) + along2 * N::load2(w + k)));
    lanes::forEachSingle(L, [&](Eigen::Index k) { x[k] += along1 * b[k] + along2 * w[k]; });
  } else {
    for (Eigen::Index k = 0; k < L; ++k) {
      const T xk = x[k];
      x[k] = N::select(early, a[k], N::select(rotates, xk + (along1 * b[k] + along2 * w[k]), xk));
    }
  }
  return {failed, N::select(rotates, phi, N::splat(0.0)), N::select(rotates, XL + along1 * BL + along2 * w[L], XL)};
}

class AbstractRotation {
 public:
  explicit AbstractRotation(int length);

  struct Result {
    bool exists;  // false when ‖b‖, ‖a‖ or ‖x‖ ≥ R
    double phi;   // the angle between B and A (0 when no rotation was made)
  };

  // x ← first L components of the rotated X. No allocation.
  Result apply(const Eigen::VectorXd& b, const Eigen::VectorXd& a, Eigen::VectorXd& x, double R, double lambda_a) {
    const RotationOf<ScalarNumbers> r =
        rotate<ScalarNumbers>(b.data(), a.data(), x.data(), w_.data(), b.size(), R, lambda_a, false);
    if (r.failed) return {false, 0.0};
    augmented_ = r.augmented;
    return {true, r.phi};
  }

  // The buffer-dimension component of the last rotated X' (dropped from x).
  double augmentedComponent() const { return augmented_; }

 private:
  Eigen::VectorXd w_;  // w = â − c·e1, of size L+1 (e2 = w/‖w‖)
  double augmented_ = 0.0;
};

}  // namespace fpi
