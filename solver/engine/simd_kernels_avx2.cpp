// The AVX2 pair loops (simd_kernels.hpp): four pore-springs, or four neighbour entries (2-D),
// or four touching entries (3-D), a lane each, in the scalar kernels' operations
// (Simulation::pore_springs and contacts). Compiled with -mavx2 only: without FMA no product and
// sum is fused, so each lane rounds as the scalar code does.
#include "engine/simd_kernels.hpp"

#if defined(__AVX2__) && !defined(__FMA__)
#include <immintrin.h>

#include <type_traits>

namespace edem::simd {

bool avx2_available() { return __builtin_cpu_supports("avx2"); }

namespace {

// Four doubles a[m * stride] from four rows: the 4 x 4 transpose of rows r0 .. r3.
inline void transpose4(__m256d r0, __m256d r1, __m256d r2, __m256d r3, __m256d& c0, __m256d& c1,
                       __m256d& c2, __m256d& c3) {
  const __m256d t0 = _mm256_unpacklo_pd(r0, r1), t1 = _mm256_unpackhi_pd(r0, r1);
  const __m256d t2 = _mm256_unpacklo_pd(r2, r3), t3 = _mm256_unpackhi_pd(r2, r3);
  c0 = _mm256_permute2f128_pd(t0, t2, 0x20);
  c1 = _mm256_permute2f128_pd(t1, t3, 0x20);
  c2 = _mm256_permute2f128_pd(t0, t2, 0x31);
  c3 = _mm256_permute2f128_pd(t1, t3, 0x31);
}

// Lanes (x, y) of four 2-vectors p0 .. p3 as an x row and a y row.
inline void split_xy(__m128d p0, __m128d p1, __m128d p2, __m128d p3, __m256d& xs, __m256d& ys) {
  const __m256d a = _mm256_insertf128_pd(_mm256_castpd128_pd256(p0), p2, 1);  // p0, p2
  const __m256d b = _mm256_insertf128_pd(_mm256_castpd128_pd256(p1), p3, 1);  // p1, p3
  xs = _mm256_unpacklo_pd(a, b);
  ys = _mm256_unpackhi_pd(a, b);
}

// Lane m's (a_m, b_m) for m = 0 .. 3: a row pair back to one 2-vector a lane.
inline void lane_pairs(__m256d a, __m256d b, __m128d out[4]) {
  const __m256d lo = _mm256_unpacklo_pd(a, b);  // lanes 0, 2
  const __m256d hi = _mm256_unpackhi_pd(a, b);  // lanes 1, 3
  out[0] = _mm256_castpd256_pd128(lo), out[1] = _mm256_castpd256_pd128(hi);
  out[2] = _mm256_extractf128_pd(lo, 1), out[3] = _mm256_extractf128_pd(hi, 1);
}

// (a . b) as the scalar code sums it: (a_x b_x + a_y b_y) + a_z b_z.
inline __m256d dot3(__m256d ax, __m256d ay, __m256d az, __m256d bx, __m256d by, __m256d bz) {
  return _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(ax, bx), _mm256_mul_pd(ay, by)),
                       _mm256_mul_pd(az, bz));
}

// a x b, component by component as Eigen's cross.
inline void cross3(__m256d ax, __m256d ay, __m256d az, __m256d bx, __m256d by, __m256d bz,
                   __m256d& cx, __m256d& cy, __m256d& cz) {
  cx = _mm256_sub_pd(_mm256_mul_pd(ay, bz), _mm256_mul_pd(az, by));
  cy = _mm256_sub_pd(_mm256_mul_pd(az, bx), _mm256_mul_pd(ax, bz));
  cz = _mm256_sub_pd(_mm256_mul_pd(ax, by), _mm256_mul_pd(ay, bx));
}

// The element-spring coefficients a lane each (ContactInputs::laws): kn, ks dt, eta_n,
// eta_s, mu and 1 / ks, of the first law, or of each lane's pair (`lanes`).
struct LaneLaws {
  __m256d kn, ksdt, eta_n, eta_s, mu, inv_ks;
  LaneLaws(const double* law, double dt)
      : kn(_mm256_set1_pd(law[0])),
        ksdt(_mm256_set1_pd(law[2] * dt)),
        eta_n(_mm256_set1_pd(law[1])),
        eta_s(_mm256_set1_pd(law[3])),
        mu(_mm256_set1_pd(law[4])),
        inv_ks(_mm256_set1_pd(law[5])) {}
  void lanes(const ContactInputs& L, const int* is, const int* js) {
    const double* l[4];
    for (int m = 0; m < 4; ++m)
      l[m] = L.laws + 6 * (L.material[is[m]] * L.n_materials + L.material[js[m]]);
    const double dt = L.dt;
    kn = _mm256_set_pd(l[3][0], l[2][0], l[1][0], l[0][0]);
    ksdt = _mm256_set_pd(l[3][2] * dt, l[2][2] * dt, l[1][2] * dt, l[0][2] * dt);
    eta_n = _mm256_set_pd(l[3][1], l[2][1], l[1][1], l[0][1]);
    eta_s = _mm256_set_pd(l[3][3], l[2][3], l[1][3], l[0][3]);
    mu = _mm256_set_pd(l[3][4], l[2][4], l[1][4], l[0][4]);
    inv_ks = _mm256_set_pd(l[3][5], l[2][5], l[1][5], l[0][5]);
  }
};

