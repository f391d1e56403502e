// `irregular_blocks`: a lattice cut by seeded region growing into CDEs and single
// elements (2-D and 3-D).
#include "scene/builders.hpp"
#include "scene/generators/generators.hpp"

namespace edem {

void read_irregular_blocks_2d(SceneBuilder<2>& sb, const YAML::Node& n, const std::string& key) {
  sb.in.only_keys(n, key,
                  {"origin", "nx", "ny", "r", "spacing", "pattern", "cdes", "sizes", "singles",
                   "seed", "material", "group", "first_id"});
  const ElementTemplate t = sb.element_template(n, key);
  if (!n["origin"]) sb.in.fail(n, key + ".origin", "is required");
  const int nx = sb.count(n, key, "nx", 1, 100000), ny = sb.count(n, key, "ny", 1, 100000);
  sb.budget(n, key, static_cast<double>(nx) * ny);
  const double spacing = n["spacing"] ? sb.in.positive(n, key, "spacing") : 2 * t.r;
  bool hex = true;
  if (const auto pt = n["pattern"]) {
    const std::string s = sb.in.text(pt, key + ".pattern");
    if (s != "square" && s != "hexagonal")
      sb.in.fail(pt, key + ".pattern", "must be 'square' or 'hexagonal'");
    hex = s == "hexagonal";
  }
  const IrregularPartition p = sb.partition_of(n, key);
  try {
    sb.append_cdes(irregular_blocks(sb.in.vec2(n["origin"], key + ".origin"), nx, ny, spacing, hex,
                                    p, t, sb.first_id(n, key)));
  } catch (const std::invalid_argument& e) {
    sb.in.fail(n, key, e.what());
  }
}

void read_irregular_blocks_3d(SceneBuilder<3>& sb, const YAML::Node& n, const std::string& key) {
  sb.in.only_keys(n, key,
                  {"origin", "nx", "ny", "nz", "r", "spacing", "pattern", "cdes", "sizes",
                   "singles", "seed", "material", "group", "first_id"});
  const ElementTemplateOf<3> t = sb.element_template(n, key);
  if (!n["origin"]) sb.in.fail(n, key + ".origin", "is required");
  const int nx = sb.count(n, key, "nx", 1, 100000), ny = sb.count(n, key, "ny", 1, 100000),
            nz = sb.count(n, key, "nz", 1, 100000);
  sb.budget(n, key, static_cast<double>(nx) * ny * nz);
  if (static_cast<double>(nx) * ny * nz > 200000)
    sb.in.fail(n, key, "more than 200,000 elements (the region growing is quadratic)");
  const double spacing = n["spacing"] ? sb.in.positive(n, key, "spacing") : 2 * t.r;
  IrregularPartition p = sb.partition_of(n, key);
  p.rebalance = true;
  try {
    sb.append_cdes(irregular_blocks(sb.in.template vec<3>(n["origin"], key + ".origin"), nx, ny, nz,
                                    spacing, sb.sphere_pattern(n, key, SphereLattice::Fcc), p, t,
                                    sb.first_id(n, key)));
  } catch (const std::invalid_argument& e) {
    sb.in.fail(n, key, e.what());
  }
}

}  // namespace edem
