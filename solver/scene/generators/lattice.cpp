// `lattice`: a rectangular lattice of elements (2-D square or hexagonal; 3-D simple
// cubic, fcc or hcp), one CDE with `cde`.
#include "scene/builders.hpp"
#include "scene/generators/generators.hpp"

namespace edem {

void read_lattice_2d(SceneBuilder<2>& sb, const YAML::Node& n, const std::string& key) {
  sb.in.only_keys(n, key,
                  {"origin", "nx", "ny", "r", "spacing", "pattern", "material", "group", "cde",
                   "wall", "v", "first_id"});
  ElementTemplate t = sb.element_template(n, key);
  t.cde = sb.cde_of(n, key);
  if (!n["origin"]) sb.in.fail(n, key + ".origin", "is required");
  const Eigen::Vector2d origin = sb.in.vec2(n["origin"], key + ".origin");
  auto count = [&](const char* k) {
    if (!n[k]) sb.in.fail(n, key + "." + k, "is required");
    const auto v = sb.in.integer(n[k], key + "." + k);
    if (v < 1 || v > 100000000) sb.in.fail(n[k], key + "." + k, "must be between 1 and 1e8");
    return static_cast<int>(v);
  };
  const int nx = count("nx"), ny = count("ny");
  sb.budget(n, key, static_cast<double>(nx) * ny);
  const double spacing = n["spacing"] ? sb.in.positive(n, key, "spacing") : 2 * t.r;
  bool hex = false;
  if (const auto p = n["pattern"]) {
    const std::string s = sb.in.text(p, key + ".pattern");
    if (s != "square" && s != "hexagonal")
      sb.in.fail(p, key + ".pattern", "must be 'square' or 'hexagonal' (got '" + s + "')");
    hex = s == "hexagonal";
  }
  sb.append(rectangle_lattice(origin, nx, ny, spacing, hex, t, sb.first_id(n, key)));
}

void read_lattice_3d(SceneBuilder<3>& sb, const YAML::Node& n, const std::string& key) {
  sb.in.only_keys(n, key,
                  {"origin", "nx", "ny", "nz", "r", "spacing", "pattern", "material", "group",
                   "cde", "wall", "v", "first_id"});
  ElementTemplateOf<3> t = sb.element_template(n, key);
  t.cde = sb.cde_of(n, key);
  if (!n["origin"]) sb.in.fail(n, key + ".origin", "is required");
  const Vec<3> origin = sb.in.template vec<3>(n["origin"], key + ".origin");
  const int nx = sb.count(n, key, "nx", 1, 1000000), ny = sb.count(n, key, "ny", 1, 1000000),
            nz = sb.count(n, key, "nz", 1, 1000000);
  sb.budget(n, key, static_cast<double>(nx) * ny * nz);
  const double spacing = n["spacing"] ? sb.in.positive(n, key, "spacing") : 2 * t.r;
  sb.append(sphere_lattice(origin, nx, ny, nz, spacing,
                           sb.sphere_pattern(n, key, SphereLattice::SimpleCubic), t,
                           sb.first_id(n, key)));
}

}  // namespace edem
