// A head-on impact of elements 0 and 1 measured as the tests and the accuracy study read
// it: the contact's start and end interpolated within the steps where the gap changes
// sign, and the restitution read once the parting step's force has been kicked in whole.
#pragma once

#include "edem/simulation.hpp"

namespace edem::test {

struct MeasuredImpact {
  double restitution = 0;   // relative normal speed after / before
  double contact_time = 0;  // s; negative when the elements never parted
};

inline MeasuredImpact measure_impact(Simulation<2>& sim, double t_max) {
  const auto& s = sim.state();
  const double reach = s.radius[0] + s.radius[1];
  auto gap = [&] { return (s.x[1] - s.x[0]).norm() - reach; };
  auto approach = [&] { return -(s.v[1] - s.v[0]).dot((s.x[1] - s.x[0]).normalized()); };
  const double before = approach();
  double t_in = -1, t_out = -1, g_prev = gap(), t_prev = sim.time();
  while (t_out < 0 && sim.time() < t_max) {
    sim.step();
    const double g = gap();
    if (g_prev >= 0 && g < 0) t_in = t_prev + (sim.time() - t_prev) * g_prev / (g_prev - g);
    if (g_prev < 0 && g >= 0) t_out = t_prev + (sim.time() - t_prev) * g_prev / (g_prev - g);
    g_prev = g;
    t_prev = sim.time();
  }
  // The force of the step where they part stands for its whole time cell, half of which
  // is kicked in at the next step: read the velocities after it.
  sim.step();
  return {-approach() / before, t_out >= 0 && t_in >= 0 ? t_out - t_in : -1.0};
}

}  // namespace edem::test
