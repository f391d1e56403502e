// The granular slots against exact answers: rolling resistance (Ai's type C) on an
// incline, on a level plane and rocking below its limit, in 2-D and 3-D; twisting
// resistance stopping a spinning sphere; a Hertz head-on impact (contact time, force law,
// Tsuji restitution); the energy ledger with them on; the invariants (a rigid motion
// loads no couple); and bad input.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <string>

#include "core/errors.hpp"
#include "impact.hpp"
#include "model/critical_step.hpp"
#include "model/laws/contact/element_spring.hpp"
#include "scene/reader.hpp"
#include "support.hpp"

namespace edem {
namespace {
namespace granular {

constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.81;
constexpr double kR = 0.05, kRho = 2500, kKn = 1.0e7, kKs = 5.0e6, kMuR = 0.1;

template <int D>
double element_mass() {
  return D == 2 ? kRho * kPi * kR * kR : kRho * 4.0 / 3.0 * kPi * kR * kR * kR;
}
// I / (m R^2): a disk's 1/2, a sphere's 2/5.
template <int D>
constexpr double inertia_ratio() {
  return D == 2 ? 0.5 : 0.4;
}

using test::yaml_number;

// One element resting on the floor (y = 0 in 2-D, z = 0 in 3-D) under gravity tilted by
// theta (downslope +x), at its static overlap, with the rolling slot elastic_plastic.
template <int D>
std::string on_floor(double theta, double v0, double spin, const std::string& extra_material,
                     const std::string& law = "rolling: elastic_plastic",
                     const std::string& omega3 = "") {
  const double m = element_mass<D>();
  const double overlap = m * kG * std::cos(theta) / kKn;
  const std::string up = yaml_number(kR - overlap);
  const std::string gx = yaml_number(kG * std::sin(theta)), gy = yaml_number(-kG * std::cos(theta));
  std::string s = "dimension: " + std::to_string(D) + R"(
time: {dt: 1.0e-5, end: 10}
contact_law: {)" + law +
                  R"(}
materials:
  m: {rho: 2500, k_en: 1.0e7, k_es: 5.0e6, mu: 1.0, )" +
                  extra_material + "}\n";
  if constexpr (D == 2) {
    s += "gravity: {vector: [" + gx + ", " + gy + "]}\n";
    s += "planar_walls:\n  - {type: plane, point: [0, 0], normal: [0, 1], material: m}\n";
    s += "elements:\n  - {id: 0, x: [0, " + up + "], r: 0.05, material: m, v: [" + yaml_number(v0) +
         ", 0], omega: " + yaml_number(spin) + "}\n";
  } else {
    s += "gravity: {vector: [" + gx + ", 0, " + gy + "]}\n";
    s += "planar_walls:\n  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: m}\n";
    s += "elements:\n  - {id: 0, x: [0, 0, " + up + "], r: 0.05, material: m, v: [" +
         yaml_number(v0) +
         ", 0, 0], omega: " + (omega3.empty() ? "[0, " + yaml_number(spin) + ", 0]" : omega3) +
         "}\n";
  }
  return s;
}

template <int D>
Simulation<D> simulation(const std::string& yaml) {
  return Simulation<D>(parse_scene<D>(yaml, "test.yaml", {}));
}

// Below tan(theta) = mu_r the element comes to rest: released on the slope it turns by
// the rolling spring's give (and slips a little while the load's first overshoot passes
// the limit), then stops; without the slot it would roll 0.6 m in the 2 s. Above, it
// rolls at g (sin theta - mu_r cos theta) / (1 + I / (m R^2)).
template <int D>
void incline() {
  {
    const double theta = std::atan(0.9 * kMuR);
    // Dashpots on the normal and tangential springs, so that the contact settles.
    auto sim = simulation<D>(on_floor<D>(theta, 0, 0, "mu_r: 0.1, eta_en: 2000, eta_es: 1000"));
    sim.advance(100000);  // 1 s
    const double x1 = sim.state().x[0].x();
    sim.advance(100000);
    const double creep = std::abs(sim.state().x[0].x());
    EXPECT_LT(creep, 1e-3) << D << "-D: crept " << creep << " m";
    EXPECT_LT(std::abs(sim.state().x[0].x() - x1), 1e-6) << D << "-D: still creeping";
    EXPECT_LT(std::abs(sim.state().v[0].x()), 1e-4) << D << "-D: still moving";
    std::printf("[ exact ] %d-D incline below the limit: at rest after %.3e m\n", D, creep);
  }
  {
    const double theta = std::atan(1.5 * kMuR);
    auto sim = simulation<D>(on_floor<D>(theta, 0, 0, "mu_r: 0.1"));
    sim.advance(50000);
    const double v1 = sim.state().v[0].x(), t1 = sim.time();
    sim.advance(100000);
    const double a = (sim.state().v[0].x() - v1) / (sim.time() - t1);
    const double exact = kG * (std::sin(theta) - kMuR * std::cos(theta)) / (1 + inertia_ratio<D>());
    EXPECT_NEAR(a, exact, 0.01 * exact) << D << "-D";
    std::printf("[ exact ] %d-D incline: a %.6f against %.6f (%.3f %%)\n", D, a, exact,
                100 * (a / exact - 1));
  }
}
TEST(RollingResistance, DiskOnInclineStaysBelowMuRAndRollsAbove) { incline<2>(); }
TEST(RollingResistance, SphereOnInclineStaysBelowMuRAndRollsAbove) { incline<3>(); }

// Rolling on a level floor at v0 (no slip), the element stops after v0^2 / (2 a),
// a = mu_r g / (1 + I / (m R^2)). The material has no dashpot but the rolling one, and
// the contact sticks: all the kinetic energy, m v0^2 (1 + I / (m R^2)) / 2, goes to the
// rolling couple (its slider and dashpot), but the rolling spring's energy at the stop,
// at most (m g)^2 / (4.5 k_n), 2e-4 of it.
template <int D>
void level_roll(bool second_order = false, const std::string& law = "rolling: elastic_plastic") {
  const double v0 = 0.5;
  // 2-D spin about z: rolling to +x turns clockwise; 3-D: about +y.
  const double spin = D == 2 ? -v0 / kR : v0 / kR;
  std::string yaml = on_floor<D>(0, v0, spin, "mu_r: 0.1", law);
  if (second_order) yaml.replace(yaml.find("end: 10}"), 8, "end: 10, dashpots: second_order}");
  auto sim = simulation<D>(yaml);
  while (sim.state().v[0].x() > 0 && sim.time() < 5) sim.step();
  const double a = kMuR * kG / (1 + inertia_ratio<D>());
  const double exact = v0 * v0 / (2 * a);
  const double run = sim.state().x[0].x();
  EXPECT_NEAR(run, exact, 0.01 * exact) << D << "-D";
  std::printf("[ exact ] %d-D level roll: stops after %.6f m against %.6f (%.3f %%)\n", D, run,
              exact, 100 * (run / exact - 1));
  const double ke0 = 0.5 * element_mass<D>() * v0 * v0 * (1 + inertia_ratio<D>());
  const auto& e = sim.energy();
  EXPECT_NEAR(e.dissipated_rolling, ke0, 0.01 * ke0) << D << "-D " << law;
  EXPECT_EQ(e.dissipated_twisting, 0.0);
  std::printf("[ exact ] %d-D %s: rolling dissipated %.6f J against %.6f (%.3f %%)\n", D,
              law.c_str(), e.dissipated_rolling, ke0, 100 * (e.dissipated_rolling / ke0 - 1));
}
TEST(RollingResistance, DiskRollingOnLevelPlaneStopsAfterV0SquaredOver2a) { level_roll<2>(); }
TEST(RollingResistance, SphereRollingOnLevelPlaneStopsAfterV0SquaredOver2a) { level_roll<3>(); }
// The second-order dashpot scheme (2-D): the spring grows at the half-step spin, the
// dashpot acts at the full-step one.
TEST(RollingResistance, DiskRollingStopsAsFarInTheSecondOrderScheme) { level_roll<2>(true); }
// Type A, the constant couple mu_r R* |F_n| against the rolling: the same deceleration.
TEST(RollingResistance, ConstantTorqueStopsADiskAndASphereAfterV0SquaredOver2a) {
  level_roll<2>(false, "rolling: constant");
  level_roll<3>(false, "rolling: constant");
}

// Below the limit a disk rocks on the rolling spring: x the centre, phi the turn, the
// contact point moves by u = x + l phi (l the lever to the contact point), so
// m x'' = -k_s u and I phi'' = -k_s l u - k_r phi; the slower mode of that pair is the
// rocking, close to sqrt(k_r / (I + m l^2)).
TEST(RollingResistance, DiskRockingBelowTheLimitOscillatesAtItsFrequency) {
  const double m = element_mass<2>(), inertia = 0.5 * m * kR * kR;
  const double overlap = m * kG / kKn, lever = kR - overlap;
  const double k_r = 2.25 * kKn * kMuR * kMuR * kR * kR;
  const double w0 = 0.02;  // rad/s: amplitude w0 sqrt(I_c / k_r), a tenth of the limit's turn
  auto sim = simulation<2>(on_floor<2>(0, -w0 * lever, w0, "mu_r: 0.1, eta_r: 0"));
  // Zero crossings of the spin, downward, over several periods.
  std::vector<double> crossings;
  double prev = sim.state().omega[0], t_prev = sim.time();
  while (crossings.size() < 6 && sim.time() < 5) {
    sim.step();
    const double w = sim.state().omega[0];
    if (prev > 0 && w <= 0) crossings.push_back(t_prev + (sim.time() - t_prev) * prev / (prev - w));
    prev = w, t_prev = sim.time();
  }
  ASSERT_EQ(crossings.size(), 6u);
  const double period = (crossings.back() - crossings.front()) / 5;
  Eigen::Matrix2d K, M;
  K << kKs, kKs * lever, kKs * lever, kKs * lever * lever + k_r;
  M << m, 0, 0, inertia;
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> eig(K, M);
  const double exact = 2 * kPi / std::sqrt(eig.eigenvalues()[0]);
  EXPECT_NEAR(period, exact, 0.01 * exact);
  std::printf("[ exact ] rocking period %.6f s against %.6f (%.3f %%)\n", period, exact,
              100 * (period / exact - 1));
  // Near sqrt(k_r / I_c), the inertia about the contact point (the stiff tangential
  // spring nearly pins it: within 2 %).
  EXPECT_NEAR(period, 2 * kPi * std::sqrt((inertia + m * lever * lever) / k_r), 0.02 * exact);
}

// A sphere at rest on the floor spinning about the normal at w0 stops in I w0 / M_tw,
// M_tw = (2/3) a mu F_n, a = sqrt(R delta) (twisting marshall).
TEST(TwistingResistance, SphereSpinningAboutTheNormalStopsInTheTimeTheLimitGives) {
  const double m = element_mass<3>(), inertia = 0.4 * m * kR * kR;
  const double fn = m * kG, overlap = fn / kKn, a = std::sqrt(kR * overlap);
  const double w0 = 5.0;
  auto sim = simulation<3>(on_floor<3>(0, 0, 0, "", "twisting: marshall", "[0, 0, 5]"));
  double prev = w0, t_prev = 0;
  while (sim.state().omega[0].z() > 0 && sim.time() < 5) {
    prev = sim.state().omega[0].z(), t_prev = sim.time();
    sim.step();
  }
  const double w = sim.state().omega[0].z();
  const double stop = t_prev + (sim.time() - t_prev) * prev / (prev - w);
  const double exact = inertia * w0 / (2.0 / 3.0 * a * 1.0 * fn);
  EXPECT_NEAR(stop, exact, 0.01 * exact);
  std::printf("[ exact ] twisting stop %.6f s against %.6f (%.3f %%)\n", stop, exact,
              100 * (stop / exact - 1));
  // Its spin energy I w0^2 / 2 goes to the twisting couple (nothing else moves), but what
  // the twisting spring holds at the stop.
  const double spin_energy = 0.5 * inertia * w0 * w0;
  const auto& e = sim.energy();
  EXPECT_NEAR(e.dissipated_twisting, spin_energy, 0.01 * spin_energy);
  EXPECT_EQ(e.dissipated_rolling, 0.0);
  std::printf("[ exact ] twisting dissipated %.6f J against %.6f (%.3f %%)\n",
              e.dissipated_twisting, spin_energy, 100 * (e.dissipated_twisting / spin_energy - 1));
}

// Two spheres (E = 1e8 Pa, nu = 0.3) meet head on at 1 m/s relative.
Simulation<3> hertz_impact(double restitution) {
  return simulation<3>(R"(dimension: 3
time: {dt: 1.0e-6, end: 1}
contact_law: {normal: hertz}
materials:
  m: {rho: 2500, E: 1.0e8, nu: 0.3, mu: 0.5, restitution: )" +
                       std::to_string(restitution) + R"(}
elements:
  - {id: 0, x: [-0.0501, 0, 0], r: 0.05, material: m, v: [0.5, 0, 0]}
  - {id: 1, x: [0.0501, 0, 0], r: 0.05, material: m, v: [-0.5, 0, 0]}
)");
}
struct HertzPair {
  double m_eff = 0.5 * element_mass<3>(), r_eff = 0.5 * kR;
  double e_star = 1.0e8 / (2 * (1 - 0.3 * 0.3));
};

TEST(HertzMindlin, UndampedImpactLastsTheHertzContactTime) {
  auto sim = hertz_impact(1.0);
  const auto m = test::measure_impact(sim, 0.1);
  const HertzPair p;
  const double v = 1.0;
  // t_c = 2 I (delta_max / v), I = int_0^1 dx / sqrt(1 - x^(5/2)) (midpoint rule on
  // x = 1 - s^2, which takes out the end's singularity), delta_max from the energy.
  double integral = 0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double s = (k + 0.5) / n, x = 1 - s * s;
    integral += 2 * s / std::sqrt(1 - std::pow(x, 2.5)) / n;
  }
  const double delta_max =
      std::pow(15 * p.m_eff * v * v / (16 * p.e_star * std::sqrt(p.r_eff)), 0.4);
  const double exact = 2 * integral * delta_max / v;
  // ... which is the textbook 2.87 (m*^2 / (R* E*^2 v))^(1/5).
  EXPECT_NEAR(exact, 2.87 * std::pow(p.m_eff * p.m_eff / (p.r_eff * p.e_star * p.e_star * v), 0.2),
              0.001 * exact);
  EXPECT_NEAR(m.contact_time, exact, 0.01 * exact);
  EXPECT_NEAR(m.restitution, 1.0, 0.01);
  std::printf("[ exact ] Hertz contact time %.6e s against %.6e (%.3f %%); restitution %.5f\n",
              m.contact_time, exact, 100 * (m.contact_time / exact - 1), m.restitution);
}

// The restitution of the dimensionless Tsuji impact x'' = -x^(3/2) - alpha x^(1/4) x',
// x(0) = 0, x'(0) = 1 (delta and t scaled so that m*, K and the impact velocity are 1):
// -x' when x returns to 0, integrated here, independently of the law's closed form:
// classical RK4 at step h, the crossing found on the last step's cubic Hermite
// interpolant. Its error is set by x^(1/4)'s kink at x = 0: 1e-6 in e at h = 1e-3, about
// 5e-8 at h = 1e-4.
double tsuji_restitution(double alpha, double h) {
  auto accel = [alpha](double x, double v) {
    const double p = std::max(x, 0.0);
    return -p * std::sqrt(p) - alpha * std::sqrt(std::sqrt(p)) * v;
  };
  double x = 0, v = 1;
  for (int n = 0; n < 100000000; ++n) {
    const double k1x = v, k1v = accel(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = accel(x + h * k3x, v + h * k3v);
    const double xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (xn <= 0 && n > 0) {
      // The root of the Hermite cubic through (x, v) and (xn, vn) on [0, h], by bisection;
      // the velocity there from the cubic's derivative.
      auto at = [&](double s, double& vel) {
        const double t = s / h, t2 = t * t, t3 = t2 * t;
        vel = (6 * t2 - 6 * t) / h * x + (3 * t2 - 4 * t + 1) * v + (6 * t - 6 * t2) / h * xn +
              (3 * t2 - 2 * t) * vn;
        return (2 * t3 - 3 * t2 + 1) * x + (t3 - 2 * t2 + t) * h * v + (-2 * t3 + 3 * t2) * xn +
               (t3 - t2) * h * vn;
      };
      double lo = 0, hi = h, vel = vn;
      for (int b = 0; b < 60; ++b) {
        const double mid = 0.5 * (lo + hi);
        (at(mid, vel) > 0 ? lo : hi) = mid;
      }
      at(hi, vel);
      return -vel;
    }
    x = xn, v = vn;
  }
  return 0;
}

TEST(HertzMindlin, TsujiDashpotGivesTheRestitutionAskedFor) {
  for (const double e : {0.9, 0.7, 0.5}) {
    auto sim = hertz_impact(e);
    const auto m = test::measure_impact(sim, 0.1);
    EXPECT_NEAR(m.restitution, e, 0.01 * e) << "e = " << e;
    std::printf("[ exact ] Tsuji restitution %.5f against %.2f (%.3f %%)\n", m.restitution, e,
                100 * (m.restitution / e - 1));
  }
}

TEST(HertzMindlin, TsujiAlphaGivesItsRestitutionByAnIndependentIntegration) {
  // The law's alpha(e) is the closed form of Antypov & Elliott (2011) and Feng (2026)
  // (hertz_mindlin.hpp); Tsuji et al. (1992) gave it as a graph only. Held against the
  // impact's ODE integrated here: alpha(e) gives e back within 1e-6; the ODE's limits (no
  // dashpot, e = 1; e falls as alpha grows); and the closed form's values (alpha(0.9) =
  // 0.07495, alpha(0.5) = 0.48177, alpha(0.1) = 1.32186; scipy's adaptive integrator gives
  // e from them to 1e-10).
  EXPECT_NEAR(tsuji_restitution(0, 1e-4), 1.0, 1e-9);
  EXPECT_GT(tsuji_restitution(0.1, 1e-4), tsuji_restitution(0.5, 1e-4));
  for (const double e : {0.95, 0.9, 0.7, 0.5, 0.3, 0.1})
    EXPECT_NEAR(tsuji_restitution(law::tsuji_alpha(e), 1e-4), e, 1e-6) << "e = " << e;
  EXPECT_NEAR(law::tsuji_alpha(0.9), 0.07495, 1e-5);
  EXPECT_NEAR(law::tsuji_alpha(0.5), 0.48177, 1e-5);
  EXPECT_NEAR(law::tsuji_alpha(0.1), 1.32186, 1e-5);
  EXPECT_EQ(law::tsuji_alpha(1.0), 0.0);
}

// The force law at the law's level: F = (4/3) E* sqrt(R*) delta^(3/2), the stored energy
// its integral, the tangent stiffnesses 2 E* a and 8 G* a.
TEST(HertzMindlin, ForceOverlapLawAndStiffnesses) {
  Material a, b;
  a.youngs_modulus = 7.0e10, a.poisson_ratio = 0.22;
  b.youngs_modulus = 2.1e11, b.poisson_ratio = 0.3;
  a.mu = b.mu = 0.5;
  const auto c = HertzSpring::between(a, b);
  const double e_star = 1 / ((1 - 0.22 * 0.22) / 7.0e10 + (1 - 0.09) / 2.1e11);
  const double g_star = 1 / ((2 - 0.22) / (7.0e10 / 2.44) + (2 - 0.3) / (2.1e11 / 2.6));
  EXPECT_NEAR(c.normal.e_star, e_star, 1e-9 * e_star);
  EXPECT_NEAR(c.tangential.g_star, g_star, 1e-9 * g_star);
  const double r_eff = 0.01;
  for (const double delta : {1e-6, 1e-5, 1e-4}) {
    law::ContactMotion<double, 3> k{delta, 0.0, Vec<3>::Zero(), Vec<3>::Zero(), Vec<3>::UnitX()};
    k.r_eff = r_eff, k.m_eff = 1;
    auto h = HertzSpring::History<double, 3>::zero();
    const auto f = HertzSpring::evaluate(c, k, 0.0, law::Whole{}, h);
    const double exact = 4.0 / 3.0 * e_star * std::sqrt(r_eff) * std::pow(delta, 1.5);
    EXPECT_NEAR(f.fn, exact, 1e-12 * exact);
    EXPECT_NEAR(f.stored_normal, 0.4 * exact * delta, 1e-12 * exact * delta);
    const auto s = HertzSpring::stiffness(c, {r_eff, delta, 1, 1});
    EXPECT_NEAR(s.normal.k, 2 * e_star * std::sqrt(r_eff * delta), 1e-9 * s.normal.k);
    EXPECT_NEAR(s.shear.k, 8 * g_star * std::sqrt(r_eff * delta), 1e-9 * s.shear.k);
  }
}

// A pair turning together as one rigid body (equal spins, the line of centres turning
// with them) loads no couple: the rolling and twisting rates are relative ones.
TEST(RollingResistance, RigidRotationOfAPairLoadsNoCouple) {
  Material m;
  m.k_en = 1e6, m.k_es = 5e5, m.mu = 0.5, m.mu_r = 0.2;
  law::LawOptions o;
  o.rolling = law::LawOptions::Rolling::ElasticPlastic, o.twisting = true;
  const auto c = RollingSpring::between(m, m, o);
  auto h = RollingSpring::History<double, 3>::zero();
  const Vec<3> spin(0.3, -1.1, 0.7);
  for (int step = 0; step < 1000; ++step) {
    // The normal turns with the pair; the relative spin stays zero.
    const double t = 1e-3 * step;
    const Vec<3> n = Eigen::AngleAxisd(spin.norm() * t, spin.normalized()) * Vec<3>::UnitX();
    law::ContactMotion<double, 3> k{1e-4, 0.0, Vec<3>::Zero(), Vec<3>::Zero(), n};
    k.w_rel = k.w_spring = Vec<3>::Zero(), k.r_eff = 0.025, k.m_eff = 1, k.i_roll = 1e-3;
    const auto f = RollingSpring::evaluate(c, k, 1e-3, law::Whole{}, h);
    ASSERT_EQ(f.couple.norm(), 0.0) << step;
    ASSERT_EQ(f.stored_couple, 0.0) << step;
  }
  // ... while a relative spin does load it (the check can fail).
  law::ContactMotion<double, 3> k{1e-4, 0.0, Vec<3>::Zero(), Vec<3>::Zero(), Vec<3>::UnitX()};
  k.w_rel = k.w_spring = Vec<3>(0, 1, 0), k.r_eff = 0.025, k.m_eff = 1, k.i_roll = 1e-3;
  EXPECT_GT(RollingSpring::evaluate(c, k, 1e-3, law::Whole{}, h).couple.norm(), 0.0);
}

// Energy with the new slots on: a heap of disks (rolling, linear) and of spheres
// (Hertz-Mindlin, rolling and twisting) poured into a box and settling: the balance
// (stored + kinetic + potential + dissipated - work) holds to 1e-3 of the budget, and
// the rolling (and twisting) couples took a share of the dissipation, booked apart.
template <int D>
void ledger(const std::string& law, const std::string& material) {
  std::string yaml = "dimension: " + std::to_string(D) + R"(
time: {dt: 2.0e-6, end: 1}
contact_law: {)" + law +
                     R"(}
materials:
  m: {rho: 2500, mu: 0.5, mu_r: 0.2, )" +
                     material + "}\n";
  if constexpr (D == 2) {
    yaml += R"(gravity: {vector: [0, -9.81]}
planar_walls:
  - {type: plane, point: [0, 0], normal: [0, 1], material: m}
  - {type: plane, point: [-0.3, 0], normal: [1, 0], material: m}
  - {type: plane, point: [0.3, 0], normal: [-1, 0], material: m}
generators:
  - random_packing: {box: [[-0.25, 0.0], [0.25, 0.4]], radii: {range: [0.02, 0.03]},
                     fraction: 0.6, seed: 3, material: m}
)";
  } else {
    yaml += R"(gravity: {vector: [0, 0, -9.81]}
planar_walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: m}
elements:
)";
    int id = 0;
    for (int q = 0; q < 4; ++q)
      for (int p = 0; p < 4; ++p)
        yaml += "  - {id: " + std::to_string(id++) + ", x: [" +
                std::to_string(0.061 * p + 0.003 * q) + ", " + std::to_string(0.061 * q) + ", " +
                std::to_string(0.031 + 0.07 * ((p + q) % 2)) +
                "], r: 0.03, material: m, omega: [0, 3, 1]}\n";
  }
  auto sim = Simulation<D>(parse_scene<D>(yaml, "test.yaml", {}));
  sim.advance(100000);
  EXPECT_LT(std::abs(sim.balance_error()), 1e-3) << D << "-D " << law;
  // The rolling (and in 3-D the twisting) couples took their share, and no more than all.
  const auto& e = sim.energy();
  EXPECT_GT(e.dissipated_rolling, 0.0) << D << "-D";
  if (D == 3) EXPECT_GT(e.dissipated_twisting, 0.0);
  EXPECT_LT(e.dissipated_rolling + e.dissipated_twisting, e.dissipated) << D << "-D";
  std::printf("[ exact ] %d-D: rolling %.4g J and twisting %.4g J of %.4g J dissipated\n", D,
              e.dissipated_rolling, e.dissipated_twisting, e.dissipated);
  std::printf("[ exact ] %d-D %s: balance error %.3e\n", D, law.c_str(), sim.balance_error());
}
TEST(GranularEnergy, RollingDisksSettleWithTheBalanceKept) {
  ledger<2>("rolling: elastic_plastic", "k_en: 1.0e6, k_es: 5.0e5, eta_en: 20, eta_r: 0.3");
}
TEST(GranularEnergy, HertzSpheresWithRollingAndTwistingKeepTheBalance) {
  ledger<3>("normal: hertz, rolling: elastic_plastic, twisting: marshall",
            "E: 1.0e8, nu: 0.3, restitution: 0.6, eta_r: 0.3");
}

