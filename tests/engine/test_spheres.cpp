// Spheres (3-D) on the same core as the disks: impacts, sliding, rolling and free
// rotation against their exact answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "engine/simulation.hpp"
#include "model/laws/contact/element_spring.hpp"
#include "spheres.hpp"

namespace edem {
namespace {

using test::floor_plane;
using test::sphere;
using test::sphere_mass;
using test::sphere_scene;
using test::V3;
constexpr double kPi = std::numbers::pi;

// The linear spring-dashpot's exact contact time and restitution for an effective mass.
struct Oscillator {
  double contact_time, restitution;
};
Oscillator linear_oscillator(double k, double eta, double m) {
  const double w0 = std::sqrt(k / m), zeta = eta / (2 * std::sqrt(k * m));
  const double wd = w0 * std::sqrt(1 - zeta * zeta);
  return {kPi / wd, std::exp(-zeta * w0 * kPi / wd)};
}

TEST(Spheres, PairFrameSeesNoSlipInARigidMotionAndTheSpinsAtTheCommonPoint) {
  // Two overlapping spheres (r 0.1 and 0.15, centres 0.24 apart) in one rigid motion,
  // v = V + W x x and spin W: the common point moves with both, so there is no relative
  // velocity at it. Then each sphere spun alone about z, the line along x: the common
  // point (l_i = 0.095 from i, l_j = 0.145 from j) moves by w x (c - x), so j's spin w
  // gives j - i = -w l_j y and i's gives -w l_i y, exactly.
  const double ri = 0.1, rj = 0.15;
  const V3 xi(0.3, -0.2, 0.5), dir = V3(1, 2, -0.5).normalized(), xj = xi + 0.24 * dir;
  const V3 V(0.4, -1.1, 0.3), W(2.0, -3.0, 1.5);
  auto f = pair_frame<3>(xi, xj, V + W.cross(xi), V + W.cross(xj), W, W, ri, rj);
  EXPECT_NEAR(f.d, 0.24, 1e-15);
  EXPECT_NEAR(f.li, 0.095, 1e-15);
  EXPECT_NEAR(f.lj, 0.145, 1e-15);
  EXPECT_LT(std::abs(f.vn), 1e-14);
  EXPECT_LT(f.vt.norm(), 1e-14);
  const double w = 3.0;
  const V3 a = V3::Zero(), b(0.24, 0, 0), spin(0, 0, w);
  f = pair_frame<3>(a, b, V3::Zero(), V3::Zero(), V3::Zero(), spin, ri, rj);
  EXPECT_LT((f.vt - V3(0, -w * 0.145, 0)).norm(), 1e-15);
  EXPECT_EQ(f.vn, 0.0);
  f = pair_frame<3>(a, b, V3::Zero(), V3::Zero(), spin, V3::Zero(), ri, rj);
  EXPECT_LT((f.vt - V3(0, -w * 0.095, 0)).norm(), 1e-15);
}

TEST(Spheres, HeadOnImpactMatchesTheLinearOscillatorAndConservesMomentum) {
  // Two spheres approaching along (1, 2, 2) / 3: a line no coordinate axis favours.
  const double r = 0.1, k = 1e6, eta = 1500, dt = 1e-6, speed = 0.5;
  const V3 n = V3(1, 2, 2) / 3;
  auto scene = sphere_scene(k, eta, 0.5, dt, 1.0);
  scene.elements = {sphere(1, V3::Zero(), speed * n, r),
                    sphere(2, V3(2 * r * n + 1e-4 * n), -speed * n, r)};
  Simulation<3> sim(scene);
  const double m = sphere_mass(r);
  const auto exact = linear_oscillator(k, eta, 0.5 * m);
  double t_on = -1, t_off = -1;
  while (t_off < 0 && sim.time() < 0.1) {
    sim.step();
    const auto& s = sim.state();
    const bool touching = (s.x[1] - s.x[0]).norm() < 2 * r;
    if (touching && t_on < 0) t_on = sim.time();
    if (!touching && t_on >= 0) t_off = sim.time();
  }
  ASSERT_GT(t_off, 0) << "the spheres never parted";
  const auto& s = sim.state();
  const double v_after = (s.v[1] - s.v[0]).dot(n);
  EXPECT_NEAR(t_off - t_on, exact.contact_time, 2 * dt);
  EXPECT_NEAR(v_after / (2 * speed), exact.restitution, 2e-3 * exact.restitution);
  // Momentum: zero before, zero after, to round-off; and the motion stays on the line.
  EXPECT_LT((s.v[0] + s.v[1]).norm(), 1e-12);
  EXPECT_LT((s.v[1] - s.v[0] - v_after * n).norm(), 1e-9);
  EXPECT_LT(s.omega[0].norm() + s.omega[1].norm(), 1e-9);  // a central impact turns nothing
}

TEST(Spheres, ObliqueSlidingImpactSpinsTheSphereByTheCoulombImpulse) {
  // A sphere hits the floor at (vx, 0, -vz) and slides throughout the impact: the
  // friction impulse is mu J_n, J_n = 2 m vz, so vx drops by 2 mu vz. Without the normal
  // dashpot (e = 1): with it, the normal force turns tensile before the sphere leaves,
  // where the slider carries nothing, and mu J_n no longer is the impulse. The friction
  // acts at the common point midway into the overlap d(t) = (vz / w0) sin(w0 t), at
  // r - d / 2 from the centre, so the spin afterwards is
  // w_y = (mu / I) int k d (r - d / 2) dt = 5/2 mu vz (2 r - pi vz / (4 w0)) / r^2.
  const double r = 0.1, k = 1e6, eta = 0, mu = 0.1, dt = 1e-6, vx = 2, vz = 1;
  auto scene = sphere_scene(k, eta, mu, dt, 1.0);
  scene.elements = {sphere(1, V3(0, 0, r + 1e-4), V3(vx, 0, -vz), r)};
  scene.planar_walls = {floor_plane()};
  Simulation<3> sim(scene);
  const double w0 = std::sqrt(k / sphere_mass(r));
  bool touched = false;
  while (sim.time() < 0.1) {
    sim.step();
    const bool touching = sim.state().x[0].z() < r;
    touched |= touching;
    if (touched && !touching) break;
  }
  ASSERT_TRUE(touched);
  const auto& s = sim.state();
  const double spin = 2.5 * mu * vz * (2 * r - kPi * vz / (4 * w0)) / (r * r);
  EXPECT_NEAR(s.v[0].z(), vz, 1e-3 * vz);
  EXPECT_NEAR(s.v[0].x(), vx - 2 * mu * vz, 1e-3 * 2 * mu * vz);
  EXPECT_NEAR(s.omega[0].y(), spin, 1e-3 * spin);
  EXPECT_LT(std::abs(s.v[0].y()) + std::abs(s.omega[0].x()) + std::abs(s.omega[0].z()), 1e-12);
}

TEST(Spheres, SphereRollsDownASlopeAtFiveSeventhsOfGSinTheta) {
  // Gravity tilted by 30 degrees over a floor; mu above 2/7 tan(theta): the sphere rolls
  // without slipping, x = 5/14 g sin(theta) t^2, and its spin w_y = v / r turns it by
  // x / r about y.
  const double r = 0.1, k = 1e6, eta = 2000, mu = 0.5, dt = 2e-6, T = 0.5;
  const double theta = kPi / 6, g = 9.81;
  auto scene = sphere_scene(k, eta, mu, dt, T);
  scene.gravity = g * V3(std::sin(theta), 0, -std::cos(theta));
  // At rest on the floor at its static overlap, so that no normal vibration starts.
  const double m = sphere_mass(r), overlap = m * g * std::cos(theta) / k;
  scene.elements = {sphere(1, V3(0, 0, r - overlap), V3::Zero(), r)};
  scene.planar_walls = {floor_plane()};
  Simulation<3> sim(scene);
  sim.advance(std::llround(T / dt));
  const auto& s = sim.state();
  const double a = 5.0 / 7.0 * g * std::sin(theta), t = sim.time();
  EXPECT_NEAR(s.x[0].x(), 0.5 * a * t * t, 1e-3 * 0.5 * a * t * t);
  EXPECT_NEAR(s.v[0].x(), a * t, 1e-3 * a * t);
  EXPECT_NEAR(s.omega[0].y() * r, s.v[0].x(), 1e-3 * a * t);  // no slip at the contact
  const Eigen::Quaterniond rolled(Eigen::AngleAxisd(s.x[0].x() / r, V3::UnitY()));
  EXPECT_LT(s.rotation[0].angularDistance(rolled), 1e-3 * s.x[0].x() / r);
  // Too little friction (mu below 2/7 tan(theta)): it slides, faster than it rolls.
  scene.materials[0].mu = 0.1;
  Simulation<3> sliding(scene);
  sliding.advance(std::llround(T / dt));
  const double a_slide = g * (std::sin(theta) - 0.1 * std::cos(theta));
  EXPECT_NEAR(sliding.state().v[0].x(), a_slide * t, 1e-3 * a_slide * t);
}

TEST(Spheres, FreeSpinTurnsTheOrientationExactlyAndKeepsItUnit) {
  // Constant spin about a skew axis: after n steps the orientation is the rotation by
  // |w| n dt about w (each step's exact turn composes with the last about one axis).
  const V3 w(1.0, -2.0, 3.0);
  const double dt = 1e-3;
  auto scene = sphere_scene(1e6, 0, 0.5, dt, 10.0);
  scene.elements = {sphere(1, V3::Zero(), V3::Zero(), 0.1)};
  scene.elements[0].omega = w;
  Simulation<3> sim(scene);
  sim.advance(10000);
  const Eigen::Quaterniond exact(Eigen::AngleAxisd(w.norm() * sim.time(), w.normalized()));
  const auto& q = sim.state().rotation[0];
  EXPECT_LT(q.angularDistance(exact), 1e-9);
  EXPECT_NEAR(q.norm(), 1.0, 1e-15);
  EXPECT_LT((sim.state().omega[0] - w).norm(), 1e-15);  // nothing acts on it
}

TEST(Spheres, FallingClusterKeepsItsEnergyBalance) {
  // 64 spheres (a jittered 4 x 4 x 4 cube with spin) fall onto the floor and tumble:
  // undamped springs, sliders that slip. The ledger (kinetic, gravitational, stored,
  // slipped) must balance to the integrator's O(dt^2), through neighbour-list rebuilds.
  const double r = 0.05, dt = 2e-5;
  auto scene = sphere_scene(2e5, 0, 0.4, dt, 0.6);
  scene.gravity = V3(0, 0, -9.81);
  scene.planar_walls = {floor_plane()};
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b)
      for (int c = 0; c < 4; ++c) {
        const int id = 16 * a + 4 * b + c;
        const V3 jitter = 0.01 * r * V3(std::sin(id), std::cos(3 * id), std::sin(7 * id));
        auto e = sphere(id, V3(2.02 * r * a, 2.02 * r * b, 0.3 + 2.02 * r * c) + jitter,
                        V3(0.3 * std::cos(id), 0.2 * std::sin(id), 0), r);
        e.omega = V3(std::sin(2 * id), std::cos(5 * id), 1.0);
        scene.elements.push_back(e);
      }
  Simulation<3> sim(scene);
  double worst = 0;
  for (int k = 0; k < 30; ++k) {
    sim.advance(1000);
    worst = std::max(worst, std::abs(sim.balance_error()));
  }
  std::printf("[ measured ] 64 spheres, %d neighbour-list builds: largest balance error %.2e\n",
              sim.contacts().builds(), worst);
  EXPECT_GT(sim.contacts().builds(), 2);
  EXPECT_LT(worst, 1e-4);
  EXPECT_GT(sim.energy().dissipated, 0);  // the sliders slipped
  double lowest = 1;
  for (const auto& x : sim.state().x) lowest = std::min(lowest, x.z());
  EXPECT_GT(lowest, 0.5 * r);  // on the floor, not through it
  EXPECT_LT(lowest, 1.5 * r);  // and landed
}

TEST(Spheres, PerturbationIsUniformInTheBall) {
  // Drawn uniformly in the ball of radius amplitude x r: inside it, |d|^3 / (a r)^3
  // uniform on [0, 1) (mean 1/2; a disc's law would give 2/5), and no direction favoured.
  const Perturbation p{7, 0.2};
  const double r = 0.1, R = p.amplitude * r;
  const int n = 20000;
  double cube = 0;
  V3 dir = V3::Zero();
  for (int id = 0; id < n; ++id) {
    const V3 d = perturbation_of<3>(p, id, r);
    ASSERT_LE(d.norm(), R * (1 + 1e-12)) << id;
    cube += std::pow(d.norm() / R, 3) / n;
    dir += d.normalized() / n;
  }
  EXPECT_NEAR(cube, 0.5, 0.01);
  EXPECT_LT(dir.norm(), 0.03);
  EXPECT_EQ(perturbation_of<3>(Perturbation{7, 0.0}, 5, r), V3::Zero());
}

TEST(Spheres, WhatIsNotBuiltIn3DIsRefused) {
  auto scene = sphere_scene(1e6, 0, 0.5, 1e-5, 1.0);
  scene.elements = {sphere(1, V3::Zero(), V3::Zero(), 0.1),
                    sphere(2, V3(0.2, 0, 0), V3::Zero(), 0.1)};
  auto second_order = scene;
  second_order.dashpots = Scene<3>::DashpotScheme::SecondOrder;
  EXPECT_THROW(Simulation<3>{second_order}, std::invalid_argument);
  test::bond_all(scene, 1e6, 1e6, 0.01);
  scene.pore_spring_sets[0].beta_bending = true;
  EXPECT_THROW(Simulation<3>{scene}, std::invalid_argument);
}

}  // namespace
}  // namespace edem