template <bool Energy, bool OneSet>
void bond_loop(std::size_t lo, std::size_t hi, const BondLoop& L) {
  const double* x = L.x;
  const double* rotation = L.rotation;
  double* sum = L.sum;
  const __m256d sign = _mm256_set1_pd(-0.0);
  const __m256d zero = _mm256_setzero_pd();
  const __m256d series_limit = _mm256_set1_pd(1.0 / 256);
  const __m256d c6 = _mm256_set1_pd(1.0 / 6), c40 = _mm256_set1_pd(3.0 / 40),
                c112 = _mm256_set1_pd(5.0 / 112);
  const __m256d half = _mm256_set1_pd(0.5), margin = _mm256_set1_pd(1 + kBreakScreen);
  __m256d k_pn = _mm256_set1_pd(L.k_pn[0]), k_ps = _mm256_set1_pd(L.k_ps[0]),
          beta = _mm256_set1_pd(L.beta[0]), cohesion = _mm256_set1_pd(L.cohesion[0]),
          mu = _mm256_set1_pd(L.mu[0]);
  double elastic = Energy ? *L.elastic_pore : 0.0;
  // A callback adds to the tally itself: hand it the running sum and take it back.
  auto scalar = [&](std::size_t a, std::size_t b) {
    if constexpr (Energy) *L.elastic_pore = elastic;
    L.scalar(L.context, a, b);
    if constexpr (Energy) elastic = *L.elastic_pore;
  };
  const std::size_t end = lo + (hi - lo) / 4 * 4;
  for (std::size_t k = lo; k < end; k += 4) {
    unsigned char* base = L.springs + 80 * k;
    // Read in order: ask for the springs ahead, as the scalar loop does.
    for (int c = 0; c < 5; ++c)
      _mm_prefetch(reinterpret_cast<const char*>(base + 80 * 16 + 64 * c), _MM_HINT_T0);
    double* s0 = reinterpret_cast<double*>(base);
    double* s1 = s0 + 10;
    double* s2 = s0 + 20;
    double* s3 = s0 + 30;
    const int* q0 = reinterpret_cast<const int*>(s0);
    const int* q1 = reinterpret_cast<const int*>(s1);
    const int* q2 = reinterpret_cast<const int*>(s2);
    const int* q3 = reinterpret_cast<const int*>(s3);
    if (!(base[12] & base[80 + 12] & base[160 + 12] & base[240 + 12])) {
      scalar(k, k + 4);  // a broken spring among them
      continue;
    }
    const int i0 = q0[0], j0 = q0[1], i1 = q1[0], j1 = q1[1];
    const int i2 = q2[0], j2 = q2[1], i3 = q3[0], j3 = q3[1];
    // The frame: dx, d = |dx|, n = dx / d.
    __m256d dxx, dxy;
    split_xy(_mm_sub_pd(_mm_loadu_pd(x + 2 * j0), _mm_loadu_pd(x + 2 * i0)),
             _mm_sub_pd(_mm_loadu_pd(x + 2 * j1), _mm_loadu_pd(x + 2 * i1)),
             _mm_sub_pd(_mm_loadu_pd(x + 2 * j2), _mm_loadu_pd(x + 2 * i2)),
             _mm_sub_pd(_mm_loadu_pd(x + 2 * j3), _mm_loadu_pd(x + 2 * i3)), dxx, dxy);
    const __m256d d =
        _mm256_sqrt_pd(_mm256_add_pd(_mm256_mul_pd(dxx, dxx), _mm256_mul_pd(dxy, dxy)));
    const __m256d nx = _mm256_div_pd(dxx, d), ny = _mm256_div_pd(dxy, d);
    // The spring's fields, four rows of (n_ref, d0, li0) and (k_r, rot_i0, rot_j0,
    // turn_ref).
    __m256d nlx, nly, d0, li0, k_r, rot_i0, rot_j0, turn;
    transpose4(_mm256_loadu_pd(s0 + 2), _mm256_loadu_pd(s1 + 2), _mm256_loadu_pd(s2 + 2),
               _mm256_loadu_pd(s3 + 2), nlx, nly, d0, li0);
    transpose4(_mm256_loadu_pd(s0 + 6), _mm256_loadu_pd(s1 + 6), _mm256_loadu_pd(s2 + 6),
               _mm256_loadu_pd(s3 + 6), k_r, rot_i0, rot_j0, turn);
    // The turn (advance_turn): the asin series where every lane is in its range (then no
    // reference moves and nothing is written back); else the group goes scalar.
    const __m256d sn = _mm256_sub_pd(_mm256_mul_pd(nlx, ny), _mm256_mul_pd(nly, nx));
    const __m256d cs = _mm256_add_pd(_mm256_mul_pd(nlx, nx), _mm256_mul_pd(nly, ny));
    const __m256d in_series =
        _mm256_and_pd(_mm256_cmp_pd(cs, zero, _CMP_GT_OQ),
                      _mm256_cmp_pd(_mm256_andnot_pd(sign, sn), series_limit, _CMP_LT_OQ));
    if (_mm256_movemask_pd(in_series) != 0xF) {
      scalar(k, k + 4);  // a reference to move
      continue;
    }
    const __m256d sq = _mm256_mul_pd(sn, sn);
    const __m256d poly =
        _mm256_add_pd(c6, _mm256_mul_pd(sq, _mm256_add_pd(c40, _mm256_mul_pd(sq, c112))));
    turn = _mm256_add_pd(turn, _mm256_add_pd(sn, _mm256_mul_pd(_mm256_mul_pd(sn, sq), poly)));
    if constexpr (!OneSet) {
      const int a = q0[2], b = q1[2], c = q2[2], e = q3[2];
      k_pn = _mm256_set_pd(L.k_pn[e], L.k_pn[c], L.k_pn[b], L.k_pn[a]);
      k_ps = _mm256_set_pd(L.k_ps[e], L.k_ps[c], L.k_ps[b], L.k_ps[a]);
      beta = _mm256_set_pd(L.beta[e], L.beta[c], L.beta[b], L.beta[a]);
      cohesion = _mm256_set_pd(L.cohesion[e], L.cohesion[c], L.cohesion[b], L.cohesion[a]);
      mu = _mm256_set_pd(L.mu[e], L.mu[c], L.mu[b], L.mu[a]);
    }
    // The law (Simulation::pore_springs' short kernel, operation for operation).
    const __m256d rot_i = _mm256_set_pd(rotation[i3], rotation[i2], rotation[i1], rotation[i0]);
    const __m256d rot_j = _mm256_set_pd(rotation[j3], rotation[j2], rotation[j1], rotation[j0]);
    const __m256d turn_i = _mm256_sub_pd(rot_i, rot_i0), turn_j = _mm256_sub_pd(rot_j, rot_j0);
    const __m256d stretch = _mm256_sub_pd(d, d0);
    const __m256d lj0 = _mm256_sub_pd(d0, li0);
    const __m256d u = _mm256_add_pd(_mm256_mul_pd(li0, _mm256_sub_pd(turn, turn_i)),
                                    _mm256_mul_pd(lj0, _mm256_sub_pd(turn, turn_j)));
    const __m256d delta = _mm256_sub_pd(turn_j, turn_i);
    const __m256d fs = _mm256_mul_pd(k_ps, u);
    const __m256d ft = _mm256_mul_pd(fs, _mm256_div_pd(d0, d));
    const __m256d line = _mm256_add_pd(
        cohesion, _mm256_mul_pd(mu, _mm256_mul_pd(_mm256_xor_pd(k_pn, sign), stretch)));
    const __m256d broken = _mm256_or_pd(
        _mm256_cmp_pd(d, _mm256_mul_pd(beta, d0), _CMP_GT_OQ),
        _mm256_cmp_pd(_mm256_mul_pd(_mm256_andnot_pd(sign, ft), margin), line, _CMP_GT_OQ));
    int take = ~_mm256_movemask_pd(broken) & 0xF;  // lanes the short law takes
    if constexpr (!OneSet)
      take &= (L.lean[q0[2]] ? 1 : 0) | (L.lean[q1[2]] ? 2 : 0) | (L.lean[q2[2]] ? 4 : 0) |
              (L.lean[q3[2]] ? 8 : 0);
    const __m256d mr = _mm256_mul_pd(k_r, delta);
    const __m256d fn = _mm256_mul_pd(k_pn, stretch);
    // on_i = k_pn stretch n + ft perp(n), perp(n) = (-n_y, n_x).
    const __m256d fx =
        _mm256_add_pd(_mm256_mul_pd(fn, nx), _mm256_mul_pd(ft, _mm256_xor_pd(ny, sign)));
    const __m256d fy = _mm256_add_pd(_mm256_mul_pd(fn, ny), _mm256_mul_pd(ft, nx));
    alignas(32) double mi[4], mj[4], e[4];
    _mm256_store_pd(mi, _mm256_add_pd(_mm256_mul_pd(fs, li0), mr));
    _mm256_store_pd(mj, _mm256_sub_pd(_mm256_mul_pd(fs, lj0), mr));
    if constexpr (Energy) {
      const __m256d en = _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(half, k_pn), stretch), stretch);
      const __m256d es = _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(half, k_ps), u), u);
      const __m256d er = _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(half, k_r), delta), delta);
      _mm256_store_pd(e, _mm256_add_pd(_mm256_add_pd(en, es), er));
    }
    __m128d on[4];  // on_i, a lane each
    lane_pairs(fx, fy, on);
    const int is[4] = {i0, i1, i2, i3}, js[4] = {j0, j1, j2, j3};
    // The scatter, a lane at a time in spring order (as the scalar loop adds them).
    for (int m = 0; m < 4; ++m) {
      if (!(take >> m & 1)) {
        if constexpr (Energy) *L.elastic_pore = elastic;
        alignas(32) double turns[4];
        _mm256_store_pd(turns, turn);
        L.reference(L.context, k + m, turns[m]);
        if constexpr (Energy) elastic = *L.elastic_pore;
        continue;
      }
      if constexpr (Energy) elastic += e[m];
      double* si = sum + 6 * is[m];
      double* sj = sum + 6 * js[m];
      _mm_storeu_pd(si, _mm_add_pd(_mm_loadu_pd(si), on[m]));
      _mm_storeu_pd(sj, _mm_sub_pd(_mm_loadu_pd(sj), on[m]));
      si[4] += mi[m];
      sj[4] += mj[m];
    }
  }
  if constexpr (Energy) *L.elastic_pore = elastic;
  if (end < hi) L.scalar(L.context, end, hi);
}

