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

  // fitted = H·window; both of size L. No allocation.
  void apply(const Eigen::VectorXd& window, Eigen::VectorXd& fitted) const;

 private:
  Eigen::VectorXd p1_, p2_;  // the basis polynomials at s = 1…L
  double norm0_, norm1_, norm2_;
};

}  // namespace fpi
