#include "scene/scene_builder.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "core/errors.hpp"
#include "core/grid.hpp"
#include "model/critical_step.hpp"
#include "model/planar_wall.hpp"
#include "model/setup.hpp"
#include "scene/generators/generators.hpp"

namespace edem {

template <int D>
Scene<D> SceneBuilder<D>::build() {
  in.only_keys(
      root_, "",
      {"description", "dimension", "time", "output", "gravity", "damping", "contact_law",
       "materials", "pore_spring_sets", "elements", "generators", "planar_walls", "pore_springs",
       "loads", "neighbor", "stability", "perturb", "moving_walls", "measure"});
  const YAML::Node d = root_["dimension"];
  const auto dim = d ? in.integer(d, "dimension") : 2;
  if (dim != 2 && dim != 3) in.fail(d, "dimension", "must be 2 or 3");
  if (dim != D)
    in.fail(
        d ? d : root_, "dimension",
        "is " + std::to_string(dim) + ", but a " + std::to_string(D) + "-D scene was asked for");
  if (const auto d = root_["description"]) in.text(d, "description");
  read_contact_law();
  read_materials();
  read_pore_spring_sets();
  read_elements();
  listed_elements_ = scene.elements.size();
  read_generators();
  if (scene.elements.empty()) in.fail(root_, "elements", "the scene has no elements");
  check_elements();
  read_planar_walls();
  read_moving_walls();
  read_measurement();
  read_pore_spring_rules();
  read_loads();
  read_gravity_and_damping();
  read_perturbation();
  read_numerics();
  check_overlaps();
  return std::move(scene);
}

// Each item of `generators` names one generator (scene/generators/generators.hpp: the
// table from key to reader), of this scene's dimension.
template <int D>
void SceneBuilder<D>::read_generators() {
  std::vector<const char*> keys;
  for (const auto& g : kGenerators)
    if (g.template reader<D>()) keys.push_back(g.key);
  each_item("generators", [&](const YAML::Node& item, const std::string& key) {
    in.only_keys(item, key, keys);
    if (item.size() != 1) in.fail(item, key, "must name exactly one generator");
    for (const auto& g : kGenerators)
      if (const auto read = g.template reader<D>())
        if (const auto n = item[g.key]) read(*this, n, key + "." + g.key);
  });
}

// A section of named parameter sets (materials, pore_spring_sets), each by its key table.
template <int D>
template <class T, std::size_t N>
void SceneBuilder<D>::read_sets(const char* section, bool required,
                                const std::array<ParameterKey<T>, N>& keys, std::vector<T>& out,
                                int law) {
  const YAML::Node m = root_[section];
  if (!m) {
    if (required) in.fail(root_, section, "is required (at least one parameter set)");
    return;
  }
  in.expect_map(m, section);
  if (required && m.size() == 0) in.fail(m, section, "must name at least one parameter set");
  for (const auto& kv : m) {
    T set;
    set.name = kv.first.as<std::string>();
    read_parameters(kv.second, std::string(section) + "." + set.name, keys, set, law);
    out.push_back(set);
  }
}

// The element-spring's slots (element_spring.hpp, ContactLaw): the paper's linear springs
// unless the scene asks for Hertz-Mindlin, rolling or twisting resistance.
template <int D>
void SceneBuilder<D>::read_contact_law() {
  const YAML::Node n = root_["contact_law"];
  if (!n) return;
  in.only_keys(n, "contact_law", contact_law_keys());
  auto& cl = scene.contact_law;
  // Each choice by its declaration (kLawChoices): absent, its first name.
  for (const auto& c : kLawChoices) {
    const YAML::Node v = n[c.key];
    if (!v) continue;
    const std::string where = std::string("contact_law.") + c.key;
    const std::string got = in.text(v, where);
    std::string list;
    int k = 0;
    for (; k < c.count() && got != c.names[k]; ++k)
      list += (k ? ", " : "") + std::string(c.names[k]);
    if (k == c.count()) in.fail(v, where, "must be one of: " + list + " (got '" + got + "')");
    c.set(cl, k);
  }
  if (D == 2 && cl.options.twisting)
    in.fail(n["twisting"], "contact_law.twisting", "a 2-D contact has no twisting (3-D only)");
  if (cl.options.adhesion != law::LawOptions::Adhesion::Off &&
      cl.normal != ContactLaw::Normal::Hertz)
    in.fail(n["adhesion"], "contact_law.adhesion",
            "dmt and sjkr are adhesion on the Hertz contact: they need contact_law.normal: hertz");
  if (const auto v = n["expected_overlap"]) {
    cl.expected_overlap = in.number(v, "contact_law.expected_overlap");
    if (!(cl.expected_overlap > 0 && cl.expected_overlap < 1))
      in.fail(v, "contact_law.expected_overlap", "must lie in (0, 1) (x the smaller radius)");
  }
}

template <int D>
void SceneBuilder<D>::read_materials() {
  read_sets("materials", true, kMaterialKeys, scene.materials, scene.contact_law.features());
  if (scene.contact_law.normal != ContactLaw::Normal::Hertz) return;
  const YAML::Node m = root_["materials"];
  for (const auto& mat : scene.materials)
    if (mat.poisson_ratio > 0.5)
      in.fail(
          m[mat.name]["nu"], "materials." + mat.name + ".nu",
          "must be <= 0.5 (Poisson's ratio lies in (-1, 0.5]; got " + num(mat.poisson_ratio) + ")");
}

// The standard normal quantile at p in (0, 1), by bisection on erfc (to round-off; a set
// has a handful of classes).
static double normal_quantile(double p) {
  double lo = -40, hi = 40;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

template <int D>
void SceneBuilder<D>::read_pore_spring_sets() {
  read_sets("pore_spring_sets", false, kPoreSpringSetKeys, scene.pore_spring_sets);
  // A set with a strength spread gives its classes (pore_spring_set.hpp), appended.
  const std::size_t given = scene.pore_spring_sets.size();
  for (std::size_t k = 0; k < given; ++k) {
    const PoreSpringSet base = scene.pore_spring_sets[k];
    if (base.strength_cv <= 0) continue;
    const YAML::Node n = root_["pore_spring_sets"][base.name];
    const std::string key = "pore_spring_sets." + base.name;
    const double c = base.strength_classes;
    if (c != std::floor(c) || c > 1000)
      in.fail(n["strength_classes"] ? n["strength_classes"] : n, key + ".strength_classes",
              "must be a whole number from 2 to 1000");
    if (base.strength_seed != std::floor(base.strength_seed) || base.strength_seed > 9.0e15)
      in.fail(n["strength_seed"], key + ".strength_seed", "must be a whole number");
    if (base.name.find('/') != std::string::npos)
      in.fail(n, key, "a set with strength_cv may not have '/' in its name (its classes do)");
    const int classes = static_cast<int>(c);
    for (int q = 0; q < classes; ++q) {
      PoreSpringSet cls = base;
      const double f = std::max(0.05, 1 + base.strength_cv * normal_quantile((q + 0.5) / classes));
      cls.name = base.name + "/" + std::to_string(q);
      cls.beta = 1 + (base.beta - 1) * f;
      cls.cohesion = base.cohesion * f;
      cls.strength_cv = 0;
      cls.class_of = static_cast<int>(k);
      scene.pore_spring_sets.push_back(cls);
    }
  }
}

template <int D>
void SceneBuilder<D>::read_elements() {
  each_item("elements", [&](const YAML::Node& n, const std::string& key) {
    in.only_keys(n, key, {"id", "x", "r", "material", "group", "cde", "wall", "v", "omega"});
    ElementSpec<D> e;
    if (!n["id"]) in.fail(n, key + ".id", "is required");
    e.id = in.integer(n["id"], key + ".id");
    if (!n["x"]) in.fail(n, key + ".x", "is required");
    e.x = in.template vec<D>(n["x"], key + ".x");
    const ElementTemplateOf<D> t = element_template(n, key);
    e.r = t.r;
    e.material = t.material;
    e.group = t.group;
    e.wall = t.wall;
    e.v = t.v;
    if constexpr (D == 2)
      e.omega = in.number_or(n, key, "omega", 0);
    else if (n["omega"])
      e.omega = in.template vec<3>(n["omega"], key + ".omega");
    if (n["cde"]) {
      e.cde = static_cast<int>(in.integer(n["cde"], key + ".cde"));
      if (e.cde < 0) in.fail(n["cde"], key + ".cde", "must be >= 0");
      next_cde = std::max(next_cde, e.cde + 1);
    }
    e.mark = mark_of(n);
    next_id = std::max(next_id, e.id + 1);
    scene.elements.push_back(e);
  });
}

// Ids unique; sizes, places and masses in a range the arithmetic can carry (a radius of
// 1e-300 or a position of 1e300 validates as a number but breaks the grid and the
// masses).
template <int D>
void SceneBuilder<D>::check_elements() {
  std::unordered_map<std::int64_t, std::size_t> seen;  // id -> its first element
  seen.reserve(scene.elements.size());
  // The `elements` list comes first in scene.elements, then the generators' (build()).
  auto where = [&](std::size_t k) {
    return k < listed_elements_ ? "elements[" + std::to_string(k) + "]"
                                : std::string("a generator's element");
  };
  for (std::size_t k = 0; k < scene.elements.size(); ++k) {
    const auto& e = scene.elements[k];
    const std::string id = "element " + std::to_string(e.id);
    if (const auto [at, fresh] = seen.emplace(e.id, k); !fresh)
      in.fail(e.mark, k < listed_elements_ ? where(k) + ".id" : "id",
              "duplicate element id " + std::to_string(e.id) + " (also " + where(at->second) +
                  ", line " + std::to_string(scene.elements[at->second].mark.line) + ")");
    if (!(e.r >= 1e-9 && e.r <= 1e9))
      in.fail(e.mark, "r", id + ": radius " + num(e.r) + " m is outside [1e-9, 1e9] m");
    if (!(e.x.cwiseAbs().maxCoeff() <= 1e12))
      in.fail(e.mark, "x", id + ": position is more than 1e12 m from the origin");
    const double m = Dim<D>::mass(scene.materials[e.material].rho, e.r);
    if (!(m >= 1e-200 && m <= 1e200))
      in.fail(e.mark, "material", id + ": mass " + num(m) + " kg is out of range");
    double spin = 0;
    if constexpr (D == 2)
      spin = std::abs(e.omega);
    else
      spin = e.omega.norm();
    if (!(e.v.allFinite() && e.v.norm() <= 1e12 && spin <= 1e12))
      in.fail(e.mark, "v", id + ": velocity out of range");
  }
}

template <int D>
void SceneBuilder<D>::read_planar_walls() {
  each_item("planar_walls", [&](const YAML::Node& n, const std::string& key) {
    if constexpr (D == 2) {
      in.only_keys(n, key, {"type", "point", "normal", "from", "to", "material", "mu"});
    } else {
      in.expect_map(n, key);
      if (const auto t = n["type"]; t && t.IsScalar() && t.Scalar() == "segment")
        in.fail(t, key + ".type", "'segment' is 2-D only; in 3-D use 'rectangle' or 'triangle'");
      in.only_keys(n, key,
                   {"type", "point", "normal", "corner", "edges", "vertices", "material", "mu"});
    }
    PlanarWall<D> w;
    w.mark = mark_of(n);
    w.material = material_ref(n, key);
    if (n["mu"]) w.mu = in.non_negative_or(n, key, "mu", 0);
    const std::string type = n["type"] ? in.text(n["type"], key + ".type") : "";
    if (type == "plane") {
      if (!n["point"] || !n["normal"]) in.fail(n, key, "a plane needs 'point' and 'normal'");
      w.kind = PlanarWall<D>::Kind::Plane;
      w.a = in.template vec<D>(n["point"], key + ".point");
      const Vec<D> normal = in.template vec<D>(n["normal"], key + ".normal");
      if (normal.norm() == 0) in.fail(n["normal"], key + ".normal", "must not be zero");
      w.normal = normal.normalized();
    } else if constexpr (D == 3) {
      if (type == "rectangle") {
        if (!n["corner"] || !n["edges"]) in.fail(n, key, "a rectangle needs 'corner' and 'edges'");
        const auto e = n["edges"];
        if (!e.IsSequence() || e.size() != 2)
          in.fail(e, key + ".edges", "must be two edge vectors [[x, y, z], [x, y, z]]");
        w.kind = PlanarWall<D>::Kind::Rectangle;
        w.a = in.template vec<3>(n["corner"], key + ".corner");
        w.b = in.template vec<3>(e[0], key + ".edges[0]");
        w.c = in.template vec<3>(e[1], key + ".edges[1]");
        if (w.b.norm() == 0 || w.c.norm() == 0 ||
            std::abs(w.b.dot(w.c)) > 1e-9 * w.b.norm() * w.c.norm())
          in.fail(e, key + ".edges", "must be two non-zero perpendicular vectors");
      } else if (type == "triangle") {
        const auto v = n["vertices"];
        if (!v || !v.IsSequence() || v.size() != 3)
          in.fail(v ? v : n, key + ".vertices", "a triangle needs 3 vertices [x, y, z]");
        w.kind = PlanarWall<D>::Kind::Triangle;
        w.a = in.template vec<3>(v[0], key + ".vertices[0]");
        w.b = in.template vec<3>(v[1], key + ".vertices[1]");
        w.c = in.template vec<3>(v[2], key + ".vertices[2]");
        if ((w.b - w.a).cross(w.c - w.a).norm() == 0)
          in.fail(v, key + ".vertices", "the three vertices are on one line");
      } else {
        in.fail(n["type"] ? n["type"] : n, key + ".type",
                "must be 'plane', 'rectangle' or 'triangle' (3-D)");
      }
    } else if (type == "segment") {
      if (!n["from"] || !n["to"]) in.fail(n, key, "a segment needs 'from' and 'to'");
      w.kind = PlanarWall<D>::Kind::Segment;
      w.a = in.vec2(n["from"], key + ".from");
      w.b = in.vec2(n["to"], key + ".to");
      if ((w.b - w.a).norm() == 0) in.fail(n, key, "'from' and 'to' are the same point");
    } else {
      in.fail(n["type"] ? n["type"] : n, key + ".type", "must be 'plane' or 'segment'");
    }
    scene.planar_walls.push_back(w);
  });
}

template <int D>
void SceneBuilder<D>::read_pore_spring_rules() {
  each_item("pore_springs", [&](const YAML::Node& n, const std::string& key) {
    in.only_keys(n, key, {"pairs", "groups", "gap", "set", "list"});
    PoreSpringRule rule;
    rule.mark = mark_of(n);
    if (!n["set"]) in.fail(n, key + ".set", "is required");
    const std::string set = in.text(n["set"], key + ".set");
    rule.set = index_by_name(scene.pore_spring_sets, set);
    if (rule.set < 0)
      in.fail(n["set"], key + ".set",
              "no pore_spring_sets entry named '" + set + "'" + there_are(scene.pore_spring_sets));
    const auto& sets = scene.pore_spring_sets;
    const PoreSpringSet& named = sets[static_cast<std::size_t>(rule.set)];
    if (named.class_of >= 0)
      in.fail(n["set"], key + ".set",
              "'" + set + "' is a strength class; name its set, '" +
                  sets[static_cast<std::size_t>(named.class_of)].name + "'");
    for (std::size_t q = 0; q < sets.size(); ++q)
      if (sets[q].class_of == rule.set) rule.classes.push_back(static_cast<int>(q));
    rule.class_seed = static_cast<std::uint64_t>(named.strength_seed);
    if (const auto l = n["list"]) {
      if (n["pairs"] || n["groups"] || n["gap"])
        in.fail(n, key, "'list' cannot be combined with pairs, groups or gap");
      in.expect_list(l, key + ".list");
      rule.pairs = PoreSpringRule::Pairs::List;
      for (std::size_t q = 0; q < l.size(); ++q) {
        const std::string pk = key + ".list[" + std::to_string(q) + "]";
        if (!l[q].IsSequence() || l[q].size() != 2) in.fail(l[q], pk, "must be [id, id]");
        rule.list.emplace_back(in.integer(l[q][0], pk), in.integer(l[q][1], pk));
      }
    } else {
      const std::string pairs = n["pairs"] ? in.text(n["pairs"], key + ".pairs") : "same_cde";
      if (pairs == "same_cde")
        rule.pairs = PoreSpringRule::Pairs::SameCde;
      else if (pairs == "different_cde")
        rule.pairs = PoreSpringRule::Pairs::DifferentCde;
      else if (pairs == "any")
        rule.pairs = PoreSpringRule::Pairs::Any;
      else
        in.fail(n["pairs"], key + ".pairs", "must be same_cde, different_cde or any");
      rule.gap = in.non_negative_or(n, key, "gap", 0);
      if (const auto g = n["groups"]) {
        if (!g.IsSequence() || g.size() < 1 || g.size() > 2)
          in.fail(g, key + ".groups", "must be a list of one or two group names");
        rule.group_a = group_ref(g[0], key + ".groups[0]");
        rule.group_b = g.size() == 2 ? group_ref(g[1], key + ".groups[1]") : rule.group_a;
      }
      // Touching within round-off counts as touching.
      rule.gap += 1e-9 * min_radius();
    }
    scene.pore_spring_rules.push_back(rule);
  });
}

template <int D>
void SceneBuilder<D>::read_loads() {
  each_item("loads", [&](const YAML::Node& n, const std::string& key) {
    in.only_keys(n, key, {"group", "acceleration", "from", "until"});
    Load<D> load;
    if (!n["group"]) in.fail(n, key + ".group", "is required");
    load.group = group_ref(n["group"], key + ".group");
    if (!n["acceleration"]) in.fail(n, key + ".acceleration", "is required");
    load.acceleration = in.template vec<D>(n["acceleration"], key + ".acceleration");
    load.t0 = in.non_negative_or(n, key, "from", 0);
    if (n["until"]) {
      load.t1 = in.number(n["until"], key + ".until");
      if (load.t1 <= load.t0) in.fail(n["until"], key + ".until", "must be later than 'from'");
    }
    scene.loads.push_back(load);
  });
}

template <int D>
void SceneBuilder<D>::read_gravity_and_damping() {
  if (const auto g = root_["gravity"]) {
    in.only_keys(g, "gravity", {"vector", "magnitude", "slope_deg"});
    if (g["vector"]) {
      if (g["magnitude"] || g["slope_deg"])
        in.fail(g, "gravity", "give either 'vector' or 'magnitude' with 'slope_deg'");
      scene.gravity = in.template vec<D>(g["vector"], "gravity.vector");
    } else {
      // A level model under gravity tilted by the slope angle: downslope is +x; up is
      // +y in 2-D and +z in 3-D.
      const double mag = in.non_negative_or(g, "gravity", "magnitude", 9.81);
      const double slope = in.number_or(g, "gravity", "slope_deg", 0);
      if (slope < -90 || slope > 90)
        in.fail(g["slope_deg"], "gravity.slope_deg", "must be in [-90, 90]");
      const double a = slope * std::numbers::pi / 180;
      scene.gravity = Vec<D>::Zero();
      scene.gravity[0] = mag * std::sin(a);
      scene.gravity[D - 1] = -mag * std::cos(a);
    }
  }
  if (const auto d = root_["damping"]) {
    in.only_keys(d, "damping", {"translational", "rotational"});
    scene.damping_translational = in.non_negative_or(d, "damping", "translational", 0);
    scene.damping_rotational = in.non_negative_or(d, "damping", "rotational", 0);
  }
}

template <int D>
void SceneBuilder<D>::read_perturbation() {
  const YAML::Node p = root_["perturb"];
  if (!p) return;
  in.only_keys(p, "perturb", {"seed", "amplitude"});
  if (const auto seed = p["seed"]) {
    const auto v = in.integer(seed, "perturb.seed");
    if (v < 0) in.fail(seed, "perturb.seed", "must be an integer >= 0");
    scene.perturb.seed = static_cast<std::uint64_t>(v);
  }
  scene.perturb.amplitude = in.non_negative_or(p, "perturb", "amplitude", 0);
  if (scene.perturb.amplitude >= 0.5)
    in.fail(p["amplitude"], "perturb.amplitude",
            "must be below 0.5 (a fraction of each element's radius)");
}

template <int D>
void SceneBuilder<D>::read_numerics() {
  const YAML::Node t = root_["time"];
  if (!t) in.fail(root_, "time", "is required (time.dt and time.end)");
  in.only_keys(t, "time", {"dt", "end", "safety", "force_dt", "dashpots", "stop_at_rest"});
  scene.dt = in.positive(t, "time", "dt");
  scene.dt_origin = in.origin(t["dt"]);
  scene.t_end = in.positive(t, "time", "end");
  if (scene.t_end / scene.dt > 1e12) in.fail(t["end"], "time.end", "more than 1e12 steps");
  if (scene.dt > scene.t_end) {
    std::ostringstream msg;
    msg << "time.end = " << scene.t_end << " s is shorter than one step (time.dt = " << scene.dt
        << " s)";
    in.fail(t["end"], "time.end", msg.str());
  }
  if (t["safety"]) scene.dt_safety = in.positive(t, "time", "safety");
  scene.force_dt = in.boolean(t, "time", "force_dt", false);
  if (const auto d = t["dashpots"]) {
    const std::string scheme = in.text(d, "time.dashpots");
    if (scheme == "half_step")
      scene.dashpots = Scene<D>::DashpotScheme::HalfStep;
    else if (scheme == "second_order" && D == 3)
      in.fail(d, "time.dashpots", "'second_order' is 2-D only; 3-D runs 'half_step'");
    else if (scheme == "second_order")
      scene.dashpots = Scene<D>::DashpotScheme::SecondOrder;
    else
      in.fail(d, "time.dashpots", "must be 'half_step' or 'second_order' (got '" + scheme + "')");
  }

  if (const auto r = t["stop_at_rest"]) {
    in.only_keys(r, "time.stop_at_rest", {"speed", "fraction", "after"});
    auto& stop = scene.stop_at_rest;
    stop.on = true;
    stop.speed = in.positive(r, "time.stop_at_rest", "speed");
    stop.fraction = in.positive(r, "time.stop_at_rest", "fraction");
    if (stop.fraction > 1)
      in.fail(r["fraction"], "time.stop_at_rest.fraction", "must be in (0, 1]");
    stop.after = in.non_negative_or(r, "time.stop_at_rest", "after", 0);
  }

  scene.series_interval = scene.t_end / 100;
  scene.frame_interval = scene.t_end / 10;
  if (const auto o = root_["output"]) {
    in.only_keys(o, "output",
                 {"series_interval", "frame_interval", "vtk", "vtk_format", "vtk_contacts",
                  "tables", "contacts"});
    scene.vtk = in.boolean(o, "output", "vtk", false);
    scene.vtk_contacts = in.boolean(o, "output", "vtk_contacts", true);
    if (const auto f = o["vtk_format"]) {
      const std::string format = in.text(f, "output.vtk_format");
      if (format != "binary" && format != "ascii")
        in.fail(f, "output.vtk_format", "is '" + format + "'; expected binary or ascii");
      scene.vtk_binary = format == "binary";
    }
    if (const auto f = o["tables"]) {
      const std::string format = in.text(f, "output.tables");
      if (format != "csv" && format != "hdf5")
        in.fail(f, "output.tables", "is '" + format + "'; expected csv or hdf5");
      scene.tables_hdf5 = format == "hdf5";
    }
    scene.contacts = in.boolean(o, "output", "contacts", false);
    if (o["series_interval"]) scene.series_interval = in.positive(o, "output", "series_interval");
    if (o["frame_interval"]) scene.frame_interval = in.positive(o, "output", "frame_interval");
  }
  if (const auto nb = root_["neighbor"]) {
    in.only_keys(nb, "neighbor", {"skin"});
    scene.skin = in.positive(nb, "neighbor", "skin");
  } else {
    scene.skin = automatic_skin(scene);
  }
  if (const auto s = root_["stability"]) {
    in.only_keys(s, "stability",
                 {"energy_growth", "overlap_tolerance", "max_overlap", "check_every"});
    scene.max_overlap = in.number_or(s, "stability", "max_overlap", scene.max_overlap);
    if (scene.max_overlap <= 0 || scene.max_overlap > 1)
      in.fail(s["max_overlap"], "stability.max_overlap", "must be in (0, 1]");
    scene.energy_growth = in.number_or(s, "stability", "energy_growth", scene.energy_growth);
    if (scene.energy_growth <= 0)
      in.fail(s["energy_growth"], "stability.energy_growth", "must be > 0");
    scene.overlap_tolerance =
        in.non_negative_or(s, "stability", "overlap_tolerance", scene.overlap_tolerance);
    if (const auto c = s["check_every"]) {
      const auto every = in.integer(c, "stability.check_every");
      if (every < 1 || every > 1000000)
        in.fail(c, "stability.check_every", "must be an integer in [1, 1000000]");
      scene.check_every = static_cast<int>(every);
    }
  }
}

template <int D>
void SceneBuilder<D>::check_overlaps() {
  const auto state = make_state<D>(scene);
  for (const auto& [i, j] : pairs_within(state, 0.0)) {
    const auto& a = scene.elements[i];
    const auto& b = scene.elements[j];
    const double d = (state.x[j] - state.x[i]).norm();  // where the run starts (perturbed)
    const double overlap = a.r + b.r - d;
    if (overlap > scene.overlap_tolerance * std::min(a.r, b.r)) {
      std::ostringstream msg;
      msg << "elements " << a.id << " and " << b.id << " overlap by " << overlap
          << " m at the start (more than stability.overlap_tolerance = " << scene.overlap_tolerance
          << " of the smaller radius)";
      in.fail(b.mark, "elements", msg.str());
    }
  }
  // Planar walls are held to the same tolerance; a wall element never touches one.
  for (std::size_t w = 0; w < scene.planar_walls.size(); ++w) {
    const auto& wall = scene.planar_walls[w];
    for (std::size_t i = 0; i < scene.elements.size(); ++i) {
      const auto& e = scene.elements[i];
      if (e.wall) continue;
      const Vec<D>& x = state.x[i];
      const double d = wall_distance(wall, x);
      const double overlap = e.r - d;
      if (overlap > scene.overlap_tolerance * e.r) {
        std::ostringstream msg;
        msg << "element " << e.id << " overlaps planar_walls[" << w << "] by " << overlap
            << " m at the start (more than stability.overlap_tolerance = "
            << scene.overlap_tolerance << " of its radius)";
        in.fail(wall.mark, "planar_walls[" + std::to_string(w) + "]", msg.str());
      }
    }
  }
}

template class SceneBuilder<2>;
template class SceneBuilder<3>;

}  // namespace edem
