// `polyhedron`: a convex polyhedron filled with spheres of decreasing radii as one CDE
// (3-D).
#include "scene/builders.hpp"
#include "scene/generators/generators.hpp"

namespace edem {

void read_polyhedron(SceneBuilder<3>& sb, const YAML::Node& n, const std::string& key) {
  sb.in.only_keys(n, key,
                  {"vertices", "box", "radii", "bond_reach", "material", "group", "cde", "wall",
                   "v", "first_id"});
  const std::vector<double> radii = sb.decreasing_radii(n, key);
  ElementTemplateOf<3> t = sb.element_template_without_r(n, key);
  t.r = radii[0];
  t.cde = n["cde"] ? sb.cde_of(n, key) : sb.next_cde++;
  std::vector<Vec<3>> vertices;
  if (n["box"] && n["vertices"]) sb.in.fail(n, key, "give 'box' or 'vertices', not both");
  if (const auto b = n["box"]) {
    if (!b.IsSequence() || b.size() != 2)
      sb.in.fail(b, key + ".box", "must be [[x0, y0, z0], [x1, y1, z1]]");
    const Vec<3> lo = sb.in.template vec<3>(b[0], key + ".box[0]"),
                 hi = sb.in.template vec<3>(b[1], key + ".box[1]");
    if (!(hi.array() > lo.array()).all())
      sb.in.fail(b, key + ".box", "must have x1 > x0, y1 > y0 and z1 > z0");
    for (int c = 0; c < 8; ++c)
      vertices.emplace_back(c & 1 ? hi.x() : lo.x(), c & 2 ? hi.y() : lo.y(),
                            c & 4 ? hi.z() : lo.z());
  } else {
    const auto v = n["vertices"];
    if (!v || !v.IsSequence() || v.size() < 4 || v.size() > 200)
      sb.in.fail(v ? v : n, key + ".vertices",
                 "must be a list of 4 to 200 points [x, y, z] (a convex polyhedron's corners)");
    for (std::size_t k = 0; k < v.size(); ++k)
      vertices.push_back(sb.in.template vec<3>(v[k], key + ".vertices[" + std::to_string(k) + "]"));
  }
  Vec<3> lo = vertices[0], hi = vertices[0];
  for (const auto& x : vertices) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  const double rmin = radii.back();
  sb.budget(n, key, ((hi - lo) / rmin + Vec<3>::Constant(2)).prod());
  const double reach = sb.in.non_negative_or(n, key, "bond_reach", 0.25 * rmin);
  std::vector<ElementSpec<3>> made;
  try {
    made = polyhedron_fill(vertices, radii, reach, t, sb.first_id(n, key));
  } catch (const std::invalid_argument& e) {
    sb.in.fail(n, key, e.what());
  }
  if (made.empty())
    sb.in.fail(n, key, "no sphere of radius " + num(radii[0]) + " fits in the polyhedron");
  sb.append(std::move(made));
}

}  // namespace edem
