// `edem keys`'s scene sections against the reader: each section's list is the one the
// reader gives when it refuses an unknown key there, so the two cannot drift apart.
#include <gtest/gtest.h>

#include <string>

#include "core/errors.hpp"
#include "scene/keys.hpp"
#include "scene/reader.hpp"
#include "support.hpp"

namespace edem {
namespace {

// A scene with every section a key can be refused in (2-D; the 3-D planar wall apart).
const char* kScene = R"(time: {dt: 1.0e-4, end: 0.1}
materials:
  m: {rho: 100, k_en: 3.0e5, k_es: 1.5e5, mu: 1.0}
pore_spring_sets:
  bond: {k_pn: 3.0e5, k_ps: 1.5e5, beta: 1.5, cohesion: 7.0e6}
elements:
  - {id: 0, x: [0, 0], r: 0.5, material: m, group: g}
  - {id: 1, x: [1, 0], r: 0.5, material: m}
pore_springs:
  - {pairs: any, set: bond}
planar_walls:
  - {type: plane, point: [0, -0.5], normal: [0, 1], material: m}
  - {type: plane, point: [0, 0.5], normal: [0, -1], material: m}
loads:
  - {group: g, acceleration: [1, 0]}
moving_walls:
  - {name: bottom, planar_wall: 0, velocity: 0, area: 2}
  - {name: top, planar_wall: 1, servo: {stress: 1.0e3, max_speed: 0.1}, area: 2}
)";

const char* kScene3d = R"(dimension: 3
time: {dt: 1.0e-4, end: 0.1}
materials:
  m: {rho: 100, k_en: 3.0e5, k_es: 1.5e5, mu: 1.0}
elements:
  - {id: 0, x: [0, 0, 0], r: 0.5, material: m}
planar_walls:
  - {type: plane, point: [0, 0, -0.5], normal: [0, 0, 1], material: m}
)";

// The list the reader names when `path` (as --set writes it) holds an unknown key.
std::string reader_list(const std::string& section) {
  std::string path = section.substr(0, section.find(' '));
  const bool three = section.find("3-D") != std::string::npos;
  // A list's first item; the servo is the second moving wall's.
  for (auto at = path.find("[]"); at != std::string::npos; at = path.find("[]"))
    path.replace(at, 2, ".0");
  if (path == "moving_walls.0.servo") path = "moving_walls.1.servo";
  const std::string key = (path.empty() ? "" : path + ".") + "zzzz_not_a_key";
  try {
    if (three)
      parse_scene<3>(kScene3d, "test.yaml", {key + "=1"});
    else
      test::scene_from(kScene, {key + "=1"});
  } catch (const ConfigError& e) {
    const std::string what = e.what(), head = "expected one of: ";
    const auto from = what.find(head);
    if (from == std::string::npos) return "(no list: " + what + ")";
    return what.substr(from + head.size(), what.rfind(')') - from - head.size());
  }
  return "(no error)";
}

TEST(SceneKeys, EachSectionListsTheKeysTheReaderTakes) {
  ASSERT_GE(scene_key_sections().size(), 15u);
  for (const auto& s : scene_key_sections()) {
    std::string listed;
    for (const char* k : s.keys) listed += (listed.empty() ? "" : ", ") + std::string(k);
    EXPECT_EQ(reader_list(s.path), listed) << "section '" << s.path << "'";
  }
}

}  // namespace
}  // namespace edem
