// `assembly`: blocks in rows (stacked or running bond), each its own CDE (2-D).
#include "scene/builders.hpp"
#include "scene/generators/generators.hpp"

namespace edem {

namespace {

BlockShape block_shape(SceneBuilder<2>& sb, const YAML::Node& n, const std::string& key) {
  sb.in.only_keys(n, key, {"shape", "nx", "ny", "n"});
  BlockShape b;
  const std::string shape = n["shape"] ? sb.in.text(n["shape"], key + ".shape") : "rectangle";
  if (shape == "hollow_square") {
    b.kind = BlockShape::Kind::HollowSquare;
    b.nx = sb.count(n, key, "n", 2, 1000, 3);
  } else if (shape == "rectangle") {
    b.nx = sb.count(n, key, "nx", 1, 1000);
    b.ny = sb.count(n, key, "ny", 1, 1000);
  } else {
    sb.in.fail(n["shape"], key + ".shape", "must be 'rectangle' or 'hollow_square'");
  }
  return b;
}

}  // namespace

void read_assembly(SceneBuilder<2>& sb, const YAML::Node& n, const std::string& key) {
  sb.in.only_keys(n, key,
                  {"pattern", "origin", "rows", "columns", "block", "r", "spacing", "block_gap",
                   "material", "group", "first_id"});
  const ElementTemplate t = sb.element_template(n, key);
  const std::string pattern = n["pattern"] ? sb.in.text(n["pattern"], key + ".pattern") : "stacked";
  if (pattern != "stacked" && pattern != "running_bond")
    sb.in.fail(n["pattern"], key + ".pattern", "must be 'stacked' or 'running_bond'");
  if (!n["origin"]) sb.in.fail(n, key + ".origin", "is required");
  if (!n["block"]) sb.in.fail(n, key + ".block", "is required");
  const int rows = sb.count(n, key, "rows", 1, 100000),
            cols = sb.count(n, key, "columns", 1, 100000);
  const BlockShape shape = block_shape(sb, n["block"], key + ".block");
  const double per_block = shape.kind == BlockShape::Kind::HollowSquare
                               ? 4.0 * shape.nx
                               : static_cast<double>(shape.nx) * shape.ny;
  sb.budget(n, key, static_cast<double>(rows) * cols * per_block);
  const double spacing = n["spacing"] ? sb.in.positive(n, key, "spacing") : 2 * t.r;
  const double gap = sb.in.non_negative_or(n, key, "block_gap", 0);
  sb.append_cdes(block_assembly(sb.in.vec2(n["origin"], key + ".origin"), rows, cols, shape,
                                spacing, gap, pattern == "running_bond", t, sb.first_id(n, key)));
}

}  // namespace edem
