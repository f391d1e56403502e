#include "scene/resolved.hpp"

#include <charconv>
#include <cmath>

#include "core/output.hpp"

namespace edem {

namespace {

template <int D>
YAML::Node flow_vector(const Vec<D>& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (int k = 0; k < D; ++k) n.push_back(num(v[k]));
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

// A parameter set's every coefficient, by its key table, as it resolved.
template <int D, class T, std::size_t N>
void write_parameters(YAML::Node n, const std::array<ParameterKey<T>, N>& keys, const T& value,
                      int law = kLawAll) {
  using Kind = typename ParameterKey<T>::Kind;
  for (const auto& k : keys) {
    if (!(k.dimensions & (1 << D))) continue;
    if (k.law != 0 && !(k.law & law)) continue;
    if (k.kind == Kind::Flag)
      n[k.name] = value.*k.flag;
    else if (k.kind == Kind::NumberOrAuto && value.*k.flag)
      n[k.name] = "auto";
    else
      n[k.name] = num(value.*k.number);
  }
}

}  // namespace

template <int D>
YAML::Node resolved_tree(YAML::Node tree, const Scene<D>& s) {
  tree["dimension"] = D;
  YAML::Node time = tree["time"];
  time["dt"] = num(s.dt);
  time["end"] = num(s.t_end);
  time["safety"] = num(s.dt_safety);
  time["force_dt"] = s.force_dt;
  time["dashpots"] =
      s.dashpots == Scene<D>::DashpotScheme::SecondOrder ? "second_order" : "half_step";
  if (s.stop_at_rest.on) {
    YAML::Node rest = time["stop_at_rest"];
    rest["speed"] = num(s.stop_at_rest.speed);
    rest["fraction"] = num(s.stop_at_rest.fraction);
    rest["after"] = num(s.stop_at_rest.after);
  }
  YAML::Node output = tree["output"];
  output["series_interval"] = num(s.series_interval);
  output["frame_interval"] = num(s.frame_interval);
  output["vtk"] = s.vtk;
  output["vtk_format"] = s.vtk_binary ? "binary" : "ascii";
  output["vtk_contacts"] = s.vtk_contacts;
  output["tables"] = s.tables_hdf5 ? "hdf5" : "csv";
  output["contacts"] = s.contacts;
  // The contact law when it is not the paper's (whose scenes resolve as they always have).
  if (!s.contact_law.paper() || s.contact_law.options.no_tension) {
    YAML::Node cl = tree["contact_law"];
    const auto& l = s.contact_law;
    for (const auto& c : kLawChoices) cl[c.key] = c.names[c.get(l)];
    cl["expected_overlap"] = num(l.expected_overlap);
  }
  for (const auto& m : s.materials)
    write_parameters<D>(tree["materials"][m.name], kMaterialKeys, m, s.contact_law.features());
  // A set's strength classes are made from it again when the file is read: not written.
  for (const auto& p : s.pore_spring_sets)
    if (p.class_of < 0)
      write_parameters<D>(tree["pore_spring_sets"][p.name], kPoreSpringSetKeys, p);
  // Gravity as the vector it resolved to (a slope becomes its components).
  YAML::Node gravity(YAML::NodeType::Map);
  gravity["vector"] = flow_vector<D>(s.gravity);
  tree["gravity"] = gravity;
  YAML::Node damping = tree["damping"];
  damping["translational"] = num(s.damping_translational);
  damping["rotational"] = num(s.damping_rotational);
  tree["neighbor"]["skin"] = num(s.skin);
  YAML::Node stability = tree["stability"];
  stability["energy_growth"] = num(s.energy_growth);
  stability["overlap_tolerance"] = num(s.overlap_tolerance);
  stability["max_overlap"] = num(s.max_overlap);
  stability["check_every"] = s.check_every;
  auto perturb = tree["perturb"];
  perturb["seed"] = static_cast<long long>(s.perturb.seed);
  perturb["amplitude"] = num(s.perturb.amplitude);
  return tree;
}

void to_json(std::ostream& o, const YAML::Node& n) {
  if (n.IsMap()) {
    o << '{';
    bool first = true;
    for (const auto& kv : n) {
      o << (first ? "" : ", ") << json_string(kv.first.Scalar()) << ": ";
      to_json(o, kv.second);
      first = false;
    }
    o << '}';
  } else if (n.IsSequence()) {
    o << '[';
    for (std::size_t k = 0; k < n.size(); ++k) {
      if (k) o << ", ";
      to_json(o, n[k]);
    }
    o << ']';
  } else if (n.IsScalar()) {
    const std::string& v = n.Scalar();
    double d;
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), d);
    if (ec == std::errc() && end == v.data() + v.size() && std::isfinite(d))
      o << num(d);
    else if (v == "true" || v == "false")
      o << v;
    else
      o << json_string(v);
  } else {
    o << "null";
  }
}

template YAML::Node resolved_tree<2>(YAML::Node, const Scene<2>&);
template YAML::Node resolved_tree<3>(YAML::Node, const Scene<3>&);

}  // namespace edem
