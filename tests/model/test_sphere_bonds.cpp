// The pore-spring between spheres (sphere_bond.hpp) against what must hold exactly: a
// rigid motion loads nothing; forces and moments are the derivatives of the stored
// energy; small deformations meet k_pn, k_ps, k_pb and k_pt; it breaks at beta and at
// the Coulomb line; a bonded CDE of spheres moves as one rigid body; an undamped bonded
// lattice keeps its energy; a cantilever chain bends as the discrete beam and twists as
// the discrete shaft; a bond twists at its eigenfrequency.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <sstream>
#include <vector>

#include "analysis/metrics.hpp"
#include "core/errors.hpp"
#include "engine/simulation.hpp"
#include "model/critical_step.hpp"
#include "model/laws/bond/sphere_bond.hpp"
#include "model/setup.hpp"
#include "spheres.hpp"
#include "support.hpp"

namespace edem {
namespace {

using test::sphere;
using test::sphere_mass;
using test::sphere_scene;
using test::V3;
using Q = Eigen::Quaterniond;

Q turn(double angle, const V3& axis) { return Q(Eigen::AngleAxisd(angle, axis.normalized())); }

PoreSpringSet bond_set() {
  PoreSpringSet p;
  p.k_pn = 2e6, p.k_ps = 5e5, p.beta = 1.2, p.cohesion = 3e3, p.mu = 0.5;
  return p;
}

// A bond made between spheres of radii 0.1 and 0.08 at x_j - x_i = d0 n0, with the
// elements turned by qi0, qj0 then (as make_pore_springs makes it).
PoreSpring<3> made_bond(const PoreSpringSet& set, const V3& xi, const V3& xj, const Q& qi0,
                        const Q& qj0) {
  PoreSpring<3> b;
  b.d0 = (xj - xi).norm();
  b.li0 = 0.5 * (b.d0 + 0.1 - 0.08);
  const Q f = Q::FromTwoVectors(V3::UnitX(), (xj - xi) / b.d0);
  b.frame_i = (qi0.conjugate() * f).normalized();
  b.frame_j = (qj0.conjugate() * f).normalized();
  b.k_pb = set.bending_stiffness(0.1, 0.08);
  b.k_pt = set.twisting_stiffness(0.1, 0.08);
  return b;
}

struct Pair {
  V3 xi, xj;
  Q qi, qj;
};

SphereBondLoad load_of(const PoreSpringSet& set, const PoreSpring<3>& b, const Pair& s) {
  return sphere_bond_load(set, b, s.xi, s.xj, s.qi, s.qj, V3::Zero(), V3::Zero(), V3::Zero(),
                          V3::Zero());
}

const Pair kMade{V3(0.3, -0.2, 0.5), V3(0.3, -0.2, 0.5) + 0.185 * V3(0.48, 0.6, 0.64),
                 turn(0.7, V3(1, 2, -1)), turn(-1.9, V3(0.2, -1, 3))};

TEST(SphereBond, QuaternionProductIsEigens) {
  // The law's product on doubles (the bond loops' arithmetic) is Eigen's a b to the bit,
  // so that the reference law kept Eigen's bits when it moved onto it; and it is a
  // rotation's product: (a b) v = a (b v).
  std::uint64_t state = 12345;
  auto uniform = [&state] {  // a 64-bit LCG: the same numbers on every machine
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * 0x1.0p-53 * 2 - 1;
  };
  int unequal = 0;
  double worst = 0;
  for (int k = 0; k < 10000; ++k) {
    const Q a = Q(uniform(), uniform(), uniform(), uniform()).normalized();
    const Q b = Q(uniform(), uniform(), uniform(), uniform()).normalized();
    const Q eigen = a * b;
    const auto ours = law::product(law::quat(a), law::quat(b));
    unequal +=
        !(ours.x == eigen.x() && ours.y == eigen.y() && ours.z == eigen.z() && ours.w == eigen.w());
    const V3 v(uniform(), uniform(), uniform());
    const Q q(ours.w, ours.x, ours.y, ours.z);
    worst = std::max(worst, (q * v - a * (b * v)).norm());
  }
  EXPECT_EQ(unequal, 0);
  EXPECT_LT(worst, 1e-14);
}

TEST(SphereBond, RigidMotionLoadsNothing) {
  const auto set = bond_set();
  const auto b = made_bond(set, kMade.xi, kMade.xj, kMade.qi, kMade.qj);
  for (double angle : {0.0, 0.3, 2.0, 3.1}) {
    const Q g = turn(angle, V3(-0.4, 1.3, 0.8));
    const V3 c(5.0, -7.0, 2.0);
    const Pair moved{g * kMade.xi + c, g * kMade.xj + c, g * kMade.qi, g * kMade.qj};
    const auto l = load_of(set, b, moved);
    const double scale = set.k_pn * b.d0;  // a force of the order of a 100 % stretch
    EXPECT_LT(l.force_on_i.norm(), 1e-12 * scale) << angle;
    EXPECT_LT(l.moment_i.norm() + l.moment_j.norm(), 1e-12 * scale * b.d0) << angle;
    EXPECT_LT(l.elastic, 1e-20 * scale * b.d0) << angle;
  }
}

TEST(SphereBond, ForcesAndMomentsAreTheStoredEnergysDerivatives) {
  // A general deformed state; central differences of the energy in each coordinate of
  // x_j and x_i and in small turns of either element about each axis.
  const auto set = bond_set();
  const auto b = made_bond(set, kMade.xi, kMade.xj, kMade.qi, kMade.qj);
  const Pair s{kMade.xi + V3(0.003, -0.002, 0.001), kMade.xj + V3(-0.004, 0.006, 0.002),
               turn(0.05, V3(1, -1, 2)) * kMade.qi, turn(-0.08, V3(3, 1, -1)) * kMade.qj};
  const auto l = load_of(set, b, s);
  const double h = 1e-7;
  for (int a = 0; a < 3; ++a) {
    const V3 e = V3::Unit(a);
    auto energy = [&](const Pair& p) { return load_of(set, b, p).elastic; };
    Pair p = s, m = s;
    p.xj += h * e, m.xj -= h * e;
    const double dEj = (energy(p) - energy(m)) / (2 * h);
    EXPECT_NEAR(-dEj, -l.force_on_i.dot(e), 1e-6 * l.force_on_i.norm()) << "x_j " << a;
    p = s, m = s;
    p.xi += h * e, m.xi -= h * e;
    EXPECT_NEAR(-(energy(p) - energy(m)) / (2 * h), l.force_on_i.dot(e), 1e-6 * l.force_on_i.norm())
        << "x_i " << a;
    p = s, m = s;
    p.qi = turn(h, e) * s.qi, m.qi = turn(-h, e) * s.qi;
    EXPECT_NEAR(-(energy(p) - energy(m)) / (2 * h), l.moment_i.dot(e), 1e-6 * l.moment_i.norm())
        << "turn i " << a;
    p = s, m = s;
    p.qj = turn(h, e) * s.qj, m.qj = turn(-h, e) * s.qj;
    EXPECT_NEAR(-(energy(p) - energy(m)) / (2 * h), l.moment_j.dot(e), 1e-6 * l.moment_j.norm())
        << "turn j " << a;
  }
  // Newton's third law for the couple: the pair's moments about the origin balance.
  const V3 total = s.xi.cross(l.force_on_i) - s.xj.cross(l.force_on_i) + l.moment_i + l.moment_j;
  EXPECT_LT(total.norm(), 1e-12 * l.moment_i.norm());
}

TEST(SphereBond, SmallDeformationsMeetTheFourStiffnesses) {
  // Equal radii (li0 = lj0): turning i and j oppositely about an axis across the line
  // bends the bond without shearing it; about the line, twists it.
  auto set = bond_set();
  const V3 xi = V3::Zero(), xj(0.2, 0, 0);
  PoreSpring<3> b = made_bond(set, xi, xj, Q::Identity(), Q::Identity());
  b.li0 = 0.1;
  const double R = 0.08, eps = 1e-6;
  EXPECT_DOUBLE_EQ(b.k_pb, set.k_pn * R * R / 4);
  EXPECT_DOUBLE_EQ(b.k_pt, set.k_ps * R * R / 2);
  const Q id = Q::Identity();
  // Stretch: k_pn.
  auto l = load_of(set, b, {xi, V3(xj + eps * V3::UnitX()), id, id});
  EXPECT_NEAR(l.force_on_i.x() / eps, set.k_pn, 1e-5 * set.k_pn);
  // Shear (j moved across, both kept from turning): k_ps.
  l = load_of(set, b, {xi, V3(xj + eps * V3::UnitY()), id, id});
  EXPECT_NEAR(l.force_on_i.y() / eps, set.k_ps, 1e-5 * set.k_ps);
  // Bending: a relative turn eps about z; the moment on j is -k_pb eps about z.
  l = load_of(set, b, {xi, xj, turn(-eps / 2, V3::UnitZ()), turn(eps / 2, V3::UnitZ())});
  EXPECT_NEAR(-l.moment_j.z() / eps, b.k_pb, 1e-5 * b.k_pb);
  EXPECT_LT(l.force_on_i.norm(), 1e-6 * set.k_ps * eps);
  // Twisting: about the line.
  l = load_of(set, b, {xi, xj, turn(-eps / 2, V3::UnitX()), turn(eps / 2, V3::UnitX())});
  EXPECT_NEAR(-l.moment_j.x() / eps, b.k_pt, 1e-5 * b.k_pt);
  EXPECT_LT(l.moment_j.tail<2>().norm(), 1e-6 * b.k_pt * eps);
  // Given stiffnesses replace the defaults.
  set.k_pb_auto = set.k_pt_auto = false;
  set.k_pb = 7.0, set.k_pt = 3.0;
  EXPECT_EQ(set.bending_stiffness(0.1, 0.08), 7.0);
  EXPECT_EQ(set.twisting_stiffness(0.1, 0.08), 3.0);
}

TEST(SphereBond, BreaksAtBetaAndAtTheCoulombLine) {
  auto set = bond_set();
  const V3 xi = V3::Zero(), xj(0.2, 0, 0);
  const auto b = made_bond(set, xi, xj, Q::Identity(), Q::Identity());
  const Q id = Q::Identity();
  auto at = [&](const V3& x) {
    return sphere_bond_break(set, b, load_of(set, b, {xi, x, id, id}));
  };
  // Beta, with a Coulomb line too high to reach first.
  const double cohesion = set.cohesion;
  set.cohesion = 1e12;
  EXPECT_FALSE(at(V3(0.2 * set.beta * (1 - 1e-9), 0, 0)).has_value());
  EXPECT_EQ(at(V3(0.2 * set.beta * (1 + 1e-9), 0, 0)), BreakMode::Tension);
  // j moved across the line by h (mu = 0, so the line is C): the line turns by
  // sin(a) = h / d, so |u_t| = d0 sin(a) and |F_s| = k_ps (d0 / d) d0 h / d
  // = k_ps d0^2 h / (d0^2 + h^2), which reaches C at the smaller root h* of
  // C h^2 - k_ps d0^2 h + C d0^2 = 0.
  set.cohesion = cohesion;
  set.mu = 0;
  const double d0 = 0.2, K = set.k_ps * d0 * d0, C = set.cohesion;
  const double h = (K - std::sqrt(K * K - 4 * C * C * d0 * d0)) / (2 * C);
  EXPECT_FALSE(at(V3(0.2, h * (1 - 1e-6), 0)).has_value());
  EXPECT_EQ(at(V3(0.2, h * (1 + 1e-6), 0)), BreakMode::Shear);
  set.mu = bond_set().mu;
  // In tension beyond the apex C / mu: the line is negative, an apex break.
  const double apex = set.cohesion / set.mu / set.k_pn;
  EXPECT_EQ(at(V3(0.2 + 1.001 * apex, 0, 0)), BreakMode::Apex);
}

TEST(SphereBond, ABreakBooksTheMeanOfTheEnergyBeforeAndAfterItsStep) {
  // Two bonded spheres fly apart (no contact, no damping) until the bond breaks at beta:
  // kinetic energy after the break plus what the break booked is what they started with.
  // The spring carried its force through half of the breaking step, so booking the mean
  // of its energy before and after the step leaves only the integrator's own O(dt^2)
  // error (2.1e-4 of E0 at dt = 1e-4, a quarter of it at half the step); booking the
  // energy after the step alone is off by about k_pn s v dt / 2, first order (1.8 % and
  // 0.9 %).
  std::vector<double> errors;
  for (const double dt : {1e-4, 5e-5}) {
    auto scene = sphere_scene(1e6, 0, 0.0, dt, 0.01);
    scene.elements = {sphere(0, V3::Zero(), V3(-1, 0.2, 0), 0.1),
                      sphere(1, V3(0.2, 0, 0), V3(1, -0.2, 0), 0.1)};
    test::bond_all(scene, 1e6, 4e5, 0.01);
    scene.pore_spring_sets[0].beta = 1.02;
    scene.pore_spring_sets[0].element_springs = false;
    Simulation<3> sim(scene);
    const double e0 = sim.energy().kinetic_translational;
    while (sim.breaks().empty() && sim.time() < 0.01) sim.step();
    ASSERT_EQ(sim.breaks().size(), 1u);
    sim.advance(5);
    const auto& e = sim.energy();
    const double error = (e.kinetic_translational + e.kinetic_rotational + e.dissipated - e0) / e0;
    std::printf("[ measured ] 3-D break, dt %g: energy after the break off by %.2g of E0\n", dt,
                error);
    EXPECT_LT(std::abs(error), 3e-4 * (dt / 1e-4) * (dt / 1e-4));
    errors.push_back(std::abs(error));
  }
  EXPECT_NEAR(errors[0] / errors[1], 4.0, 0.5);  // second order
}

// Linear momentum, and angular momentum about the origin, of every element.
V3 momentum(const State<3>& s) {
  V3 p = V3::Zero();
  for (std::size_t i = 0; i < s.size(); ++i) p += s.mass[i] * s.v[i];
  return p;
}
V3 angular_momentum(const State<3>& s) {
  V3 L = V3::Zero();
  for (std::size_t i = 0; i < s.size(); ++i)
    L +=
        s.mass[i] * s.x[i].cross(s.v[i]) + 0.4 * s.mass[i] * s.radius[i] * s.radius[i] * s.omega[i];
  return L;
}

// A tetrahedron of four bonded spheres in zero gravity.
Scene<3> tetrahedron(const V3& v, const V3& w) {
  auto scene = sphere_scene(1e6, 0, 0.5, 2e-5, 1.0);
  const double r = 0.1, a = 2 * r;
  const V3 corners[] = {V3(0, 0, 0), V3(a, 0, 0), V3(a / 2, a * std::sqrt(3.0) / 2, 0),
                        V3(a / 2, a * std::sqrt(3.0) / 6, a * std::sqrt(2.0 / 3))};
  const V3 centre = (corners[0] + corners[1] + corners[2] + corners[3]) / 4;
  for (int k = 0; k < 4; ++k) {
    auto e = sphere(k, corners[k], V3(v + w.cross(corners[k] - centre)), r);
    e.omega = w;
    scene.elements.push_back(e);
  }
  test::bond_all(scene, 1e6, 4e5, 0.01);
  return scene;
}

TEST(SphereCde, SpunAndPushedTetrahedronMovesAsOneRigidBody) {
  const V3 v(0.3, -0.1, 0.2), w(2.0, -1.0, 3.0);
  Simulation<3> sim(tetrahedron(v, w));
  ASSERT_EQ(sim.pore_springs().size(), 6u);
  const auto x0 = sim.state().x;
  const V3 p0 = momentum(sim.state()), L0 = angular_momentum(sim.state());
  sim.advance(25000);  // 0.5 s: 1.3 turns
  EXPECT_LT((momentum(sim.state()) - p0).norm(), 1e-12 * p0.norm());
  EXPECT_LT((angular_momentum(sim.state()) - L0).norm(), 1e-9 * L0.norm());
  const auto& s = sim.state();
  double worst = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      worst = std::max(worst, std::abs((s.x[j] - s.x[i]).norm() / (x0[j] - x0[i]).norm() - 1));
  EXPECT_LT(worst, 1e-3);  // centrifugal stretch m w^2 a / k ~ 1e-4
  // Each element turned with the cluster: its spin is the cluster's (w about the centre
  // of mass stays w for this symmetric top, whose inertia is isotropic).
  for (int i = 0; i < 4; ++i) EXPECT_LT((s.omega[i] - w).norm(), 1e-2 * w.norm()) << i;
  EXPECT_LT(std::abs(sim.balance_error()), 1e-6);
}

TEST(SphereCde, RigidFitRecoversTheTurnItsAngleMisfitAndSpinDeviation) {
  // The tetrahedron at rest, turned rigidly by a known quaternion about a known axis and
  // moved: the Kabsch fit gives that quaternion, its angle, the new centre, no misfit and
  // no spin deviation. A turn by more than pi is the same turn by 2 pi minus it about the
  // reversed axis: the angle is reported in [0, pi].
  const std::vector<int> all{0, 1, 2, 3};
  const V3 axis = V3(1, -2, 0.5).normalized(), shift(0.3, -1.0, 2.0);
  for (const double a : {0.0, 1e-6, 1.3, 2.9, 4.0}) {
    Simulation<3> sim(tetrahedron(V3::Zero(), V3::Zero()));
    auto& s = sim.state();
    const V3 c0 = (s.x[0] + s.x[1] + s.x[2] + s.x[3]) / 4;
    const Q q = turn(a, axis);
    for (int i : all) {
      s.x[i] = c0 + shift + q * (s.x[i] - c0);
      s.rotation[i] = q;
    }
    auto fit = FractureMetrics<3>::rigid_fit(sim, all);
    const double expected = a <= std::numbers::pi ? a : 2 * std::numbers::pi - a;
    EXPECT_NEAR(fit.rotation, expected, 1e-12) << a;
    EXPECT_NEAR(fit.turn.angularDistance(q), 0.0, 1e-12) << a;
    EXPECT_LT((fit.centre - (c0 + shift)).norm(), 1e-15) << a;
    EXPECT_LT(fit.misfit, 1e-14) << a;
    EXPECT_LT(fit.spin_deviation, 1e-15) << a;
    if (a != 2.9) continue;
    // Element 3 pushed out from the centre by e along the tetrahedron's 3-fold axis and
    // turned on its own by 0.1 about another axis: by that symmetry the fit keeps its turn,
    // the centre moves e / 4 along the axis, the residuals are 3e/4 once and e/4 three
    // times, so the rms misfit is e sqrt((9 + 3) / 16 / 4) = e sqrt(3) / 4; the spin
    // deviation is 0.1.
    const double e = 0.02;
    const V3 out = (s.x[3] - (c0 + shift)).normalized();
    s.x[3] += e * out;
    s.rotation[3] = q * turn(0.1, V3(0.2, 1, -0.7));
    fit = FractureMetrics<3>::rigid_fit(sim, all);
    EXPECT_NEAR(fit.turn.angularDistance(q), 0.0, 1e-12);
    EXPECT_LT((fit.centre - (c0 + shift + e / 4 * out)).norm(), 1e-15);
    EXPECT_NEAR(fit.misfit, e * std::sqrt(3.0) / 4, 1e-14);
    EXPECT_NEAR(fit.spin_deviation, 0.1, 1e-12);
  }
}

TEST(SphereCde, DampedBondsDissipateAndKeepTheMomenta) {
  // The tetrahedron spun and pushed, one sphere kicked against the others so that the
  // bonds ring, with the three dashpots on: they act at the common point and on the
  // relative spin, so momentum and angular momentum stay exact while the ringing dies;
  // the ledger books what they take.
  auto scene = tetrahedron(V3(0.3, -0.1, 0.2), V3(2.0, -1.0, 3.0));
  scene.elements[3].v += V3(0.05, 0.02, -0.04);
  scene.elements[3].omega += V3(1.0, 0.0, -2.0);
  auto& set = scene.pore_spring_sets[0];
  set.eta_pn = 500, set.eta_ps = 200, set.eta_pr = 2.0;
  Simulation<3> sim(scene);
  const V3 L0 = angular_momentum(sim.state());
  const V3 p0 = momentum(sim.state());
  sim.advance(25000);
  EXPECT_LT((momentum(sim.state()) - p0).norm(), 1e-12 * p0.norm());
  EXPECT_LT((angular_momentum(sim.state()) - L0).norm(), 1e-9 * L0.norm());
  EXPECT_GT(sim.energy().dissipated, 0.0);
  EXPECT_LT(std::abs(sim.balance_error()), 1e-6);
  // The ringing has died: every sphere spins with the body.
  V3 mean = V3::Zero();
  for (const auto& w : sim.state().omega) mean += w / 4;
  for (const auto& w : sim.state().omega) EXPECT_LT((w - mean).norm(), 1e-3 * mean.norm());
}

// A 3 x 2 x 1 block of bonded spheres (r = 0.1, spacing 0.2) about its centre: principal
// moments 0.084 m, 0.184 m and 0.244 m along x, y, z (m one sphere's mass), all unequal.
Scene<3> block(const V3& w) {
  auto scene = sphere_scene(1e6, 0, 0.5, 5e-5, 1.0);
  int id = 0;
  for (int a = -1; a <= 1; ++a)
    for (int b = 0; b < 2; ++b) {
      const V3 x(0.2 * a, 0.2 * b - 0.1, 0);
      auto e = sphere(id++, x, V3(w.cross(x)), 0.1);
      e.omega = w;
      scene.elements.push_back(e);
    }
  test::bond_all(scene, 1e7, 4e6, 0.01);
  scene.pore_spring_sets[0].element_springs = false;
  return scene;
}

TEST(SphereCde, BlockSpinsStablyAboutItsMajorAxisAndFlipsAboutItsIntermediateOne) {
  // Euler's equations for a rigid body: spin about the largest or smallest principal
  // axis is stable, about the intermediate one a small wobble grows as exp(lambda t),
  // lambda = W sqrt((I2 - I1)(I3 - I2) / (I1 I3)) = 0.54 W, until the body turns over (the
  // Dzhanibekov effect). A CDE with a floppy mode would not follow a rigid body's rules.
  const double W = 5.0;
  for (int axis : {2, 1}) {  // major (z), then intermediate (y)
    V3 w = 1e-3 * W * V3(1, 1, 1);
    w[axis] = W;
    Simulation<3> sim(block(w));
    ASSERT_EQ(sim.pore_springs().size(), 7u);
    const V3 L0 = angular_momentum(sim.state());
    // The block's own axis now, from its elements: y from element 0 to 1 (the first
    // column), z across the plane of the block.
    auto body_axis = [&] {
      const auto& x = sim.state().x;
      const V3 ey = (x[1] - x[0]).normalized(), ex = (x[4] - x[0]).normalized();
      return axis == 1 ? ey : V3(ex.cross(ey).normalized());
    };
    double lowest = W;  // the smallest spin about the body's axis over the run
    for (int k = 0; k < 100; ++k) {
      sim.advance(800);  // 4 s in all: e^(0.54 x 5 x 4) = 5e4 times the wobble's start
      V3 mean = V3::Zero();
      for (const auto& wi : sim.state().omega) mean += wi / 6;
      lowest = std::min(lowest, mean.dot(body_axis()));
    }
    const V3 L1 = angular_momentum(sim.state());
    EXPECT_LT((L1 - L0).norm(), 1e-11 * L0.norm()) << "axis " << axis;
    if (axis == 2)
      EXPECT_GT(lowest, 0.99 * W) << "the major axis wobbled";
    else
      EXPECT_LT(lowest, -0.9 * W) << "the intermediate axis did not turn over";
  }
}

TEST(SphereCde, PushedBlockTakesTheImpulse) {
  // A pulse of acceleration on one corner sphere for [t0, t1): the CDE's momentum is the
  // impulse m a (t1 - t0), and the block moves on as one body.
  auto scene = block(V3::Zero());
  scene.groups = {"corner"};
  scene.elements[0].group = 0;
  const V3 a(3.0, -1.0, 2.0);
  scene.loads.push_back({0, a, 0.01237, 0.05311});
  Simulation<3> sim(scene);
  sim.advance(4000);  // 0.2 s
  const auto& s = sim.state();
  V3 p = V3::Zero();
  for (std::size_t i = 0; i < s.size(); ++i) p += s.mass[i] * s.v[i];
  const V3 impulse = s.mass[0] * a * (0.05311 - 0.01237);
  EXPECT_LT((p - impulse).norm(), 1e-12 * impulse.norm());
  // Pushed off its centre, it moves and turns as one body: every bond near its length.
  for (const auto& b : sim.pore_springs())
    EXPECT_NEAR((s.x[b.j] - s.x[b.i]).norm() / b.d0, 1.0, 1e-4);
  EXPECT_GT(s.omega[0].norm(), 0.1);  // it does turn
}

TEST(SphereCde, BondedClustersHaveNoFloppyModesUnlessTheBondsCarryNoMoment) {
  // Linearised at set-up, a CDE's bond stiffness has exactly the 6 zero modes of a free
  // rigid body. A pair bonded without bending and twisting stiffness keeps 3 more: it can
  // twist, and turn both spheres alike across the line, at no cost.
  auto count = [](const Scene<3>& scene) {
    const auto state = make_state<3>(scene);
    const auto springs = make_pore_springs(scene, state);
    return floppy_modes(scene, state, PoreSpringView<3>(springs), std::vector<int>(state.size(), 0),
                        1, 100)[0];
  };
  EXPECT_EQ(count(block(V3::Zero())), 0);
  auto pair = sphere_scene(1e6, 0, 0.5, 1e-5, 1.0);
  pair.elements = {sphere(0, V3::Zero(), V3::Zero(), 0.1),
                   sphere(1, V3(0.2, 0, 0), V3::Zero(), 0.1)};
  test::bond_all(pair, 1e6, 4e5, 0.01);
  EXPECT_EQ(count(pair), 0);
  auto& set = pair.pore_spring_sets[0];
  set.k_pb_auto = set.k_pt_auto = false;
  set.k_pb = set.k_pt = 0;
  EXPECT_EQ(count(pair), 3);
}

TEST(SphereCde, AssembledCriticalStepBoundsTheExactOne) {
  // A bonded 3 x 3 x 3 cube on a floor (bonds, element-springs between touching
  // neighbours, the floor's springs): the assembled Gershgorin bound is below the exact
  // 2 / omega_max of the linearised system, and not far below; a run at 0.9 x the exact
  // step holds, one at 1.3 x is stopped as unstable.
  auto scene = sphere_scene(1e6, 0, 0.5, 1e-5, 1.0);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int c = 0; c < 3; ++c)
        scene.elements.push_back(
            sphere(9 * a + 3 * b + c, V3(0.2 * a, 0.2 * b, 0.1 + 0.2 * c), V3::Zero(), 0.1));
  scene.planar_walls = {test::floor_plane()};
  scene.gravity = V3(0, 0, -9.81);
  test::bond_all(scene, 4e6, 1e6, 0.01);
  const auto state = make_state<3>(scene);
  const auto springs = make_pore_springs(scene, state);
  const auto bound = critical_time_step(scene, state, PoreSpringView<3>(springs));
  const double exact = dense_critical_dt(scene, state, PoreSpringView<3>(springs));
  std::printf("[ measured ] 3-D bonded cube: assembled bound %.4g s, exact %.4g s (%.2f), %s\n",
              bound.assembled_dt, exact, bound.assembled_dt / exact, bound.limited_by.c_str());
  EXPECT_LE(bound.dt, exact);
  EXPECT_GT(bound.assembled_dt, 0.3 * exact);
  auto run = [&](double factor) {
    auto s = scene;
    s.dt = factor * exact;
    Simulation<3> sim(s);
    sim.advance(20000);
  };
  EXPECT_NO_THROW(run(0.9));
  EXPECT_THROW(run(1.3), StabilityError);
}

TEST(SphereCde, DroppedCubeRepeatsToTheBitAndResumesFromACheckpointToTheBit) {
  // A weakly bonded 3 x 3 x 3 cube dropped on the floor, spinning: contacts, sliders,
  // bonds that break. The same run twice (on 1 and on 2 threads) gives the same bits;
  // stopped halfway, saved and restored into a new simulation, it ends on them too.
  auto scene = sphere_scene(1e6, 200, 0.5, 2e-5, 1.0);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int c = 0; c < 3; ++c) {
        const V3 x(0.2 * a, 0.2 * b, 0.3 + 0.2 * c);
        auto e = sphere(9 * a + 3 * b + c, x, V3(V3(0, 0, -1.5) + V3(0, 0, 2).cross(x)), 0.1);
        e.omega = V3(0, 0, 2);
        scene.elements.push_back(e);
      }
  scene.planar_walls = {test::floor_plane()};
  scene.gravity = V3(0, 0, -9.81);
  test::bond_all(scene, 1e6, 4e5, 0.01);
  scene.pore_spring_sets[0].cohesion = 400;
  scene.pore_spring_sets[0].mu = 0.3;
  for (int threads : {1, 2}) {
    SCOPED_TRACE("threads " + std::to_string(threads));
    Simulation<3> a(scene), b(scene);
    a.set_threads(threads), b.set_threads(threads);
    a.advance(10000);
    b.advance(5000);
    std::stringstream saved;
    CheckpointWriter out(saved);
    b.save(out);
    Simulation<3> c(scene);
    c.set_threads(threads);
    CheckpointReader in(saved);
    c.restore(in);
    c.advance(5000);
    Simulation<3> again(scene);
    again.set_threads(threads);
    again.advance(10000);
    // Step by step: the next step's first pass is then never made inside the bond loop.
    Simulation<3> single(scene);
    single.set_threads(threads);
    while (single.steps() < 10000) single.step();
    EXPECT_GT(a.breaks().size(), 0u);
    test::expect_identical(a, single);
    test::expect_identical(a, c);
    test::expect_identical(a, again);
  }
}

