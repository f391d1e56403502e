#include "scene/keys.hpp"

#include <string>

#include "core/output.hpp"
#include "model/scene.hpp"

namespace edem {

namespace {

template <class T, std::size_t N>
void rows(std::ostream& out, const std::string& prefix,
          const std::array<ParameterKey<T>, N>& keys) {
  const T defaults{};
  for (const auto& k : keys) {
    std::string value;
    if (k.required)
      value = "required";
    else if (k.kind == ParameterKind::Flag)
      value = defaults.*k.flag ? "true" : "false";
    else if (k.kind == ParameterKind::NumberOrAuto && defaults.*k.flag)
      value = "auto";
    else
      value = num(defaults.*k.number);
    std::string allowed;
    if (k.kind == ParameterKind::Flag)
      allowed = "true, false";
    else
      allowed = (k.above_min ? "> " : ">= ") + num(k.min) +
                (k.kind == ParameterKind::NumberOrAuto ? ", or auto" : "");
    std::string doc;  // a | would end the table's cell
    for (const char* c = k.doc; *c; ++c) doc += *c == '|' ? std::string("\\|") : std::string(1, *c);
    const char* dims = k.dimensions == (4 | 8) ? "2, 3" : k.dimensions == 4 ? "2" : "3";
    // The contact laws that take it (contact_law): any, or the option it belongs to.
    const char* law = law_bit_name(k.law);
    out << "| `" << prefix << k.name << "` | " << (*k.unit ? k.unit : "-") << " | " << allowed
        << " | " << value << " | " << dims << " | " << law << " | " << doc << " |\n";
  }
}

}  // namespace

void write_key_table(std::ostream& out) {
  out << "| key | unit | allowed | default | dimensions | law | what |\n"
         "|---|---|---|---|---|---|---|\n";
  rows(out, "materials.NAME.", kMaterialKeys);
  rows(out, "pore_spring_sets.NAME.", kPoreSpringSetKeys);
}

const std::vector<SceneKeySection>& scene_key_sections() {
  static const std::vector<SceneKeySection> sections{
      {"",
       {"description", "dimension", "time", "output", "gravity", "damping", "contact_law",
        "materials", "pore_spring_sets", "elements", "generators", "planar_walls", "pore_springs",
        "loads", "neighbor", "stability", "perturb", "moving_walls", "measure"}},
      {"time", {"dt", "end", "safety", "force_dt", "dashpots", "stop_at_rest"}},
      {"time.stop_at_rest", {"speed", "fraction", "after"}},
      {"output",
       {"series_interval", "frame_interval", "vtk", "vtk_format", "vtk_contacts", "tables",
        "contacts"}},
      {"gravity", {"vector", "magnitude", "slope_deg"}},
      {"damping", {"translational", "rotational"}},
      {"contact_law", contact_law_keys()},
      {"elements[]", {"id", "x", "r", "material", "group", "cde", "wall", "v", "omega"}},
      {"planar_walls[] (2-D)", {"type", "point", "normal", "from", "to", "material", "mu"}},
      {"planar_walls[] (3-D)",
       {"type", "point", "normal", "corner", "edges", "vertices", "material", "mu"}},
      {"pore_springs[]", {"pairs", "groups", "gap", "set", "list"}},
      {"loads[]", {"group", "acceleration", "from", "until"}},
      {"moving_walls[]",
       {"name", "planar_wall", "group", "direction", "velocity", "servo", "area", "span"}},
      {"moving_walls[].servo", {"stress", "gain_factor", "gain", "max_speed"}},
      {"measure", {"region", "strains"}},
      {"neighbor", {"skin"}},
      {"perturb", {"seed", "amplitude"}},
  };
  return sections;
}

void write_scene_keys(std::ostream& out) {
  out << "\n| scene section | its keys (each explained in docs/scene-reference.md) |\n|---|---|\n";
  for (const auto& s : scene_key_sections()) {
    // (Streamed piece by piece: "`" + path + "`" trips GCC 12's false -Wrestrict.)
    out << "| ";
    if (*s.path)
      out << '`' << s.path << '`';
    else
      out << "(top level)";
    out << " | ";
    for (std::size_t k = 0; k < s.keys.size(); ++k) out << (k ? ", " : "") << s.keys[k];
    out << " |\n";
  }
}

}  // namespace edem
