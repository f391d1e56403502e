// `hollow_square`: the n x n square ring as one CDE (2-D).
#include "scene/builders.hpp"
#include "scene/generators/generators.hpp"

namespace edem {

void read_hollow_square(SceneBuilder<2>& sb, const YAML::Node& n, const std::string& key) {
  sb.in.only_keys(n, key, {"origin", "n", "r", "spacing", "material", "group", "v", "first_id"});
  ElementTemplate t = sb.element_template(n, key);
  t.cde = sb.next_cde++;
  if (!n["origin"]) sb.in.fail(n, key + ".origin", "is required");
  const int side = sb.count(n, key, "n", 2, 10000, 3);
  sb.budget(n, key, 4.0 * side);
  const double spacing = n["spacing"] ? sb.in.positive(n, key, "spacing") : 2 * t.r;
  sb.append(hollow_square(sb.in.vec2(n["origin"], key + ".origin"), side, spacing, t,
                          sb.first_id(n, key)));
}

}  // namespace edem
