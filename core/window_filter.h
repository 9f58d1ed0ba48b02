#pragma once
// The quadratic least-squares window filter (seed eq. 3): fits p(s) = a0 + a1·s + a2·s²
// to the buffer points (s, W[s]), s = 1…L, and returns the fitted buffer F[s] = p(s).
//
// The fit is computed in the discrete orthogonal polynomial basis of the points
// (1, u, u² − (L²−1)/12 with u = s − (L+1)/2), which is exact, well conditioned for any
// L, and O(L) per call instead of the O(L²) product with the hat matrix.

#include <Eigen/Core>

#include "core/numbers.h"

namespace fpi {

// What a cycle needs of the filter of length L: the basis polynomials at s = 1…L and the
// inverse norms of the basis.
struct FilterBasis {
  int L;
  const double* p1;
  const double* p2;
  double invNorm0, invNorm1, invNorm2;
};

// The fitted quadratic in the orthogonal basis: p = c0 + c1·p1 + c2·p2.
template <class N>
struct FitOf {
  typename N::T c0, c1, c2;
};

// Fits the L points window[0 … L−1] (laid out as in lanes.h). No allocation.
template <class N>
inline FitOf<N> fitWindow(const FilterBasis& f, const typename N::T* w) {
  using T = typename N::T;
  const Eigen::Index L = f.L;
  const Eigen::Index paired = lanes::pairedLength(L);
  const double* p1 = f.p1;
  const double* p2 = f.p2;
  typename N::Pair m0 = N::zero2(), m1 = N::zero2(), m2 = N::zero2();  // projections on 1, p1, p2
  for (Eigen::Index k = 0; k < paired; k += 2) {
    const typename N::Pair vw = N::load2(w + k);
    m0 += vw;
    m1 += N::basis2(p1 + k) * vw;
    m2 += N::basis2(p2 + k) * vw;
  }
  T s0 = N::sum2(m0), s1 = N::sum2(m1), s2 = N::sum2(m2);
  lanes::forEachSingle(L, [&](Eigen::Index k) {
    s0 += w[k];
    s1 += p1[k] * w[k];
    s2 += p2[k] * w[k];
  });
  return {s0 * f.invNorm0, s1 * f.invNorm1, s2 * f.invNorm2};
}

// fitted[k] = p(k + 1) for k = 0 … L−1 and, when `shifted` is not null, the same values
// one place towards the past, shifted[k] = fitted[k + 1] for k = 0 … L−2 (copied in
// registers, so bit for bit). Both are laid out as in lanes.h. No allocation.
template <class N>
inline void evaluateFit(const FilterBasis& f, FitOf<N> fit, typename N::T* fitted, typename N::T* shifted) {
  using T = typename N::T;
  using Pair = typename N::Pair;
  const Eigen::Index L = f.L;
  const Eigen::Index paired = lanes::pairedLength(L);
  const double* p1 = f.p1;
  const double* p2 = f.p2;
  const auto pairAt = [&](Eigen::Index k) -> Pair { return fit.c0 + fit.c1 * N::basis2(p1 + k) + fit.c2 * N::basis2(p2 + k); };
  const auto single = [&](Eigen::Index k) -> T { return fit.c0 + fit.c1 * p1[k] + fit.c2 * p2[k]; };
  const T first = single(paired);  // the first single component, then the last
  const T last = single(L - 1);
  if (paired > 0) {
    Pair current = pairAt(0);
    for (Eigen::Index k = 0; k < paired; k += 2) {
      N::store2(fitted + k, current);
      const Pair next = k + 2 < paired ? pairAt(k + 2) : N::pairOf(first, N::splat(0.0));
      if (shifted) N::store2(shifted + k, N::pairOf(N::hi(current), N::lo(next)));
      current = next;
    }
  }
  fitted[paired] = first;
  if (L - paired == 2) {
    fitted[L - 1] = last;
    if (shifted) shifted[paired] = last;
  }
}

class QuadraticWindowFilter {
 public:
  explicit QuadraticWindowFilter(int length);

  int length() const { return static_cast<int>(p1_.size()); }

  using Fit = FitOf<ScalarNumbers>;

  // Fits the L points window[0 … L−1]. No allocation.
  Fit fit(const double* window) const { return fitWindow<ScalarNumbers>(basis(), window); }

  // fitted[k] = p(k + 1) for k = 0 … L−1 and, when `shifted` is not null, the same values
  // one place towards the past, shifted[k] = fitted[k + 1] for k = 0 … L−2 (copied in
  // registers, so bit for bit). Both are laid out as in lanes.h. No allocation.
  void evaluate(Fit fit, double* fitted, double* shifted = nullptr) const {
    evaluateFit<ScalarNumbers>(basis(), fit, fitted, shifted);
  }

  FilterBasis basis() const {
    return {static_cast<int>(p1_.size()), p1_.data(), p2_.data(), invNorm0_, invNorm1_, invNorm2_};
  }

  // The basis polynomials at s = 1…L and the inverse norms of the basis (the lockstep sweep
  // runs this filter on its own layout, with the same numbers).
  const Eigen::VectorXd& basis1() const { return p1_; }
  const Eigen::VectorXd& basis2() const { return p2_; }
  double invNorm0() const { return invNorm0_; }
  double invNorm1() const { return invNorm1_; }
  double invNorm2() const { return invNorm2_; }

  // fitted = H·window; both of size L.
  void apply(const Eigen::VectorXd& window, Eigen::VectorXd& fitted) const;

 private:
  Eigen::VectorXd p1_, p2_;  // the basis polynomials at s = 1…L
  double invNorm0_, invNorm1_, invNorm2_;
};

}  // namespace fpi
