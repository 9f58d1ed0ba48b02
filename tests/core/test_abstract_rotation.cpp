#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "core/abstract_rotation.h"
#include "test_support.h"

namespace fpi {
namespace {

Eigen::VectorXd vec(const nlohmann::json& j) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i) v[static_cast<Eigen::Index>(i)] = j[i].get<double>();
  return v;
}

Eigen::VectorXd randomVector(int n, double scale, unsigned seed) {
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = scale * std::sin(12.9898 * (i + 1) * (seed + 1) + 78.233 * seed);
  return v;
}

}  // namespace

// Reference cases computed independently from docs/method.md §3. The tolerance allows for the
// order of summation in the dot products: a few ulps of the inputs, scaled by R where
// the buffer dimension enters.
TEST(AbstractRotation, MatchesReferenceCases) {
  const auto cases = nlohmann::json::parse(test::readFile(test::dataPath("rotation-cases.json")));
  ASSERT_GE(cases.size(), 4u);
  for (const auto& c : cases) {
    const Eigen::VectorXd b = vec(c["b"]), a = vec(c["a"]), expected = vec(c["result"]);
    Eigen::VectorXd x = vec(c["x"]);
    AbstractRotation rot(static_cast<int>(b.size()));
    const auto r = rot.apply(b, a, x, c["R"].get<double>(), c["lambda_a"].get<double>());
    ASSERT_TRUE(r.exists);
    const double R = c["R"].get<double>();
    EXPECT_NEAR(r.phi, c["phi"].get<double>(), 1e-12 * std::max(1.0, std::abs(c["phi"].get<double>())));
    for (Eigen::Index i = 0; i < x.size(); ++i) EXPECT_NEAR(x[i], expected[i], 1e-14 * R) << "component " << i;
  }
}

// With λa = 1 the rotation takes B exactly onto A: applied to x = b it returns a.
TEST(AbstractRotation, FullRotationMapsBOntoA) {
  for (double R : {2.0, 10.0, 1e4}) {
    for (int L : {3, 5, 10}) {
      const Eigen::VectorXd b = randomVector(L, 0.3, 1), a = randomVector(L, 0.35, 2);
      Eigen::VectorXd x = b;
      AbstractRotation rot(L);
      const auto r = rot.apply(b, a, x, R, 1.0);
      ASSERT_TRUE(r.exists);
      EXPECT_GT(r.phi, 0.0);
      EXPECT_LT((x - a).cwiseAbs().maxCoeff(), 1e-12 * R) << "R=" << R << " L=" << L;
      EXPECT_NEAR(rot.augmentedComponent(), std::sqrt(R * R - a.squaredNorm()), 1e-12 * R);
    }
  }
}

// A rotation keeps the norm of the augmented vector (= R) for every λa.
TEST(AbstractRotation, PreservesTheAugmentedNorm) {
  const int L = 6;
  const double R = 3.0;
  const Eigen::VectorXd b = randomVector(L, 0.5, 3), a = randomVector(L, 0.6, 4);
  for (double lambda : {0.0, 0.1, 0.5, 0.9, 1.0}) {
    Eigen::VectorXd x = randomVector(L, 0.7, 5);
    AbstractRotation rot(L);
    ASSERT_TRUE(rot.apply(b, a, x, R, lambda).exists);
    const double norm2 = x.squaredNorm() + rot.augmentedComponent() * rot.augmentedComponent();
    EXPECT_NEAR(norm2, R * R, 1e-12) << "lambda_a=" << lambda;
  }
}

// λa = 0 is the identity; the angle is still reported.
TEST(AbstractRotation, ZeroInterpolationLeavesXAlone) {
  const Eigen::VectorXd b = randomVector(5, 0.2, 6), a = randomVector(5, 0.25, 7);
  Eigen::VectorXd x = randomVector(5, 0.3, 8);
  const Eigen::VectorXd before = x;
  AbstractRotation rot(5);
  const auto r = rot.apply(b, a, x, 5.0, 0.0);
  ASSERT_TRUE(r.exists);
  EXPECT_GT(r.phi, 0.0);
  EXPECT_EQ(x, before);
}

// The angle between B and A is the angle of the augmented vectors.
TEST(AbstractRotation, AngleIsTheAngleOfTheAugmentedVectors) {
  const int L = 4;
  const double R = 2.5;
  const Eigen::VectorXd b = randomVector(L, 0.4, 9), a = randomVector(L, 0.45, 10);
  Eigen::VectorXd B(L + 1), A(L + 1);
  B << b, std::sqrt(R * R - b.squaredNorm());
  A << a, std::sqrt(R * R - a.squaredNorm());
  Eigen::VectorXd x = b;
  AbstractRotation rot(L);
  const auto r = rot.apply(b, a, x, R, 0.5);
  EXPECT_NEAR(r.phi, std::acos(B.dot(A) / (R * R)), 1e-10);
}

