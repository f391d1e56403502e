// The AVX2 pair loops (simd_kernels.hpp): four pore-springs, or four neighbour entries (2-D),
// or four touching entries (3-D), a lane each, in the scalar kernels' operations
// (Simulation::pore_springs and contacts). Compiled with -mavx2 only: without FMA no product and
// sum is fused, so each lane rounds as the scalar code does.
#include "engine/simd/kernels.hpp"

#if defined(__AVX2__) && !defined(__FMA__)
#include <immintrin.h>

#include <type_traits>

#include "engine/simd/contact_loops.hpp"
#include "engine/simd/lanes_avx2.hpp"

namespace edem::simd {

bool avx2_available() { return __builtin_cpu_supports("avx2"); }

namespace {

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
    loop.one_law ? contact_loop_2d<F4, true, true>(lo, hi, loop)
                 : contact_loop_2d<F4, true, false>(lo, hi, loop);
  else
    loop.one_law ? contact_loop_2d<F4, false, true>(lo, hi, loop)
                 : contact_loop_2d<F4, false, false>(lo, hi, loop);
}

void contacts_3d_avx2(ContactLoop3& loop) {
  if (loop.energy)
    loop.one_law ? contact_loop_3d<F4, true, true>(loop) : contact_loop_3d<F4, true, false>(loop);
  else
    loop.one_law ? contact_loop_3d<F4, false, true>(loop) : contact_loop_3d<F4, false, false>(loop);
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