TEST(SphereCde, UndampedBondedLatticeKeepsItsEnergy) {
  // A 3 x 3 x 3 bonded cube, every element kicked: it rings undamped; the energy
  // oscillates by O(dt^2) about its start and does not drift.
  auto scene = sphere_scene(1e6, 0, 0.5, 2e-5, 1.0);
  const double r = 0.1;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int c = 0; c < 3; ++c) {
        const int id = 9 * a + 3 * b + c;
        auto e = sphere(id, V3(2 * r * a, 2 * r * b, 2 * r * c),
                        0.05 * V3(std::sin(id), std::cos(2 * id), std::sin(3 * id)), r);
        e.omega = 2.0 * V3(std::cos(id), std::sin(5 * id), std::cos(7 * id));
        scene.elements.push_back(e);
      }
  test::bond_all(scene, 1e6, 4e5, 0.01);
  // The bonds alone: element-springs between the touching neighbours would slip and
  // dissipate.
  scene.pore_spring_sets[0].element_springs = false;
  Simulation<3> sim(scene);
  ASSERT_EQ(sim.pore_springs().size(), 54u);
  const double e0 = sim.energy().mechanical();
  double worst = 0, early = 0, late = 0;
  const int rounds = 100;
  for (int k = 0; k < rounds; ++k) {
    sim.advance(500);
    const double err = (sim.energy().mechanical() - e0) / e0;
    worst = std::max(worst, std::abs(err));
    (k < rounds / 2 ? early : late) += err / (rounds / 2);
  }
  std::printf(
      "[ measured ] bonded 27-sphere cube, 50,000 undamped steps: max |E - E0| / E0 = "
      "%.2e, mean in the first half %.2e, in the second %.2e\n",
      worst, early, late);
  EXPECT_LT(worst, 1e-4);
  EXPECT_LT(std::abs(late - early), 1e-6);
  EXPECT_TRUE(sim.breaks().empty());
  // On 2 threads the sums are added in another order, and nothing else changes.
  Simulation<3> one(scene), two(scene);
  two.set_threads(2);
  one.advance(2000), two.advance(2000);
  for (std::size_t i = 0; i < one.state().size(); ++i)
    EXPECT_LT((one.state().x[i] - two.state().x[i]).norm(), 1e-12) << i;
}