// Element-springs at four neighbour entries a lane each (Simulation::contacts, the
// half-step scheme, and element_spring_2d, operation for operation). A last group of
// fewer than four repeats its first entry in the lanes beyond, which are neither stored
// nor scattered.
template <bool Energy, bool OneLaw>
void contact_loop(std::size_t lo, std::size_t hi, ContactLoop& L) {
  const double *x = L.x, *v = L.v, *omega = L.omega, *radius = L.radius;
  const int* material = L.material;
  const int nm = L.n_materials;
  double* sum = L.sum;
  const __m256d sign = _mm256_set1_pd(-0.0);
  const __m256d zero = _mm256_setzero_pd();
  const __m256d half = _mm256_set1_pd(0.5);
  const __m256d max_overlap = _mm256_set1_pd(L.max_overlap);
  const __m256d deep_screen = _mm256_set1_pd(L.deep_screen);
  const double dt = L.dt;
  const bool dashpots = L.dashpots;
  const double* law0 = L.laws;
  LaneLaws coef(L.laws, dt);
  __m256d &kn = coef.kn, &ksdt = coef.ksdt, &eta_n = coef.eta_n, &eta_s = coef.eta_s, &mu = coef.mu,
          &inv_ks = coef.inv_ks;
  double elastic = 0, dissipated = 0;
  std::size_t deep_at = hi;
  double deep_overlap = 0;
  // One group at entry k: four lanes (`full`, known when compiled) or the last few.
  auto group = [&](std::size_t k, auto full) __attribute__((always_inline)) {
    const int lanes = decltype(full)::value ? 4 : static_cast<int>(hi - k);
    unsigned char* base = L.entries + 16 * k;
    _mm_prefetch(reinterpret_cast<const char*>(base + 16 * 32), _MM_HINT_T0);
    int is[4], js[4];
    double* fts[4];
    for (int m = 0; m < 4; ++m) {
      unsigned char* e = base + 16 * (m < lanes ? m : 0);
      is[m] = reinterpret_cast<const int*>(e)[0];
      js[m] = reinterpret_cast<const int*>(e)[1];
      fts[m] = reinterpret_cast<double*>(e + 8);
    }
    const __m256d ri = _mm256_set_pd(radius[is[3]], radius[is[2]], radius[is[1]], radius[is[0]]);
    const __m256d rj = _mm256_set_pd(radius[js[3]], radius[js[2]], radius[js[1]], radius[js[0]]);
    const __m256d before = _mm256_set_pd(*fts[3], *fts[2], *fts[1], *fts[0]);
    __m256d dxx, dxy;
    split_xy(_mm_sub_pd(_mm_loadu_pd(x + 2 * js[0]), _mm_loadu_pd(x + 2 * is[0])),
             _mm_sub_pd(_mm_loadu_pd(x + 2 * js[1]), _mm_loadu_pd(x + 2 * is[1])),
             _mm_sub_pd(_mm_loadu_pd(x + 2 * js[2]), _mm_loadu_pd(x + 2 * is[2])),
             _mm_sub_pd(_mm_loadu_pd(x + 2 * js[3]), _mm_loadu_pd(x + 2 * is[3])), dxx, dxy);
    const __m256d reach = _mm256_add_pd(ri, rj);
    const __m256d d2 = _mm256_add_pd(_mm256_mul_pd(dxx, dxx), _mm256_mul_pd(dxy, dxy));
    // In contact unless d2 >= reach^2 (a NaN distance counts as in contact, as there).
    const int touching =
        _mm256_movemask_pd(_mm256_cmp_pd(d2, _mm256_mul_pd(reach, reach), _CMP_NGE_UQ)) &
        ((1 << lanes) - 1);
    // A contact lost: its tangential spring's stored energy is released.
    auto release = [&](int m) {
      const double f = *fts[m];
      if (f * f == 0) return;
      const double* law = OneLaw ? law0 : L.laws + 6 * (material[is[m]] * nm + material[js[m]]);
      dissipated += 0.5 * (f * f) * law[5];
      *fts[m] = 0;
    };
    if (touching == 0) {
      for (int m = 0; m < lanes; ++m) release(m);
      return;
    }
    if constexpr (!OneLaw) coef.lanes(L, is, js);
    const __m256d d = _mm256_sqrt_pd(d2);
    const __m256d nx = _mm256_div_pd(dxx, d), ny = _mm256_div_pd(dxy, d);
    const __m256d mny = _mm256_xor_pd(ny, sign);  // t = (-n_y, n_x)
    const __m256d li = _mm256_mul_pd(half, _mm256_sub_pd(_mm256_add_pd(d, ri), rj));
    const __m256d lj = _mm256_sub_pd(d, li);
    __m256d dvx, dvy;
    split_xy(_mm_sub_pd(_mm_loadu_pd(v + 2 * js[0]), _mm_loadu_pd(v + 2 * is[0])),
             _mm_sub_pd(_mm_loadu_pd(v + 2 * js[1]), _mm_loadu_pd(v + 2 * is[1])),
             _mm_sub_pd(_mm_loadu_pd(v + 2 * js[2]), _mm_loadu_pd(v + 2 * is[2])),
             _mm_sub_pd(_mm_loadu_pd(v + 2 * js[3]), _mm_loadu_pd(v + 2 * is[3])), dvx, dvy);
    const __m256d wi = _mm256_set_pd(omega[is[3]], omega[is[2]], omega[is[1]], omega[is[0]]);
    const __m256d wj = _mm256_set_pd(omega[js[3]], omega[js[2]], omega[js[1]], omega[js[0]]);
    const __m256d vn = _mm256_add_pd(_mm256_mul_pd(dvx, nx), _mm256_mul_pd(dvy, ny));
    const __m256d vt = _mm256_sub_pd(_mm256_add_pd(_mm256_mul_pd(dvx, mny), _mm256_mul_pd(dvy, nx)),
                                     _mm256_add_pd(_mm256_mul_pd(wj, lj), _mm256_mul_pd(wi, li)));
    const __m256d overlap = _mm256_sub_pd(reach, d);
    if (deep_at == hi) {
      const int deep = _mm256_movemask_pd(_mm256_and_pd(
                           _mm256_cmp_pd(overlap, deep_screen, _CMP_GT_OQ),
                           _mm256_cmp_pd(overlap, _mm256_mul_pd(max_overlap, _mm256_min_pd(ri, rj)),
                                         _CMP_GT_OQ))) &
                       touching;
      if (deep != 0) {
        const int m = __builtin_ctz(static_cast<unsigned>(deep));
        alignas(32) double o[4];
        _mm256_store_pd(o, overlap);
        deep_at = k + m, deep_overlap = o[m];
      }
    }
    // The law: normal spring and dashpot, tangential spring, Coulomb slider.
    const __m256d dash_n = _mm256_mul_pd(eta_n, vn);
    const __m256d fn = _mm256_sub_pd(_mm256_mul_pd(kn, overlap), dash_n);
    const __m256d limit = _mm256_mul_pd(mu, _mm256_max_pd(zero, fn));  // (0 > fn) ? 0 : fn
    const __m256d trial = _mm256_add_pd(before, _mm256_mul_pd(ksdt, vt));
    const __m256d slip_mask = _mm256_cmp_pd(_mm256_andnot_pd(sign, trial), limit, _CMP_GT_OQ);
    const int slip = _mm256_movemask_pd(slip_mask);
    const __m256d capped = _mm256_or_pd(_mm256_andnot_pd(sign, limit), _mm256_and_pd(sign, trial));
    const __m256d ft = _mm256_blendv_pd(trial, capped, slip_mask);
    const __m256d dash_t = _mm256_andnot_pd(slip_mask, _mm256_mul_pd(eta_s, vt));
    const __m256d out_ft = _mm256_blendv_pd(_mm256_add_pd(ft, dash_t), ft, slip_mask);
    alignas(32) double slipped[4], ftv[4], ea[4], eb[4], mi[4], mj[4];
    if (slip != 0)
      _mm256_store_pd(
          slipped, _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(half, _mm256_add_pd(capped, before)),
                                               _mm256_sub_pd(trial, capped)),
                                 inv_ks));
    _mm256_store_pd(ftv, ft);
    if constexpr (Energy) {
      _mm256_store_pd(ea, _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(half, kn), overlap), overlap));
      _mm256_store_pd(eb, _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(half, ft), ft), inv_ks));
    }
    // on i: ft t - fn n; i turns by l_i ft, j by l_j ft.
    const __m256d fx = _mm256_sub_pd(_mm256_mul_pd(out_ft, mny), _mm256_mul_pd(fn, nx));
    const __m256d fy = _mm256_sub_pd(_mm256_mul_pd(out_ft, nx), _mm256_mul_pd(fn, ny));
    const __m256d m_i = _mm256_mul_pd(li, out_ft), m_j = _mm256_mul_pd(lj, out_ft);
    // With dashpots, each lane's (force, dashpot force) as one row and (moment, dashpot
    // moment) as a pair: ElementSum's layout, so a side takes two adds. Without, the force
    // as a pair and the moments alone.
    __m256d row[4];
    __m128d on[4], turn_i[4], turn_j[4];
    if (dashpots) {
      const __m256d px = _mm256_add_pd(_mm256_mul_pd(dash_n, nx), _mm256_mul_pd(dash_t, mny));
      const __m256d py = _mm256_add_pd(_mm256_mul_pd(dash_n, ny), _mm256_mul_pd(dash_t, nx));
      transpose4(fx, fy, px, py, row[0], row[1], row[2], row[3]);
      lane_pairs(m_i, _mm256_mul_pd(li, dash_t), turn_i);
      lane_pairs(m_j, _mm256_mul_pd(lj, dash_t), turn_j);
    } else {
      lane_pairs(fx, fy, on);
      _mm256_store_pd(mi, m_i);
      _mm256_store_pd(mj, m_j);
    }
    // Lane by lane in entry order, as the scalar loop adds them.
    for (int m = 0; m < lanes; ++m) {
      if (!(touching >> m & 1)) {
        release(m);
        continue;
      }
      if constexpr (Energy) elastic += ea[m];
      if (slip >> m & 1) dissipated += slipped[m];
      if constexpr (Energy) elastic += eb[m];
      *fts[m] = ftv[m];
      double* si = sum + 6 * is[m];
      double* sj = sum + 6 * js[m];
      if (dashpots) {
        _mm256_storeu_pd(si, _mm256_add_pd(_mm256_loadu_pd(si), row[m]));
        _mm_storeu_pd(si + 4, _mm_add_pd(_mm_loadu_pd(si + 4), turn_i[m]));
        _mm256_storeu_pd(sj, _mm256_sub_pd(_mm256_loadu_pd(sj), row[m]));
        _mm_storeu_pd(sj + 4, _mm_add_pd(_mm_loadu_pd(sj + 4), turn_j[m]));
        continue;
      }
      _mm_storeu_pd(si, _mm_add_pd(_mm_loadu_pd(si), on[m]));
      _mm_storeu_pd(sj, _mm_sub_pd(_mm_loadu_pd(sj), on[m]));
      si[4] += mi[m];
      sj[4] += mj[m];
    }
  };
  const std::size_t end = lo + (hi - lo) / 4 * 4;
  for (std::size_t k = lo; k < end; k += 4) group(k, std::true_type{});
  if (end < hi) group(end, std::false_type{});
  L.elastic = elastic, L.dissipated = dissipated;
  L.deep_at = deep_at, L.deep_overlap = deep_overlap;
}

