#pragma once
// The number type of the lockstep sweep (core/numbers.h): a pack of lanes, one run per
// lane, as a vector of the compiler (GCC's vector extensions, which Clang shares). Each
// arithmetic operator is one IEEE operation per lane, division and square root are exact,
// the library's atan2, sin, cos and tanh are called per lane where the single run calls
// them (or their bits are computed in the pack: sin, tanh; below), and the translation units
// that include this are compiled without fused multiply-add (-ffp-contract=off; the one
// fused operation is Isa::fma, where the library's sin has it): every lane computes the
// single run's operations.
//
// Included only by the kernels of one instruction set each (lockstep_sse2.cpp, …). Isa is
// a type of that file's own (in an unnamed namespace), so that every function made from
// these templates there is that file's own and the linker never takes one of them for
// code that runs on any x86-64.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "core/sincos_table.h"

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

// What a pack does lane by lane, for a vector of the compiler and (below) for two of them.
template <class V, class X>
inline void setLane(V& v, int k, X x) { v[k] = x; }
template <class M, class V>
inline V selectLanes(M m, V a, V b) { return m ? a : b; }
template <class M, class V>
inline V clearSign(V x) { return (V)((M)x & 0x7fffffffffffffffLL); }
template <class U, class M>
inline U bitsOf(M m) { return (U)m; }
template <class V, class U>
inline V toDouble(U u) { return __builtin_convertvector(u, V); }

// Two vectors of the compiler as one pack (SSE2: four lanes in two 128-bit registers; one
// vector of 256 bits would be lowered through memory at every operation). Each operator is
// the vectors' own, on each half.
template <class E>
struct Two {
  E lo, hi;
  static constexpr int kHalf = static_cast<int>(sizeof(E) / 8);
  auto operator[](int k) const { return k < kHalf ? lo[k] : hi[k - kHalf]; }
};
#define FPI_TWO_BINARY(op)                                                                            \
  template <class E>                                                                                  \
  inline Two<E> operator op(Two<E> a, Two<E> b) { return {a.lo op b.lo, a.hi op b.hi}; }             \
  template <class E, class X, class = std::enable_if_t<std::is_arithmetic_v<X>>>                      \
  inline Two<E> operator op(Two<E> a, X x) { return {a.lo op x, a.hi op x}; }                       \
  template <class E, class X, class = std::enable_if_t<std::is_arithmetic_v<X>>>                      \
  inline Two<E> operator op(X x, Two<E> a) { return {x op a.lo, x op a.hi}; }                       \
  template <class E, class X>                                                                         \
  inline Two<E>& operator op##=(Two<E>& a, X b) { return a = a op b; }
FPI_TWO_BINARY(+)
FPI_TWO_BINARY(-)
FPI_TWO_BINARY(*)
FPI_TWO_BINARY(/)
FPI_TWO_BINARY(&)
FPI_TWO_BINARY(|)
FPI_TWO_BINARY(^)
FPI_TWO_BINARY(>>)
#undef FPI_TWO_BINARY
#define FPI_TWO_COMPARE(op)                                                                           \
  template <class E>                                                                                  \
  inline auto operator op(Two<E> a, Two<E> b) -> Two<decltype(a.lo op b.lo)> { return {a.lo op b.lo, a.hi op b.hi}; } \
  template <class E>                                                                                  \
  inline auto operator op(Two<E> a, double x) -> Two<decltype(a.lo op x)> { return {a.lo op x, a.hi op x}; }
FPI_TWO_COMPARE(<)
FPI_TWO_COMPARE(>)
FPI_TWO_COMPARE(==)
FPI_TWO_COMPARE(!=)
#undef FPI_TWO_COMPARE
template <class E>
inline Two<E> operator-(Two<E> a) { return {-a.lo, -a.hi}; }
template <class E>
inline Two<E> operator~(Two<E> a) { return {~a.lo, ~a.hi}; }
template <class E>
inline auto operator!(Two<E> a) -> Two<decltype(!a.lo)> { return {!a.lo, !a.hi}; }
template <class E, class X>
inline void setLane(Two<E>& v, int k, X x) {
  if (k < Two<E>::kHalf) v.lo[k] = x;
  else v.hi[k - Two<E>::kHalf] = x;
}
template <class MH, class VH>
inline Two<VH> selectLanes(Two<MH> m, Two<VH> a, Two<VH> b) { return {m.lo ? a.lo : b.lo, m.hi ? a.hi : b.hi}; }
template <class M, class VH>
inline Two<VH> clearSign(Two<VH> x) { return {clearSign<decltype(M{}.lo)>(x.lo), clearSign<decltype(M{}.lo)>(x.hi)}; }
template <class U, class MH>
inline U bitsOf(Two<MH> m) { return {bitsOf<decltype(U{}.lo)>(m.lo), bitsOf<decltype(U{}.lo)>(m.hi)}; }
template <class V, class UH>
inline V toDouble(Two<UH> u) { return {toDouble<decltype(V{}.lo)>(u.lo), toDouble<decltype(V{}.lo)>(u.hi)}; }