TEST(SphereCde, CantileverChainBendsAsTheDiscreteBeam) {
  // A chain of n bonded spheres along x from a fixed wall element, a tip load P in a
  // skew transverse direction: each bond carries the shear P, k_ps u = P, and the moment
  // at its common point, k_pb (theta_k - theta_{k-1}) = P d (n - k + 1/2), as the 2-D
  // discrete beam (test_rotational_bond.cpp) with k_pr -> k_pb.
  const int n = 8;
  const double r = 0.1, d = 0.2, P = 20.0, k_pn = 1e6, k_ps = 4e5;
  auto scene = sphere_scene(1e6, 0, 0.0, 2e-5, 5.0);
  // About critical for the lowest bending mode (~4 rad/s): at rest within the run.
  scene.damping_translational = scene.damping_rotational = 8.0;
  scene.groups = {"tip"};
  for (int k = 0; k <= n; ++k) {
    auto e = sphere(k, V3(k * d, 0, 0), V3::Zero(), r);
    e.wall = k == 0;
    if (k == n) e.group = 0;
    scene.elements.push_back(e);
  }
  test::bond_all(scene, k_pn, k_ps, 0.01);
  const V3 dir = V3(0, 0.6, 0.8);
  scene.loads.push_back(
      {0, V3(P / sphere_mass(r) * dir), 0.0, std::numeric_limits<double>::infinity()});
  // Keep contacts out of it: the spheres touch, but frictionless and with no normal
  // stiffness needed (the bonds hold the chain), element-springs would only add k_en.
  scene.pore_spring_sets[0].element_springs = false;
  Simulation<3> sim(scene);
  ASSERT_EQ(sim.pore_springs().size(), static_cast<std::size_t>(n));
  sim.advance(250000);  // 5 s
  const auto beam = test::discrete_beam(n, d, P, k_pn * r * r / 4, k_ps);
  const auto& theta = beam.theta;
  const double y = beam.y[n];
  const auto& s = sim.state();
  const double deflection = s.x[n].dot(dir);
  const double tip_turn = Eigen::AngleAxisd(s.rotation[n]).angle();
  std::printf(
      "[ measured ] 3-D cantilever tip: turn %.6g (beam %.6g), deflection %.6g m "
      "(beam %.6g)\n",
      tip_turn, theta[n], deflection, y);
  EXPECT_NEAR(deflection / y, 1.0, 2e-3);
  EXPECT_NEAR(tip_turn / theta[n], 1.0, 2e-3);
  // It turned about the axis across the line and the load: x cross dir.
  const V3 axis = Eigen::AngleAxisd(s.rotation[n]).axis();
  EXPECT_NEAR(std::abs(axis.dot(V3::UnitX().cross(dir))), 1.0, 1e-3);
  EXPECT_LT(sim.max_speed(), 1e-6);
}