// The 3-D contact law over the touching entries of one block (ContactLoop3), four a
// group, the last group's spare lanes a copy of its last entry (computed, not stored).
template <bool Energy, bool OneLaw>
void contact_loop_3d(ContactLoop3& L) {
  const double* x = L.x;
  const double* v = L.v;
  const double* omega = L.omega;
  const double* radius = L.radius;
  double* sum = L.sum;
  const double dt = L.dt;
  // Three doubles of a row (the fourth lane zero, never read: the last element's row
  // may end the array).
  const __m256i three = _mm256_setr_epi64x(-1, -1, -1, 0);
  auto row3 = [three](const double* p) { return _mm256_maskload_pd(p, three); };
  const __m256d sign = _mm256_set1_pd(-0.0), zero = _mm256_setzero_pd();
  const __m256d half = _mm256_set1_pd(0.5), one = _mm256_set1_pd(1.0);
  const __m256d max_overlap = _mm256_set1_pd(L.max_overlap);
  LaneLaws coef(L.laws, dt);
  __m256d &kn = coef.kn, &ksdt = coef.ksdt, &eta_n = coef.eta_n, &eta_s = coef.eta_s, &mu = coef.mu,
          &inv_ks = coef.inv_ks;
  double elastic = L.elastic, dissipated = L.dissipated;
  std::size_t deep_at = L.deep_at;
  double deep_overlap = L.deep_overlap;
  const std::size_t n = L.count;
  const __m256d dash_on = L.dashpots ? _mm256_castsi256_pd(_mm256_set1_epi64x(-1)) : zero;
  // One group's law, without a branch, into r; then its sums and histories, lane by lane.
  // Two groups are computed before either is scattered. Their chains of square roots and
  // divisions are not what bounds the loop: one, two or three groups interleaved operation
  // by operation ran at the same speed (2026-12-17); its instructions do (gathers,
  // transposes and the scatter, which with the rows it builds is nearly half its time).
  struct Group {
    int lanes, deep;
    int is[4], js[4];
    std::size_t ks[4];
    double* ent[4];
    __m256d ai[4], bi[4], ci[4], bj[4], cj[4], out[4];
    alignas(32) double slipped[4], ea[4], eb[4], overlap[4];
  };
  auto compute = [&](std::size_t g, Group & r) __attribute__((always_inline)) {
    const int lanes = n - g < 4 ? static_cast<int>(n - g) : 4;
    r.lanes = lanes;
    int* is = r.is;
    int* js = r.js;
    std::size_t* ks = r.ks;
    double** ent = r.ent;
    for (int m = 0; m < 4; ++m) {
      ks[m] = L.touching[g + (m < lanes ? m : lanes - 1)];
      ent[m] = reinterpret_cast<double*>(L.entries + 32 * ks[m]);
      is[m] = reinterpret_cast<const int*>(ent[m])[0];
      js[m] = reinterpret_cast<const int*>(ent[m])[1];
    }
    if constexpr (!OneLaw) coef.lanes(L, is, js);
    // The pair frame (pair_frame<3>): dx, d, n = dx (1 / d), the lever arms, and the
    // relative velocity at the common point (v_j - v_i) + n x (l_i w_i + l_j w_j).
    __m256d dx, dy, dz, dvx, dvy, dvz, wix, wiy, wiz, wjx, wjy, wjz, rows, ftx, fty, ftz, unused;
    transpose4(_mm256_sub_pd(row3(x + 3 * js[0]), row3(x + 3 * is[0])),
               _mm256_sub_pd(row3(x + 3 * js[1]), row3(x + 3 * is[1])),
               _mm256_sub_pd(row3(x + 3 * js[2]), row3(x + 3 * is[2])),
               _mm256_sub_pd(row3(x + 3 * js[3]), row3(x + 3 * is[3])), dx, dy, dz, unused);
    transpose4(_mm256_sub_pd(row3(v + 3 * js[0]), row3(v + 3 * is[0])),
               _mm256_sub_pd(row3(v + 3 * js[1]), row3(v + 3 * is[1])),
               _mm256_sub_pd(row3(v + 3 * js[2]), row3(v + 3 * is[2])),
               _mm256_sub_pd(row3(v + 3 * js[3]), row3(v + 3 * is[3])), dvx, dvy, dvz, unused);
    transpose4(row3(omega + 3 * is[0]), row3(omega + 3 * is[1]), row3(omega + 3 * is[2]),
               row3(omega + 3 * is[3]), wix, wiy, wiz, unused);
    transpose4(row3(omega + 3 * js[0]), row3(omega + 3 * js[1]), row3(omega + 3 * js[2]),
               row3(omega + 3 * js[3]), wjx, wjy, wjz, unused);
    // The entries whole: (i and j, ft): the first lane passes i and j through untouched.
    transpose4(_mm256_loadu_pd(ent[0]), _mm256_loadu_pd(ent[1]), _mm256_loadu_pd(ent[2]),
               _mm256_loadu_pd(ent[3]), rows, ftx, fty, ftz);
    const __m256d ri = _mm256_set_pd(radius[is[3]], radius[is[2]], radius[is[1]], radius[is[0]]);
    const __m256d rj = _mm256_set_pd(radius[js[3]], radius[js[2]], radius[js[1]], radius[js[0]]);
    const __m256d reach = _mm256_add_pd(ri, rj);
    const __m256d d = _mm256_sqrt_pd(dot3(dx, dy, dz, dx, dy, dz));
    const __m256d inv_d = _mm256_div_pd(one, d);
    const __m256d nx = _mm256_mul_pd(dx, inv_d), ny = _mm256_mul_pd(dy, inv_d),
                  nz = _mm256_mul_pd(dz, inv_d);
    const __m256d li = _mm256_mul_pd(half, _mm256_sub_pd(_mm256_add_pd(d, ri), rj));
    const __m256d lj = _mm256_sub_pd(d, li);
    const __m256d sx = _mm256_add_pd(_mm256_mul_pd(li, wix), _mm256_mul_pd(lj, wjx));
    const __m256d sy = _mm256_add_pd(_mm256_mul_pd(li, wiy), _mm256_mul_pd(lj, wjy));
    const __m256d sz = _mm256_add_pd(_mm256_mul_pd(li, wiz), _mm256_mul_pd(lj, wjz));
    __m256d cx, cy, cz;
    cross3(nx, ny, nz, sx, sy, sz, cx, cy, cz);
    const __m256d vrx = _mm256_add_pd(dvx, cx), vry = _mm256_add_pd(dvy, cy),
                  vrz = _mm256_add_pd(dvz, cz);
    const __m256d vn = dot3(vrx, vry, vrz, nx, ny, nz);
    const __m256d vtx = _mm256_sub_pd(vrx, _mm256_mul_pd(vn, nx));
    const __m256d vty = _mm256_sub_pd(vry, _mm256_mul_pd(vn, ny));
    const __m256d vtz = _mm256_sub_pd(vrz, _mm256_mul_pd(vn, nz));
    const __m256d overlap = _mm256_sub_pd(reach, d);
    r.deep = _mm256_movemask_pd(_mm256_cmp_pd(
                 overlap, _mm256_mul_pd(max_overlap, _mm256_min_pd(rj, ri)), _CMP_GT_OQ)) &
             ((1 << lanes) - 1);
    _mm256_store_pd(r.overlap, overlap);
    // The law (element_spring_force<3>): normal spring and dashpot.
    const __m256d dash_n = _mm256_mul_pd(eta_n, vn);
    const __m256d fn = _mm256_sub_pd(_mm256_mul_pd(kn, overlap), dash_n);
    const __m256d limit = _mm256_mul_pd(mu, _mm256_max_pd(zero, fn));  // (0 > fn) ? 0 : fn
    // The history into the tangent plane (rotate_into_tangent_plane): unchanged when
    // zero, zero when normal, else projected and rescaled to its length.
    const __m256d b2 = dot3(ftx, fty, ftz, ftx, fty, ftz);
    const __m256d along = dot3(ftx, fty, ftz, nx, ny, nz);
    const __m256d px = _mm256_sub_pd(ftx, _mm256_mul_pd(along, nx));
    const __m256d py = _mm256_sub_pd(fty, _mm256_mul_pd(along, ny));
    const __m256d pz = _mm256_sub_pd(ftz, _mm256_mul_pd(along, nz));
    const __m256d a2 = dot3(px, py, pz, px, py, pz);
    const __m256d scale = _mm256_sqrt_pd(_mm256_div_pd(b2, a2));
    const __m256d was_zero = _mm256_cmp_pd(b2, zero, _CMP_EQ_OQ);
    const __m256d normal = _mm256_cmp_pd(a2, zero, _CMP_EQ_OQ);
    auto turned = [&](__m256d f, __m256d p) {
      return _mm256_blendv_pd(_mm256_andnot_pd(normal, _mm256_mul_pd(p, scale)), f, was_zero);
    };
    const __m256d bx = turned(ftx, px), by = turned(fty, py), bz = turned(ftz, pz);
    // The trial spring and the Coulomb slider.
    const __m256d tx = _mm256_add_pd(bx, _mm256_mul_pd(ksdt, vtx));
    const __m256d ty = _mm256_add_pd(by, _mm256_mul_pd(ksdt, vty));
    const __m256d tz = _mm256_add_pd(bz, _mm256_mul_pd(ksdt, vtz));
    const __m256d t2 = dot3(tx, ty, tz, tx, ty, tz);
    const __m256d slip_mask = _mm256_cmp_pd(t2, _mm256_mul_pd(limit, limit), _CMP_GT_OQ);
    // Sliding: the spring held at the Coulomb limit, and what the slider dissipates
    // (computed in every lane; a stick lane's is +0, whose sum adds nothing to the bit
    // where the scalar loop adds nothing: no branch, in the law or in the scatter).
    const __m256d f = _mm256_div_pd(limit, _mm256_sqrt_pd(t2));
    const __m256d capx = _mm256_mul_pd(tx, f), capy = _mm256_mul_pd(ty, f),
                  capz = _mm256_mul_pd(tz, f);
    _mm256_store_pd(
        r.slipped,
        _mm256_and_pd(
            _mm256_mul_pd(
                _mm256_mul_pd(half, dot3(_mm256_add_pd(capx, bx), _mm256_add_pd(capy, by),
                                         _mm256_add_pd(capz, bz), _mm256_sub_pd(tx, capx),
                                         _mm256_sub_pd(ty, capy), _mm256_sub_pd(tz, capz))),
                inv_ks),
            slip_mask));
    // The new history.
    const __m256d fx = _mm256_blendv_pd(tx, capx, slip_mask),
                  fy = _mm256_blendv_pd(ty, capy, slip_mask),
                  fz = _mm256_blendv_pd(tz, capz, slip_mask);
    // Sticking: the spring and its dashpot; sliding: the slider alone. The tangential
    // force u, and the dashpots' force on i, q.
    const __m256d edx = _mm256_mul_pd(eta_s, vtx), edy = _mm256_mul_pd(eta_s, vty),
                  edz = _mm256_mul_pd(eta_s, vtz);
    const __m256d ux = _mm256_blendv_pd(_mm256_add_pd(fx, edx), fx, slip_mask);
    const __m256d uy = _mm256_blendv_pd(_mm256_add_pd(fy, edy), fy, slip_mask);
    const __m256d uz = _mm256_blendv_pd(_mm256_add_pd(fz, edz), fz, slip_mask);
    const __m256d pnx = _mm256_mul_pd(dash_n, nx), pny = _mm256_mul_pd(dash_n, ny),
                  pnz = _mm256_mul_pd(dash_n, nz);
    // Without dashpots their sums stay zero (the kicks do not read them).
    const __m256d qx =
        _mm256_and_pd(_mm256_blendv_pd(_mm256_add_pd(pnx, edx), pnx, slip_mask), dash_on);
    const __m256d qy =
        _mm256_and_pd(_mm256_blendv_pd(_mm256_add_pd(pny, edy), pny, slip_mask), dash_on);
    const __m256d qz =
        _mm256_and_pd(_mm256_blendv_pd(_mm256_add_pd(pnz, edz), pnz, slip_mask), dash_on);
    if constexpr (Energy) {
      _mm256_store_pd(r.ea,
                      _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(half, kn), overlap), overlap));
      _mm256_store_pd(r.eb,
                      _mm256_mul_pd(_mm256_mul_pd(half, dot3(fx, fy, fz, fx, fy, fz)), inv_ks));
    }
    // On i: -fn n + the tangential force, at the common point (add_at_common_point):
    // c = n x on_i turns i by l_i c and j by l_j c; the dashpots' share likewise.
    const __m256d mfn = _mm256_xor_pd(fn, sign);
    const __m256d ox = _mm256_add_pd(_mm256_mul_pd(mfn, nx), ux);
    const __m256d oy = _mm256_add_pd(_mm256_mul_pd(mfn, ny), uy);
    const __m256d oz = _mm256_add_pd(_mm256_mul_pd(mfn, nz), uz);
    __m256d mx, my, mz;
    cross3(nx, ny, nz, ox, oy, oz, mx, my, mz);
    __m256d gx, gy, gz;  // n x the dashpots' force
    cross3(nx, ny, nz, qx, qy, qz, gx, gy, gz);
    // Each lane's rows of ElementSum<3> (force, dashpot force, moment, dashpot moment):
    // i adds (on, q, l_i c, l_i g), j adds (-on, -q, l_j c, l_j g); a - b is a + (-b).
    __m256d *ai = r.ai, *bi = r.bi, *ci = r.ci, *bj = r.bj, *cj = r.cj;
    transpose4(ox, oy, oz, qx, ai[0], ai[1], ai[2], ai[3]);
    transpose4(qy, qz, _mm256_mul_pd(li, mx), _mm256_mul_pd(li, my), bi[0], bi[1], bi[2], bi[3]);
    transpose4(_mm256_mul_pd(li, mz), _mm256_mul_pd(li, gx), _mm256_mul_pd(li, gy),
               _mm256_mul_pd(li, gz), ci[0], ci[1], ci[2], ci[3]);
    transpose4(_mm256_xor_pd(qy, sign), _mm256_xor_pd(qz, sign), _mm256_mul_pd(lj, mx),
               _mm256_mul_pd(lj, my), bj[0], bj[1], bj[2], bj[3]);
    transpose4(_mm256_mul_pd(lj, mz), _mm256_mul_pd(lj, gx), _mm256_mul_pd(lj, gy),
               _mm256_mul_pd(lj, gz), cj[0], cj[1], cj[2], cj[3]);
    // The new histories with each entry's i and j.
    transpose4(rows, fx, fy, fz, r.out[0], r.out[1], r.out[2], r.out[3]);
  };
  auto scatter = [&](const Group& r) __attribute__((always_inline)) {
    if (r.deep != 0 && deep_at == L.none) {
      const int m = __builtin_ctz(static_cast<unsigned>(r.deep));
      deep_at = r.ks[m], deep_overlap = r.overlap[m];
    }
    // Lane by lane in entry order, as the scalar loop adds them.
    for (int m = 0; m < r.lanes; ++m) {
      if constexpr (Energy) elastic += r.ea[m];
      dissipated += r.slipped[m];
      if constexpr (Energy) elastic += r.eb[m];
      _mm256_storeu_pd(r.ent[m], r.out[m]);
      double* si = sum + 12 * r.is[m];
      double* sj = sum + 12 * r.js[m];
      _mm256_storeu_pd(si, _mm256_add_pd(_mm256_loadu_pd(si), r.ai[m]));
      _mm256_storeu_pd(si + 4, _mm256_add_pd(_mm256_loadu_pd(si + 4), r.bi[m]));
      _mm256_storeu_pd(si + 8, _mm256_add_pd(_mm256_loadu_pd(si + 8), r.ci[m]));
      _mm256_storeu_pd(sj, _mm256_sub_pd(_mm256_loadu_pd(sj), r.ai[m]));
      _mm256_storeu_pd(sj + 4, _mm256_add_pd(_mm256_loadu_pd(sj + 4), r.bj[m]));
      _mm256_storeu_pd(sj + 8, _mm256_add_pd(_mm256_loadu_pd(sj + 8), r.cj[m]));
    }
  };
  Group a, b;
  std::size_t g = 0;
  for (; g + 8 <= n; g += 8) {
    compute(g, a);
    compute(g + 4, b);
    scatter(a);
    scatter(b);
  }
  for (; g < n; g += 4) {
    compute(g, a);
    scatter(a);
  }
  L.elastic = elastic, L.dissipated = dissipated;
  L.deep_at = deep_at, L.deep_overlap = deep_overlap;
}

