#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Dense>

#include "core/window_filter.h"

namespace fpi {

// Any quadratic is its own least-squares quadratic fit.
TEST(QuadraticWindowFilter, ReproducesAQuadraticExactly) {
  for (int L : {3, 4, 5, 10, 25, 50, 200}) {
    QuadraticWindowFilter f(L);
    Eigen::VectorXd w(L), out(L);
    for (int s = 1; s <= L; ++s) w[s - 1] = 0.3 - 1.7 * s + 0.05 * s * s;
    f.apply(w, out);
    const double scale = w.cwiseAbs().maxCoeff();
    for (int s = 0; s < L; ++s) EXPECT_NEAR(out[s], w[s], 1e-13 * scale) << "L=" << L << " s=" << s + 1;
  }
}

// The filter equals the hat matrix H = S (SᵀS)⁻¹ Sᵀ of the design matrix S = [1 s s²].
TEST(QuadraticWindowFilter, EqualsTheHatMatrixProduct) {
  for (int L : {3, 5, 8, 13}) {
    Eigen::MatrixXd S(L, 3);
    for (int s = 1; s <= L; ++s) S.row(s - 1) << 1.0, s, double(s) * s;
    const Eigen::MatrixXd H = S * (S.transpose() * S).inverse() * S.transpose();
    Eigen::VectorXd w(L), out(L);
    for (int s = 0; s < L; ++s) w[s] = std::sin(1.3 * s) + 0.1 * s * s * s;
    QuadraticWindowFilter(L).apply(w, out);
    EXPECT_LT((out - H * w).cwiseAbs().maxCoeff(), 1e-11) << "L=" << L;
  }
}

// L = 3 means no smoothing: three points determine the quadratic.
TEST(QuadraticWindowFilter, LengthThreeIsTheIdentity) {
  Eigen::VectorXd w(3), out(3);
  w << 0.7, -2.5, 9.25;
  QuadraticWindowFilter(3).apply(w, out);
  EXPECT_LT((out - w).cwiseAbs().maxCoeff(), 1e-14);
}

// A step [0 … 0 1] of L = 5: the last fitted point is the hat matrix entry H[5,5] = 31/35.
TEST(QuadraticWindowFilter, LastPointWeightForLengthFive) {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(5), out(5);
  w[4] = 1.0;
  QuadraticWindowFilter(5).apply(w, out);
  EXPECT_NEAR(out[4], 31.0 / 35.0, 1e-15);
}

// The shifted buffer the controller uses as the start of D_i is the fitted buffer moved
// one place towards the past, bit for bit, for even and odd L (lanes.h splits them
// differently); the fitted buffer is the same whether the shifted one is asked for or not.
TEST(QuadraticWindowFilter, ShiftedBufferIsTheFittedBufferMovedOnePlace) {
  for (int L = 3; L <= 14; ++L) {
    QuadraticWindowFilter f(L);
    Eigen::VectorXd w(L), fitted(L), alone(L), shifted = Eigen::VectorXd::Constant(L, -7.0);
    for (int s = 0; s < L; ++s) w[s] = std::cos(0.7 * s) + 0.01 * s * s;
    const auto fit = f.fit(w.data());
    f.evaluate(fit, fitted.data(), shifted.data());
    f.evaluate(fit, alone.data());
    EXPECT_EQ(fitted, alone) << "L=" << L;
    for (int k = 0; k + 1 < L; ++k) EXPECT_EQ(shifted[k], fitted[k + 1]) << "L=" << L << " k=" << k;
    EXPECT_EQ(shifted[L - 1], -7.0) << "the last place is the controller's: L=" << L;
  }
}

}  // namespace fpi
