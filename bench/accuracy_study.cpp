// The speed/accuracy trade: reference problems with exact answers, each run at time
// steps from 1/100 of its critical step up to the critical step. Writes one CSV row per
// (problem, dt): the relative error against the exact answer and the wall time.
//   edem_accuracy OUT.csv [--scenes DIR]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <numbers>
#include <string>

#include "core/errors.hpp"
#include "engine/simulation.hpp"
#include "impact.hpp"  // tests/: the impact as the tests measure it
#include "scene/reader.hpp"

namespace {

using edem::Scene;
using edem::Simulation;

// The damped two-disk impact of the tests (tests/impact.hpp), with its exact answers.
const char* kImpact = edem::test::kDampedImpact;
const edem::test::DampedImpactExact kExact;

double impact_restitution_error(Simulation<2>& sim) {
  const double exact = kExact.restitution;
  return std::abs(edem::test::measure_impact(sim, 1.0).restitution - exact) / exact;
}
double impact_time_error(Simulation<2>& sim) {
  const double exact = kExact.contact_time;
  return std::abs(edem::test::measure_impact(sim, 1.0).contact_time - exact) / exact;
}

// Fig. 3 case 2: the column's momentum after the pulse must be the impulse exactly.
double column_momentum_error(Simulation<2>& sim) {
  while (sim.time() < 1.0) sim.step();
  const auto& s = sim.state();
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < s.size(); ++i) p += s.mass[i] * s.v[i];
  const double J = s.mass[0] * 98.1 * 0.25;
  return (p - Eigen::Vector2d(J, 0)).norm() / J;
}

// An undamped bonded lattice (pore-springs only): max |E - E0| / E0 over 2 s.
const char* kLattice = R"(
time: {dt: 1.0e-4, end: 10, force_dt: true}
materials:
  m: {rho: 100, k_en: 3.0e5, k_es: 1.5e5, mu: 1.0}
pore_spring_sets:
  inside: {k_pn: 3.0e5, k_ps: 1.5e5, beta: 1.5, cohesion: 7.0e6, mu: 1.0}
generators:
  - lattice: {origin: [0, 0], nx: 4, ny: 4, r: 0.5, spacing: 1.01, pattern: hexagonal,
              material: m, cde: true}
pore_springs:
  - {pairs: same_cde, gap: 0.02, set: inside}
)";
void kick(Scene<2>& scene) {
  for (std::size_t k = 0; k < scene.elements.size(); ++k) {
    const double a = 1.7 * static_cast<double>(k);
    scene.elements[k].v = 0.3 * Eigen::Vector2d(std::sin(a), std::cos(a));
  }
}
double lattice_energy_error(Simulation<2>& sim) {
  const double e0 = sim.energy().mechanical();
  double worst = 0;
  while (sim.time() < 2.0) {
    sim.step();
    worst = std::max(worst, std::abs(sim.energy().mechanical() - e0) / e0);
  }
  return worst;
}

// A disk rolling without slip down a 30-degree slope: a = g sin(theta) / 1.5.
const char* kRolling = R"(
time: {dt: 1.0e-5, end: 10, force_dt: true}
gravity: {magnitude: 9.81, slope_deg: 30}
materials:
  m: {rho: 100, k_en: 1.0e7, k_es: 5.0e6, eta_en: 2.0e3, eta_es: 1.0e3, mu: 0.5}
elements:
  - {id: 0, x: [0, 0.4999615], r: 0.5, material: m}
planar_walls:
  - {type: plane, point: [0, 0], normal: [0, 1], material: m}
)";
double rolling_error(Simulation<2>& sim) {
  while (sim.time() < 0.2) sim.step();
  const double v1 = sim.state().v[0].x(), t1 = sim.time();
  while (sim.time() < 1.0) sim.step();
  const double a = (sim.state().v[0].x() - v1) / (sim.time() - t1);
  const double exact = 9.81 * 0.5 / 1.5;
  return std::abs(a - exact) / exact;
}

struct Problem {
  const char* name;
  std::function<Scene<2>()> scene;
  std::function<double(Simulation<2>&)> error;
};

}  // namespace

int main(int argc, char** argv) {
  const std::string usage =
      "usage: edem_accuracy OUT.csv [SCENES_DIR]\n"
      "Sweeps dt from 1/100 of the critical time step to the critical one on reference\n"
      "problems with exact answers and writes problem, dt_ratio, error, wall_s per row.\n"
      "Example: build/release/bench/edem_accuracy results/studies/accuracy.csv configs/scenes\n";
  if (argc >= 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::fputs(usage.c_str(), stdout);
    return 0;
  }
  if (argc < 2) {
    std::fputs(usage.c_str(), stderr);
    return 2;
  }
  const std::string scenes = argc > 2 ? argv[2] : "configs/scenes";
  const std::vector<Problem> problems = {
      {"impact_restitution", [] { return edem::parse_scene(kImpact, "impact"); },
       impact_restitution_error},
      {"impact_contact_time", [] { return edem::parse_scene(kImpact, "impact"); },
       impact_time_error},
      {"free_column_momentum",
       [&] { return edem::load_scene(scenes + "/fig3_case2.yaml", {"time.force_dt=true"}); },
       column_momentum_error},
      {"lattice_energy",
       [] {
         auto s = edem::parse_scene(kLattice, "lattice");
         kick(s);
         return s;
       },
       lattice_energy_error},
      {"rolling_acceleration", [] { return edem::parse_scene(kRolling, "rolling"); },
       rolling_error},
  };
  std::ofstream out(argv[1]);
  out << "problem,scheme,dt_fraction,dt,critical_dt,error,wall_time_s,steps,status\n";
  using Scheme = Scene<2>::DashpotScheme;
  const std::pair<Scheme, const char*> schemes[] = {{Scheme::HalfStep, "half_step"},
                                                    {Scheme::SecondOrder, "second_order"}};
  for (const auto& p : problems) {
    for (const auto& [scheme, scheme_name] : schemes)
      for (double f : {0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 0.9, 1.0}) {
        auto scene = p.scene();
        const double crit = edem::critical_time_step(scene).dt;
        scene.dt = f * crit;
        scene.dashpots = scheme;
        const auto start = std::chrono::steady_clock::now();
        Simulation<2> sim(scene);
        double error = std::nan("");
        std::string status = "ok";
        try {
          error = p.error(sim);
        } catch (const edem::StabilityError&) {
          status = "unstable";
        }
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        char row[256];
        std::snprintf(row, sizeof row, "%s,%s,%g,%.6g,%.6g,%.6g,%.6g,%lld,%s\n", p.name,
                      scheme_name, f, scene.dt, crit, error, wall,
                      static_cast<long long>(sim.steps()), status.c_str());
        out << row;
        std::fputs(row, stdout);
      }
  }
  return 0;
}
