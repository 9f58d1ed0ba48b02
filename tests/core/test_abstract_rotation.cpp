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

// Reference cases computed independently from SPEC.md §3. The tolerance allows for the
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

// ‖b‖, ‖a‖ or ‖x‖ ≥ R: no rotation exists (SPEC.md §3).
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
