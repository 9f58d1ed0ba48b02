// The lockstep cycle (included once per instruction set by lockstep_sse2.cpp and
// lockstep_avx2.cpp, inside a namespace of its own). It is the cycle of simulation.cpp for
// van der Pol plant and model with the abstract rotation, operation for operation: each
// expression below is the one of controller.h, window_filter.cpp, kinematic_block.h,
// rotation_deformation.h, abstract_rotation.cpp, delayed_plant.h and van_der_pol.h, in the
// same order of operations, on four runs at once (GCC's vector extensions: one AVX
// register, or two SSE2 registers). Sums keep the two lanes (even and odd components) of
// core/lanes.h. The library's atan2, sin and cos are called per run, as the single run
// calls them; division and square root are exact in every lane. Compiled with
// -ffp-contract=off and without FMA: no multiply-add is fused.

// The including file includes <cmath> and core/lockstep_batch.h first.

namespace {

using fpi::lockstep::Batch;
using fpi::lockstep::kLanes;
using fpi::lockstep::Lanes;

#if defined(FPI_LOCKSTEP_PAIRS)
// SSE2: the four lanes as two registers of two. (A 32-byte vector type on SSE2 would be
// lowered by the compiler through memory at every operation.)
typedef double D2 __attribute__((vector_size(16)));
typedef long long M2 __attribute__((vector_size(16)));
struct M {
  M2 lo, hi;
  long long operator[](int k) const { return k < 2 ? lo[k] : hi[k - 2]; }
};
inline M operator&(M a, M b) { return {a.lo & b.lo, a.hi & b.hi}; }
inline M operator~(M a) { return {~a.lo, ~a.hi}; }
inline M& operator&=(M& a, M b) { return a = a & b; }
struct V {
  D2 lo, hi;
  double operator[](int k) const { return k < 2 ? lo[k] : hi[k - 2]; }
};
inline V vec(double x) { return {D2{x, x}, D2{x, x}}; }
#define FPI_BINARY(op)                                                           \
  inline V operator op(V a, V b) { return {a.lo op b.lo, a.hi op b.hi}; }        \
  inline V operator op(V a, double x) { return a op vec(x); }                     \
  inline V operator op(double x, V a) { return vec(x) op a; }                     \
  inline V& operator op##=(V& a, V b) { return a = a op b; }
FPI_BINARY(+)
FPI_BINARY(-)
FPI_BINARY(*)
FPI_BINARY(/)
#undef FPI_BINARY
inline V operator-(V a) { return {-a.lo, -a.hi}; }
#define FPI_COMPARE(op)                                                                   \
  inline M operator op(V a, V b) { return {(M2)(a.lo op b.lo), (M2)(a.hi op b.hi)}; }     \
  inline M operator op(V a, double x) { return a op vec(x); }
FPI_COMPARE(<)
FPI_COMPARE(>)
FPI_COMPARE(==)
FPI_COMPARE(!=)
#undef FPI_COMPARE
inline V load(const Lanes& l) {
  V v;
  __builtin_memcpy(&v.lo, l.lane, sizeof v.lo);
  __builtin_memcpy(&v.hi, l.lane + 2, sizeof v.hi);
  return v;
}
inline void store(Lanes& l, V v) {
  __builtin_memcpy(l.lane, &v.lo, sizeof v.lo);
  __builtin_memcpy(l.lane + 2, &v.hi, sizeof v.hi);
}
inline V fromArray(const double* a) { return {D2{a[0], a[1]}, D2{a[2], a[3]}}; }
inline M maskFromArray(const long long* a) { return {M2{a[0], a[1]}, M2{a[2], a[3]}}; }
inline V vabs(V x) { return {(D2)((M2)x.lo & 0x7fffffffffffffffLL), (D2)((M2)x.hi & 0x7fffffffffffffffLL)}; }
inline bool any(M m) { return ((m.lo[0] | m.lo[1]) | (m.hi[0] | m.hi[1])) != 0; }
inline V select(M m, V a, V b) { return {m.lo ? a.lo : b.lo, m.hi ? a.hi : b.hi}; }
#else
typedef double V __attribute__((vector_size(32)));
typedef long long M __attribute__((vector_size(32)));
inline V vec(double x) { return V{x, x, x, x}; }
inline V load(const Lanes& l) {
  V v;
  __builtin_memcpy(&v, l.lane, sizeof v);
  return v;
}
inline void store(Lanes& l, V v) { __builtin_memcpy(l.lane, &v, sizeof v); }
inline V fromArray(const double* a) { return V{a[0], a[1], a[2], a[3]}; }
inline M maskFromArray(const long long* a) { return M{a[0], a[1], a[2], a[3]}; }
inline V vabs(V x) { return (V)((M)x & 0x7fffffffffffffffLL); }
inline bool any(M m) { return (m[0] | m[1] | m[2] | m[3]) != 0; }
inline V select(M m, V a, V b) { return m ? a : b; }
#endif
inline V splat(double x) { return vec(x); }
inline void toArray(V v, double* a) {
  for (int k = 0; k < kLanes; ++k) a[k] = v[k];
}
inline V vsqrt(V x) {  // sqrtpd: exact, as sqrtsd
  double a[kLanes];
  for (int k = 0; k < kLanes; ++k) a[k] = __builtin_sqrt(x[k]);
  return fromArray(a);
}

// SplitMix64 (docs/method.md §4), as core/splitmix64.h.
inline double uniform(std::uint64_t& state) {
  state += 0x9E3779B97F4A7C15ULL;
  std::uint64_t z = state;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z = z ^ (z >> 31);
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

inline void stopLane(Batch& b, int lane, int status, int reason) {
  b.status[lane] = status;
  b.reason[lane] = reason;
}

int advance(Batch& b, int cycles) {
  const fpi::lockstep::Shape& sh = b.shape;
  const int L = sh.L, paired = sh.paired;
  const bool twoSingles = L - paired == 2;
  fpi::lockstep::Params& P = *b.params;
  fpi::lockstep::State& S = *b.state;
  Lanes* const W = b.W;
  Lanes* const F = b.F;
  Lanes* const D = b.D;
  Lanes* const X = b.X;
  Lanes* const w = b.w;
  const double* const p1 = b.p1;
  const double* const p2 = b.p2;

  const V dt = load(P.dt), invDt = load(P.invDt), invDt2 = load(P.invDt2), dt2 = load(P.dt2), h = load(P.h),
          invM = load(P.invM);
  const V pk = load(P.plantK), pa = load(P.plantA), pb1 = load(P.plantB1), pb2 = load(P.plantB2);
  const V mm = load(P.modelM), mk = load(P.modelK), ma = load(P.modelA), mb1 = load(P.modelB1), mb2 = load(P.modelB2);
  const V Lambda = load(P.Lambda), R = load(P.R), lambdaA = load(P.lambdaA), noise = load(P.noise),
          metricsFrom = load(P.metricsFrom), total = load(P.total);
  const V earlyLimit = splat(static_cast<double>(L - 1));

  int done = 0;
  while (done < cycles) {
    long long running[kLanes];
    for (int k = 0; k < kLanes; ++k) running[k] = b.status[k] == fpi::lockstep::kRunning ? -1 : 0;
    M active = maskFromArray(running);
    if (!any(active)) break;
    bool stopped = false;

    const V iD = load(S.i);
    const V t = iD * dt;
    const V q = load(S.q), qDot = load(S.qDot);
    const M big = (vabs(q) > 1e6) & active;
    if (any(big)) {
      for (int k = 0; k < kLanes; ++k)
        if (big[k]) stopLane(b, k, fpi::lockstep::kDiverged, fpi::lockstep::kBigQ);
      active &= ~big;
      stopped = true;
    }

    // 1. Measurement: one draw per cycle.
    double rA[kLanes] = {}, qNA[kLanes] = {}, qNDotA[kLanes] = {}, qNDdotA[kLanes] = {};
    for (int k = 0; k < kLanes; ++k) {
      if (!active[k]) continue;
      rA[k] = uniform(b.rng[k]);
      if (b.nominalNext[k] == fpi::lockstep::kNominalBlock) {
        b.refillNominal(b.context, k, b.steps[k]);
        b.nominalNext[k] = 0;
      }
      const double* n = b.nominal[k] + 3 * b.nominalNext[k]++;
      qNA[k] = n[0];
      qNDotA[k] = n[1];
      qNDdotA[k] = n[2];
    }
    const V r = fromArray(rA), qN = fromArray(qNA), qNDot = fromArray(qNDotA), qNDdot = fromArray(qNDdotA);
    const V qMeasured = q + noise * 2.0 * (0.5 - r);

    // 2. Buffer W_i; before t = 0 it holds q̃_0.
    for (int k = 0; k + 1 < L; ++k) W[k] = W[k + 1];
    store(W[L - 1], qMeasured);
    const M first = (iD == 0.0) & active;
    if (any(first))
      for (int k = 0; k < L; ++k) store(W[k], select(first, qMeasured, load(W[k])));

    // 3. Filter: projections in two lanes, then the single components.
    V m0e = splat(0.0), m0o = splat(0.0), m1e = splat(0.0), m1o = splat(0.0), m2e = splat(0.0), m2o = splat(0.0);
    for (int k = 0; k < paired; k += 2) {
      const V we = load(W[k]), wo = load(W[k + 1]);
      m0e += we;
      m0o += wo;
      m1e += p1[k] * we;
      m1o += p1[k + 1] * wo;
      m2e += p2[k] * we;
      m2o += p2[k + 1] * wo;
    }
    V s0 = m0e + m0o, s1 = m1e + m1o, s2 = m2e + m2o;
    auto single = [&](int k) {
      const V wk = load(W[k]);
      s0 += wk;
      s1 += p1[k] * wk;
      s2 += p2[k] * wk;
    };
    if (twoSingles) single(paired);
    single(L - 1);
    const V c0 = s0 * b.invNorm0, c1 = s1 * b.invNorm1, c2 = s2 * b.invNorm2;
    for (int k = 0; k < L; ++k) store(F[k], c0 + c1 * p1[k] + c2 * p2[k]);
    const V fL1 = load(F[L - 1]), fL2 = load(F[L - 2]), fL3 = load(F[L - 3]);
    const V qFilt = fL1;
    const V qFiltDot = (fL1 - fL2) * invDt;
    const V qddObserved = (fL1 - 2.0 * fL2 + fL3) * invDt2;

    // 4. Kinematic block.
    const V e = qN - qFilt;
    const V eDot = qNDot - qFiltDot;
    const V E = load(S.E);
    V qddDesired;
    if (sh.pid)
      qddDesired = qNDdot + 3.0 * Lambda * eDot + 3.0 * Lambda * Lambda * e + Lambda * Lambda * Lambda * E;
    else
      qddDesired = qNDdot + 2.0 * Lambda * eDot + Lambda * Lambda * e;
    store(S.E, E + e * dt);

    // 5.–7. The deformation.
    V qddDeformed = qddDesired, phi = splat(0.0);
    if (sh.adaptive) {
      for (int k = 0; k + 1 < L; ++k) D[k] = F[k + 1];
      store(D[L - 1], qddDesired * dt2 + 2.0 * fL1 - fL2);
      const M early = iD < earlyLimit;
      if (!any(~early & active)) {
        for (int k = 0; k < L; ++k) X[k] = D[k];
      } else {
        // The abstract rotation of F onto D applied to X (abstract_rotation.cpp).
        const V R2 = R * R;
        V bbe = splat(0.0), bbo = bbe, aae = bbe, aao = bbe, xxe = bbe, xxo = bbe, abe = bbe, abo = bbe, bxe = bbe,
          bxo = bbe;
        for (int k = 0; k < paired; k += 2) {
          const V be = load(F[k]), bo = load(F[k + 1]), ae = load(D[k]), ao = load(D[k + 1]), xe = load(X[k]),
                  xo = load(X[k + 1]);
          bbe += be * be;
          bbo += bo * bo;
          aae += ae * ae;
          aao += ao * ao;
          xxe += xe * xe;
          xxo += xo * xo;
          abe += ae * be;
          abo += ao * bo;
          bxe += be * xe;
          bxo += bo * xo;
        }
        V bbSum = bbe + bbo, aaSum = aae + aao, xxSum = xxe + xxo, abSum = abe + abo, bxSum = bxe + bxo;
        auto sums = [&](int k) {
          const V bk = load(F[k]), ak = load(D[k]), xk = load(X[k]);
          bbSum += bk * bk;
          aaSum += ak * ak;
          xxSum += xk * xk;
          abSum += ak * bk;
          bxSum += bk * xk;
        };
        if (twoSingles) sums(paired);
        sums(L - 1);
        const M fails = ~((bbSum < R2) & (aaSum < R2) & (xxSum < R2)) & ~early & active;
        if (any(fails)) {
          for (int k = 0; k < kLanes; ++k)
            if (fails[k]) stopLane(b, k, fpi::lockstep::kDiverged, fpi::lockstep::kNorm);
          active &= ~fails;
          stopped = true;
        }
        const V invR = 1.0 / R;
        const V BL = vsqrt(R2 - bbSum), AL = vsqrt(R2 - aaSum), XL = vsqrt(R2 - xxSum);
        const V c = (abSum + AL * BL) * invR * invR;
        V wwe = splat(0.0), wwo = wwe, wxe = wwe, wxo = wwe;
        for (int k = 0; k < paired; k += 2) {
          const V we = load(D[k]) * invR - c * (load(F[k]) * invR);
          const V wo = load(D[k + 1]) * invR - c * (load(F[k + 1]) * invR);
          store(w[k], we);
          store(w[k + 1], wo);
          wwe += we * we;
          wwo += wo * wo;
          wxe += we * load(X[k]);
          wxo += wo * load(X[k + 1]);
        }
        V wwSum = wwe + wwo, wxSum = wxe + wxo;
        auto wSingle = [&](int k) {
          const V wk = load(D[k]) * invR - c * (load(F[k]) * invR);
          store(w[k], wk);
          wwSum += wk * wk;
          wxSum += wk * load(X[k]);
        };
        if (twoSingles) wSingle(paired);
        wSingle(L - 1);
        const V wL = AL * invR - c * (BL * invR);
        const V s = vsqrt(wwSum + wL * wL);
        const M rotates = ~early & (s != 0.0);

        // φ = angleOf(s, c): the series below 1e-3, else the library's atan2 per run.
        const M series = (c > 0.0) & (s < 1e-3 * c);
        const V tt = s / c, t2 = tt * tt;
        V angle = tt * (1.0 - t2 * (1.0 / 3.0 - t2 * 0.2));
        if (any(rotates & active & ~series)) {
          double a[kLanes];
          toArray(angle, a);
          for (int k = 0; k < kLanes; ++k)
            if (rotates[k] && active[k] && !series[k]) a[k] = std::atan2(s[k], c[k]);
          angle = fromArray(a);
        }
        // sin and cos of θ/2 = 0.5·λa·φ: the series below 1e-3, else the library's.
        const V half = 0.5 * lambdaA * angle;
        const V h2 = half * half;
        V sinHalf = half * (1.0 - h2 * (1.0 / 6.0 - h2 * (1.0 / 120.0)));
        V cosHalf = 1.0 - h2 * (0.5 - h2 * (1.0 / 24.0));
        const M small = vabs(half) < 1e-3;
        if (any(rotates & active & ~small)) {
          double sa[kLanes], ca[kLanes];
          toArray(sinHalf, sa);
          toArray(cosHalf, ca);
          for (int k = 0; k < kLanes; ++k)
            if (rotates[k] && active[k] && !small[k]) {
              sa[k] = std::sin(half[k]);
              ca[k] = std::cos(half[k]);
            }
          sinHalf = fromArray(sa);
          cosHalf = fromArray(ca);
        }
        const V cosMinusOne = -2.0 * sinHalf * sinHalf;
        const V sinTheta = 2.0 * sinHalf * cosHalf;
        const V invS = 1.0 / s;
        const V x1 = (bxSum + BL * XL) * invR;
        const V x2 = (wxSum + wL * XL) * invS;
        const V along1 = (cosMinusOne * x1 - sinTheta * x2) * invR;
        const V along2 = (cosMinusOne * x2 + sinTheta * x1) * invS;
        for (int k = 0; k < L; ++k) {
          const V xk = load(X[k]);
          const V rotated = xk + (along1 * load(F[k]) + along2 * load(w[k]));
          store(X[k], select(early, load(D[k]), select(rotates, rotated, xk)));
        }
        phi = select(rotates, angle, splat(0.0));
      }
      qddDeformed = (load(X[L - 1]) - 2.0 * load(X[L - 2]) + load(X[L - 3])) * invDt2;
    }

    // 8. Control force from the model, with the filtered state n̂ cycles old.
    const std::size_t mSlots = static_cast<std::size_t>(sh.modelSlots);
    b.modelSlot = b.modelSlot + 1 == mSlots ? 0 : b.modelSlot + 1;
    Lanes* const mh = b.modelHistory;
    store(mh[2 * b.modelSlot], qFilt);
    store(mh[2 * b.modelSlot + 1], qFiltDot);
    if (any(first))
      for (std::size_t j = 0; j < mSlots; ++j) {
        store(mh[2 * j], select(first, qFilt, load(mh[2 * j])));
        store(mh[2 * j + 1], select(first, qFiltDot, load(mh[2 * j + 1])));
      }
    const std::size_t delayed = b.modelSlot + 1 == mSlots ? 0 : b.modelSlot + 1;
    const V dq = load(mh[2 * delayed]), dqDot = load(mh[2 * delayed + 1]);
    const V u = mm * qddDeformed + mk * dq - mb1 * (ma * ma - dq * dq) * dqDot + mb2 * dqDot;

    // 9. Plant over [t_i, t_{i+1}] with u held (delayed_plant.h, van_der_pol.h).
    const std::size_t pSlots = static_cast<std::size_t>(sh.plantSlots);
    Lanes* const ph = b.plantHistory;
    V pq = q, pqDot = qDot;
    std::size_t slot = b.plantSlot;
    for (int n = 0; n < sh.substeps; ++n) {
      const std::size_t next = slot + 1 == pSlots ? 0 : slot + 1;
      const V hq = load(ph[2 * next]), hqDot = load(ph[2 * next + 1]);
      const V qdd = (-pk * hq + pb1 * (pa * pa - hq * hq) * hqDot - pb2 * hqDot + u) * invM;
      if (sh.semiImplicit) {
        pqDot += h * qdd;
        pq += h * pqDot;
      } else {
        pq += h * pqDot;
        pqDot += h * qdd;
      }
      store(ph[2 * next], pq);
      store(ph[2 * next + 1], pqDot);
      slot = next;
    }
    b.plantSlot = slot;
    const V qddRealised = (pqDot - qDot) * invDt;

    // A row with a non-finite value stops its run (x·0 is 0 exactly for finite x).
    const V zero = t * 0.0 + qN * 0.0 + qNDot * 0.0 + qNDdot * 0.0 + q * 0.0 + qDot * 0.0 + qMeasured * 0.0 +
                   qFilt * 0.0 + qFiltDot * 0.0 + qddDesired * 0.0 + qddDeformed * 0.0 + qddObserved * 0.0 +
                   qddRealised * 0.0 + u * 0.0 + phi * 0.0;
    const M nonFinite = (zero != 0.0) & active;
    if (any(nonFinite)) {
      for (int k = 0; k < kLanes; ++k) {
        if (!nonFinite[k]) continue;
        const double values[15] = {t[k],        qN[k],          qNDot[k],          qNDdot[k],       q[k],
                                   qDot[k],     qMeasured[k],   qFilt[k],          qFiltDot[k],     qddDesired[k],
                                   qddDeformed[k], qddObserved[k], qddRealised[k], u[k],            phi[k]};
        for (int c = 0; c < 15; ++c) b.row[k][c] = values[c];
        stopLane(b, k, fpi::lockstep::kDiverged, fpi::lockstep::kNonFinite);
      }
      active &= ~nonFinite;
      stopped = true;
    }

    // The cycle counts: the metrics (metrics.h) over t ≥ metrics_from_s, the next cycle.
    store(S.q, pq);
    store(S.qDot, pqDot);
    const M counted = ~(t < metricsFrom) & active;
    const V err = qN - q;
    const V absErr = vabs(err), absU = vabs(u);
    store(S.count, select(counted, load(S.count) + 1.0, load(S.count)));
    store(S.sumE2, select(counted, load(S.sumE2) + err * err, load(S.sumE2)));
    store(S.sumAbsE, select(counted, load(S.sumAbsE) + absErr, load(S.sumAbsE)));
    const V maxE = load(S.maxAbsE), maxU = load(S.maxAbsU);
    store(S.maxAbsE, select(counted & (maxE < absErr), absErr, maxE));
    store(S.sumU2, select(counted, load(S.sumU2) + u * u, load(S.sumU2)));
    store(S.maxAbsU, select(counted & (maxU < absU), absU, maxU));
    const V nextI = iD + 1.0;
    store(S.i, select(active, nextI, iD));
    const M finished = (nextI == total) & active;
    for (int k = 0; k < kLanes; ++k)
      if (active[k]) {
        ++b.steps[k];
        if (finished[k]) {
          stopLane(b, k, fpi::lockstep::kOk, fpi::lockstep::kNone);
          stopped = true;
        }
      }
    ++done;
    if (stopped) break;
  }
  return done;
}

}  // namespace