TEST(SphereCde, TorsionChainTwistsAsTheDiscreteShaft) {
  // A chain of n bonded spheres along x from a fixed wall element, twisted by a couple at
  // its tip: two arm spheres bonded above and below the tip element, pushed by +F and -F
  // along y. No net force: every bond carries the torque T about x (statics), and a
  // twisted bond's moment is k_pt sin(a) (the twist measure 4 (v . e1)^2 of a turn by a
  // about e1), so element k is turned by k asin(T / k_pt): the discrete shaft, whose
  // twist grows linearly along it (theta = T L / GJ for k_pt = GJ / d).
  const int n = 8;
  const double r = 0.1, d = 0.2, F = 50.0, k_pn = 1e6, k_ps = 4e5;
  auto scene = sphere_scene(1e6, 0, 0.0, 2e-5, 6.0);
  scene.damping_translational = scene.damping_rotational = 60.0;
  scene.groups = {"up", "down"};
  for (int k = 0; k <= n; ++k) {
    auto e = sphere(k, V3(k * d, 0, 0), V3::Zero(), r);
    e.wall = k == 0;
    scene.elements.push_back(e);
  }
  for (int side : {1, -1}) {
    auto arm = sphere(n + (side > 0 ? 1 : 2), V3(n * d, 0, side * d), V3::Zero(), r);
    arm.group = side > 0 ? 0 : 1;
    scene.elements.push_back(arm);
    scene.loads.push_back({arm.group, V3(0, side * F / sphere_mass(r), 0), 0.0,
                           std::numeric_limits<double>::infinity()});
  }
  test::bond_all(scene, k_pn, k_ps, 0.01);
  scene.pore_spring_sets[0].element_springs = false;
  Simulation<3> sim(scene);
  ASSERT_EQ(sim.pore_springs().size(), static_cast<std::size_t>(n + 2));
  sim.advance(300000);  // 6 s: at rest
  ASSERT_LT(sim.max_speed(), 1e-9);
  const auto& s = sim.state();
  // The couple about x from where the arms are now (they turned with the tip).
  double T = 0;
  for (int a : {n + 1, n + 2}) {
    const double side = a == n + 1 ? 1.0 : -1.0;
    T += (s.x[a] - s.x[n]).cross(V3(0, side * F, 0)).x();
  }
  const double k_pt = k_ps * r * r / 2, per_bond = std::asin(T / k_pt);
  double worst = 0;
  for (int k = 1; k <= n; ++k) {
    const Eigen::AngleAxisd aa(s.rotation[k]);
    const double turn_x = aa.angle() * aa.axis().x();
    worst = std::max(worst, std::abs(turn_x / (k * per_bond) - 1));
    // No bending: the chain stays on its line and turns about it only.
    EXPECT_LT(std::abs(aa.angle() * aa.axis().tail<2>().norm()), 1e-6 * aa.angle());
    EXPECT_LT(s.x[k].tail<2>().norm(), 1e-9);
  }
  const Eigen::AngleAxisd tip(s.rotation[n]);
  std::printf(
      "[ measured ] 3-D torsion chain: tip twist %.7g rad (shaft %.7g), worst element %.2g "
      "off\n",
      tip.angle() * tip.axis().x(), n * per_bond, worst);
  EXPECT_GT(std::abs(n * per_bond), 0.05);  // a real twist, well past round-off
  EXPECT_LT(worst, 1e-6);
}

