// `element_plane`: wall elements on a parallelogram (3-D).
#include "scene/builders.hpp"
#include "scene/generators/generators.hpp"

namespace edem {

void read_element_plane(SceneBuilder<3>& sb, const YAML::Node& n, const std::string& key) {
  sb.in.only_keys(
      n, key, {"origin", "edges", "r", "spacing", "material", "group", "cde", "wall", "first_id"});
  ElementTemplateOf<3> t = sb.element_template(n, key);
  t.wall = sb.in.boolean(n, key, "wall", true);
  t.cde = sb.cde_of(n, key);
  if (!n["origin"]) sb.in.fail(n, key + ".origin", "is required");
  const auto e = n["edges"];
  if (!e || !e.IsSequence() || e.size() != 2)
    sb.in.fail(e ? e : n, key + ".edges", "must be two edge vectors [[x, y, z], [x, y, z]]");
  const Vec<3> u = sb.in.template vec<3>(e[0], key + ".edges[0]"),
               v = sb.in.template vec<3>(e[1], key + ".edges[1]");
  if (u.cross(v).norm() == 0) sb.in.fail(e, key + ".edges", "must not be parallel or zero");
  const double spacing = n["spacing"] ? sb.in.positive(n, key, "spacing") : 2 * t.r;
  sb.budget(n, key, (u.norm() / spacing + 2) * (v.norm() / spacing + 2));
  sb.append(element_plane(sb.in.template vec<3>(n["origin"], key + ".origin"), u, v, spacing, t,
                          sb.first_id(n, key)));
}

}  // namespace edem
