// The laws' parameters as a scene file names them (materials.NAME.*, pore_spring_sets.NAME.*),
// from their declarations (model/parameters.hpp): `edem keys` prints this table, and a
// test holds the copy in docs/scene-reference.md to it.
#pragma once

#include <ostream>
#include <vector>

namespace edem {

// A Markdown table: key, unit, default, the dimensions that take it, what it is.
void write_key_table(std::ostream& out);

// The scene's own sections and the keys each takes (docs/scene-reference.md says what
// they mean): `edem keys` lists them after the laws' table, and a test holds each list
// to the one the reader refuses an unknown key with.
struct SceneKeySection {
  const char* path;  // as --set names it: "" (the top level), "time", "elements[]", ...
  std::vector<const char*> keys;
};
const std::vector<SceneKeySection>& scene_key_sections();
void write_scene_keys(std::ostream& out);

}  // namespace edem
