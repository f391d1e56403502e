// Element-springs against exact answers: the linear spring-dashpot impact of two disks,
// and the Coulomb slider's stick/slip threshold (law level and a disk on a slope).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "impact.hpp"
#include "model/laws/contact/element_spring.hpp"
#include "support.hpp"

namespace edem {
namespace {

struct Impact {
  double duration = 0;     // s
  double restitution = 0;  // -(v_rel after) / (v_rel before)
};

// Two equal disks (r = 0.5 m, Table 1 density) meet head on at 1 m/s each.
Impact two_disk_impact(double eta_en) {
  const std::string yaml = R"(
time: {dt: 1.0e-5, end: 0.15}
materials:
  m: {rho: 100, k_en: 3.0e5, k_es: 0, eta_en: )" +
                           std::to_string(eta_en) + R"(, mu: 0}
elements:
  - {id: 0, x: [-0.55, 0], r: 0.5, material: m, v: [1, 0]}
  - {id: 1, x: [0.55, 0], r: 0.5, material: m, v: [-1, 0]}
)";
  Simulation<2> sim(test::scene_from(yaml));
  const auto m = test::measure_impact(sim, 0.15);
  return {m.contact_time, m.restitution};
}

TEST(ElementSpring, ElasticImpactLastsHalfAPeriodAndRestitutesFully) {
  const double m_red = 0.5 * 100 * std::numbers::pi * 0.25;
  const double omega = std::sqrt(3.0e5 / m_red);
  const auto r = two_disk_impact(0.0);
  EXPECT_NEAR(r.duration, std::numbers::pi / omega, 0.01 * std::numbers::pi / omega);
  EXPECT_NEAR(r.restitution, 1.0, 0.01);
}

TEST(ElementSpring, DampedImpactMatchesLinearOscillator) {
  const double m_red = 0.5 * 100 * std::numbers::pi * 0.25;
  const double k = 3.0e5, zeta = 0.2;
  const double eta = 2 * zeta * std::sqrt(k * m_red);
  const double omega_d = std::sqrt(k / m_red) * std::sqrt(1 - zeta * zeta);
  const double e = std::exp(-zeta * std::numbers::pi / std::sqrt(1 - zeta * zeta));
  const auto r = two_disk_impact(eta);
  EXPECT_NEAR(r.duration, std::numbers::pi / omega_d, 0.01 * std::numbers::pi / omega_d);
  EXPECT_NEAR(r.restitution, e, 0.01 * e);
  EXPECT_LT(r.restitution, 0.9);  // the dashpot did dissipate
}

// A disk pressed onto a wall element with a normal force F_n, its contact point dragged
// tangentially at constant speed: the tangential force grows as k_es * u and stops at
// mu * F_n exactly, first exceeding it in the step the analysis predicts.
TEST(ElementSpring, CoulombSliderSticksBelowMuFnAndSlidesAbove) {
  Material m;
  m.k_en = 1.0e6, m.k_es = 2.0e5, m.mu = 0.4;
  const ContactCoef law = ElementSpring::between(m, m);
  const double overlap = 1.0e-3, dt = 1.0e-4, vt = 0.01;  // F_n = 1000 N, limit 400 N
  PairFrame<2> f{{0, 1}, 1.0, 0.5, 0.5, 0.0, {vt, 0}};
  auto ft = ContactHistory<2>::zero();
  const double limit = law.tangential.mu * law.normal.kn * overlap;
  // k_es * vt * dt * n > 400  <=>  n > 2000
  for (int n = 1; n <= 2500; ++n) {
    SpringTally tally;
    Eigen::Vector2d dashpot;
    const Eigen::Vector2d force = element_spring_force<2>(
        law, overlap, f, dt, ft, tally.elastic_element, tally.dissipated, dashpot);
    const double expected = std::min(law.tangential.ks * vt * dt * n, limit);
    ASSERT_NEAR(force.x(), expected, 1e-9 * limit) << "step " << n;
    ASSERT_NEAR(force.y(), -law.normal.kn * overlap, 1e-9);
    if (n <= 2000) ASSERT_EQ(tally.dissipated, 0.0) << "slid before the limit, step " << n;
    if (n > 2001) ASSERT_GT(tally.dissipated, 0.0) << "no slip dissipation, step " << n;
  }
}

// A disk on a 30-degree slope rolls without slip (a = g sin(theta) / 1.5) when
// mu >= tan(theta) / 3, and slides otherwise (a = g (sin - mu cos), spin 2 mu g cos / r).
struct SlopeRun {
  double a = 0;        // downslope acceleration of the centre, m/s^2
  double slip = 0;     // slip speed at the contact / centre speed, at the end
  double alpha = 0;    // angular acceleration, rad/s^2 (clockwise positive)
  double balance = 0;  // energy balance error at the end
};

SlopeRun disk_on_slope(double mu) {
  const double g = 9.81, r = 0.5, m = 100 * std::numbers::pi * r * r, k = 1.0e7;
  const double cs = std::cos(std::numbers::pi / 6);
  const double y0 = r - m * g * cs / k;  // start at the static overlap
  const std::string yaml = R"(
time: {dt: 2.0e-5, end: 0.5}
gravity: {magnitude: 9.81, slope_deg: 30}
materials:
  m: {rho: 100, k_en: 1.0e7, k_es: 5.0e6, eta_en: 2.0e3, eta_es: 1.0e3, mu: )" +
                           std::to_string(mu) + R"(}
elements:
  - {id: 0, x: [0, )" + std::to_string(y0) +
                           R"(], r: 0.5, material: m}
planar_walls:
  - {type: plane, point: [0, 0], normal: [0, 1], material: m}
)";
  Simulation<2> sim(test::scene_from(yaml));
  // Fit from t = 0.1 s (transients gone) to the end: a from the velocity change.
  while (sim.time() < 0.1 - 1e-12) sim.step();
  const double v1 = sim.state().v[0].x(), w1 = sim.state().omega[0], t1 = sim.time();
  while (sim.time() < 0.5 - 1e-12) sim.step();
  const double v2 = sim.state().v[0].x(), w2 = sim.state().omega[0], t2 = sim.time();
  SlopeRun out;
  out.a = (v2 - v1) / (t2 - t1);
  out.alpha = -(w2 - w1) / (t2 - t1);
  out.slip = (v2 + w2 * r) / v2;
  out.balance = sim.balance_error();
  return out;
}

TEST(ElementSpring, DiskRollsWithoutSlipAboveTheFrictionThreshold) {
  const double g = 9.81, theta = std::numbers::pi / 6;
  const double mu = 1.05 * std::tan(theta) / 3;
  const auto r = disk_on_slope(mu);
  const double a = g * std::sin(theta) / 1.5;
  EXPECT_NEAR(r.a, a, 0.005 * a);
  EXPECT_LT(std::abs(r.slip), 0.005);
  EXPECT_NEAR(r.alpha, a / 0.5, 0.005 * a / 0.5);
  EXPECT_LT(r.balance, 1e-4);
}

TEST(ElementSpring, DiskSlidesBelowTheFrictionThreshold) {
  const double g = 9.81, theta = std::numbers::pi / 6;
  const double mu = 0.95 * std::tan(theta) / 3;
  const auto r = disk_on_slope(mu);
  const double a = g * (std::sin(theta) - mu * std::cos(theta));
  const double alpha = 2 * mu * g * std::cos(theta) / 0.5;
  EXPECT_NEAR(r.a, a, 0.005 * a);
  EXPECT_NEAR(r.alpha, alpha, 0.005 * alpha);
  EXPECT_GT(r.slip, 0.02);  // really sliding: the contact point moves
  // The slider's dissipation is booked as the integrator applies the force: the balance
  // closes (booking the trial spring's energy instead leaves an O(dt) error of ~1e-3).
  EXPECT_LT(r.balance, 1e-4);
}

}  // namespace
}  // namespace edem
