// 3-D scene files (dimension: 3): the reader's generators and walls against what they
// must make (FCC and HCP spheres touch 12 neighbours, a filled polyhedron holds its
// spheres wholly inside without overlap), errors that name the dimension, the slope, the
// finite walls' nearest points, and `edem run` on a 3-D scene end to end.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "core/errors.hpp"
#include "engine/simulation.hpp"
#include "model/planar_wall.hpp"
#include "scene/builders.hpp"
#include "scene/reader.hpp"
#include "support.hpp"

namespace edem {
namespace {

using V3 = Eigen::Vector3d;

const std::string kHead = R"(dimension: 3
time: {dt: 1.0e-5, end: 0.01}
materials:
  m: {rho: 2500, k_en: 1.0e6, k_es: 5.0e5, mu: 0.5}
pore_spring_sets:
  b: {k_pn: 1.0e6, k_ps: 5.0e5, beta: 1.5, cohesion: 1.0e4, mu: 0.5}
)";

Scene<3> scene3(const std::string& body, const std::vector<std::string>& set = {}) {
  return parse_scene<3>(kHead + body, "test.yaml", set);
}

std::string error3(const std::string& body, const std::vector<std::string>& set = {}) {
  try {
    scene3(body, set);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

// How many elements are within 1e-9 of `spacing` from element k.
int neighbours_at(const Scene<3>& s, std::size_t k, double spacing) {
  int n = 0;
  for (std::size_t j = 0; j < s.elements.size(); ++j)
    if (j != k && std::abs((s.elements[j].x - s.elements[k].x).norm() - spacing) < 1e-9) ++n;
  return n;
}

double min_distance(const Scene<3>& s) {
  double d = 1e300;
  for (std::size_t i = 0; i < s.elements.size(); ++i)
    for (std::size_t j = i + 1; j < s.elements.size(); ++j)
      d = std::min(d, (s.elements[i].x - s.elements[j].x).norm());
  return d;
}

TEST(Scenes3D, LatticesTouchTheirNeighboursAtTheSpacing) {
  for (const auto& [pattern, coordination] :
       {std::pair{"simple_cubic", 6}, {"fcc", 12}, {"hcp", 12}}) {
    const auto s = scene3(std::string("generators:\n  - lattice: {origin: [0, 0, 0], nx: 5, ny: 5, "
                                      "nz: 5, r: 0.1, material: m, pattern: ") +
                          pattern + "}\n");
    ASSERT_EQ(s.elements.size(), 125u) << pattern;
    EXPECT_NEAR(min_distance(s), 0.2, 1e-12) << pattern;
    // The middle sphere (layer 2, row 2, column 2) has its full shell.
    EXPECT_EQ(neighbours_at(s, 62, 0.2), coordination) << pattern;
  }
  // FCC and HCP differ in the third layer: ABC against ABA.
  const auto fcc = scene3(
      "generators:\n  - lattice: {origin: [0, 0, 0], nx: 1, ny: 1, nz: 3, r: 0.1, material: m, "
      "pattern: fcc}\n");
  const auto hcp = scene3(
      "generators:\n  - lattice: {origin: [0, 0, 0], nx: 1, ny: 1, nz: 3, r: 0.1, material: m, "
      "pattern: hcp}\n");
  EXPECT_GT((fcc.elements[2].x - fcc.elements[0].x).head<2>().norm(), 0.1);
  EXPECT_NEAR((hcp.elements[2].x - hcp.elements[0].x).head<2>().norm(), 0, 1e-12);
}

TEST(Scenes3D, PolyhedronHoldsItsSpheresInsideWithoutOverlap) {
  const auto s = scene3(
      "generators:\n"
      "  - polyhedron: {vertices: [[0, 0, 0], [1, 0, 0], [0.5, 0.9, 0], [0.5, 0.3, 0.8]], "
      "radii: [0.1, 0.05, 0.03], material: m}\n"
      "  - polyhedron: {box: [[2, 0, 0], [2.6, 0.4, 0.4]], radii: [0.1], material: m}\n"
      "pore_springs:\n  - {pairs: same_cde, gap: 0.01, set: b}\n");
  const auto faces = convex_hull_faces(
      {V3(0, 0, 0), V3(1, 0, 0), V3(0.5, 0.9, 0), V3(0.5, 0.3, 0.8), V3(0.5, 0.3, 0.2)});
  EXPECT_EQ(faces.size(), 4u);  // an inner point adds no face
  std::set<double> radii;
  std::size_t in_tetrahedron = 0;
  for (const auto& e : s.elements) {
    if (e.cde != 0) continue;
    ++in_tetrahedron;
    radii.insert(e.r);
    for (const auto& f :
         convex_hull_faces({V3(0, 0, 0), V3(1, 0, 0), V3(0.5, 0.9, 0), V3(0.5, 0.3, 0.8)}))
      EXPECT_GE((f.point - e.x).dot(f.normal), e.r * (1 - 1e-9));
  }
  EXPECT_EQ(radii.size(), 3u);  // every radius found room
  EXPECT_GT(in_tetrahedron, 10u);
  for (std::size_t i = 0; i < s.elements.size(); ++i)
    for (std::size_t j = i + 1; j < s.elements.size(); ++j)
      EXPECT_GE((s.elements[i].x - s.elements[j].x).norm(),
                (s.elements[i].r + s.elements[j].r) * (1 - 1e-9));
  // The box: FCC of pitch 0.2 in 0.6 x 0.4 x 0.4, one CDE of its own.
  std::size_t in_box = 0;
  for (const auto& e : s.elements)
    if (e.cde == 1) {
      ++in_box;
      EXPECT_TRUE((e.x.array() >= V3(2.1, 0.1, 0.1).array() - 1e-12).all() &&
                  (e.x.array() <= V3(2.5, 0.3, 0.3).array() + 1e-12).all());
    }
  EXPECT_GE(in_box, 6u);
  // Each filled polyhedron is one rigid CDE: no floppy internal modes.
  const Simulation<3> sim(s);
  std::vector<int> label(s.elements.size());
  for (std::size_t i = 0; i < label.size(); ++i) label[i] = s.elements[i].cde;
  for (int f : floppy_modes<3>(s, sim.state(), sim.pore_springs(), label, 2, 400)) EXPECT_EQ(f, 0);
}

TEST(Scenes3D, PlanesLinesAndIrregularBlocks) {
  const auto s = scene3(
      "generators:\n"
      "  - element_plane: {origin: [0, 0, 0], edges: [[1, 0, 0], [0, 0.6, 0]], r: 0.1, "
      "material: m}\n"
      "  - element_line: {from: [0, 0, 1], to: [0, 0, 2], r: 0.1, material: m}\n"
      "  - irregular_blocks: {origin: [3, 0, 0.2], nx: 6, ny: 5, nz: 4, r: 0.1, cdes: 12, "
      "sizes: [6, 14], material: m}\n");
  std::size_t walls = 0;
  std::map<int, int> sizes;
  for (const auto& e : s.elements) {
    walls += e.wall;
    if (e.cde >= 0) ++sizes[e.cde];
  }
  EXPECT_EQ(walls, 6u * 4u + 6u);  // a 6 x 4 grid of wall elements and a line of 6
  EXPECT_EQ(sizes.size(), 12u);
  int total = 0;
  for (const auto& [cde, n] : sizes) {
    EXPECT_GE(n, 6);
    EXPECT_LE(n, 14);
    total += n;
  }
  EXPECT_EQ(total, 120);
}

TEST(Scenes3D, LargeIrregularMediumNeedsTheRebalancedPartition) {
  // 1,728 spheres in 200 CDEs: some block is always hemmed in before its drawn size, so
  // the plain partition finds none in 1000 attempts; the rebalanced one keeps the counts.
  ElementTemplateOf<3> t;
  t.r = 0.1;
  IrregularPartition p;
  p.cdes = 200, p.min_size = 3, p.max_size = 11, p.singles = 150, p.seed = 7;
  auto lattice = sphere_lattice(V3::Zero(), 12, 12, 12, 0.2, SphereLattice::Fcc, t, 0);
  auto plain = lattice;
  EXPECT_THROW(partition_irregular<3>(plain, 0.2, p), std::invalid_argument);
  p.rebalance = true;
  partition_irregular<3>(lattice, 0.2, p);
  std::map<int, int> sizes;
  int singles = 0;
  for (const auto& e : lattice) (e.cde < 0 ? ++singles : ++sizes[e.cde]);
  EXPECT_EQ(singles, 150);
  EXPECT_EQ(sizes.size(), 200u);
  for (const auto& [cde, n] : sizes) {
    EXPECT_GE(n, 3);
    EXPECT_LE(n, 11);
  }
}

TEST(Scenes3D, SlopeTiltsGravityAboutYAndWallsAreRead) {
  const auto s = scene3(
      "gravity: {magnitude: 10, slope_deg: 30}\n"
      "elements:\n  - {id: 0, x: [0, 0, 0.5], r: 0.1, material: m, omega: [0, 1, 2]}\n"
      "planar_walls:\n"
      "  - {type: plane, point: [0, 0, 0], normal: [0, 0, 2], material: m}\n"
      "  - {type: rectangle, corner: [1, 1, 0], edges: [[1, 0, 0], [0, 2, 0]], material: m}\n"
      "  - {type: triangle, vertices: [[0, 0, -1], [1, 0, -1], [0, 1, -1]], material: m}\n");
  EXPECT_NEAR(s.gravity.x(), 5.0, 1e-12);
  EXPECT_EQ(s.gravity.y(), 0.0);
  EXPECT_NEAR(s.gravity.z(), -10 * std::sqrt(3.0) / 2, 1e-12);
  EXPECT_EQ(s.elements[0].omega, V3(0, 1, 2));
  ASSERT_EQ(s.planar_walls.size(), 3u);
  EXPECT_EQ(s.planar_walls[0].normal, V3::UnitZ());
  // Nearest points: inside the face, past an edge, past a corner.
  const auto& rect = s.planar_walls[1];
  EXPECT_EQ(nearest_point<3>(rect, V3(1.5, 2, 3)), V3(1.5, 2, 0));
  EXPECT_EQ(nearest_point<3>(rect, V3(3, 2, 1)), V3(2, 2, 0));
  EXPECT_EQ(nearest_point<3>(rect, V3(0, -1, 1)), V3(1, 1, 0));
  const auto& tri = s.planar_walls[2];
  EXPECT_TRUE(nearest_point<3>(tri, V3(0.2, 0.2, 4)).isApprox(V3(0.2, 0.2, -1)));
  EXPECT_TRUE(nearest_point<3>(tri, V3(1, 1, -1)).isApprox(V3(0.5, 0.5, -1)));   // hypotenuse
  EXPECT_TRUE(nearest_point<3>(tri, V3(-1, -2, 0)).isApprox(V3(0, 0, -1)));      // corner
  EXPECT_TRUE(nearest_point<3>(tri, V3(0.5, -3, -1)).isApprox(V3(0.5, 0, -1)));  // edge
}

TEST(Scenes3D, SphereRestsOnATriangleAndFallsPastItsEdge) {
  // Under gravity, a damped sphere over the triangle comes to rest at the overlap
  // m g / k_en; one beside it falls past.
  const auto s = scene3(
      "gravity: {magnitude: 9.81}\n"
      "damping: {translational: 50}\n"
      "elements:\n"
      "  - {id: 0, x: [0.2, 0.2, 0.1], r: 0.1, material: m}\n"
      "  - {id: 1, x: [1.5, 1.5, 0.1], r: 0.1, material: m}\n"
      "planar_walls:\n"
      "  - {type: triangle, vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]], material: m}\n",
      {"time.end=1.0"});
  Simulation<3> sim(s);
  sim.advance(100000);
  const double m = 2500 * 4.0 / 3.0 * 3.14159265358979323846 * 1e-3;
  EXPECT_NEAR(0.1 - sim.state().x[0].z(), m * 9.81 / 1e6, 1e-9);
  EXPECT_LT(sim.state().x[1].z(), -0.05);  // past the triangle's plane
}

TEST(Scenes3D, ErrorsNameTheDimension) {
  EXPECT_EQ(error3("elements:\n  - {id: 0, x: [0, 0], r: 0.1, material: m}\n"),
            "test.yaml:8:16: key 'elements[0].x': must be a list of 3 numbers [x, y, z] (this "
            "is a 3-D scene, dimension: 3)");
  EXPECT_EQ(error3("generators:\n  - polygon: {vertices: [[0, 0], [1, 0], [0, 1]], radii: [0.1], "
                   "material: m}\n"),
            "test.yaml:8:5: key 'generators[0].polygon': unknown key (expected one of: lattice, "
            "element_line, element_plane, polyhedron, irregular_blocks, random_packing)");
  const std::string one = "elements:\n  - {id: 0, x: [0, 0, 0], r: 0.1, material: m}\n";
  // The 2-D bond's rotational stiffness in a 3-D scene says it is a 2-D key.
  EXPECT_NE(error3(one, {"pore_spring_sets.b.k_pr=1"})
                .find("key 'pore_spring_sets.b.k_pr': is a 2-D key (rotational stiffness (2-D)"),
            std::string::npos)
      << error3(one, {"pore_spring_sets.b.k_pr=1"});
  EXPECT_NE(error3("elements:\n  - {id: 0, x: [0, 0, 0], r: 0.1, material: m}\n"
                   "planar_walls:\n  - {type: rectangle, corner: [0, 0, 0], edges: [[1, 0, 0], "
                   "[1, 1, 0]], material: m}\n")
                .find("must be two non-zero perpendicular vectors"),
            std::string::npos);
  EXPECT_NE(error3("elements:\n  - {id: 0, x: [0, 0, 0], r: 0.1, material: m}\n"
                   "planar_walls:\n  - {type: segment, from: [0, 0, 0], to: [1, 0, 0], "
                   "material: m}\n")
                .find("'segment' is 2-D only; in 3-D use 'rectangle' or 'triangle'"),
            std::string::npos);
  EXPECT_NE(error3(one, {"time.dashpots=second_order"}).find("'second_order' is 2-D only"),
            std::string::npos);
  // A 3-D file read as 2-D (and the other way) says so; the dimension must be 2 or 3.
  try {
    parse_scene<2>(kHead + "elements:\n  - {id: 0, x: [0, 0, 0], r: 0.1, material: m}\n", "t");
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "t:1:12: key 'dimension': is 3, but a 2-D scene was asked for");
  }
  EXPECT_EQ(scene_dimension_text(kHead, "t"), 3);
  EXPECT_EQ(scene_dimension_text("time: {dt: 1}", "t"), 2);
  EXPECT_NE(error3("elements: []\n").find("dimension"), 0u);
}

TEST(Scenes3D, ResolvedSceneReadsBackToTheSameScene) {
  const std::string body =
      "gravity: {magnitude: 9.81, slope_deg: 20}\n"
      "generators:\n  - lattice: {origin: [0, 0, 0.1], nx: 3, ny: 2, nz: 2, r: 0.1, material: m, "
      "pattern: hcp, cde: true}\n"
      "pore_springs:\n  - {pairs: same_cde, gap: 0.01, set: b}\n";
  const auto r = resolve_scene_text<3>(kHead + body, "t.yaml", {"pore_spring_sets.b.k_pt=7"});
  EXPECT_NE(r.yaml.find("k_pb: auto"), std::string::npos);
  EXPECT_NE(r.yaml.find("k_pt: 7"), std::string::npos);
  EXPECT_EQ(r.yaml.find("k_pr"), std::string::npos);
  const auto again = parse_scene<3>(r.yaml, "resolved.yaml");
  ASSERT_EQ(again.elements.size(), r.scene.elements.size());
  for (std::size_t i = 0; i < again.elements.size(); ++i)
    EXPECT_EQ(again.elements[i].x, r.scene.elements[i].x);
  EXPECT_EQ(again.gravity, r.scene.gravity);
  EXPECT_FALSE(again.pore_spring_sets[0].k_pt_auto);
  EXPECT_EQ(again.pore_spring_sets[0].k_pt, 7.0);
}

TEST(Scenes3D, EdemRunsA3DSceneEndToEnd) {
  const auto out = test::fresh_dir("run3d");
  const std::string scene = std::string(EDEM_CONFIGS) + "/scenes/fig4_3d.yaml";
  const auto r =
      test::run_edem("run " + scene + " --out " + out.string() + " -q --set time.end=0.002");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream frames(out / "frames.csv");
  std::string header;
  std::getline(frames, header);
  EXPECT_EQ(header, "time,id,x,y,z,qw,qx,qy,qz,vx,vy,vz,omega_x,omega_y,omega_z,body");
  const std::string summary = test::slurp(out / "summary.json");
  EXPECT_NE(summary.find("\"dimension\": 3"), std::string::npos);
  EXPECT_NE(test::slurp(out / "cdes.csv").find("time,cde,elements,x,y,z,rotation"),
            std::string::npos);
  // A 2-vector in it: exit 2, one line, nothing written.
  const auto bad = test::fresh_dir("run3d_bad");
  const auto e = test::run_edem("run " + scene + " --out " + bad.string() +
                                " --set 'gravity={vector: [0, -9.81]}'");
  EXPECT_EQ(e.exit_code, 2) << e.output;
  EXPECT_NE(e.output.find("must be a list of 3 numbers [x, y, z]"), std::string::npos) << e.output;
  EXPECT_FALSE(std::filesystem::exists(bad));
}

}  // namespace
}  // namespace edem
