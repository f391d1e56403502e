// The adhesion slot (model/laws/contact/adhesion.hpp) against exact answers: the law's
// force and stored energy against the closed forms over the overlap, the pull-off force
// 2 pi gamma R* as the weight a sphere under a ceiling can hang by, and an undamped impact
// that returns what it took, at the peak overlap the energy gives.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "model/laws/contact/element_spring.hpp"
#include "support.hpp"

namespace edem {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kE = 1.0e8, kNu = 0.3, kR = 0.05, kRho = 2500;
// Two spheres of kE, kNu: E* and the Hertz constant K = (4/3) E* sqrt(R*).
constexpr double kEStar = kE / (2 * (1 - kNu * kNu));
double hertz_k(double r_eff) { return 4.0 / 3.0 * kEStar * std::sqrt(r_eff); }
double sphere_mass() { return kRho * 4.0 / 3.0 * kPi * kR * kR * kR; }

using Adhesion = law::LawOptions::Adhesion;
using test::yaml_number;

// The pull at overlap d > 0 and its potential (the closed forms the slot's header gives).
double pull(Adhesion form, double gamma, double k_c, double r_eff, double d) {
  return form == Adhesion::Dmt ? 2 * kPi * gamma * r_eff : kPi * k_c * r_eff * d;
}
double potential(Adhesion form, double gamma, double k_c, double r_eff, double d) {
  return form == Adhesion::Dmt ? -2 * kPi * gamma * r_eff * d : -0.5 * kPi * k_c * r_eff * d * d;
}

TEST(Adhesion, ForceAndEnergyFollowTheClosedFormsOverTheOverlap) {
  // F_n = K d^(3/2) - pull(d), E = (2/5) K d^(5/2) + potential(d), and nothing apart.
  for (const Adhesion form : {Adhesion::Dmt, Adhesion::Sjkr}) {
    Material m;
    m.youngs_modulus = kE, m.poisson_ratio = kNu, m.restitution = 1, m.mu = 0.5;
    m.gamma = 0.8, m.k_c = 3.0e4;
    law::LawOptions o;
    o.adhesion = form;
    const auto c = AdhesiveHertzSpring::between(m, m, o);
    const double r_eff = 0.5 * kR, K = hertz_k(r_eff);
    double worst = 0;
    for (double d = -1e-4; d < 2e-3; d += 7.3e-6) {
      law::ContactMotion<double, 3> k;
      k.overlap = d, k.vn = 0, k.vt = k.vt_spring = Vec<3>::Zero(), k.n = Vec<3>(1, 0, 0);
      k.w_rel = k.w_spring = Vec<3>::Zero();
      k.r_eff = r_eff, k.m_eff = 0.5 * sphere_mass(), k.i_roll = 1;
      auto h = AdhesiveHertzSpring::History<double, 3>::zero();
      const auto f = AdhesiveHertzSpring::evaluate(c, k, 1e-6, law::Whole{}, h);
      const double dp = std::max(d, 0.0);
      const double fn = d > 0 ? K * dp * std::sqrt(dp) - pull(form, 0.8, 3.0e4, r_eff, d) : 0;
      const double e =
          d > 0 ? 0.4 * K * dp * dp * std::sqrt(dp) + potential(form, 0.8, 3.0e4, r_eff, d) : 0;
      const double scale = K * 2e-3 * std::sqrt(2e-3) + pull(form, 0.8, 3.0e4, r_eff, 2e-3);
      worst = std::max(
          {worst, std::abs(f.fn - fn) / scale, std::abs(f.stored_normal - e) / (scale * 2e-3)});
    }
    std::printf("[ exact ] %s: force and energy over the overlap, worst relative error %.2g\n",
                form == Adhesion::Dmt ? "dmt" : "sjkr", worst);
    EXPECT_LT(worst, 1e-14);
  }
}

// A sphere hanging under a ceiling (a planar wall facing down: R* is the sphere's r)
// under gravity, from a touch, with a dashpot to settle it: the DMT contact holds it while
// its weight is below the pull-off force 2 pi gamma r, and lets it fall beyond.
Simulation<3> hanging(double weight_over_pull_off) {
  const double weight = sphere_mass() * 9.81;
  const double gamma = weight / weight_over_pull_off / (2 * kPi * kR);
  return Simulation<3>(parse_scene<3>(R"(dimension: 3
time: {dt: 1.0e-5, end: 1}
gravity: {vector: [0, 0, -9.81]}
contact_law: {normal: hertz, adhesion: dmt}
materials:
  m: {rho: 2500, E: 1.0e8, nu: 0.3, restitution: 0.3, mu: 0.5, gamma: )" +
                                          yaml_number(gamma) + R"(}
planar_walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, -1], material: m}
elements:
  - {id: 0, x: [0, 0, -0.04999999], r: 0.05, material: m}
)",
                                      "hanging.yaml"));
}

