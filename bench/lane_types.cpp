// The choice of lane type, measured: the 3-D contact law (the pair frame, the element-
// spring and its vector outputs, model/laws/contact/) on four lanes of the project's own
// AVX2 type (engine/simd/lanes_avx2.hpp: F4) and of std::experimental::simd (GCC 12's
// libstdc++, native ABI: four doubles with -mavx2), over the same contacts stored a lane
// apart (no gathers or scatters: the arithmetic alone, which is what the lane type
// decides). Both must give the same bits, which the program checks before timing.
// Run: build/release/bench/edem_lane_types; instructions per contact:
// valgrind --tool=callgrind build/release/bench/edem_lane_types --passes=100 --lanes=F4
// (or --lanes=StdSimd), against --passes=0.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <experimental/simd>
#include <vector>

#include "engine/simd/lanes_avx2.hpp"
#include "model/laws/contact/element_spring.hpp"
#include "model/scene.hpp"

namespace edem::simd {
namespace {

namespace stdx = std::experimental;

// std::experimental::simd in the laws' vocabulary (core/lanes.hpp): its operators, and
// the functions with the scalar code's NaN and signed-zero order (where() selects).
struct MX {
  stdx::native_simd_mask<double> m;
};
struct SX {
  stdx::native_simd<double> v;
  SX() = default;
  SX(double x) : v(x) {}
  explicit SX(stdx::native_simd<double> x) : v(x) {}
  static constexpr int width = 4;
};
inline SX operator+(SX a, SX b) { return SX(a.v + b.v); }
inline SX operator-(SX a, SX b) { return SX(a.v - b.v); }
inline SX operator*(SX a, SX b) { return SX(a.v * b.v); }
inline SX operator/(SX a, SX b) { return SX(a.v / b.v); }
inline SX operator-(SX a) { return SX(-a.v); }
inline MX operator>(SX a, SX b) { return {a.v > b.v}; }
inline MX operator>=(SX a, SX b) { return {a.v >= b.v}; }
inline MX operator<(SX a, SX b) { return {a.v < b.v}; }
inline MX operator<=(SX a, SX b) { return {a.v <= b.v}; }
inline MX operator==(SX a, SX b) { return {a.v == b.v}; }
inline MX operator!=(SX a, SX b) { return {a.v != b.v}; }
inline MX operator&&(MX a, MX b) { return {a.m && b.m}; }
inline MX operator||(MX a, MX b) { return {a.m || b.m}; }
inline MX operator!(MX a) { return {!a.m}; }
inline SX select(MX m, SX a, SX b) {
  auto r = b.v;
  stdx::where(m.m, r) = a.v;
  return SX(r);
}
inline SX sqrt(SX a) { return SX(stdx::sqrt(a.v)); }
inline SX abs(SX a) { return SX(stdx::abs(a.v)); }
inline SX max(SX a, SX b) { return select(a < b, b, a); }
inline SX min(SX a, SX b) { return select(b < a, b, a); }
inline SX copysign(SX m, SX s) { return SX(stdx::copysign(m.v, s.v)); }
inline bool maybe(MX) { return true; }
inline bool any(MX m) { return stdx::any_of(m.m); }
inline bool all(MX m) { return stdx::all_of(m.m); }

}  // namespace
}  // namespace edem::simd

namespace edem::law {
template <>
struct Number<simd::SX> {
  using Mask = simd::MX;
  static constexpr int width = 4;
};
}  // namespace edem::law

