// The pore-spring loop's short kernel against the reference law (pore_spring_evaluate),
// and the bond turn kept without atan2 against the exact angle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "model/laws/bond/pore_spring.hpp"
#include "settling_lattice.hpp"
#include "support.hpp"

namespace edem {
namespace {

using test::kScenes;

TEST(BondKernel, TurnStepIsTheExactAngle) {
  // From every start direction, turns from 1e-14 rad to just short of pi either way: the
  // series branch (|sin| < 1/256, about 0.0039 rad) and atan2's beyond.
  constexpr double eps = std::numeric_limits<double>::epsilon();
  double worst_series = 0, worst_atan2 = 0;
  for (double start = -3.1; start < 3.2; start += 0.37) {
    const Eigen::Vector2d a(std::cos(start), std::sin(start));
    for (double mag = 1e-14; mag < 3.14; mag *= 1.7) {
      for (const double theta : {mag, -mag}) {
        const Eigen::Vector2d b(std::cos(start + theta), std::sin(start + theta));
        // The exact angle between the two vectors as rounded (not theta itself, which
        // their rounding moves by up to 1 ulp of 1).
        const double exact = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
        const double err = std::abs(bond_turn_step(a, b) - exact) / std::abs(exact);
        (std::abs(exact) < 0.0039 ? worst_series : worst_atan2) =
            std::max(std::abs(exact) < 0.0039 ? worst_series : worst_atan2, err);
      }
    }
  }
  std::printf("[ measured ] bond turn step: worst relative error %.2g (series), %.2g (atan2)\n",
              worst_series, worst_atan2);
  EXPECT_LT(worst_series, 4 * eps);
  EXPECT_EQ(worst_atan2, 0.0);  // the same call
}

TEST(BondKernel, SpinningPairKeepsItsTurnOverManyTurns) {
  // A bonded pair spun about its centre at 20 rad/s for 10 s (about 32 turns, 2e5 steps):
  // the spring's turn, the sum of 2e5 steps' angles, keeps every whole turn and stays the
  // line of centres' angle to round-off. (It leads the elements' own rotation by about
  // 1e-3 rad: the spun pair stretches, its line turns slower than the elements spin, and
  // the tangential spring takes up the difference.)
  auto scene = test::scene_from(R"(
time: {dt: 5.0e-5, end: 10.0}
materials:
  m: {rho: 100, k_en: 3.0e5, k_es: 1.5e5, mu: 1.0}
pore_spring_sets:
  s: {k_pn: 3.0e6, k_ps: 1.5e6, beta: 1.5, cohesion: 7.0e6, mu: 1.0}
elements:
  - {id: 1, x: [-0.5, 0], r: 0.5, material: m, cde: 0}
  - {id: 2, x: [0.5, 0], r: 0.5, material: m, cde: 0}
pore_springs:
  - {pairs: same_cde, set: s}
)");
  const double omega = 20;
  scene.elements[0].v = {0, -omega * 0.5};
  scene.elements[1].v = {0, omega * 0.5};
  scene.elements[0].omega = scene.elements[1].omega = omega;
  Simulation<2> sim(scene);
  ASSERT_EQ(sim.pore_springs().size(), 1u);
  sim.advance(200000);
  const auto& p = sim.pore_springs()[0];
  const auto& s = sim.state();
  const double turn = std::atan2(s.x[1].y() - s.x[0].y(), s.x[1].x() - s.x[0].x());
  const double spring_turn = bond_turn(p, Vec<2>((s.x[1] - s.x[0]).normalized()));
  std::printf(
      "[ measured ] spinning pair after %.1f turns: turn - rotation %.2g rad, turn mod 2 pi "
      "- line angle %.2g rad\n",
      spring_turn / (2 * std::numbers::pi), spring_turn - s.rotation[0],
      wrap_angle(spring_turn - turn));
  EXPECT_GT(spring_turn, 31 * 2 * std::numbers::pi);
  EXPECT_NEAR(spring_turn, s.rotation[0], 0.01);
  EXPECT_NEAR(spring_turn, s.rotation[1], 0.01);
  EXPECT_NEAR(wrap_angle(spring_turn - turn), 0.0, 1e-10);
}

// The scenes both bit-for-bit tests run: fig10 breaks springs (in the vector loop, groups
// with a broken spring go scalar); fig5 has two sets, the one between CDEs damped, so that
// both paths run in one loop (per-lane coefficients, springs to the reference law inside
// a group); fig8 has the bending criterion; and the benchmark's settling lattice has one
// lean set, 21 x 21 so that the loop ends on a part group, its elements spun so that the
// turns differ lane by lane.
struct KernelCase {
  const char* scene;
  std::vector<std::string> set;
  int steps;
};
const std::vector<KernelCase> kKernelCases = {
    {"fig10_irregular.yaml", {}, 20000},
    {"fig5_medium.yaml",
     {"pore_spring_sets.between.eta_pn=500", "pore_spring_sets.between.eta_ps=200"},
     5000},
    {"fig8_model1.yaml", {"pore_spring_sets.table3.beta_bending=true"}, 5000},
    {"lattice", {}, 500},
};
Scene<2> kernel_case_scene(const KernelCase& c) {
  if (std::string(c.scene) != "lattice") return load_scene(kScenes + c.scene, c.set);
  auto scene = parse_scene(test::settling_lattice_yaml(21, true), "lattice");
  for (std::size_t k = 0; k < scene.elements.size(); ++k)
    scene.elements[k].omega = 3.0 * std::sin(1.3 * static_cast<double>(k));
  return scene;
}

TEST(BondKernel, ShortKernelGivesTheReferenceLawsStateToTheBit) {
  // Every spring through the reference law, or through the short kernel where it may,
  // gives the same bits, breaks included, on one thread and on two (kKernelCases).
  for (const auto& c : kKernelCases) {
    for (int threads : {1, 2}) {
      SCOPED_TRACE(std::string(c.scene) + ", threads " + std::to_string(threads));
      Simulation<2> kernel(kernel_case_scene(c));
      Simulation<2> reference(kernel_case_scene(c));
      reference.use_reference_bond_law(true);
      kernel.set_threads(threads);
      reference.set_threads(threads);
      kernel.advance(c.steps);
      reference.advance(c.steps);
      test::expect_identical(kernel, reference);
      if (HasFatalFailure()) return;
      if (threads == 1)
        std::printf("[ measured ] %s: %zu of %zu springs broken after %d steps, both ways\n",
                    c.scene, kernel.breaks().size(), kernel.pore_springs().size(), c.steps);
    }
  }
}

// A 3-D case of the bit-for-bit tests, and spins that differ element by element (so lane
// by lane), of `w` rad/s in each component at most.
struct Case3 {
  std::string name;
  Scene<3> scene;
  int steps;
};
void spin(Scene<3>& scene, double w) {
  for (std::size_t k = 0; k < scene.elements.size(); ++k) {
    const double a = static_cast<double>(k);
    scene.elements[k].omega =
        Eigen::Vector3d(w * std::sin(1.3 * a), w * std::cos(0.7 * a), w * std::sin(2.1 * a));
  }
}

TEST(BondKernel, ShortKernelGivesTheReferenceLawsStateToTheBitBetweenSpheres) {
  // The 3-D short kernel (law::sphere_bond_springs alone, scalar or on lanes) against
  // every spring through the reference law (sphere_bond_load): the same bits on one
  // thread and on two. The cases: the 3-D slope (two sets, springs breaking between
  // CDEs), the column impact's CDE, the 3-D shapes with the set damped (no spring takes
  // the short kernel) and a bonded lattice thrown with spins (its bonds bent and twisted
  // lane by lane).
  auto thrown = [] {
    auto scene = parse_scene<3>(test::settling_cube_yaml(7, 6, 5, true), "bonded3d.yaml");
    spin(scene, 5);
    return scene;
  };
  const std::vector<Case3> cases = {
      {"fig10_slope_3d.yaml", load_scene<3>(kScenes + "fig10_slope_3d.yaml"), 2000},
      {"fig3_case1_3d.yaml", load_scene<3>(kScenes + "fig3_case1_3d.yaml"), 2000},
      {"fig4_3d.yaml, damped",
       load_scene<3>(kScenes + "fig4_3d.yaml",
                     {"pore_spring_sets.inside.eta_pn=50", "pore_spring_sets.inside.eta_ps=20"}),
       400},
      {"thrown bonded lattice", thrown(), 500},
  };
  const char* scale_text = std::getenv("EDEM_SCENE_TEST_SCALE");
  const double scale = scale_text ? std::clamp(std::atof(scale_text), 0.05, 1.0) : 1.0;
  for (const auto& c : cases) {
    for (bool lanes : {false, true})
      for (int threads : {1, 2}) {
        SCOPED_TRACE(c.name + (lanes ? ", lanes" : ", scalar") + ", threads " +
                     std::to_string(threads));
        Simulation<3> kernel(c.scene), reference(c.scene);
        kernel.use_simd_kernels(lanes);
        reference.use_simd_kernels(lanes);
        reference.use_reference_bond_law(true);
        kernel.set_threads(threads);
        reference.set_threads(threads);
        const int steps = std::max(50, static_cast<int>(scale * c.steps));
        kernel.advance(steps);
        reference.advance(steps);
        test::expect_identical(kernel, reference);
        if (HasFatalFailure()) return;
        EXPECT_GT(kernel.energy().elastic_pore, 0.0);  // the bonds were loaded
        if (threads == 1 && !lanes)
          std::printf("[ measured ] %s: %zu of %zu springs broken after %d steps, both ways\n",
                      c.name.c_str(), kernel.breaks().size(), kernel.pore_springs().size(), steps);
      }
  }
}

TEST(BondKernel, VectorLoopGivesTheScalarLoopsStateToTheBit) {
  // The AVX2 contact and bond loops (four pairs a lane each) against the scalar ones: the
  // same bits, breaks and energies included, on one thread and on two (kKernelCases).
  if (!Simulation<2>(load_scene(kScenes + "fig3_case1.yaml")).simd_kernels())
    GTEST_SKIP() << "this processor (or build) has no AVX2 kernels";
  for (const auto& c : kKernelCases) {
    for (int threads : {1, 2}) {
      SCOPED_TRACE(std::string(c.scene) + ", threads " + std::to_string(threads));
      test::expect_vector_loops_match(kernel_case_scene(c), c.steps, threads);
      if (HasFatalFailure()) return;
    }
  }
}

TEST(BondKernel, ThreadsShareTheLoopsWithoutChangingTheForces) {
  // 2 and 3 threads (each writing straight into the sums beyond its boundary rows, into
  // its own array before them) against 1, on the bonded, walled fig8 stack and a
  // settling lattice: the same state to round-off after 2000 steps, the same breaks.
  const std::vector<std::string> scenes = {"fig8_model1.yaml", "fig10_irregular.yaml"};
  for (const auto& name : scenes) {
    Simulation<2> one(load_scene(kScenes + name));
    one.advance(2000);
    for (int threads : {2, 3}) {
      SCOPED_TRACE(name + ", threads " + std::to_string(threads));
      Simulation<2> many(load_scene(kScenes + name));
      many.set_threads(threads);
      many.advance(2000);
      double worst = 0, scale = 0;
      for (std::size_t i = 0; i < one.state().size(); ++i) {
        worst = std::max(worst, (one.state().v[i] - many.state().v[i]).norm());
        scale = std::max(scale, one.state().v[i].norm());
      }
      EXPECT_LT(worst, 1e-9 * scale);
      EXPECT_GT(scale, 0.0);
      ASSERT_EQ(one.breaks().size(), many.breaks().size());
      EXPECT_NEAR(one.energy().elastic_pore, many.energy().elastic_pore,
                  1e-9 * one.energy().elastic_pore);
    }
  }
}

// The 3-D contact law four (AVX2) or eight (AVX-512) touching entries at a time and the
// element pass four or eight elements at a time against one at a time: the same bits,
// energies included, on one thread and on two. The cases: a settling lattice thrown with
// spins (some beyond the quaternion series) and a sideways drift (contacts made, lost and
// sliding, with and without dashpots and mass damping, one law), the 3-D column impacts and
// CDEs, and the 3-D slope (two materials, so a law per lane, and breaks between CDEs).
void expect_3d_vector_loops_match(int lanes) {
  auto thrown = [](const std::vector<std::string>& set) {
    auto scene = parse_scene<3>(test::settling_cube_yaml(9, 9, 8, false), "lattice3d.yaml", set);
    spin(scene, 30);
    for (std::size_t k = 0; k < scene.elements.size(); ++k) {
      const double a = static_cast<double>(k);
      scene.elements[k].v = Eigen::Vector3d(0.5 * std::sin(0.3 * a), 0.0, -1.0);
      // Some turn by more than 1/64 rad a step, beyond the quaternion step's series.
      if (k % 37 == 5) scene.elements[k].omega = Eigen::Vector3d(400, -50, 20);
    }
    return scene;
  };
  const std::vector<Case3> cases = {
      {"thrown lattice", thrown({}), 300},
      {"thrown lattice, damped", thrown({"damping.translational=2.0", "damping.rotational=1.0"}),
       200},
      {"thrown lattice, no dashpots",
       thrown({"materials.rock.eta_en=0", "materials.rock.eta_es=0"}), 300},
      {"fig3_case1_3d.yaml", load_scene<3>(kScenes + "fig3_case1_3d.yaml"), 400},
      {"fig4_3d.yaml", load_scene<3>(kScenes + "fig4_3d.yaml"), 400},
      {"fig10_slope_3d.yaml", load_scene<3>(kScenes + "fig10_slope_3d.yaml"), 80},
  };
  // The sanitizer build shortens the runs (EDEM_SCENE_TEST_SCALE, as for the scene tests).
  const char* scale_text = std::getenv("EDEM_SCENE_TEST_SCALE");
  const double scale = scale_text ? std::clamp(std::atof(scale_text), 0.05, 1.0) : 1.0;
  for (const auto& c : cases) {
    for (int threads : {1, 2}) {
      SCOPED_TRACE(c.name + ", threads " + std::to_string(threads) + ", lanes " +
                   std::to_string(lanes));
      const int steps = std::max(20, static_cast<int>(scale * c.steps));
      const auto vector = test::expect_vector_loops_match(c.scene, steps, threads, lanes);
      if (::testing::Test::HasFatalFailure()) return;
      // Not a vacuous comparison: contacts were loaded and slid.
      EXPECT_GT(vector.elastic_element, 0.0);
      EXPECT_GT(vector.dissipated, 0.0);
    }
  }
}

TEST(Kernels3D, VectorLoopsGiveTheScalarLoopsStateToTheBit) {
  if (!Simulation<3>(parse_scene<3>(test::settling_cube_yaml(3, 3, 3, false), "c")).simd_kernels())
    GTEST_SKIP() << "this processor (or build) has no AVX2 kernels";
  expect_3d_vector_loops_match(4);
}

TEST(Kernels3D, EightLaneLoopsGiveTheScalarLoopsStateToTheBit) {
  // A skip (ctest reports it) where the processor has no AVX-512: a machine without it
  // shows what it did not test.
  Simulation<3> probe(parse_scene<3>(test::settling_cube_yaml(3, 3, 3, false), "c"));
  probe.use_lanes(8);
  if (probe.lanes() != 8) GTEST_SKIP() << "no AVX-512 here: the 8-lane loops are not compared";
  expect_3d_vector_loops_match(8);
}
}  // namespace
}  // namespace edem
