// Every contact model on lanes against the same model one pair at a time (the loop on the
// lane of one): the paper's law, rolling resistance (elastic-plastic and constant),
// twisting (3-D) and Hertz-Mindlin, in 2-D in both dashpot schemes,
// with one law and with a law per lane (two materials, one without rolling friction or a
// dashpot, so that the slots' masks split a group), 4 lanes and (3-D, where the processor
// has AVX-512) 8, on one thread and two. The same bits are expected, the ledger's couple
// accounts included; each case shows that the couples were loaded.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "settling_lattice.hpp"
#include "support.hpp"

namespace edem {
namespace {

using test::kScenes;

// The model variants of the slots benchmark (bench_settling.cpp's set_slots): 1 rolling
// elastic-plastic (3-D: with twisting), 2 rolling constant, 3 Hertz-Mindlin, 4 Hertz with
// rolling (3-D: and twisting); 5 and 6 Hertz with adhesion, dmt and sjkr.
template <int D>
void set_model(Scene<D>& scene, int variant, bool mixed) {
  using Rolling = law::LawOptions::Rolling;
  auto& law = scene.contact_law;
  law.options.rolling = variant == 2                   ? Rolling::Constant
                        : variant == 1 || variant == 4 ? Rolling::ElasticPlastic
                                                       : Rolling::Off;
  law.options.twisting = D == 3 && (variant == 1 || variant == 4);
  if (variant >= 3) law.normal = ContactLaw::Normal::Hertz;
  if (variant == 5) law.options.adhesion = law::LawOptions::Adhesion::Dmt;
  if (variant == 6) law.options.adhesion = law::LawOptions::Adhesion::Sjkr;
  for (auto& m : scene.materials) {
    m.mu_r = 0.1;
    m.youngs_modulus = 1.0e8, m.poisson_ratio = 0.3, m.restitution = 0.5;
    m.gamma = 0.05, m.k_c = 1.0e3;
  }
  if (!mixed) return;
  // A second material on every third element: no rolling friction, no Hertz dashpot
  // (restitution 1), another friction and stiffness.
  Material other = scene.materials[0];
  other.name = "other";
  other.mu_r = 0, other.restitution = 1, other.mu = 0.3, other.k_en *= 0.7, other.k_es *= 0.7;
  other.youngs_modulus = 0.6e8, other.gamma = 0, other.k_c = 0;
  scene.materials.push_back(other);
  const int id = static_cast<int>(scene.materials.size()) - 1;
  for (std::size_t k = 0; k < scene.elements.size(); k += 3) scene.elements[k].material = id;
}
const char* kVariant[] = {"paper",         "rolling",     "rolling constant", "hertz",
                          "hertz rolling", "hertz + dmt", "hertz + sjkr"};

// A lattice thrown sideways and spun element by element: contacts made, lost, sliding
// and rolling.
Scene<2> lattice_2d() {
  auto scene = parse_scene(test::settling_lattice_yaml(17, false), "lattice.yaml");
  for (std::size_t k = 0; k < scene.elements.size(); ++k) {
    const double a = static_cast<double>(k);
    scene.elements[k].omega = 30.0 * std::sin(1.3 * a);
    scene.elements[k].v = Vec<2>(0.4 * std::sin(0.3 * a), -0.5);
  }
  return scene;
}
Scene<3> lattice_3d() {
  auto scene = parse_scene<3>(test::settling_cube_yaml(7, 7, 6, false), "lattice3d.yaml");
  for (std::size_t k = 0; k < scene.elements.size(); ++k) {
    const double a = static_cast<double>(k);
    scene.elements[k].omega =
        Eigen::Vector3d(30 * std::sin(1.3 * a), 30 * std::cos(0.7 * a), 30 * std::sin(2.1 * a));
    scene.elements[k].v = Eigen::Vector3d(0.4 * std::sin(0.3 * a), 0.0, -0.5);
  }
  return scene;
}

template <int D>
void expect_models_match(const Scene<D>& base, int steps, int lanes) {
  for (int variant = 1; variant <= 6; ++variant)
    for (bool mixed : {false, true})
      for (int threads : {1, 2}) {
        SCOPED_TRACE(std::string(kVariant[variant]) + (mixed ? ", two materials" : "") +
                     ", threads " + std::to_string(threads) + ", lanes " + std::to_string(lanes));
        Scene<D> scene = base;
        set_model(scene, variant, mixed);
        const auto e = test::expect_vector_loops_match(scene, steps, threads, lanes);
        if (::testing::Test::HasFatalFailure()) return;
        // Not vacuous: contacts loaded and slid, and the couples (rolling models) lost
        // energy.
        EXPECT_GT(e.elastic_element, 0.0);
        EXPECT_GT(e.dissipated, 0.0);
        if (variant != 3 && variant < 5) EXPECT_GT(e.dissipated_rolling, 0.0);
        if (D == 3 && (variant == 1 || variant == 4)) EXPECT_GT(e.dissipated_twisting, 0.0);
      }
}

bool has_lanes(int lanes) {
  Simulation<3> probe(parse_scene<3>(test::settling_cube_yaml(3, 3, 3, false), "c"));
  probe.use_lanes(lanes);
  return probe.lanes() == lanes;
}

TEST(ContactLanes, EveryModelOnFourLanesIsTheScalarLoopToTheBit2D) {
  if (!has_lanes(4)) GTEST_SKIP() << "this processor (or build) has no AVX2 kernels";
  expect_models_match(lattice_2d(), 400, 4);
}

TEST(ContactLanes, SecondOrderSchemeOnFourLanesIsTheScalarLoopToTheBit2D) {
  // The second-order dashpot scheme: the dashpots at the full step, the contact's part of
  // the time cell, and pairs just apart taking their dashpots' share.
  if (!has_lanes(4)) GTEST_SKIP() << "this processor (or build) has no AVX2 kernels";
  auto scene = lattice_2d();
  scene.dashpots = Scene<2>::DashpotScheme::SecondOrder;
  for (int threads : {1, 2}) {
    SCOPED_TRACE("paper's law, threads " + std::to_string(threads));
    const auto e = test::expect_vector_loops_match(scene, 400, threads);
    if (HasFatalFailure()) return;
    EXPECT_GT(e.dissipated, 0.0);
  }
  expect_models_match(scene, 400, 4);
}

TEST(ContactLanes, EveryModelOnFourLanesIsTheScalarLoopToTheBit3D) {
  if (!has_lanes(4)) GTEST_SKIP() << "this processor (or build) has no AVX2 kernels";
  expect_models_match(lattice_3d(), 300, 4);
}

TEST(ContactLanes, EveryModelOnEightLanesIsTheScalarLoopToTheBit3D) {
  if (!has_lanes(8)) GTEST_SKIP() << "no AVX-512 here: the 8-lane loops are not compared";
  expect_models_match(lattice_3d(), 300, 8);
}

TEST(ContactLanes, ShippedGranularScenesOnLanesAreTheScalarLoopsToTheBit) {
  // The shipped scenes with rolling resistance as the study runs them (column collapse,
  // heap) and their walls: wall elements, planar walls.
  if (!has_lanes(4)) GTEST_SKIP() << "this processor (or build) has no AVX2 kernels";
  using Rolling = law::LawOptions::Rolling;
  auto rolling = [](auto scene) {
    scene.contact_law.options.rolling = Rolling::ElasticPlastic;
    for (auto& m : scene.materials) m.mu_r = 0.2;
    return scene;
  };
  for (const char* name : {"column_collapse.yaml", "heap.yaml"}) {
    SCOPED_TRACE(name);
    test::expect_vector_loops_match(rolling(load_scene(kScenes + name)), 300, 2);
    if (HasFatalFailure()) return;
  }
  SCOPED_TRACE("column_collapse_3d.yaml");
  auto scene3 = rolling(load_scene<3>(kScenes + "column_collapse_3d.yaml"));
  scene3.contact_law.options.twisting = true;
  test::expect_vector_loops_match(scene3, 200, 2, has_lanes(8) ? 8 : 4);
}

}  // namespace
}  // namespace edem
