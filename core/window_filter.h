#pragma once
// The quadratic least-squares window filter (seed eq. 3): fits p(s) = a0 + a1·s + a2·s²
// to the buffer points (s, W[s]), s = 1…L, and returns the fitted buffer F[s] = p(s).
//
// The fit is computed in the discrete orthogonal polynomial basis of the points
// (1, u, u² − (L²−1)/12 with u = s − (L+1)/2), which is exact, well conditioned for any
// L, and O(L) per call instead of the O(L²) product with the hat matrix.

#include <Eigen/Core>

namespace fpi {

class QuadraticWindowFilter {
 public:
  explicit QuadraticWindowFilter(int length);

  int length() const { return static_cast<int>(p1_.size()); }

  // The fitted quadratic in the orthogonal basis: p = c0 + c1·p1 + c2·p2.
  struct Fit {
    double c0, c1, c2;
  };

  // Fits the L points window[0 … L−1]. No allocation.
  Fit fit(const double* window) const;

  // fitted[k] = p(k + 1) for k = 0 … L−1 and, when `shifted` is not null, the same values
  // one place towards the past, shifted[k] = fitted[k + 1] for k = 0 … L−2 (copied in
  // registers, so bit for bit). Both are laid out as in lanes.h. No allocation.
  void evaluate(Fit fit, double* fitted, double* shifted = nullptr) const;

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