// The rotation uses series for the arctangent and the sine/cosine of small angles and the
// library above 1e-3 rad. On both sides of that threshold, and far from it, it agrees with
// the formulas of docs/method.md §3 evaluated in long double with the library's functions.
TEST(AbstractRotation, AgreesWithLongDoubleOnBothSidesOfTheSmallAngleSeries) {
  const int L = 6;
  const double R = 3.0;
  const Eigen::VectorXd b = randomVector(L, 0.4, 13), d = randomVector(L, 1.0, 14), x0 = randomVector(L, 0.5, 15);
  using LVec = Eigen::Matrix<long double, Eigen::Dynamic, 1>;
  // φ ≈ 0.665·eps here: the arctangent's series ends at φ ≈ 1e-3 (eps 1.45e-3 / 1.55e-3),
  // the sine's at λa·φ/2 = 1e-3 (eps 2.9e-3 / 3.1e-3 with λa = 1).
  for (double eps : {1e-7, 1e-4, 1.45e-3, 1.55e-3, 2.9e-3, 3.1e-3, 1e-2, 0.1}) {
    for (double lambda : {0.9, 1.0}) {
      const Eigen::VectorXd a = b + eps * d;
      Eigen::VectorXd x = x0;
      AbstractRotation rot(L);
      const auto r = rot.apply(b, a, x, R, lambda);
      ASSERT_TRUE(r.exists);

      const long double RL = R;
      auto augmented = [&](const Eigen::VectorXd& v) {
        LVec out(L + 1);
        out.head(L) = v.cast<long double>();
        out[L] = std::sqrt(RL * RL - out.head(L).squaredNorm());
        return out;
      };
      const LVec B = augmented(b), A = augmented(a), X = augmented(x0);
      const LVec e1 = B / RL;
      const long double c = e1.dot(A) / RL;
      const LVec w = A / RL - c * e1;
      const long double s = w.norm();
      const LVec e2 = w / s;
      const long double phi = std::atan2(s, c), theta = lambda * phi;
      const long double x1 = e1.dot(X), x2 = e2.dot(X);
      const LVec expected = X + (std::cos(theta) - 1) * (x1 * e1 + x2 * e2) + std::sin(theta) * (x1 * e2 - x2 * e1);

      // The double w = â − c·e1 cancels to ‖w‖ ≈ φ: ~1e-16 absolute in φ, whatever its size.
      EXPECT_NEAR(r.phi, static_cast<double>(phi), 1e-15 + 1e-14 * static_cast<double>(phi))
          << "eps=" << eps << " lambda=" << lambda;
      for (int k = 0; k < L; ++k)
        EXPECT_NEAR(x[k], static_cast<double>(expected[k]), 1e-14 * R) << "eps=" << eps << " component " << k;
    }
  }
}

TEST(AbstractRotation, EqualBuffersMakeNoRotation) {
  const Eigen::VectorXd b = randomVector(5, 0.2, 11);
  Eigen::VectorXd x = randomVector(5, 0.3, 12);
  const Eigen::VectorXd before = x;
  AbstractRotation rot(5);
  const auto r = rot.apply(b, b, x, 10.0, 0.9);
  ASSERT_TRUE(r.exists);
  EXPECT_EQ(r.phi, 0.0);
  EXPECT_EQ(x, before);
}

// ‖b‖, ‖a‖ or ‖x‖ ≥ R: no rotation exists (docs/method.md §3).
TEST(AbstractRotation, RefusesBuffersAtOrAboveR) {
  const int L = 3;
  Eigen::VectorXd small(L), big(L);
  small << 0.1, 0.2, 0.3;
  big << 3.0, 4.0, 0.0;  // norm exactly 5
  AbstractRotation rot(L);
  Eigen::VectorXd x = small;
  EXPECT_FALSE(rot.apply(big, small, x, 5.0, 0.9).exists);
  EXPECT_FALSE(rot.apply(small, big, x, 5.0, 0.9).exists);
  Eigen::VectorXd xBig = big;
  EXPECT_FALSE(rot.apply(small, small * 1.1, xBig, 5.0, 0.9).exists);
  EXPECT_TRUE(rot.apply(big, small, x, 5.0 + 1e-9, 0.9).exists);
}

}  // namespace fpi