namespace {

using namespace edem;

// N contacts, each quantity a column of doubles (contact k in place k).
struct Contacts {
  static constexpr int kFields = 20;  // dx, dv, wi, wj (3 each), ri, rj, ft (3), ...
  std::size_t n;
  std::vector<double> in, out;
  explicit Contacts(std::size_t count) : n(count), in(kFields * count), out(9 * count) {
    std::srand(7);
    auto u = [] { return std::rand() / static_cast<double>(RAND_MAX) - 0.5; };
    for (std::size_t k = 0; k < n; ++k) {
      const double d = 0.199 + 0.0005 * u();  // radii 0.1: in contact
      const double a = 6.0 * u(), b = 3.0 * u();
      double* c = &in[0] + k;
      c[0 * n] = d * std::cos(a) * std::cos(b), c[1 * n] = d * std::sin(a) * std::cos(b);
      c[2 * n] = d * std::sin(b);
      for (int f = 3; f < 12; ++f) c[f * n] = 0.5 * u();
      c[12 * n] = c[13 * n] = 0.1;
      for (int f = 14; f < 17; ++f) c[f * n] = 20.0 * u();  // the history, N
    }
  }
};

template <class L>
L lanes(const double* p) {
  if constexpr (std::is_same_v<L, simd::F4>)
    return L(_mm256_loadu_pd(p));
  else
    return L(std::experimental::native_simd<double>(p, std::experimental::element_aligned));
}
template <class L>
void put(double* p, L a) {
  if constexpr (std::is_same_v<L, simd::F4>)
    _mm256_storeu_pd(p, a.v);
  else
    a.v.copy_to(p, std::experimental::element_aligned);
}

// The law over every contact, four at a time: forces on i, dashpot shares and histories.
template <class L>
void run(Contacts& c, const ContactCoef& coef) {
  const std::size_t n = c.n;
  const double* cf = reinterpret_cast<const double*>(&coef);
  const auto k =
      law::gather_fields<L, ElementSpring::Coef<L>>([cf](std::size_t f) { return L(cf[f]); });
  const L dt(1e-4);
  for (std::size_t m = 0; m < n; m += 4) {
    auto col = [&](int f) { return lanes<L>(&c.in[f * n + m]); };
    const law::LaneVec<L, 3> dx(col(0), col(1), col(2)), dv(col(3), col(4), col(5));
    const law::LaneVec<L, 3> wi(col(6), col(7), col(8)), wj(col(9), col(10), col(11));
    const L ri = col(12), rj = col(13);
    ElementSpring::History<L, 3> h;
    h.tangential.ft = {col(14), col(15), col(16)};
    const auto g = law::frame_of<L, 3>(dx, law::dot(dx, dx), dv, wi, wj, ri, rj);
    const law::ContactMotion<L, 3> motion{(ri + rj) - g.d, g.vn, g.vt, g.vt, g.n};
    const auto f = ElementSpring::evaluate(k, motion, dt, law::Whole{}, h);
    const auto on = force_on_i<L, 3>(f, g.n);
    const auto q = dashpot_on_i<L, 3>(f, g.n);
    double* o = &c.out[m];
    put(o + 0 * n, on.x()), put(o + 1 * n, on.y()), put(o + 2 * n, on.z());
    put(o + 3 * n, q.x()), put(o + 4 * n, q.y()), put(o + 5 * n, q.z());
    put(o + 6 * n, h.tangential.ft.x()), put(o + 7 * n, h.tangential.ft.y());
    put(o + 8 * n, h.tangential.ft.z());
  }
}

ContactCoef table3() {
  Material m;
  m.k_en = 6.0e7, m.k_es = 1.5e7, m.eta_en = 3.0e3, m.eta_es = 7.0e2, m.mu = 1.0;
  return ElementSpring::between(m, m);
}

template <class L>
void BM_ContactLaw3D(benchmark::State& state) {
  Contacts c(4096);
  const auto coef = table3();
  for (auto _ : state) {
    run<L>(c, coef);
    benchmark::DoNotOptimize(c.out.data());
  }
  state.counters["contacts_per_s"] =
      benchmark::Counter(static_cast<double>(c.n) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}
void BM_ContactLaw3D_F4(benchmark::State& s) { BM_ContactLaw3D<simd::F4>(s); }
void BM_ContactLaw3D_StdSimd(benchmark::State& s) { BM_ContactLaw3D<simd::SX>(s); }
BENCHMARK(BM_ContactLaw3D_F4);
BENCHMARK(BM_ContactLaw3D_StdSimd);

}  // namespace

int main(int argc, char** argv) {
  // The two lane types must agree to the bit before their speed means anything.
  Contacts a(4096), b(4096);
  run<simd::F4>(a, table3());
  run<simd::SX>(b, table3());
  if (std::memcmp(a.out.data(), b.out.data(), a.out.size() * sizeof(double)) != 0) {
    std::fprintf(stderr, "the lane types disagree\n");
    return 1;
  }
  // --passes=N --lanes=F4|StdSimd: N passes of one lane type and no timing, for an
  // instruction count (valgrind --tool=callgrind) per contact.
  if (argc == 3 && std::strncmp(argv[1], "--passes=", 9) == 0) {
    const int passes = std::atoi(argv[1] + 9);
    const bool f4 = std::strcmp(argv[2], "--lanes=F4") == 0;
    for (int k = 0; k < passes; ++k) f4 ? run<simd::F4>(a, table3()) : run<simd::SX>(b, table3());
    std::printf("%d passes of %zu contacts\n", passes, a.n);
    return 0;
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
