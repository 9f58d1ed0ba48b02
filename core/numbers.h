#pragma once
// The number type of the control cycle. The cycle (window_filter.h, kinematic_block.h,
// abstract_rotation.h, rotation_deformation.h, rfpt_deformation.h, delayed_plant.h,
// controller.h and the plant kinds) is written once, as templates on a policy N that
// names the number type T and what the cycle does with it; one run instantiates it with
// ScalarNumbers below, the lockstep sweep with a pack of lanes (core/lane_numbers.h), one
// run per lane. Both compute the same operations in the same order, so every lane gives
// the single run's bits.
//
// A policy N provides
//   T, Mask, Index          a number, a truth value per lane, a cycle index per lane
//   kLanes                  runs per T
//   splat(x)                x in every lane; set(t, lane, x), get(t, lane) one lane
//   noLanes()               the mask that is false in every lane
//   any(m), all(m)          whether any lane / every lane of m is true
//   select(m, a, b)         a where m, b elsewhere
//   sqrt, abs               exact in every lane
//   sin, tanh, atan2Where, sinCosWhere   the library's functions, called per lane
//   isZero(i), less(i, n), real(i)       the cycle index: i = 0, i < n, i as a double
//   Pair, zero2, load2, store2, basis2, pairOf, lo, hi, sum2
//                           two components of a buffer, in the split of core/lanes.h
// The comparisons of numbers (<, ==, !=) and the arithmetic operators are T's own.

#include <cmath>
#include <cstdint>

#include <Eigen/Core>

#include "core/lanes.h"

namespace fpi {

struct ScalarNumbers {
  using T = double;
  using Mask = bool;
  using Index = std::int64_t;
  static constexpr int kLanes = 1;

  static T splat(double x) { return x; }
  static void set(T& t, int /*lane*/, double x) { t = x; }
  static double get(T t, int /*lane*/) { return t; }
  static bool noLanes() { return false; }
  static bool any(bool m) { return m; }
  static bool all(bool m) { return m; }
  static T select(bool m, T a, T b) { return m ? a : b; }
  static T sqrt(T x) { return std::sqrt(x); }
  static T abs(T x) { return std::abs(x); }
  static T sin(T x) { return std::sin(x); }
  static T tanh(T x) { return std::tanh(x); }
  // atan2(s, c) where m, `otherwise` elsewhere.
  static T atan2Where(bool m, T s, T c, T otherwise) { return m ? std::atan2(s, c) : otherwise; }
  // sin h and cos h where m; sinH and cosH unchanged elsewhere.
  static void sinCosWhere(bool m, T h, T& sinH, T& cosH) {
    if (!m) return;
    sinH = std::sin(h);
    cosH = std::cos(h);
  }
  static bool isZero(Index i) { return i == 0; }
  static bool less(Index i, std::int64_t n) { return i < n; }
  static T real(Index i) { return static_cast<double>(i); }

  using Pair = lanes::Pair;
  static Pair zero2() { return Pair::Zero(); }
  static Pair load2(const T* p) { return lanes::ConstPairMap(p); }
  static void store2(T* p, const Pair& v) { lanes::PairMap m(p); m = v; }
  static Pair basis2(const double* p) { return lanes::ConstPairMap(p); }  // two numbers of every lane
  static Pair pairOf(T lo, T hi) { return Pair(lo, hi); }
  static T lo(const Pair& v) { return v[0]; }
  static T hi(const Pair& v) { return v[1]; }
  static T sum2(const Pair& v) { return v[0] + v[1]; }
};

}  // namespace fpi
