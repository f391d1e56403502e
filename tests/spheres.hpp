// 3-D scenes built in code for the sphere tests (scene files: tests/test_scenes_3d.cpp).
#pragma once

#include <cstdint>
#include <numbers>

#include "model/scene.hpp"

namespace edem::test {

using V3 = Eigen::Vector3d;

// One material (rho 2500, k_en = k_es = k, eta_en = eta_es = eta, mu); no gravity.
inline Scene<3> sphere_scene(double k, double eta, double mu, double dt, double t_end) {
  Scene<3> s;
  s.source = "test (3-D)";
  Material m;
  m.name = "m", m.rho = 2500, m.k_en = m.k_es = k, m.eta_en = m.eta_es = eta, m.mu = mu;
  s.materials.push_back(m);
  s.dt = dt;
  s.t_end = t_end;
  s.check_every = 100;
  return s;
}

inline ElementSpec<3> sphere(std::int64_t id, const V3& x, const V3& v, double r) {
  ElementSpec<3> e;
  e.id = id;
  e.x = x;
  e.v = v;
  e.r = r;
  return e;
}

inline PlanarWall<3> floor_plane() {
  PlanarWall<3> w;
  w.a = V3::Zero();
  w.normal = V3::UnitZ();
  return w;
}

inline double sphere_mass(double r) { return 2500 * 4.0 / 3.0 * std::numbers::pi * r * r * r; }

// Every pair within `gap` of touching bonded by one set (k_pn, k_ps; beta, cohesion and
// mu that do not break it unless given).
inline void bond_all(Scene<3>& s, double k_pn, double k_ps, double gap) {
  PoreSpringSet set;
  set.name = "bond";
  set.k_pn = k_pn;
  set.k_ps = k_ps;
  set.beta = 1.5;
  set.cohesion = 1e12;
  set.mu = 1.0;
  s.pore_spring_sets.push_back(set);
  PoreSpringRule rule;
  rule.pairs = PoreSpringRule::Pairs::Any;
  rule.gap = gap;
  rule.set = 0;
  s.pore_spring_rules.push_back(rule);
}

}  // namespace edem::test