// Four consecutive 3-vectors (12 doubles at p) as their x, y and z rows, and back.
inline void load3x4(const double* p, __m256d& x, __m256d& y, __m256d& z) {
  const __m256d a0 = _mm256_loadu_pd(p);      // x0 y0 z0 x1
  const __m256d a1 = _mm256_loadu_pd(p + 4);  // y1 z1 x2 y2
  const __m256d a2 = _mm256_loadu_pd(p + 8);  // z2 x3 y3 z3
  x = _mm256_permute4x64_pd(_mm256_blend_pd(_mm256_blend_pd(a0, a1, 0b0100), a2, 0b0010), 0x6C);
  y = _mm256_permute_pd(_mm256_blend_pd(_mm256_blend_pd(a0, a1, 0b1001), a2, 0b0100), 0b0101);
  z = _mm256_permute4x64_pd(_mm256_blend_pd(_mm256_blend_pd(a0, a1, 0b0010), a2, 0b1001), 0xC6);
}
inline void store3x4(double* p, __m256d x, __m256d y, __m256d z) {
  const __m256d xs = _mm256_permute4x64_pd(x, 0x6C);  // x0 x3 x2 x1
  const __m256d ys = _mm256_permute_pd(y, 0b0101);    // y1 y0 y3 y2
  const __m256d zs = _mm256_permute4x64_pd(z, 0xC6);  // z2 z1 z0 z3
  _mm256_storeu_pd(p, _mm256_blend_pd(_mm256_blend_pd(xs, ys, 0b0010), zs, 0b0100));
  _mm256_storeu_pd(p + 4, _mm256_blend_pd(_mm256_blend_pd(ys, zs, 0b0010), xs, 0b0100));
  _mm256_storeu_pd(p + 8, _mm256_blend_pd(_mm256_blend_pd(zs, xs, 0b0010), ys, 0b0100));
}

