// Coulomb's law at every contact (docs/model.md, "Dashpots and Coulomb's limit"): the
// tangential force, its dashpot included, never exceeds mu max(F_n, 0). Against exact
// answers: an oblique impact that slides throughout carries mu times the positive part of
// the normal impulse, which the damped linear oscillator gives in closed form; with the
// normal dashpot's pull clipped (contact_law.normal_damping: no_tension) that is mu times
// the normal impulse, and the restitution is the clipped oscillator's. And the invariant at
// every contact and every step of a random dense cluster with strong damping (restitution
// 0.5), in 2-D (both dashpot schemes) and 3-D, with the energy balance kept.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>

#include "engine/simulation.hpp"
#include "scene/reader.hpp"

namespace edem {
namespace {
namespace coulomb {

constexpr double kPi = std::numbers::pi;
constexpr double kR = 0.05, kRho = 2500, kKn = 1.0e6, kMu = 0.3;

std::string num17(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}
template <int D>
double mass_of(double r) {
  return D == 2 ? kRho * kPi * r * r : kRho * 4.0 / 3.0 * kPi * r * r * r;
}
// The damping ratio of restitution e for the linear spring-dashpot: -ln e / sqrt(pi^2 + ln^2 e).
double zeta_of(double e) { return -std::log(e) / std::sqrt(kPi * kPi + std::log(e) * std::log(e)); }

// The damped linear oscillator of an impact on a fixed wall at normal speed v0:
// x(t) = v0 / w_d e^(-zeta w_n t) sin(w_d t), the overlap; F_n = m (w_n^2 x + 2 zeta w_n x').
// Integrated here on a fine grid (independently of the solver): the normal impulse, the
// impulse of F_n's positive part, and the restitution, with the dashpot's pull (full) or
// with F_n clipped at zero (no tension: the element leaves once F_n reaches zero, since
// thereafter k x + c x' only falls).
struct Oscillator {
  double normal_impulse, positive_impulse, restitution;
  double overlap_moment;  // the integral of max(F_n, 0) x: the friction's lever shortens
};
Oscillator oscillator(double m, double k, double zeta, double v0, bool no_tension) {
  const double wn = std::sqrt(k / m), wd = wn * std::sqrt(1 - zeta * zeta);
  auto x = [&](double t) { return v0 / wd * std::exp(-zeta * wn * t) * std::sin(wd * t); };
  auto xd = [&](double t) {
    return v0 * std::exp(-zeta * wn * t) * (std::cos(wd * t) - zeta * wn / wd * std::sin(wd * t));
  };
  auto fn = [&](double t) { return m * (wn * wn * x(t) + 2 * zeta * wn * xd(t)); };
  double end = kPi / wd;  // the overlap returns to zero
  if (no_tension) {
    // F_n's zero after the peak compression (t in (pi / (2 w_d), pi / w_d)), by bisection.
    double lo = 0.5 * kPi / wd, hi = end;
    for (int b = 0; b < 200; ++b) (fn(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
    end = 0.5 * (lo + hi);
  }
  constexpr int kN = 400000;
  const double h = end / kN;
  double positive = 0, moment = 0;
  for (int q = 0; q < kN; ++q) {
    const double a = std::max(fn(q * h), 0.0), b = std::max(fn((q + 1) * h), 0.0);
    positive += 0.5 * h * (a + b);
    moment += 0.5 * h * (a * x(q * h) + b * x((q + 1) * h));
  }
  const double e = -xd(end) / v0;
  return {m * v0 * (1 + e), positive, e, moment};
}

// An element of radius kR meets the floor at (vt, -vn), fast enough along it to slide
// throughout; restitution 0.5 and a tangential dashpot as strong as the normal one.
template <int D>
std::string oblique(double vt, double vn, bool no_tension, double dt) {
  const double m = mass_of<D>(kR), zeta = zeta_of(0.5);
  const double eta = 2 * zeta * std::sqrt(kKn * m);
  std::string s =
      "dimension: " + std::to_string(D) + "\ntime: {dt: " + num17(dt) +
      ", end: 1}\ncontact_law: {normal_damping: " + (no_tension ? "no_tension" : "full") +
      "}\nmaterials:\n  m: {rho: 2500, k_en: " + num17(kKn) + ", k_es: " + num17(2.0 / 7.0 * kKn) +
      ", eta_en: " + num17(eta) + ", eta_es: " + num17(eta) + ", mu: " + num17(kMu) + "}\n";
  const std::string y = num17(kR + 1e-4);
  if constexpr (D == 2) {
    s += "planar_walls:\n  - {type: plane, point: [0, 0], normal: [0, 1], material: m}\n";
    s += "elements:\n  - {id: 0, x: [0, " + y + "], r: " + num17(kR) + ", material: m, v: [" +
         num17(vt) + ", " + num17(-vn) + "]}\n";
  } else {
    s += "planar_walls:\n  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: m}\n";
    s += "elements:\n  - {id: 0, x: [0, 0, " + y + "], r: " + num17(kR) + ", material: m, v: [" +
         num17(vt) + ", 0, " + num17(-vn) + "]}\n";
  }
  return s;
}

template <int D>
void oblique_impact(bool no_tension) {
  const double vt = 2, vn = 1, m = mass_of<D>(kR);
  const double tc = kPi / std::sqrt(kKn / m);
  auto sim =
      Simulation<D>(parse_scene<D>(oblique<D>(vt, vn, no_tension, tc / 2000), "oblique.yaml", {}));
  const auto& s = sim.state();
  bool touched = false;
  double max_ratio = 0;  // the largest |F_t| / (mu max(F_n, 0)) seen
  while (sim.time() < 0.5) {
    sim.step();
    const auto forces = sim.pair_forces();
    for (const auto& f : forces)  // (F_t read back from the force vector: 1e-12 |F_n|)
      max_ratio = std::max(max_ratio,
                           (f.ft - 1e-12 * std::abs(f.fn)) / (kMu * std::max(f.fn, 0.0) + 1e-300));
    if (!forces.empty()) touched = true;
    if (touched && forces.empty() && s.v[0][D - 1] > 0) break;
  }
  ASSERT_TRUE(touched);
  sim.step();  // the parting step's force kicked in whole (impact.hpp)
  const double jn = m * (s.v[0][D - 1] + vn), jt = m * (vt - s.v[0].x());
  const auto exact = oscillator(m, kKn, zeta_of(0.5), vn, no_tension);
  // Sliding throughout: the contact point still moves forward at the end.
  double spin;  // about -z in 2-D, about y in 3-D
  if constexpr (D == 2)
    spin = -s.omega[0];
  else
    spin = s.omega[0].y();
  EXPECT_GT(s.v[0].x() - spin * kR, 0.1) << "the contact stuck";
  EXPECT_LE(max_ratio, 1 + 1e-9);
  EXPECT_NEAR(jn, exact.normal_impulse, 0.005 * exact.normal_impulse) << D << "-D";
  EXPECT_NEAR(jt, kMu * exact.positive_impulse, 0.002 * kMu * exact.positive_impulse) << D << "-D";
  if (no_tension) {
    EXPECT_NEAR(jt / (kMu * jn), 1.0, 0.005);
    EXPECT_NEAR(-s.v[0][D - 1] / -vn, exact.restitution, 0.005 * exact.restitution);
  } else {
    // The pull near the end: J_t above mu J_n, by the oscillator's share of it.
    EXPECT_GT(exact.positive_impulse, 1.01 * exact.normal_impulse);
  }
  // The ledger with the cap: what the impact dissipates is the kinetic energy it takes,
  // from the exact impulses (normal: m vn (1 + e); tangential: mu times the positive
  // normal impulse, which also spins the element up about the common point midway into
  // the overlap, at R - x / 2: I w = mu (R P - Q / 2), Q the overlap's moment).
  const double inertia = (D == 2 ? 0.5 : 0.4) * m * kR * kR;
  const double vt_after = vt - kMu * exact.positive_impulse / m;
  const double w_after = kMu * (exact.positive_impulse * kR - 0.5 * exact.overlap_moment) / inertia;
  const double lost = 0.5 * m * vn * vn * (1 - exact.restitution * exact.restitution) +
                      0.5 * m * (vt * vt - vt_after * vt_after) - 0.5 * inertia * w_after * w_after;
  EXPECT_NEAR(sim.energy().dissipated, lost, 0.001 * lost) << D << "-D";
  std::printf(
      "[ exact ] %d-D oblique impact (%s): J_t / (mu J_n) %.5f against %.5f; e %.5f against "
      "%.5f; dissipated %.5f J against %.5f; max |F_t| / (mu F_n) %.3g\n",
      D, no_tension ? "no_tension" : "full", jt / (kMu * jn),
      exact.positive_impulse / exact.normal_impulse, s.v[0][D - 1] / vn, exact.restitution,
      sim.energy().dissipated, lost, max_ratio);
}
TEST(Coulomb, ObliqueDampedImpactOfADiskSlidesWithMuTimesThePositiveNormalImpulse) {
  oblique_impact<2>(false);
  oblique_impact<2>(true);
}
TEST(Coulomb, ObliqueDampedImpactOfASphereSlidesWithMuTimesThePositiveNormalImpulse) {
  oblique_impact<3>(false);
  oblique_impact<3>(true);
}

// A random dense cluster in a box of planar walls: elements of radius 0.045 to 0.055 m on
// a jittered lattice 0.105 m apart (most neighbours overlap at the start), random
// velocities up to 1 m/s and spins up to 20 rad/s, gravity; restitution 0.5, the
// tangential dashpot half the normal one.
template <int D>
std::string cluster(int side, bool no_tension, bool second_order) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const double m = mass_of<D>(kR), zeta = zeta_of(0.5);
  const double eta = 2 * zeta * std::sqrt(kKn * 0.5 * m);
  const double gap = 0.105, box = side * gap + 0.05;
  const double dt = D == 2 ? 5.0e-5 : 2.0e-5;
  std::string s = "dimension: " + std::to_string(D) + "\ntime: {dt: " + num17(dt) + ", end: 1" +
                  (second_order ? ", dashpots: second_order" : "") +
                  "}\ncontact_law: {normal_damping: " + (no_tension ? "no_tension" : "full") +
                  "}\nmaterials:\n  m: {rho: 2500, k_en: " + num17(kKn) +
                  ", k_es: " + num17(2.0 / 7.0 * kKn) + ", eta_en: " + num17(eta) +
                  ", eta_es: " + num17(0.5 * eta) + ", mu: " + num17(kMu) + "}\n";
  s += D == 2 ? "gravity: {vector: [0, -9.81]}\n" : "gravity: {vector: [0, 0, -9.81]}\n";
  s += "stability: {overlap_tolerance: 0.3}\n";  // dense: neighbours overlap up to 0.011 m
  s += "planar_walls:\n";
  for (int a = 0; a < D; ++a)
    for (int sign : {1, -1}) {
      std::string point = "[", normal = "[";
      for (int b = 0; b < D; ++b) {
        point += (b ? ", " : "") + num17(a == b ? (sign > 0 ? -0.05 : box) : 0.0);
        normal += (b ? ", " : "") + std::to_string(a == b ? sign : 0);
      }
      s += "  - {type: plane, point: " + point + "], normal: " + normal + "], material: m}\n";
    }
  s += "elements:\n";
  int id = 0;
  const int nz = D == 2 ? 1 : side;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < side; ++j)
      for (int i = 0; i < side; ++i) {
        const double r = kR * (1 + 0.1 * u(rng));
        std::string x =
            "[" + num17(i * gap + 0.002 * u(rng)) + ", " + num17(j * gap + 0.002 * u(rng));
        std::string v = "[" + num17(u(rng)) + ", " + num17(u(rng));
        if (D == 3) x += ", " + num17(k * gap + 0.002 * u(rng)), v += ", " + num17(u(rng));
        const std::string w = D == 2 ? num17(20 * u(rng))
                                     : "[" + num17(20 * u(rng)) + ", " + num17(20 * u(rng)) + ", " +
                                           num17(20 * u(rng)) + "]";
        s += "  - {id: " + std::to_string(id++) + ", x: " + x + "], r: " + num17(r) +
             ", material: m, v: " + v + "], omega: " + w + "}\n";
      }
  return s;
}

template <int D>
void cluster_within_coulomb(bool no_tension, bool second_order = false) {
  auto sim = Simulation<D>(
      parse_scene<D>(cluster<D>(D == 2 ? 8 : 5, no_tension, second_order), "cluster.yaml", {}));
  long checked = 0, at_limit = 0, pulling = 0, over = 0;
  double worst = 0;  // the largest |F_t| - mu max(F_n, 0), over |F_n|
  for (int step = 0; step < 4000; ++step) {
    sim.step();
    for (const auto& f : sim.pair_forces()) {
      ++checked;
      const double limit = kMu * std::max(f.fn, 0.0);
      const double excess = (f.ft - limit) / (std::abs(f.fn) + 1e-300);
      worst = std::max(worst, f.ft > 0 ? excess : -1.0);
      // PairForce's ft is read back from the force vector (pair_target.hpp), to round-off
      // of the whole force: 1e-12 |F_n| allows for it and for nothing more.
      if (f.ft > limit + 1e-12 * std::abs(f.fn)) ++over;
      if (f.fn > 0 && f.ft >= limit * (1 - 1e-12)) ++at_limit;
      if (f.fn < 0) ++pulling;
    }
  }
  const char* mode = no_tension ? "no_tension" : second_order ? "full, second order" : "full";
  EXPECT_EQ(over, 0) << D << "-D " << mode << ": of " << checked << ", worst excess " << worst;
  EXPECT_GT(at_limit, 100) << "the cap was not exercised";
  if (no_tension)
    EXPECT_EQ(pulling, 0) << "F_n < 0 with no tension";
  else
    EXPECT_GT(pulling, 0) << "the dashpot never pulled: the case F_n < 0 was not exercised";
  EXPECT_LT(std::abs(sim.balance_error()), 1e-3) << D << "-D " << mode;
  std::printf(
      "[ exact ] %d-D cluster (%s): %ld contact-steps, %ld at mu F_n, %ld pulling, none over "
      "(worst %.2e of |F_n|); balance error %.2e\n",
      D, mode, checked, at_limit, pulling, std::max(worst, 0.0), sim.balance_error());
}
TEST(Coulomb, EveryContactOfADampedDiskClusterStaysWithinMuFnAtEveryStep) {
  cluster_within_coulomb<2>(false);
  cluster_within_coulomb<2>(false, true);
  cluster_within_coulomb<2>(true);
}
TEST(Coulomb, EveryContactOfADampedSphereClusterStaysWithinMuFnAtEveryStep) {
  cluster_within_coulomb<3>(false);
  cluster_within_coulomb<3>(true);
}

}  // namespace coulomb
}  // namespace
}  // namespace edem
