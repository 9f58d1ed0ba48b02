#pragma once
// The abstract rotation Rot(b → a; R, λa) of docs/method.md §3: the generalised Rodrigues
// formula with one extra "buffer dimension" that makes ‖B‖ = ‖A‖ = R, so that the
// observed buffer b can be rotated onto the desired buffer a. The same rotation, scaled
// to the angle λa·φ, is applied to the deformed buffer x. O(L), no (L+1)×(L+1) matrix.

#include <Eigen/Core>

namespace fpi {

class AbstractRotation {
 public:
  explicit AbstractRotation(int length);

  struct Result {
    bool exists;  // false when ‖b‖, ‖a‖ or ‖x‖ ≥ R
    double phi;   // the angle between B and A (0 when no rotation was made)
  };

  // x ← first L components of the rotated X. No allocation.
  Result apply(const Eigen::VectorXd& b, const Eigen::VectorXd& a, Eigen::VectorXd& x, double R, double lambda_a);

  // The buffer-dimension component of the last rotated X' (dropped from x).
  double augmentedComponent() const { return augmented_; }

 private:
  Eigen::VectorXd w_;  // w = â − c·e1, of size L+1 (e2 = w/‖w‖)
  double augmented_ = 0.0;
};

}  // namespace fpi