// The 3-D first pass over elements [k, end) four at a time (ElementPass3); returns where
// it stopped: `end`, or a group with a turn beyond the quaternion step's series.
template <bool Close>
std::size_t element_loop_3d(std::size_t k, std::size_t end, ElementPass3& L) {
  const __m256d half = _mm256_set1_pd(L.half), dt = _mm256_set1_pd(L.dt);
  const __m256d gx = _mm256_set1_pd(L.g[0]), gy = _mm256_set1_pd(L.g[1]),
                gz = _mm256_set1_pd(L.g[2]);
  const __m256d work = _mm256_set1_pd(-0.5 * L.half);  // -1/2 (dt/2): the kick's work
  const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0), three = _mm256_set1_pd(3.0),
                halves = _mm256_set1_pd(0.5);
  const __m256d series = _mm256_set1_pd(1.0 / 4096), c8 = _mm256_set1_pd(0.125),
                c48 = _mm256_set1_pd(1.0 / 48), c24 = _mm256_set1_pd(1.0 / 24),
                c80 = _mm256_set1_pd(1.0 / 80);
  __m256d step2 = _mm256_set1_pd(L.step2), disp2 = _mm256_set1_pd(L.disp2);
  double closing = L.closing, lost = L.lost;
  for (; k < end; k += 4) {
    double* sum = L.sum + 12 * k;
    // The sums, four elements' rows of (force, dashpot force, moment, dashpot moment).
    __m256d fx, fy, fz, qx, qy, qz, mx, my, mz, px, py, pz;
    transpose4(_mm256_loadu_pd(sum), _mm256_loadu_pd(sum + 12), _mm256_loadu_pd(sum + 24),
               _mm256_loadu_pd(sum + 36), fx, fy, fz, qx);
    transpose4(_mm256_loadu_pd(sum + 4), _mm256_loadu_pd(sum + 16), _mm256_loadu_pd(sum + 28),
               _mm256_loadu_pd(sum + 40), qy, qz, mx, my);
    transpose4(_mm256_loadu_pd(sum + 8), _mm256_loadu_pd(sum + 20), _mm256_loadu_pd(sum + 32),
               _mm256_loadu_pd(sum + 44), mz, px, py, pz);
    // The increments (Kicks::increments): dt/2 (F / m + g), dt/2 M / I.
    const __m256d im = _mm256_loadu_pd(L.inv_mass + k);
    const __m256d ii = _mm256_mul_pd(half, _mm256_loadu_pd(L.inv_inertia + k));
    const __m256d dvx = _mm256_mul_pd(half, _mm256_add_pd(_mm256_mul_pd(im, fx), gx));
    const __m256d dvy = _mm256_mul_pd(half, _mm256_add_pd(_mm256_mul_pd(im, fy), gy));
    const __m256d dvz = _mm256_mul_pd(half, _mm256_add_pd(_mm256_mul_pd(im, fz), gz));
    const __m256d dwx = _mm256_mul_pd(ii, mx), dwy = _mm256_mul_pd(ii, my),
                  dwz = _mm256_mul_pd(ii, mz);
    __m256d vx, vy, vz, wx, wy, wz;
    load3x4(L.v + 3 * k, vx, vy, vz);
    load3x4(L.omega + 3 * k, wx, wy, wz);
    // A half-kick (Kicks::kick) and the work of the dashpots in it.
    auto kick = [&]() __attribute__((always_inline)) {
      const __m256d v0x = vx, v0y = vy, v0z = vz, w0x = wx, w0y = wy, w0z = wz;
      vx = _mm256_add_pd(vx, dvx), vy = _mm256_add_pd(vy, dvy), vz = _mm256_add_pd(vz, dvz);
      wx = _mm256_add_pd(wx, dwx), wy = _mm256_add_pd(wy, dwy), wz = _mm256_add_pd(wz, dwz);
      if (!L.dashpots) return zero;
      return _mm256_mul_pd(
          work, _mm256_add_pd(dot3(qx, qy, qz, _mm256_add_pd(v0x, vx), _mm256_add_pd(v0y, vy),
                                   _mm256_add_pd(v0z, vz)),
                              dot3(px, py, pz, _mm256_add_pd(w0x, wx), _mm256_add_pd(w0y, wy),
                                   _mm256_add_pd(w0z, wz))));
    };
    alignas(32) double closed[4], opened[4];
    if constexpr (Close) _mm256_store_pd(closed, kick());
    _mm256_store_pd(opened, kick());
    // The quaternion step (advance_rotation): the series where every turning lane is in
    // its range, else this group goes to the scalar pass.
    const __m256d a2 = _mm256_mul_pd(_mm256_mul_pd(dot3(wx, wy, wz, wx, wy, wz), dt), dt);
    const __m256d still = _mm256_cmp_pd(a2, zero, _CMP_EQ_OQ);
    const __m256d small = _mm256_cmp_pd(a2, series, _CMP_LT_OQ);
    if (_mm256_movemask_pd(_mm256_or_pd(still, small)) != 0xF) break;
    const __m256d c = _mm256_sub_pd(
        one, _mm256_mul_pd(_mm256_mul_pd(a2, c8), _mm256_sub_pd(one, _mm256_mul_pd(a2, c48))));
    const __m256d s = _mm256_mul_pd(
        halves, _mm256_sub_pd(one, _mm256_mul_pd(_mm256_mul_pd(a2, c24),
                                                 _mm256_sub_pd(one, _mm256_mul_pd(a2, c80)))));
    const __m256d sdt = _mm256_mul_pd(s, dt);
    const __m256d tx = _mm256_mul_pd(sdt, wx), ty = _mm256_mul_pd(sdt, wy),
                  tz = _mm256_mul_pd(sdt, wz);
    double* rot = L.rotation + 4 * k;
    __m256d ox, oy, oz, ow;  // Eigen's coefficient order: x, y, z, w
    transpose4(_mm256_loadu_pd(rot), _mm256_loadu_pd(rot + 4), _mm256_loadu_pd(rot + 8),
               _mm256_loadu_pd(rot + 12), ox, oy, oz, ow);
    const __m256d nw = _mm256_sub_pd(_mm256_mul_pd(c, ow), dot3(tx, ty, tz, ox, oy, oz));
    const __m256d nx = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(c, ox), _mm256_mul_pd(ow, tx)),
                                     _mm256_sub_pd(_mm256_mul_pd(ty, oz), _mm256_mul_pd(tz, oy)));
    const __m256d ny = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(c, oy), _mm256_mul_pd(ow, ty)),
                                     _mm256_sub_pd(_mm256_mul_pd(tz, ox), _mm256_mul_pd(tx, oz)));
    const __m256d nz = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(c, oz), _mm256_mul_pd(ow, tz)),
                                     _mm256_sub_pd(_mm256_mul_pd(tx, oy), _mm256_mul_pd(ty, ox)));
    const __m256d r = _mm256_mul_pd(
        halves,
        _mm256_sub_pd(three,
                      _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(nx, nx), _mm256_mul_pd(ny, ny)),
                                    _mm256_add_pd(_mm256_mul_pd(nz, nz), _mm256_mul_pd(nw, nw)))));
    // A lane that does not turn keeps its quaternion.
    __m256d q[4];
    transpose4(_mm256_blendv_pd(_mm256_mul_pd(nx, r), ox, still),
               _mm256_blendv_pd(_mm256_mul_pd(ny, r), oy, still),
               _mm256_blendv_pd(_mm256_mul_pd(nz, r), oz, still),
               _mm256_blendv_pd(_mm256_mul_pd(nw, r), ow, still), q[0], q[1], q[2], q[3]);
    // The drift, and the largest step and drift since the list was built.
    const __m256d sx = _mm256_mul_pd(dt, vx), sy = _mm256_mul_pd(dt, vy),
                  sz = _mm256_mul_pd(dt, vz);
    __m256d x0, y0, z0, bx, by, bz;
    load3x4(L.x + 3 * k, x0, y0, z0);
    load3x4(L.x_at_build + 3 * k, bx, by, bz);
    const __m256d xx = _mm256_add_pd(x0, sx), xy = _mm256_add_pd(y0, sy),
                  xz = _mm256_add_pd(z0, sz);
    const __m256d ex = _mm256_sub_pd(xx, bx), ey = _mm256_sub_pd(xy, by),
                  ez = _mm256_sub_pd(xz, bz);
    // std::max(m, a) is (m < a) ? a : m, which is max_pd(a, m).
    step2 = _mm256_max_pd(dot3(sx, sy, sz, sx, sy, sz), step2);
    disp2 = _mm256_max_pd(dot3(ex, ey, ez, ex, ey, ez), disp2);
    // Stores, and the sums zeroed for the coming force evaluation.
    store3x4(L.v + 3 * k, vx, vy, vz);
    store3x4(L.omega + 3 * k, wx, wy, wz);
    store3x4(L.x + 3 * k, xx, xy, xz);
    for (int m = 0; m < 4; ++m) _mm256_storeu_pd(rot + 4 * m, q[m]);
    for (int m = 0; m < 12; ++m) _mm256_storeu_pd(sum + 4 * m, zero);
    for (int m = 0; m < 4; ++m) {
      if constexpr (Close) closing += closed[m];
      lost += opened[m];
    }
  }
  alignas(32) double a[4], b[4];
  _mm256_store_pd(a, step2);
  _mm256_store_pd(b, disp2);
  for (int m = 0; m < 4; ++m) {
    L.step2 = a[m] > L.step2 ? a[m] : L.step2;
    L.disp2 = b[m] > L.disp2 ? b[m] : L.disp2;
  }
  L.closing = closing, L.lost = lost;
  return k;
}

}  // namespace

