// `polygon`: a polygon filled with circles of decreasing radii as one CDE (2-D).
#include "scene/builders.hpp"
#include "scene/generators/generators.hpp"

namespace edem {

void read_polygon(SceneBuilder<2>& sb, const YAML::Node& n, const std::string& key) {
  sb.in.only_keys(
      n, key,
      {"vertices", "radii", "bond_reach", "material", "group", "cde", "wall", "v", "first_id"});
  const std::vector<double> radii = sb.decreasing_radii(n, key);
  ElementTemplate t = sb.element_template_without_r(n, key);
  t.r = radii[0];
  t.cde = n["cde"] ? sb.cde_of(n, key) : sb.next_cde++;
  const auto vertices = sb.points(n["vertices"], key + ".vertices", 3);
  {
    // No more circles of the smallest radius fit than cover the bounding box.
    Eigen::Vector2d lo = vertices[0], hi = vertices[0];
    for (const auto& v : vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    const double rmin = radii.back();
    sb.budget(n, key, ((hi.x() - lo.x()) / rmin + 2) * ((hi.y() - lo.y()) / rmin + 2));
  }
  const double reach = sb.in.non_negative_or(n, key, "bond_reach", 0.25 * radii.back());
  auto made = polygon_fill(vertices, radii, reach, t, sb.first_id(n, key));
  if (made.empty())
    sb.in.fail(n, key, "no circle of radius " + std::to_string(radii[0]) + " fits in the polygon");
  sb.append(std::move(made));
}

}  // namespace edem
