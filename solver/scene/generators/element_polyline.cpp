// `element_polyline`: wall elements along a polyline (2-D).
#include "scene/builders.hpp"
#include "scene/generators/generators.hpp"

namespace edem {

void read_element_polyline(SceneBuilder<2>& sb, const YAML::Node& n, const std::string& key) {
  sb.in.only_keys(n, key, {"points", "r", "spacing", "material", "group", "wall", "first_id"});
  ElementTemplate t = sb.element_template(n, key);
  t.wall = sb.in.boolean(n, key, "wall", true);
  const auto pts = sb.points(n["points"], key + ".points", 2);
  const double spacing = n["spacing"] ? sb.in.positive(n, key, "spacing") : 2 * t.r;
  double length = 0;
  for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
    if ((pts[k + 1] - pts[k]).norm() == 0)
      sb.in.fail(n["points"], key + ".points", "repeats a point");
    length += (pts[k + 1] - pts[k]).norm();
  }
  sb.budget(n, key, length / spacing + static_cast<double>(pts.size()));
  sb.append(element_polyline(pts, spacing, t, sb.first_id(n, key)));
}

}  // namespace edem
