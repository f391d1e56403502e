// Bad input: every error names the file, line, column and key, and nothing is computed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/errors.hpp"
#include "engine/simulation.hpp"
#include "support.hpp"

namespace edem {
namespace {

const char* kGood = R"(time: {dt: 1.0e-4, end: 0.1}
materials:
  m: {rho: 100, k_en: 3.0e5, k_es: 1.5e5, mu: 1.0}
pore_spring_sets:
  bond: {k_pn: 3.0e5, k_ps: 1.5e5, beta: 1.5, cohesion: 7.0e6}
elements:
  - {id: 0, x: [0, 0], r: 0.5, material: m}
  - {id: 1, x: [1, 0], r: 0.5, material: m}
pore_springs:
  - {pairs: any, set: bond}
)";

// The message of the ConfigError that `yaml` (kGood with edits) raises.
std::string error_of(const std::string& yaml, const std::vector<std::string>& set = {}) {
  try {
    test::scene_from(yaml, set);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(ConfigErrors, GoodSceneLoads) { EXPECT_EQ(error_of(kGood), "(no error)"); }

// A file that could mean two things is refused: a key given twice (yaml-cpp kept both, the
// run used the first and its record said the last), a merge key (read as a plain key), a
// second document (ignored).
TEST(ConfigErrors, AFileThatCouldMeanTwoThingsIsRefused) {
  EXPECT_EQ(error_of(std::string(kGood) + "time: {dt: 1.0e-4, end: 0.2}\n"),
            "test.yaml:11:1: key 'time': given twice in one mapping (first at line 1): give it "
            "once (a reader would take one and the record could say the other)");
  EXPECT_EQ(error_of(replaced(kGood, "{rho: 100,", "{rho: 100, rho: 200,")),
            "test.yaml:3:17: key 'materials.m.rho': given twice in one mapping (first at line "
            "3): give it once (a reader would take one and the record could say the other)");
  EXPECT_EQ(error_of(replaced(kGood, "  m: {rho: 100, k_en: 3.0e5, k_es: 1.5e5, mu: 1.0}",
                              "  m: &m {rho: 100, k_en: 3.0e5, k_es: 1.5e5, mu: 1.0}\n"
                              "  n: {<<: *m, rho: 200}")),
            "test.yaml:4:7: key 'materials.n.<<': YAML merge keys ('<<: *anchor') are not "
            "supported: write the keys out (an anchor and its alias alone, '*anchor', are)");
  // An alias alone is fine: the same material under two names.
  EXPECT_EQ(error_of(replaced(kGood, "  m: {rho: 100, k_en: 3.0e5, k_es: 1.5e5, mu: 1.0}",
                              "  m: &m {rho: 100, k_en: 3.0e5, k_es: 1.5e5, mu: 1.0}\n  n: *m")),
            "(no error)");
  EXPECT_EQ(error_of(std::string(kGood) + "---\ntime: {dt: 1.0e-4, end: 0.2}\n"),
            "test.yaml:11:1: a second YAML document (after '---'): a scene file holds one, and "
            "the rest would be ignored");
}

// A misspelt key names the key it most likely meant; one far from every key does not.
TEST(ConfigErrors, AMisspeltKeySaysWhatItMeant) {
  const std::string near = error_of(replaced(kGood, "{rho: 100,", "{rhoo: 100,"));
  EXPECT_NE(near.find("test.yaml:3:7: key 'materials.m.rhoo': unknown key; did you mean 'rho'? "
                      "(expected one of: "),
            std::string::npos)
      << near;
  const std::string swapped = error_of(replaced(kGood, "pore_springs:\n", "pore_sprigns:\n"));
  EXPECT_NE(swapped.find("did you mean 'pore_springs'?"), std::string::npos) << swapped;
  const std::string far = error_of(replaced(kGood, "{rho: 100,", "{zzzzzz: 100,"));
  EXPECT_NE(far.find("unknown key (expected one of: "), std::string::npos) << far;
  EXPECT_EQ(far.find("did you mean"), std::string::npos) << far;
}

// The laboratory's sections (moving_walls, measure): kGood between two planes.
const std::string kLab = std::string(kGood) + R"(planar_walls:
  - {type: plane, point: [0, -0.5], normal: [0, 1], material: m}
  - {type: plane, point: [0, 0.5], normal: [0, -1], material: m}
moving_walls:
  - {name: bottom, planar_wall: 0, velocity: 0, area: 2}
  - {name: top, planar_wall: 1, servo: {stress: 1.0e3, max_speed: 0.1}, area: 2}
)";

TEST(ConfigErrors, LaboratoryInputIsRefusedWithItsKey) {
  EXPECT_EQ(error_of(kLab), "(no error)");
  EXPECT_EQ(
      error_of(replaced(kLab, "servo: {stress: 1.0e3, max_speed: 0.1}", "servo: {max_speed: 0.1}")),
      "test.yaml:16:40: key 'moving_walls[1].servo.stress': is required (the target "
      "stress, Pa, compression positive)");
  EXPECT_EQ(error_of(replaced(kLab, "stress: 1.0e3,", "stress: -1.0e5,")),
            "test.yaml:16:49: key 'moving_walls[1].servo.stress': is a tension (< 0), which a "
            "planar wall cannot hold: it only pushes; pull through a group of wall elements "
            "bonded to the sample (pore_springs)");
  EXPECT_EQ(error_of(replaced(kLab, "max_speed: 0.1}", "max_speed: 0.1, gain_factor: 1.5}")),
            "test.yaml:16:85: key 'moving_walls[1].servo.gain_factor': must be in (0, 1]: above "
            "1 the servo overshoots its target every step, above 2 it diverges");
  EXPECT_EQ(error_of(replaced(kLab, "{name: bottom, planar_wall: 0, velocity: 0, area: 2}",
                              "{name: bottom, planar_wall: 0, velocity: 0}")),
            "test.yaml:15:5: key 'moving_walls[0]': must give either 'area' (m, per metre of "
            "thickness) or 'span' (the moving walls across it)");
  // A wall that starts inside the elements.
  EXPECT_EQ(error_of(replaced(kLab, "point: [0, 0.5]", "point: [0, 0.3]")),
            "test.yaml:13:5: key 'planar_walls[1]': element 0 overlaps planar_walls[1] by 0.2 m "
            "at the start (more than stability.overlap_tolerance = 0.01 of its radius)");
  // A region that holds no element.
  EXPECT_EQ(error_of(kLab + "measure: {region: {box: [[5, 5], [6, 6]]}}\n"),
            "test.yaml:17:19: key 'measure.region': contains no element (by centre) at the "
            "start");
  EXPECT_EQ(error_of(kLab + "measure: {region: {walls: [bottom, top]}}\n"),
            "test.yaml:17:27: key 'measure.region.walls': must name 4 walls, two along each axis");
  // A name that names nothing lists the names there are.
  EXPECT_EQ(error_of(replaced(kLab, "velocity: 0, area: 2}", "velocity: 0, span: [top, side]}")),
            "test.yaml:15:61: key 'moving_walls[0].span[1]': no moving wall named 'side' (there "
            "are: bottom, top)");
  EXPECT_EQ(error_of(replaced(kLab, "planar_wall: 0, velocity: 0", "group: g, velocity: 0")),
            "test.yaml:15:27: key 'moving_walls[0].group': no element is in a group named 'g' "
            "(there are: none)");
  // A group that holds an element that is not a wall element.
  EXPECT_EQ(error_of(replaced(
                replaced(kLab, "material: m}\n  - {id: 1", "material: m, group: g}\n  - {id: 1"),
                "planar_wall: 0, velocity: 0", "group: g, direction: [0, 1], velocity: 0")),
            "test.yaml:15:27: key 'moving_walls[0].group': element 0 of the group is not a wall "
            "element (wall: true): a moving wall moves wall elements only");
}

TEST(ConfigErrors, UnknownKeyNamesLineColumnAndKey) {
  EXPECT_EQ(error_of(replaced(kGood, "k_es: 1.5e5,", "k_ess: 1.5e5,")),
            "test.yaml:3:30: key 'materials.m.k_ess': unknown key; did you mean 'k_es'? "
            "(expected one of: rho, k_en, k_es, eta_en, eta_es, mu)");
  EXPECT_EQ(error_of(std::string(kGood) + "gravty: {magnitude: 9.81}\n"),
            "test.yaml:11:1: key 'gravty': unknown key; did you mean 'gravity'? (expected one "
            "of: description, dimension, "
            "time, output, gravity, damping, contact_law, materials, pore_spring_sets, elements, "
            "generators, planar_walls, pore_springs, loads, neighbor, stability, perturb, "
            "moving_walls, measure)");
}

TEST(ConfigErrors, AnOutputFormatNotKnownIsNamed) {
  EXPECT_EQ(error_of(std::string(kGood) + "output: {vtk: true, vtk_format: xml}\n"),
            "test.yaml:11:33: key 'output.vtk_format': is 'xml'; expected binary or ascii");
  EXPECT_EQ(error_of(std::string(kGood) + "output: {vtk: true, vtk_format: ascii}\n"),
            "(no error)");
  EXPECT_EQ(error_of(std::string(kGood) + "output: {tables: parquet}\n"),
            "test.yaml:11:18: key 'output.tables': is 'parquet'; expected csv or hdf5");
  EXPECT_EQ(error_of(std::string(kGood) + "output: {tables: hdf5}\n"), "(no error)");
}

TEST(ConfigErrors, AKeyOfTheOtherDimensionSaysSo) {
  // k_pb (the 3-D bond's bending stiffness) in a 2-D scene; k_pr (2-D) in a 3-D one.
  EXPECT_EQ(error_of(replaced(kGood, "cohesion: 7.0e6}", "cohesion: 7.0e6, k_pb: 1}")),
            "test.yaml:5:70: key 'pore_spring_sets.bond.k_pb': is a 3-D key (bending stiffness "
            "(3-D); auto: k_pn R^2 / 4); this is a 2-D scene (dimension: 3 for spheres)");
}

TEST(ConfigErrors, WrongTypeIsNamed) {
  EXPECT_EQ(error_of(replaced(kGood, "rho: 100", "rho: heavy")),
            "test.yaml:3:12: key 'materials.m.rho': must be a number (got 'heavy')");
  EXPECT_EQ(error_of(replaced(kGood, "x: [1, 0]", "x: [1, 0, 2]")),
            "test.yaml:8:16: key 'elements[1].x': must be a list of 2 numbers [x, y] (this is a "
            "2-D scene)");
  EXPECT_EQ(error_of(replaced(kGood, "rho: 100", "rho: .nan")),
            "test.yaml:3:12: key 'materials.m.rho': must be finite (got '.nan')");
}

TEST(ConfigErrors, ImpossibleValuesAreRefused) {
  EXPECT_EQ(error_of(replaced(kGood, "r: 0.5, material: m}\n  - {id: 1",
                              "r: 0, material: m}\n  - {id: 1")),
            "test.yaml:7:27: key 'elements[0].r': must be > 0 (got 0)");
  EXPECT_EQ(error_of(replaced(kGood, "rho: 100", "rho: -1")),
            "test.yaml:3:12: key 'materials.m.rho': must be > 0 (got -1)");
  EXPECT_EQ(error_of(replaced(kGood, "dt: 1.0e-4", "dt: 0")),
            "test.yaml:1:12: key 'time.dt': must be > 0 (got 0)");
  EXPECT_EQ(
      error_of(replaced(kGood, "beta: 1.5", "beta: 0.9")),
      "test.yaml:5:42: key 'pore_spring_sets.bond.beta': must be >= 1 (a ratio of distances)");
}

TEST(ConfigErrors, DuplicateIdsAndOverlapsAreRefused) {
  // The duplicate's list index, and where the first one is.
  EXPECT_EQ(error_of(replaced(kGood, "{id: 1,", "{id: 0,")),
            "test.yaml:8:5: key 'elements[1].id': duplicate element id 0 (also elements[0], "
            "line 7)");
  // A generator's element that takes a listed id.
  EXPECT_EQ(error_of(std::string(kGood) + "generators:\n  - lattice: {origin: [5, 5], nx: 1, ny: "
                                          "1, r: 0.5, material: m, first_id: 1}\n"),
            "test.yaml:12:14: key 'id': duplicate element id 1 (also elements[1], line 8)");
  const auto overlap = error_of(replaced(kGood, "x: [1, 0]", "x: [0.9, 0]"));
  EXPECT_EQ(overlap.rfind("test.yaml:8:5: key 'elements': elements 0 and 1 overlap by 0.1", 0), 0u)
      << overlap;
}

TEST(ConfigErrors, ATabInTheIndentationIsNamed) {
  EXPECT_EQ(error_of(replaced(kGood, "  m: {rho", "\tm: {rho")),
            "test.yaml:3:1: invalid YAML: a tab in the indentation (YAML indents with spaces "
            "only)");
}

TEST(ConfigErrors, ReferencesAndSyntax) {
  EXPECT_EQ(error_of(replaced(kGood, "r: 0.5, material: m}\n  - {id: 1",
                              "r: 0.5, material: x}\n  - {id: 1")),
            "test.yaml:7:42: key 'elements[0].material': no material named 'x' (there are: m)");
  EXPECT_EQ(error_of(replaced(kGood, "set: bond", "set: glue")),
            "test.yaml:10:23: key 'pore_springs[0].set': no pore_spring_sets entry named 'glue' "
            "(there are: bond)");
  EXPECT_EQ(error_of(replaced(kGood, "time: {dt", "time: {dt: [")).rfind("test.yaml:1:", 0), 0u);
}

TEST(ConfigErrors, RotationalPoreSpringKeys) {
  auto with = [&](const std::string& keys) {
    return error_of(replaced(kGood, "beta: 1.5,", keys + ", beta: 1.5,"));
  };
  EXPECT_EQ(with("k_pr: auto"), "(no error)");
  EXPECT_EQ(with("k_pr: 0, eta_pr: 5, beta_bending: true, element_springs: false"), "(no error)");
  const auto negative = with("k_pr: -1");
  EXPECT_NE(
      negative.find("key 'pore_spring_sets.bond.k_pr': must be a number >= 0 (N m/rad) or auto"),
      std::string::npos)
      << negative;
  EXPECT_NE(with("k_pr: stiff").find("key 'pore_spring_sets.bond.k_pr'"), std::string::npos);
  EXPECT_NE(with("eta_pr: -2").find("key 'pore_spring_sets.bond.eta_pr': must be >= 0"),
            std::string::npos);
  EXPECT_NE(with("element_springs: maybe").find("key 'pore_spring_sets.bond.element_springs'"),
            std::string::npos);
  // auto resolves per spring to k_pn R^2 / 3 (R the smaller radius: 0.4 here).
  const auto scene = test::scene_from(kGood, {"elements.1.r=0.4"});
  EXPECT_TRUE(scene.pore_spring_sets[0].k_pr_auto);
  EXPECT_DOUBLE_EQ(scene.pore_spring_sets[0].rotational_stiffness(0.5, 0.4),
                   scene.pore_spring_sets[0].k_pn * 0.16 / 3);
}

// The message of the ConfigError that setting up a run of `yaml` raises (the time step is
// checked where its critical step is computed, once: Simulation).
std::string set_up_error_of(const std::string& yaml) {
  try {
    Simulation<2> sim(test::scene_from(yaml));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ConfigErrors, TimeStepAboveCriticalIsRefusedUnlessForced) {
  // Critical: the assembled (block Gershgorin) bound of the bonded, touching pair,
  // lambda_max(A_00) + ||A_01||_2 of the mass-scaled 6 x 6 stiffness (pore-spring and
  // element-spring together): 2 / sqrt(lambda) = 0.0131396 s, 0.5 % below the exact
  // 0.0132111 s of the pair's dense eigenvalues (the scalar row sums gave 0.011327 s).
  const auto msg = set_up_error_of(replaced(kGood, "dt: 1.0e-4", "dt: 0.01315"));
  EXPECT_EQ(
      msg.rfind(
          "test.yaml:1:12: key 'time.dt': dt = 0.01315 s is above the critical time step 0.0131396",
          0),
      0u)
      << msg;
  EXPECT_NE(msg.find("(assembled system: block Gershgorin bound"), std::string::npos) << msg;
  EXPECT_EQ(set_up_error_of(replaced(kGood, "dt: 1.0e-4", "dt: 0.02, force_dt: true")),
            "(no error)");
  EXPECT_EQ(set_up_error_of(replaced(kGood, "dt: 1.0e-4", "dt: 0.0131")), "(no error)");
  // Given by --set, the refusal names the argument.
  try {
    Simulation<2> sim(test::scene_from(kGood, {"time.dt=0.02"}));
    ADD_FAILURE() << "dt = 0.02 s ran";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--set time.dt=0.02: key 'time.dt': dt = 0.02 s", 0), 0u)
        << e.what();
  }
}

TEST(ConfigErrors, OverridesApplyAndAreChecked) {
  const auto scene =
      test::scene_from(kGood, {"pore_spring_sets.bond.beta=1.2", "elements.1.r=0.4"});
  EXPECT_DOUBLE_EQ(scene.pore_spring_sets[0].beta, 1.2);
  EXPECT_DOUBLE_EQ(scene.elements[1].r, 0.4);
  // Errors of an override are located at its --set argument.
  EXPECT_EQ(error_of(kGood, {"elements.5.r=1"}),
            "--set elements.5.r=1: key 'elements.5.r': index 5 is past the end of the list "
            "(test.yaml:7:3)");
  EXPECT_EQ(
      error_of(kGood, {"time.dtt=1"}).rfind("--set time.dtt=1: key 'time.dtt': unknown key", 0),
      0u);
  EXPECT_EQ(error_of(kGood, {"beta"}), "--set beta: expected key.path=value");
}

// The stability guard: a forced dt far above critical blows up and is stopped.
TEST(StabilityGuard, ForcedUnstableStepIsStopped) {
  auto scene = test::scene_from(
      replaced(kGood, "dt: 1.0e-4, end: 0.1", "dt: 0.03, end: 100, force_dt: true"));
  scene.elements[0].v = {1, 0.3};
  Simulation<2> sim(scene);
  EXPECT_THROW(
      {
        while (sim.steps() < 2000) sim.step();
      },
      StabilityError);
  EXPECT_LT(sim.steps(), 2000);
}

// Below the critical step the run is bounded; velocity Verlet's whole-step energy then
// oscillates by about (omega dt / 2)^2 / (1 - (omega dt / 2)^2): measured on this bonded
// pair, max balance error 0.0036 at 0.1x, 0.030 at 0.3x, 0.11 at 0.5x, 1.1 at 0.9x.
TEST(StabilityGuard, StepBelowCriticalStaysBoundedAndAccurate) {
  auto scene = test::scene_from(replaced(kGood, "end: 0.1", "end: 100"));
  scene.dt = 0.3 * 0.013211;
  scene.elements[0].v = {1, 0.3};
  Simulation<2> sim(scene);
  double worst = 0;
  EXPECT_NO_THROW({
    while (sim.steps() < 5000) {
      sim.step();
      worst = std::max(worst, sim.balance_error());
    }
  });
  EXPECT_LT(worst, 0.05);
  EXPECT_GT(sim.energy().elastic_pore, 0);
}

}  // namespace
}  // namespace edem