TEST(SphereCde, BondTwistsAtItsEigenfrequency) {
  // A sphere bonded to a fixed wall element, spun about the line: it twists back and
  // forth at w = sqrt(k_pt / I) (the twist couples to nothing else about this axis).
  const double r = 0.1, k_ps = 4e5, w0 = 0.5;
  auto scene = sphere_scene(1e6, 0, 0.0, 1e-5, 1.0);
  auto a = sphere(0, V3::Zero(), V3::Zero(), r);
  a.wall = true;
  auto b = sphere(1, V3(2 * r, 0, 0), V3::Zero(), r);
  b.omega = V3(w0, 0, 0);
  scene.elements = {a, b};
  test::bond_all(scene, 1e6, k_ps, 0.01);
  Simulation<3> sim(scene);
  const double I = 0.4 * sphere_mass(r) * r * r, k_pt = k_ps * r * r / 2;
  const double period = 2 * std::numbers::pi * std::sqrt(I / k_pt);
  // Spin crossings from + to -: half a period after the start, then every period.
  std::vector<double> down;
  double last = w0;
  while (sim.time() < 3.2 * period) {
    sim.step();
    const double wx = sim.state().omega[1].x();
    if (last > 0 && wx <= 0) down.push_back(sim.time() - 1e-5 * wx / (wx - last));
    last = wx;
  }
  ASSERT_GE(down.size(), 3u);
  const double measured = (down.back() - down.front()) / static_cast<double>(down.size() - 1);
  std::printf("[ measured ] bond twist period %.7g s (predicted %.7g)\n", measured, period);
  EXPECT_NEAR(measured / period, 1.0, 1e-4);
  EXPECT_LT(sim.state().omega[1].tail<2>().norm(), 1e-9 * w0);
}

}  // namespace
}  // namespace edem