// The critical step sees the rolling mode, and says when it limits the step.
TEST(RollingResistance, CriticalStepNamesTheRollingModeWhenItLimits) {
  const auto scene = parse_scene<2>(on_floor<2>(0, 0, 0, "mu_r: 1.0, k_r_factor: 100"), "test.yaml",
                                    {"time.force_dt=true"});
  const auto crit = critical_time_step(scene);
  EXPECT_NE(crit.limited_by.find("rolling"), std::string::npos) << crit.limited_by;
  const auto soft = parse_scene<2>(on_floor<2>(0, 0, 0, "mu_r: 0.1"), "test.yaml", {});
  EXPECT_EQ(critical_time_step(soft).limited_by.find("rolling"), std::string::npos)
      << critical_time_step(soft).limited_by;
}

// Bad input names file, line and key.
std::string granular_error_of(const std::string& yaml) {
  try {
    parse_scene<2>(yaml, "test.yaml", {});
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}
TEST(GranularInput, BadKeysAreNamedWithFileLineAndKey) {
  const std::string base = R"(time: {dt: 1.0e-5, end: 0.1}
contact_law: {rolling: elastic_plastic}
materials:
  m: {rho: 100, k_en: 3.0e5, mu_r: 0.1}
elements:
  - {id: 0, x: [0, 0], r: 0.5, material: m}
)";
  EXPECT_EQ(granular_error_of(base), "(no error)");
  auto with = [&](const std::string& from, const std::string& to) {
    std::string s = base;
    return s.replace(s.find(from), from.size(), to);
  };
  EXPECT_EQ(granular_error_of(with("mu_r: 0.1", "mu_r: -0.1")),
            "test.yaml:4:36: key 'materials.m.mu_r': must be >= 0 (got -0.1)");
  EXPECT_EQ(granular_error_of(with("contact_law: {rolling: elastic_plastic}\n", "")),
            "test.yaml:3:36: key 'materials.m.mu_r': is a rolling-resistance key: the scene's "
            "contact_law has no rolling slot (set contact_law.rolling: elastic_plastic or "
            "constant)");
  EXPECT_EQ(granular_error_of(
                with("{rolling: elastic_plastic}", "{normal: hertz, rolling: elastic_plastic}")),
            "test.yaml:4:23: key 'materials.m.k_en': is a linear-spring key: the scene's "
            "contact_law.normal is hertz, which takes E, nu and restitution");
  const std::string hertz =
      with("{rolling: elastic_plastic}", "{normal: hertz, rolling: elastic_plastic}");
  std::string no_nu = hertz;
  no_nu.replace(no_nu.find("k_en: 3.0e5"), 11, "E: 1.0e7");
  EXPECT_EQ(granular_error_of(no_nu), "test.yaml:4:6: key 'materials.m.nu': is required");
  EXPECT_EQ(granular_error_of(with("rolling: elastic_plastic", "twisting: marshall")),
            "test.yaml:2:25: key 'contact_law.twisting': a 2-D contact has no twisting (3-D only)");
  EXPECT_EQ(granular_error_of(with("rolling: elastic_plastic", "rolling: sticky")),
            "test.yaml:2:24: key 'contact_law.rolling': must be one of: off, constant, "
            "elastic_plastic (got 'sticky')");
  EXPECT_EQ(granular_error_of(with("{rolling: elastic_plastic}",
                                   "{rolling: elastic_plastic, normal_damping: none}")),
            "test.yaml:2:57: key 'contact_law.normal_damping': must be one of: full, no_tension "
            "(got 'none')");
}

}  // namespace granular
}  // namespace
}  // namespace edem