void contacts_avx2(std::size_t lo, std::size_t hi, ContactLoop& loop) {
  if (loop.energy)
    loop.one_law ? contact_loop<true, true>(lo, hi, loop) : contact_loop<true, false>(lo, hi, loop);
  else
    loop.one_law ? contact_loop<false, true>(lo, hi, loop)
                 : contact_loop<false, false>(lo, hi, loop);
}

void contacts_3d_avx2(ContactLoop3& loop) {
  if (loop.energy)
    loop.one_law ? contact_loop_3d<true, true>(loop) : contact_loop_3d<true, false>(loop);
  else
    loop.one_law ? contact_loop_3d<false, true>(loop) : contact_loop_3d<false, false>(loop);
}

std::size_t open_elements_3d_avx2(std::size_t k, std::size_t end, ElementPass3& pass) {
  return pass.close ? element_loop_3d<true>(k, end, pass) : element_loop_3d<false>(k, end, pass);
}

void pore_springs_avx2(std::size_t lo, std::size_t hi, const BondLoop& loop) {
  if (loop.energy)
    loop.one_set ? bond_loop<true, true>(lo, hi, loop) : bond_loop<true, false>(lo, hi, loop);
  else
    loop.one_set ? bond_loop<false, true>(lo, hi, loop) : bond_loop<false, false>(lo, hi, loop);
}

}  // namespace edem::simd

#else  // no AVX2 here: the scalar loops only

#include <cstdlib>

namespace edem::simd {
bool avx2_available() { return false; }
void pore_springs_avx2(std::size_t, std::size_t, const BondLoop&) { std::abort(); }
void contacts_avx2(std::size_t, std::size_t, ContactLoop&) { std::abort(); }
void contacts_3d_avx2(ContactLoop3&) { std::abort(); }
std::size_t open_elements_3d_avx2(std::size_t, std::size_t, ElementPass3&) { std::abort(); }
}  // namespace edem::simd

#endif
