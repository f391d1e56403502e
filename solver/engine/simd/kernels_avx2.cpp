// The AVX2 pair loops (simd_kernels.hpp): four pore-springs, or four neighbour entries (2-D),
// or four touching entries (3-D), a lane each, in the scalar kernels' operations
// (Simulation::pore_springs and contacts). Compiled with -mavx2 only: without FMA no product and
// sum is fused, so each lane rounds as the scalar code does.
#include "engine/simd/kernels.hpp"

#if defined(__AVX2__) && !defined(__FMA__)
#include <immintrin.h>

#include <type_traits>

#include "engine/simd/bond_loops.hpp"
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
    loop.one_set ? bond_loop_2d<F4, true, true>(lo, hi, loop)
                 : bond_loop_2d<F4, true, false>(lo, hi, loop);
  else
    loop.one_set ? bond_loop_2d<F4, false, true>(lo, hi, loop)
                 : bond_loop_2d<F4, false, false>(lo, hi, loop);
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
