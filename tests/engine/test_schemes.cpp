// The two dashpot schemes (time.dashpots): the observed order of accuracy of each on a
// damped impact with an exact answer, and the second-order scheme's energy booking.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "impact.hpp"
#include "model/critical_step.hpp"
#include "support.hpp"

namespace edem {
namespace {

using Scheme = Scene<2>::DashpotScheme;

const char* kImpact = test::kDampedImpact;
const test::DampedImpactExact kExact;
const double kRestitution = kExact.restitution;
const double kContactTime = kExact.contact_time;

struct ImpactErrors {
  double restitution_error, time_error;
};

// One impact at dt = fraction x critical, the contact beginning at `phase` (0..1) of a
// step: the errors of restitution and of the contact time, the time interpolated within
// the steps where the gap changes sign.
ImpactErrors impact(Scheme scheme, double fraction, double phase) {
  auto scene = parse_scene(kImpact, "impact.yaml");
  scene.dashpots = scheme;
  scene.dt = fraction * critical_time_step(scene).dt;
  // The gap 0.1 m closes at 2 m/s: shift it so that contact starts `phase` into a step.
  const double steps = std::floor(0.05 / scene.dt) + phase;
  scene.elements[0].x.x() = -0.5 - steps * scene.dt;
  scene.elements[1].x.x() = 0.5 + steps * scene.dt;
  Simulation<2> sim(scene);
  const auto m = test::measure_impact(sim, 1.0);
  return {std::abs(m.restitution - kRestitution) / kRestitution,
          std::abs(m.contact_time - kContactTime) / kContactTime};
}

// Mean errors over contact onsets spread across a step: a single onset's error depends on
// where in the step the contact begins, and the order shows in the mean.
ImpactErrors mean_impact(Scheme scheme, double fraction) {
  ImpactErrors m{0, 0};
  const int n = 16;
  for (int k = 0; k < n; ++k) {
    const auto e = impact(scheme, fraction, (k + 0.5) / n);
    m.restitution_error += e.restitution_error / n;
    m.time_error += e.time_error / n;
  }
  return m;
}

TEST(Schemes, ObservedOrderOfEachSchemeOnADampedImpact) {
  for (auto [scheme, name, lo, hi] : {std::tuple{Scheme::HalfStep, "half_step", 0.7, 1.4},
                                      std::tuple{Scheme::SecondOrder, "second_order", 1.7, 3.0}}) {
    const double h = 0.005;
    const auto e1 = mean_impact(scheme, h), e2 = mean_impact(scheme, 2 * h),
               e4 = mean_impact(scheme, 4 * h);
    const double p_restitution = std::log2(e4.restitution_error / e1.restitution_error) / 2;
    const double p_time = std::log2(e4.time_error / e1.time_error) / 2;
    std::printf(
        "[ measured ] %s: restitution error %.3g, %.3g, %.3g at dt/dt_crit = 0.005, 0.01, 0.02 "
        "(order %.2f); contact time %.3g, %.3g, %.3g (order %.2f)\n",
        name, e1.restitution_error, e2.restitution_error, e4.restitution_error, p_restitution,
        e1.time_error, e2.time_error, e4.time_error, p_time);
    EXPECT_GT(p_restitution, lo) << name;
    EXPECT_LT(p_restitution, hi) << name;
    EXPECT_GT(p_time, lo) << name;
    EXPECT_LT(p_time, hi) << name;
  }
}

}  // namespace
}  // namespace edem
