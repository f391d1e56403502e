// `element_line`: wall elements along a straight line (2-D and 3-D).
#include "scene/builders.hpp"
#include "scene/generators/generators.hpp"

namespace edem {

template <int D>
void read_element_line(SceneBuilder<D>& sb, const YAML::Node& n, const std::string& key) {
  sb.in.only_keys(n, key,
                  {"from", "to", "r", "spacing", "material", "group", "cde", "wall", "first_id"});
  ElementTemplateOf<D> t = sb.element_template(n, key);
  t.wall = sb.in.boolean(n, key, "wall", true);
  t.cde = sb.cde_of(n, key);
  if (!n["from"] || !n["to"]) sb.in.fail(n, key, "'from' and 'to' are required");
  const Vec<D> a = sb.in.template vec<D>(n["from"], key + ".from"),
               b = sb.in.template vec<D>(n["to"], key + ".to");
  if ((b - a).norm() == 0) sb.in.fail(n, key, "'from' and 'to' are the same point");
  const double spacing = n["spacing"] ? sb.in.positive(n, key, "spacing") : 2 * t.r;
  sb.budget(n, key, (b - a).norm() / spacing + 1);
  sb.append(element_line<D>(a, b, spacing, t, sb.first_id(n, key)));
}

template void read_element_line<2>(SceneBuilder<2>&, const YAML::Node&, const std::string&);
template void read_element_line<3>(SceneBuilder<3>&, const YAML::Node&, const std::string&);

}  // namespace edem
