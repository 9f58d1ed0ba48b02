#pragma once
// The number type of the lockstep sweep (core/numbers.h): a pack of lanes, one run per
// lane, as a vector of the compiler (GCC's vector extensions, which Clang shares). Each
// arithmetic operator is one IEEE operation per lane, division and square root are exact,
// the library's atan2, sin, cos and tanh are called per lane where the single run calls
// them, and the translation units that include this are compiled without fused
// multiply-add (-ffp-contract=off): every lane computes the single run's operations.
//
// Included only by the kernels of one instruction set each (lockstep_sse2.cpp, …). Isa is
// a type of that file's own (in an unnamed namespace), so that every function made from
// these templates there is that file's own and the linker never takes one of them for
// code that runs on any x86-64.

#include <cmath>
#include <cstdint>

namespace fpi::lockstep {

// Two components of a buffer of packs, in the split of core/lanes.h: even and odd.
template <class V>
struct LanePair {
  V e, o;
};
// Two numbers of the filter's basis, the same in every lane.
struct BasisPair {
  double e, o;
};

template <class V>
inline LanePair<V> operator+(LanePair<V> a, LanePair<V> b) { return {a.e + b.e, a.o + b.o}; }
template <class V>
inline LanePair<V> operator-(LanePair<V> a, LanePair<V> b) { return {a.e - b.e, a.o - b.o}; }
template <class V>
inline LanePair<V> operator*(LanePair<V> a, LanePair<V> b) { return {a.e * b.e, a.o * b.o}; }
template <class V>
inline LanePair<V>& operator+=(LanePair<V>& a, LanePair<V> b) { return a = a + b; }
template <class V>
inline LanePair<V> operator*(LanePair<V> a, V x) { return {a.e * x, a.o * x}; }
template <class V>
inline LanePair<V> operator*(V x, LanePair<V> a) { return {x * a.e, x * a.o}; }
template <class V>
inline LanePair<V> operator+(V x, LanePair<V> a) { return {x + a.e, x + a.o}; }
template <class V>
inline LanePair<V> operator*(BasisPair p, LanePair<V> a) { return {p.e * a.e, p.o * a.o}; }
template <class V>
inline LanePair<V> operator*(V x, BasisPair p) { return {x * p.e, x * p.o}; }

template <class V, class M, class U, int Lanes, class Isa>
struct LaneNumbers {
  using T = V;
  using Mask = M;
  using Bits = U;  // 64 bits per lane
  using Index = V;  // the cycle index as a double per lane (exact below 2⁵³)
  static constexpr int kLanes = Lanes;

  static T splat(double x) {
    T t;
    for (int k = 0; k < Lanes; ++k) t[k] = x;
    return t;
  }
  static void set(T& t, int lane, double x) { t[lane] = x; }
  static double get(const T& t, int lane) { return t[lane]; }
  static Mask noLanes() { return splat(0.0) != 0.0; }
  static bool any(Mask m) {
    long long r = 0;
    for (int k = 0; k < Lanes; ++k) r |= m[k];
    return r != 0;
  }
  static bool all(Mask m) {
    long long r = -1;
    for (int k = 0; k < Lanes; ++k) r &= m[k];
    return r != 0;
  }
  static T select(Mask m, T a, T b) { return m ? a : b; }
  static T sqrt(T x) {
    for (int k = 0; k < Lanes; ++k) x[k] = __builtin_sqrt(x[k]);  // sqrtpd: exact, as sqrtsd
    return x;
  }
  static T abs(T x) { return (T)((Mask)x & 0x7fffffffffffffffLL); }
  static T sin(T x) {
    for (int k = 0; k < Lanes; ++k) x[k] = std::sin(x[k]);
    return x;
  }
  static T tanh(T x) {
    for (int k = 0; k < Lanes; ++k) x[k] = std::tanh(x[k]);
    return x;
  }
  static T atan2Where(Mask m, T s, T c, T otherwise) {
    for (int k = 0; k < Lanes; ++k)
      if (m[k]) otherwise[k] = std::atan2(s[k], c[k]);
    return otherwise;
  }
  static void sinCosWhere(Mask m, T h, T& sinH, T& cosH) {
    for (int k = 0; k < Lanes; ++k)
      if (m[k]) {
        sinH[k] = std::sin(h[k]);
        cosH[k] = std::cos(h[k]);
      }
  }
  // a[0 … Lanes−1] as a pack.
  static T load(const double* a) {
    T t;
    __builtin_memcpy(&t, a, sizeof t);
    return t;
  }
  // SplitMix64 (docs/method.md §4), as core/splitmix64.h, in every lane of `active`: the
  // next number in [0, 1) from the top 53 bits (exactly representable: the conversion and
  // the scaling are exact). Drawn in the pack also where 64-bit products take several
  // instructions (SSE2, AVX2): still faster than lane by lane.
  static T uniform(U& state, Mask active) {
    const U advanced = state + 0x9E3779B97F4A7C15ULL;
    state = (advanced & (U)active) | (state & ~(U)active);
    U z = state;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z = z ^ (z >> 31);
    return __builtin_convertvector(z >> 11, T) * 0x1.0p-53;
  }
  static Mask isZero(Index i) { return i == 0.0; }
  static Mask less(Index i, std::int64_t n) { return i < static_cast<double>(n); }
  static T real(Index i) { return i; }

  using Pair = LanePair<V>;
  static Pair zero2() { return {splat(0.0), splat(0.0)}; }
  static Pair load2(const T* p) { return {p[0], p[1]}; }
  static void store2(T* p, Pair v) {
    p[0] = v.e;
    p[1] = v.o;
  }
  static BasisPair basis2(const double* p) { return {p[0], p[1]}; }
  static Pair pairOf(T lo, T hi) { return {lo, hi}; }
  static T lo(Pair v) { return v.e; }
  static T hi(Pair v) { return v.o; }
  static T sum2(Pair v) { return v.e + v.o; }
};

}  // namespace fpi::lockstep