TEST(Adhesion, DmtHoldsAHangingSphereUpToItsPullOffForce) {
  // Just below the pull-off force it hangs, settled where the spring and the weight
  // balance the pull, K d^(3/2) = 2 pi gamma r - W (K of a sphere on a rigid plane of
  // the same material: E* = E / (2 (1 - nu^2)), R* = r); just above it falls.
  auto holds = hanging(0.98);
  holds.advance(50000);  // 0.5 s, some eight periods of the contact
  const double weight = sphere_mass() * 9.81;
  const double pull_off = weight / 0.98;
  const double d_eq = std::pow((pull_off - weight) / hertz_k(kR), 2.0 / 3.0);
  const double d = kR + holds.state().x[0].z();
  std::printf("[ exact ] hanging at 0.98 of the pull-off: overlap %.6e m against %.6e (%.3f %%)\n",
              d, d_eq, 100 * (d / d_eq - 1));
  EXPECT_NEAR(d, d_eq, 0.01 * d_eq);
  auto falls = hanging(1.02);
  falls.advance(50000);
  EXPECT_LT(falls.state().x[0].z(), -1.0);  // in free fall: 1.2 m in 0.5 s
}

// Two spheres thrown at each other at 0.5 m/s each, undamped: the contact's pull is the
// gradient of a potential, so the rebound speed is the impact speed, the ledger's sum of
// kinetic and stored energy stays the throw's through the contact, and the peak overlap
// is the root of (1/2) m* v^2 = (2/5) K d^(5/2) + potential(d).
void expect_conservative_impact(Adhesion form, double gamma, double k_c) {
  const std::string law = form == Adhesion::Dmt ? "dmt" : "sjkr";
  Simulation<3> sim(parse_scene<3>(R"(dimension: 3
time: {dt: 1.0e-7, end: 1}
contact_law: {normal: hertz, adhesion: )" +
                                       law + R"(}
materials:
  m: {rho: 2500, E: 1.0e8, nu: 0.3, mu: 0.5, gamma: )" +
                                       yaml_number(gamma) + ", k_c: " + yaml_number(k_c) + R"(}
elements:
  - {id: 0, x: [-0.0501, 0, 0], r: 0.05, material: m, v: [0.5, 0, 0]}
  - {id: 1, x: [0.0501, 0, 0], r: 0.05, material: m, v: [-0.5, 0, 0]}
)",
                                   "impact.yaml"));
  const auto& s = sim.state();
  sim.step();
  const double e0 = sim.energy().mechanical();
  double peak = 0, drift = 0, pulled = 0;
  while (sim.time() < 0.01) {
    sim.step();
    const double d = 2 * kR - (s.x[1] - s.x[0]).norm();
    peak = std::max(peak, d);
    drift = std::max(drift, std::abs(sim.energy().mechanical() - e0) / e0);
    if (d > 0) pulled = std::max(pulled, pull(form, gamma, k_c, 0.5 * kR, d));
  }
  const double v_out = s.v[1].x() - s.v[0].x();
  // The peak overlap from the energy, by bisection.
  const double m_eff = 0.5 * sphere_mass(), K = hertz_k(0.5 * kR), kinetic = 0.5 * m_eff * 1.0;
  double lo = 0, hi = 1e-2;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    const double stored = 0.4 * K * std::pow(mid, 2.5) + potential(form, gamma, k_c, 0.5 * kR, mid);
    (stored < kinetic ? lo : hi) = mid;
  }
  const double peak_exact = 0.5 * (lo + hi);
  const double peak_hertz = std::pow(kinetic / (0.4 * K), 0.4);
  std::printf(
      "[ exact ] %s impact: rebound %.6f m/s of 1; peak overlap %.6e m against %.6e (%.3f %%; "
      "%.1f %% beyond Hertz's); energy drift %.2g; the pull reached %.1f N\n",
      law.c_str(), v_out, peak, peak_exact, 100 * (peak / peak_exact - 1),
      100 * (peak_exact / peak_hertz - 1), drift, pulled);
  EXPECT_NEAR(v_out, 1.0, 1e-4);
  EXPECT_NEAR(peak, peak_exact, 1e-4 * peak_exact);
  EXPECT_LT(drift, 1e-4);
  EXPECT_GT(peak_exact, 1.05 * peak_hertz);  // the pull matters here
}

TEST(Adhesion, UndampedDmtImpactReturnsWhatItTook) {
  expect_conservative_impact(Adhesion::Dmt, 300.0, 0.0);
}
TEST(Adhesion, UndampedSimplifiedJkrImpactReturnsWhatItTook) {
  expect_conservative_impact(Adhesion::Sjkr, 0.0, 8.0e5);
}

TEST(Adhesion, NeedsTheHertzContact) {
  // Bad input: file, line and key.
  try {
    (void)parse_scene<3>(R"(dimension: 3
time: {dt: 1.0e-6, end: 1}
contact_law: {adhesion: dmt}
materials:
  m: {rho: 2500, k_en: 1.0e5, k_es: 5.0e4, mu: 0.5}
elements:
  - {id: 0, x: [0, 0, 0], r: 0.05, material: m}
)",
                         "linear.yaml");
    FAIL() << "a linear contact took adhesion";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("linear.yaml:3"), std::string::npos) << what;
    EXPECT_NE(what.find("contact_law.adhesion"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace edem