// Whether LaneNumbers::tanhFromExpm1 gives the library's tanh bit for bit on x[0 … n − 1]
// (below: for the kernels' check at first use and, through each kernel, for the tests).
template <class N>
bool laneTanhFromExpm1Agrees(const double* x, std::size_t n);
// Whether LaneNumbers::sin (inPack: sinInPack) gives the library's sin bit for bit on
// x[0 … n − 1] (the same).
template <class N, bool inPack = false>
bool laneSinAgrees(const double* x, std::size_t n);

template <class V, class M, class U, int Lanes, class Isa>
struct LaneNumbers {
  using T = V;
  using Mask = M;
  using Bits = U;  // 64 bits per lane
  using Index = V;  // the cycle index as a double per lane (exact below 2⁵³)
  static constexpr int kLanes = Lanes;

  static T splat(double x) {
    T t;
    for (int k = 0; k < Lanes; ++k) setLane(t, k, x);
    return t;
  }
  static void set(T& t, int lane, double x) { setLane(t, lane, x); }
  static void setBits(U& u, int lane, std::uint64_t x) { setLane(u, lane, x); }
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
  static T select(Mask m, T a, T b) { return selectLanes(m, a, b); }
  static T sqrt(T x) {
    for (int k = 0; k < Lanes; ++k) setLane(x, k, __builtin_sqrt(x[k]));  // sqrtpd: exact, as sqrtsd
    return x;
  }
  static T abs(T x) { return clearSign<Mask>(x); }
  // sin: the library's lane by lane, through arrays (the lanes are stored once, the calls run
  // back to back, and the result is loaded once: inserting each result into the pack kept it
  // live across every call); or the same bits in the pack (sinInPack), where the kernel's
  // instruction set fuses multiply-add (Isa::fma; Isa::rows reads the table) and that was
  // seen to agree with the library at the first use (sinInPackAgrees).
  static constexpr bool kFusedMultiplyAdd = requires(T a) { Isa::fma(a, a, a); };
  static T sin(T x) {
    if constexpr (kFusedMultiplyAdd)
      if (sinRunsInPack()) return sinInPack(x);
    return eachLane(x, [](double v) { return std::sin(v); });
  }
  // glibc's sin for |x| < 2.426265 (s_sin.c since glibc 2.28, as its x86-64 libm compiles it
  // for processors with FMA, __sin_fma, which it picks at run time on those): the operations
  // and the fused ones of that code, read from its disassembly, lane by lane in the pack.
  //   |x| < 2⁻²⁶: x.
  //   |x| < 0.126: x + x²·(x·P(x²)), P of degree 4 (Taylor).
  //   |x| < 0.85546875: sin(k/128 + y) = sin(k/128) + cor, with k/128 the nearest to |x|,
  //     sin and cos of k/128 from a table of high and low parts, y's sine and 1 − cosine as
  //     short polynomials; with the sign of x.
  //   |x| < 2.426265: cos(k/128 + y) the same way, of π/2 − |x| as a double and a low part.
  // The library's table is its own: its high parts are the nearest doubles, as ours (core/
  // sincos_table.h), but 18 of its 220 low parts (at 17 k) are not (one to 39 units in their
  // last place away, glibc 2.36). Each is within 2⁻¹⁰⁰ of its high part of ours (at most 1.6 % of that),
  // so cor is computed twice, at the two corners of that box of low parts: the result grows
  // (or shrinks) with each low part, so where both corners give the same double, so does the
  // library. Lanes where they do not (none in four million), those beyond 2.426265, ±∞ and
  // NaN call the library's sin.
  static T fma(T a, T b, T c) requires kFusedMultiplyAdd { return Isa::fma(a, b, c); }
  static T sinInPack(T x) requires kFusedMultiplyAdd {
    const T a = abs(x);
    const Mask nearZero = a < 0.126;
    auto taylor = [&] {  // Taylor's polynomial, as s_sin.c's TAYLOR_SIN(x², x, 0); x below 2⁻²⁶
      const T xx = x * x;
      T p = fma(xx, splat(-0x1.addffc2fcdf59p-26), splat(0x1.71de27b9a7ed9p-19));
      p = fma(xx, p, splat(-0x1.a01a019db08b8p-13));
      p = fma(xx, p, splat(0x1.1111111110ecep-7));
      p = fma(xx, p, splat(-0x1.5555555555555p-3));
      p = fma(x, p, splat(-0.0));
      return select(a < 0x1p-26, x, x + fma(xx, p, splat(0.0)));
    };
    if (all(nearZero)) return taylor();  // a pendulum at rest, say: no table
    // The table's ways: do_sin(x, 0) below 0.85546875, do_cos(π/2 − |x|, its low part) above.
    const double big = 0x1.8p45, hp1 = 0x1.1a62633145c07p-54;
    const Mask small = a < 0x1.b6p-1, table = a < 0x1.368fdp1;
    const T t = 0x1.921fb54442d18p0 - a;
    const T r = select(table, select(small, a, abs(t)), splat(0.0));  // 0: an index in range
    const T u = r + big;
    const T y0 = r - (u - big);
    const T y = select(small, y0, y0 + select(t < 0.0, splat(-hp1), splat(hp1)));
    const T dx = select(x > 0.0, splat(0.0), splat(-0.0));  // do_sin's: −0 for x ≤ 0
    const T yy = y * y;
    const T p2 = fma(yy, splat(0x1.11110e829872fp-7), splat(-0x1.5555555555515p-3));
    T q = fma(yy, splat(0x1.6c16bedd9e239p-10), splat(-0x1.5555555555535p-5));
    q = fma(yy, q, splat(0.5));
    const T yq = yy * q, yp = y * yy;
    const T s = select(small, y + fma(yp, p2, dx), fma(yp, p2, y));
    const T c = select(small, fma(y, dx, yq), yq);
    // k (< 110 in the table's lanes, 0 elsewhere) from the low bits of u, as an index of four
    Bits k;
    __builtin_memcpy(&k, &u, sizeof u);
    k = (k & splatBits(127)) * splatBits(4);
    T sn, ssn, cs, ccs;
    Isa::rows(kSinCosTable, k, sn, ssn, cs, ccs);  // each lane's row of four, as four packs
    // cor = (ssn + s·ccs − sn·c) + cs·s  and  (ccs − s·ssn − cs·c) − sn·s, fused as compiled:
    // both a + fma(p, b, fma(−c, a, fma(p, qq, rr))), growing with rr, and with qq where p ≥ 0.
    const T A = select(small, sn, cs), B = select(small, cs, sn), P = select(small, s, -s);
    const T Q = select(small, ccs, ssn), R = select(small, ssn, ccs);
    const T mQ = abs(B) * 0x1p-100, mR = abs(A) * 0x1p-100;  // exact: the box's half widths
    const Mask up = P >= 0.0;
    const T Qlow = select(up, Q - mQ, Q + mQ), Qhigh = select(up, Q + mQ, Q - mQ);
    const T mc = -c;
    const T low = A + fma(P, B, fma(mc, A, fma(P, Qlow, R - mR)));
    const T high = A + fma(P, B, fma(mc, A, fma(P, Qhigh, R + mR)));
    T z = copySign(low, x);
    if (any(nearZero)) z = select(nearZero, taylor(), z);
    const Mask library = (!table) | ((!nearZero) & (low != high));
    if (any(library))
      for (int lane = 0; lane < Lanes; ++lane)
        if (library[lane]) setLane(z, lane, std::sin(x[lane]));
    return z;
  }
  static T copySign(T v, T x) {
    const Bits sign = splatBits(0x8000000000000000ULL);
    Bits bv, bx;
    __builtin_memcpy(&bv, &v, sizeof v);
    __builtin_memcpy(&bx, &x, sizeof x);
    const Bits b = (bv & ~sign) | (bx & sign);
    T z;
    __builtin_memcpy(&z, &b, sizeof b);
    return z;
  }
  static Bits splatBits(std::uint64_t x) {
    Bits b;
    for (int k = 0; k < Lanes; ++k) setLane(b, k, x);
    return b;
  }
  // Whether sinInPack gives the library's sin bit for bit on inputs that reach each of its
  // ways and their edges, on every entry of the table, and on others spread from 2⁻³⁰ to 4.
  [[gnu::noinline]] static bool sinInPackAgrees() requires kFusedMultiplyAdd {
    double inputs[2400];
    int n = 0;
    const double edges[] = {0.0, 0x1p-1074, 0x1p-1022, 0x1.fffffffffffffp-27, 0x1p-26, 0.1, 0.125,
                            0x1.020c49ba5e353p-3, 0.126, 0x1.020c49ba5e355p-3, 0.5, 0x1.b5fffffffffffp-1,
                            0x1.b6p-1, 0x1.b600000000001p-1, 1.0, 0x1.921fb54442d18p0, 0x1.921fb54442d19p0,
                            2.0, 0x1.368fcffffffffp1, 0x1.368fdp1, 3.0, 1e300, __builtin_inf(), __builtin_nan("")};
    for (double e : edges) {
      inputs[n++] = e;
      inputs[n++] = -e;
    }
    for (int i = 0; i < 110; ++i) {  // each entry, and half-way to the next (where k rounds),
      inputs[n++] = i / 128.0;         // for the sine and for the cosine of π/2 − |x| either side
      inputs[n++] = (i + 0.5) / 128.0;
      inputs[n++] = 0x1.921fb54442d18p0 - (i + 0.5) / 128.0;
      if (i < 95) inputs[n++] = 0x1.921fb54442d18p0 + (i + 0.5) / 128.0;
    }
    spread(inputs, n, 2400, 20261224, -30, 33);  // 2⁻³⁰ … 2³
    return laneSinAgrees<LaneNumbers, /*inPack=*/true>(inputs, static_cast<std::size_t>(n));
  }
  // Whether sin runs in the pack (for the tests).
  static bool sinRunsInPack() {
    if constexpr (kFusedMultiplyAdd) {
      static const bool inPack = sinInPackAgrees();
      return inPack;
    }
    return false;
  }
  // tanh: the library's, or the same bits with one library call per lane instead of two
  // (tanhFromExpm1), where that was seen to agree with it (tanhFromExpm1Agrees).
  static T tanh(T x) {
    static const bool fromExpm1 = tanhFromExpm1Agrees();
    return fromExpm1 ? tanhFromExpm1(x) : eachLane(x, [](double v) { return std::tanh(v); });
  }
  // glibc's tanh is fdlibm's (s_tanh.c; its compiled code has no fused operation): a few IEEE
  // operations around the library's expm1, which it calls through the same symbol as we do.
  // Here those operations run in the pack, and only expm1 lane by lane:
  //   ±0 → x;  |x| < 2⁻⁵⁵ → x·(1 + x);  |x| < 1 → −t/(t + 2) with t = expm1(−2|x|);
  //   |x| < 22 → 1 − 2/(t + 2) with t = expm1(2|x|);  else 1 − 10⁻³⁰⁰;  with the sign of x
  //   (but the first two);  ±∞, NaN → 1/x ± 1.
  static T tanhFromExpm1(T x) {
    const T a = abs(x);
    const Mask belowOne = a < 1.0;
    const T t = eachLane(select(belowOne, a * -2.0, a + a), [](double v) { return std::expm1(v); });
    T z = select(belowOne, (-t) / (t + 2.0), 1.0 - 2.0 / (t + 2.0));
    z = select(a < 22.0, z, splat(1.0 - 1e-300));
    z = select(x < 0.0, -z, z);
    z = select(a < 0x1p-55, x * (1.0 + x), z);
    z = select(x == 0.0, x, z);
    const T r = 1.0 / x;
    return select(a < __builtin_inf(), z, select(x < 0.0, r - 1.0, r + 1.0));
  }
  // Whether tanhFromExpm1 gives the library's tanh bit for bit on inputs that reach each of
  // its branches, their edges and the specials, and on 2 048 spread over the exponents
  // from 2⁻⁶⁰ to 2⁶ (SplitMix64): a library whose tanh is made otherwise (another C library)
  // keeps its own, lane by lane.
  [[gnu::noinline]] static bool tanhFromExpm1Agrees() {  // kept out of the flattened kernel
    double inputs[2096];
    int n = 0;
    const double edges[] = {0.0, 0x1p-1074, 1e-320, 0x1p-1022, 0x1p-56, 0x1p-55, 0x1.0000000000001p-55,
                            0x1.fffffffffffffp-56, 1e-10, 0.1, 0.5, 0x1.fffffffffffffp-1, 1.0, 0x1.0000000000001p0,
                            1.5, 3.0, 10.0, 0x1.5ffffffffffffp4, 22.0, 0x1.6000000000001p4, 100.0, 1e308,
                            __builtin_inf(), __builtin_nan("")};
    for (double e : edges) {
      inputs[n++] = e;
      inputs[n++] = -e;
    }
    spread(inputs, n, 2096, 20260101, -60, 67);  // 2⁻⁶⁰ … 2⁶
    return laneTanhFromExpm1Agrees<LaneNumbers>(inputs, static_cast<std::size_t>(n));
  }
  // inputs[n … until − 1] for the checks above: ± (1 + u)·2ᵉ, e from `lowest` over
  // `exponents` values, drawn with SplitMix64 from `seed` (written out: core/splitmix64.h's
  // inline code must not be compiled into this file's instruction set).
  static void spread(double* inputs, int& n, int until, std::uint64_t seed, int lowest, int exponents) {
    std::uint64_t state = seed;
    while (n < until) {
      state += 0x9E3779B97F4A7C15ULL;
      std::uint64_t z = state;
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
      z ^= z >> 31;
      const double u = static_cast<double>(z >> 11) * 0x1.0p-53;  // [0, 1)
      const int exponent = static_cast<int>(z % static_cast<std::uint64_t>(exponents)) + lowest;
      inputs[n++] = (z & 1 ? -1.0 : 1.0) * (1.0 + u) * __builtin_ldexp(1.0, exponent);
    }
  }
  template <class F>
  static T eachLane(T x, F f) {
    alignas(64) double in[Lanes], out[Lanes];
    __builtin_memcpy(in, &x, sizeof x);
    for (int k = 0; k < Lanes; ++k) out[k] = f(in[k]);
    T r;
    __builtin_memcpy(&r, out, sizeof r);
    return r;
  }
  static T atan2Where(Mask m, T s, T c, T otherwise) {
    for (int k = 0; k < Lanes; ++k)
      if (m[k]) setLane(otherwise, k, std::atan2(s[k], c[k]));
    return otherwise;
  }
  static void sinCosWhere(Mask m, T h, T& sinH, T& cosH) {
    for (int k = 0; k < Lanes; ++k)
      if (m[k]) {
        setLane(sinH, k, std::sin(h[k]));
        setLane(cosH, k, std::cos(h[k]));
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
    const U lanes = bitsOf<U>(active);
    state = (advanced & lanes) | (state & ~lanes);
    U z = state;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z = z ^ (z >> 31);
    return toDouble<T>(z >> 11) * 0x1.0p-53;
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

// Whether LaneNumbers::tanhFromExpm1 gives the library's tanh bit for bit on x[0 … n − 1]
// (n a multiple of the lanes): for the tests, through each kernel.
// Whether pack(x) gives library(x)'s bits in every lane, pack by pack over x[0 … n − 1].
template <class N, class Pack, class Library>
bool lanesAgree(const double* x, std::size_t n, Pack pack, Library library) {
  for (std::size_t i = 0; i + N::kLanes <= n; i += N::kLanes) {
    const typename N::T got = pack(N::load(x + i));
    for (int k = 0; k < N::kLanes; ++k) {
      const double want = library(x[i + static_cast<std::size_t>(k)]), have = got[k];
      if (__builtin_memcmp(&want, &have, sizeof want) != 0) return false;
    }
  }
  return true;
}

template <class N>
bool laneTanhFromExpm1Agrees(const double* x, std::size_t n) {
  return lanesAgree<N>(x, n, [](typename N::T v) { return N::tanhFromExpm1(v); }, [](double v) { return std::tanh(v); });
}

template <class N, bool inPack>
bool laneSinAgrees(const double* x, std::size_t n) {
  return lanesAgree<N>(x, n, [](typename N::T v) {
    if constexpr (inPack) return N::sinInPack(v);
    else return N::sin(v);
  }, [](double v) { return std::sin(v); });
}

}  // namespace fpi::lockstep
