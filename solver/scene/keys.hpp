// The laws' parameters as a scene file names them (materials.NAME.*, pore_spring_sets.NAME.*),
// from their declarations (model/parameters.hpp): `edem keys` prints this table, and a
// test holds the copy in docs/scene-reference.md to it.
#pragma once

#include <ostream>

namespace edem {

// A Markdown table: key, unit, default, the dimensions that take it, what it is.
void write_key_table(std::ostream& out);

}  // namespace edem
