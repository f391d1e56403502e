#include "scene/reader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <numeric>
#include <optional>
#include <sstream>
#include <unordered_set>

#include "core/errors.hpp"
#include "core/grid.hpp"
#include "core/output.hpp"
#include "core/state.hpp"
#include "model/critical_step.hpp"
#include "model/planar_wall.hpp"
#include "model/setup.hpp"
#include "scene/generators.hpp"

namespace edem {

namespace {

SourceMark mark_of(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  if (m.is_null()) return {};
  return {m.line + 1, m.column + 1};
}

// The nodes a --set put into the tree, with the argument that did: an error in one of
// them is located at that argument, not at a line of the scene file.
struct OverrideOrigin {
  YAML::Node node;
  std::string argument;
};

// Reads typed values out of the tree; every failure names file, line, column and key.
class Reader {
 public:
  explicit Reader(std::string file, std::vector<OverrideOrigin> origins = {})
      : file_(std::move(file)), origins_(std::move(origins)) {}
  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const YAML::Node& n, const std::string& key,
                         const std::string& msg) const {
    for (const auto& o : origins_)
      if (o.node.is(n)) throw ConfigError("--set " + o.argument, {}, key, msg);
    throw ConfigError(file_, mark_of(n), key, msg);
  }
  [[noreturn]] void fail(SourceMark m, const std::string& key, const std::string& msg) const {
    throw ConfigError(file_, m, key, msg);
  }

  void expect_map(const YAML::Node& n, const std::string& key) const {
    if (!n.IsMap()) fail(n, key, "must be a mapping");
  }
  void expect_list(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence()) fail(n, key, "must be a list");
  }
  // Unknown keys are errors: a typo must not silently fall back to a default.
  void only_keys(const YAML::Node& map, const std::string& key,
                 std::initializer_list<const char*> allowed) const {
    only_keys(map, key, std::vector<const char*>(allowed));
  }
  void only_keys(const YAML::Node& map, const std::string& key,
                 const std::vector<const char*>& allowed) const {
    expect_map(map, key);
    for (const auto& kv : map) {
      const std::string k = kv.first.as<std::string>();
      if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return k == a; })) {
        std::string list;
        for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
        fail(kv.first, join(key, k), "unknown key (expected one of: " + list + ")");
      }
    }
  }
  static std::string join(const std::string& a, const std::string& b) {
    return a.empty() ? b : a + "." + b;
  }

  double number(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "must be a number");
    double v;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, key, "must be a number (got '" + n.Scalar() + "')");
    }
    if (!std::isfinite(v)) fail(n, key, "must be finite (got '" + n.Scalar() + "')");
    return v;
  }
  double number(const YAML::Node& map, const std::string& parent, const char* k) const {
    const YAML::Node n = map[k];
    if (!n) fail(map, join(parent, k), "is required");
    return number(n, join(parent, k));
  }
  double number_or(const YAML::Node& map, const std::string& parent, const char* k,
                   double fallback) const {
    const YAML::Node n = map[k];
    return n ? number(n, join(parent, k)) : fallback;
  }
  double positive(const YAML::Node& map, const std::string& parent, const char* k) const {
    const double v = number(map, parent, k);
    if (v <= 0) fail(map[k], join(parent, k), "must be > 0 (got " + map[k].Scalar() + ")");
    return v;
  }
  double non_negative_or(const YAML::Node& map, const std::string& parent, const char* k,
                         double fallback) const {
    const double v = number_or(map, parent, k, fallback);
    if (v < 0) fail(map[k], join(parent, k), "must be >= 0 (got " + map[k].Scalar() + ")");
    return v;
  }
  std::int64_t integer(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "must be an integer");
    try {
      return n.as<std::int64_t>();
    } catch (const YAML::Exception&) {
      fail(n, key, "must be an integer (got '" + n.Scalar() + "')");
    }
  }
  bool boolean(const YAML::Node& map, const std::string& parent, const char* k,
               bool fallback) const {
    const YAML::Node n = map[k];
    if (!n) return fallback;
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(n, join(parent, k), "must be true or false (got '" + n.Scalar() + "')");
    }
  }
  std::string text(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "must be a string");
    return n.Scalar();
  }
  Eigen::Vector2d vec2(const YAML::Node& n, const std::string& key) const { return vec<2>(n, key); }
  // A point or vector of the scene's dimension; a 2-vector in a 3-D scene (or the other
  // way round) names the dimension.
  template <int D>
  Vec<D> vec(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence() || n.size() != D)
      fail(n, key,
           D == 2 ? "must be a list of 2 numbers [x, y] (this is a 2-D scene)"
                  : "must be a list of 3 numbers [x, y, z] (this is a 3-D scene, dimension: 3)");
    Vec<D> v;
    for (int k = 0; k < D; ++k) v[k] = number(n[k], key + "[" + std::to_string(k) + "]");
    return v;
  }

 private:
  std::string file_;
  std::vector<OverrideOrigin> origins_;
};

// The keys of a mapping, for messages ("a, b, c").
std::string key_list(const YAML::Node& map) {
  std::string list;
  if (map.IsMap())
    for (const auto& kv : map) list += (list.empty() ? "" : ", ") + kv.first.as<std::string>();
  return list.empty() ? "none" : list;
}

// Apply "a.b.0.c=value" to the tree; missing map keys are created (validation then
// rejects the unknown ones), list indices must exist. A name under materials or
// pore_spring_sets must exist unless the whole entry is given: a misspelt name would
// otherwise become a new, incomplete entry. The value's nodes are recorded in `origins`.
void apply_override(YAML::Node root, const std::string& item, const std::string& file,
                    std::vector<OverrideOrigin>& origins) {
  const auto eq = item.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set " + item, {}, "", "expected key.path=value");
  const std::string path = item.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(item.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw ConfigError("--set " + item, {}, path, "value is not valid YAML: " + e.msg);
  }
  // Where in the scene file the path went wrong.
  auto at = [&](const YAML::Node& n) {
    const auto m = mark_of(n);
    return m.line
               ? " (" + file + ":" + std::to_string(m.line) + ":" + std::to_string(m.column) + ")"
               : std::string();
  };
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  // The value and everything in it came from this argument.
  std::vector<YAML::Node> todo{value};
  while (!todo.empty()) {
    const YAML::Node n = todo.back();
    todo.pop_back();
    origins.push_back({n, item});
    if (n.IsSequence())
      for (const auto& v : n) todo.push_back(v);
    if (n.IsMap())
      for (const auto& kv : n) todo.push_back(kv.first), todo.push_back(kv.second);
  }
  if (parts.size() > 2 && (parts[0] == "materials" || parts[0] == "pore_spring_sets") &&
      root[parts[0]] && root[parts[0]].IsMap() && !root[parts[0]][parts[1]])
    throw ConfigError("--set " + item, {}, parts[0] + "." + parts[1],
                      "no " + parts[0] + " entry named '" + parts[1] +
                          "' (there are: " + key_list(root[parts[0]]) + ")");
  YAML::Node cur = root;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const std::string& p = parts[k];
    const bool last = k + 1 == parts.size();
    if (p.empty()) throw ConfigError("--set " + item, {}, path, "empty key in path");
    if (cur.IsSequence()) {
      std::size_t idx = 0;
      try {
        std::size_t used = 0;
        idx = std::stoul(p, &used);
        if (used != p.size()) throw std::invalid_argument(p);
      } catch (const std::exception&) {
        throw ConfigError("--set " + item, {}, path, "'" + p + "' is not a list index" + at(cur));
      }
      if (idx >= cur.size())
        throw ConfigError("--set " + item, {}, path,
                          "index " + p + " is past the end of the list" + at(cur));
      if (last) {
        cur[idx] = value;
        return;
      }
      YAML::Node next = cur[idx];
      cur.reset(next);
    } else {
      if (!cur.IsMap() && !cur.IsNull())
        throw ConfigError("--set " + item, {}, path,
                          "'" + p + "' is not inside a mapping" + at(cur));
      const bool created = !cur[p];
      if (last)
        cur[p] = value;
      else if (created)
        cur[p] = YAML::Node(YAML::NodeType::Map);
      // A key this argument made is located at it too (an unknown key, say).
      if (created)
        for (const auto& kv : cur)
          if (kv.first.Scalar() == p) origins.push_back({kv.first, item});
      if (last) return;
      YAML::Node next = cur[p];
      cur.reset(next);
    }
  }
}

template <class T>
int index_by_name(const std::vector<T>& items, const std::string& name) {
  for (std::size_t k = 0; k < items.size(); ++k)
    if (items[k].name == name) return static_cast<int>(k);
  return -1;
}

template <int D>
class SceneBuilder {
 public:
  SceneBuilder(const YAML::Node& root, const std::string& file, const SceneLimits& limits,
               std::vector<OverrideOrigin> origins = {})
      : root_(root), in_(file, std::move(origins)), limits_(limits) {
    scene_.source = file;
  }

  Scene<D> build() {
    in_.only_keys(root_, "",
                  {"description", "dimension", "time", "output", "gravity", "damping", "materials",
                   "pore_spring_sets", "elements", "generators", "planar_walls", "pore_springs",
                   "loads", "neighbor", "stability", "perturb"});
    const YAML::Node d = root_["dimension"];
    const auto dim = d ? in_.integer(d, "dimension") : 2;
    if (dim != 2 && dim != 3) in_.fail(d, "dimension", "must be 2 or 3");
    if (dim != D)
      in_.fail(
          d ? d : root_, "dimension",
          "is " + std::to_string(dim) + ", but a " + std::to_string(D) + "-D scene was asked for");
    if (const auto d = root_["description"]) in_.text(d, "description");
    read_materials();
    read_pore_spring_sets();
    read_elements();
    read_generators();
    if (scene_.elements.empty()) in_.fail(root_, "elements", "the scene has no elements");
    check_elements();
    read_planar_walls();
    read_pore_spring_rules();
    read_loads();
    read_gravity_and_damping();
    read_perturbation();
    read_numerics();
    check_overlaps();
    check_time_step();
    return std::move(scene_);
  }

 private:
  // Call f(item, key) for each item of the top-level list `name` (absent: nothing).
  template <class F>
  void each_item(const char* name, F f) {
    const YAML::Node list = root_[name];
    if (!list) return;
    in_.expect_list(list, name);
    for (std::size_t k = 0; k < list.size(); ++k)
      f(list[k], std::string(name) + "[" + std::to_string(k) + "]");
  }

  int material_ref(const YAML::Node& map, const std::string& parent) {
    const YAML::Node n = map["material"];
    if (!n) in_.fail(map, Reader::join(parent, "material"), "is required");
    const std::string name = in_.text(n, Reader::join(parent, "material"));
    const int k = index_by_name(scene_.materials, name);
    if (k < 0) in_.fail(n, Reader::join(parent, "material"), "no material named '" + name + "'");
    return k;
  }
  int group_def(const YAML::Node& map, const std::string& parent) {
    const YAML::Node n = map["group"];
    if (!n) return -1;
    const std::string name = in_.text(n, Reader::join(parent, "group"));
    const auto it = std::find(scene_.groups.begin(), scene_.groups.end(), name);
    if (it != scene_.groups.end()) return static_cast<int>(it - scene_.groups.begin());
    scene_.groups.push_back(name);
    return static_cast<int>(scene_.groups.size()) - 1;
  }
  int group_ref(const YAML::Node& n, const std::string& key) {
    const std::string name = in_.text(n, key);
    const auto it = std::find(scene_.groups.begin(), scene_.groups.end(), name);
    if (it == scene_.groups.end())
      in_.fail(n, key, "no element is in a group named '" + name + "'");
    return static_cast<int>(it - scene_.groups.begin());
  }

  // One parameter set's coefficients, by its key table (scene.hpp).
  template <class T, std::size_t N>
  void read_parameters(const YAML::Node& n, const std::string& key,
                       const std::array<ParameterKey<T>, N>& keys, T& out) {
    std::vector<const char*> allowed;
    for (const auto& k : keys)
      if (k.dimensions & (1 << D)) allowed.push_back(k.name);
    in_.only_keys(n, key, allowed);
    using Kind = typename ParameterKey<T>::Kind;
    for (const auto& k : keys) {
      if (!(k.dimensions & (1 << D))) continue;
      const YAML::Node v = n[k.name];
      const std::string where = key + "." + k.name;
      if (!v) {
        if (k.required) in_.fail(n, where, "is required");
        continue;
      }
      if (k.kind == Kind::Flag) {
        out.*k.flag = in_.boolean(n, key, k.name, out.*k.flag);
      } else if (k.kind == Kind::NumberOrAuto) {
        // A number (0: a bond without that moment) or `auto`.
        if (v.IsScalar() && v.Scalar() == "auto") continue;
        double x = 0;
        if (!v.IsScalar() || !YAML::convert<double>::decode(v, x) || !std::isfinite(x) || x < 0)
          in_.fail(v, where, std::string("must be a number >= 0 (") + k.unit + ") or auto");
        out.*k.flag = false;
        out.*k.number = x;
      } else {
        const double x = in_.number(v, where);
        if (k.above_min ? !(x > k.min) : !(x >= k.min))
          in_.fail(v, where,
                   std::string("must be ") + (k.above_min ? "> " : ">= ") + num(k.min) + " (" +
                       (k.why ? std::string(k.why) : "got " + v.Scalar()) + ")");
        out.*k.number = x;
      }
    }
  }

  void read_materials() {
    const YAML::Node m = root_["materials"];
    if (!m) in_.fail(root_, "materials", "is required (at least one parameter set)");
    in_.expect_map(m, "materials");
    if (m.size() == 0) in_.fail(m, "materials", "must name at least one parameter set");
    for (const auto& kv : m) {
      Material mat;
      mat.name = kv.first.as<std::string>();
      read_parameters(kv.second, "materials." + mat.name, kMaterialKeys, mat);
      scene_.materials.push_back(mat);
    }
  }

  void read_pore_spring_sets() {
    const YAML::Node m = root_["pore_spring_sets"];
    if (!m) return;
    in_.expect_map(m, "pore_spring_sets");
    for (const auto& kv : m) {
      PoreSpringSet p;
      p.name = kv.first.as<std::string>();
      read_parameters(kv.second, "pore_spring_sets." + p.name, kPoreSpringSetKeys, p);
      scene_.pore_spring_sets.push_back(p);
    }
  }

  ElementTemplateOf<D> element_template(const YAML::Node& n, const std::string& key) {
    const double r = in_.positive(n, key, "r");  // first, so that its error is the first
    ElementTemplateOf<D> t = element_template_without_r(n, key);
    t.r = r;
    return t;
  }

  void read_elements() {
    each_item("elements", [&](const YAML::Node& n, const std::string& key) {
      in_.only_keys(n, key, {"id", "x", "r", "material", "group", "cde", "wall", "v", "omega"});
      ElementSpec<D> e;
      if (!n["id"]) in_.fail(n, key + ".id", "is required");
      e.id = in_.integer(n["id"], key + ".id");
      if (!n["x"]) in_.fail(n, key + ".x", "is required");
      e.x = in_.template vec<D>(n["x"], key + ".x");
      const ElementTemplateOf<D> t = element_template(n, key);
      e.r = t.r;
      e.material = t.material;
      e.group = t.group;
      e.wall = t.wall;
      e.v = t.v;
      if constexpr (D == 2)
        e.omega = in_.number_or(n, key, "omega", 0);
      else if (n["omega"])
        e.omega = in_.template vec<3>(n["omega"], key + ".omega");
      if (n["cde"]) {
        e.cde = static_cast<int>(in_.integer(n["cde"], key + ".cde"));
        if (e.cde < 0) in_.fail(n["cde"], key + ".cde", "must be >= 0");
        next_cde_ = std::max(next_cde_, e.cde + 1);
      }
      e.mark = mark_of(n);
      next_id_ = std::max(next_id_, e.id + 1);
      scene_.elements.push_back(e);
    });
  }

  void read_generators() {
    if constexpr (D == 3) {
      each_item("generators", [&](const YAML::Node& item, const std::string& key) {
        in_.only_keys(
            item, key,
            {"lattice", "element_line", "element_plane", "polyhedron", "irregular_blocks"});
        if (item.size() != 1) in_.fail(item, key, "must name exactly one generator");
        if (const auto n = item["lattice"]) lattice3(n, key + ".lattice");
        if (const auto n = item["element_line"]) line(n, key + ".element_line");
        if (const auto n = item["element_plane"]) plane(n, key + ".element_plane");
        if (const auto n = item["polyhedron"]) polyhedron(n, key + ".polyhedron");
        if (const auto n = item["irregular_blocks"]) irregular3(n, key + ".irregular_blocks");
      });
    } else {
      read_generators_2d();
    }
  }

  void read_generators_2d() {
    each_item("generators", [&](const YAML::Node& item, const std::string& key) {
      in_.only_keys(item, key,
                    {"lattice", "element_line", "element_polyline", "hollow_square", "polygon",
                     "assembly", "irregular_blocks", "random_packing"});
      if (item.size() != 1) in_.fail(item, key, "must name exactly one generator");
      if (const auto n = item["lattice"]) lattice(n, key + ".lattice");
      if (const auto n = item["element_line"]) line(n, key + ".element_line");
      if (const auto n = item["element_polyline"]) polyline(n, key + ".element_polyline");
      if (const auto n = item["hollow_square"]) hollow(n, key + ".hollow_square");
      if (const auto n = item["polygon"]) polygon(n, key + ".polygon");
      if (const auto n = item["assembly"]) assembly(n, key + ".assembly");
      if (const auto n = item["irregular_blocks"]) irregular(n, key + ".irregular_blocks");
      if (const auto n = item["random_packing"]) random(n, key + ".random_packing");
    });
  }

  // A generator's `cde`: true (a new CDE), false (independent elements) or an integer
  // label shared with other elements.
  int cde_of(const YAML::Node& n, const std::string& key) {
    const YAML::Node c = n["cde"];
    if (!c) return -1;
    bool flag;
    if (YAML::convert<bool>::decode(c, flag)) return flag ? next_cde_++ : -1;
    const auto label = in_.integer(c, key + ".cde");
    if (label < 0) in_.fail(c, key + ".cde", "must be true, false or a label >= 0");
    next_cde_ = std::max(next_cde_, static_cast<int>(label) + 1);
    return static_cast<int>(label);
  }

  std::int64_t first_id(const YAML::Node& n, const std::string& key) {
    return n["first_id"] ? in_.integer(n["first_id"], key + ".first_id") : next_id_;
  }
  // Refuse a generator before it builds more elements than the scene may hold.
  void budget(const YAML::Node& n, const std::string& key, double count) {
    const double room =
        static_cast<double>(limits_.max_elements) - static_cast<double>(scene_.elements.size());
    if (!(count <= room))
      in_.fail(n, key,
               "would make the scene more than " + std::to_string(limits_.max_elements) +
                   " elements (about " + num(std::round(count)) + " more)");
  }
  void append(std::vector<ElementSpec<D>> made) {
    for (const auto& e : made) next_id_ = std::max(next_id_, e.id + 1);
    scene_.elements.insert(scene_.elements.end(), made.begin(), made.end());
  }

  void lattice(const YAML::Node& n, const std::string& key) {
    in_.only_keys(n, key,
                  {"origin", "nx", "ny", "r", "spacing", "pattern", "material", "group", "cde",
                   "wall", "v", "first_id"});
    ElementTemplate t = element_template(n, key);
    t.cde = cde_of(n, key);
    if (!n["origin"]) in_.fail(n, key + ".origin", "is required");
    const Eigen::Vector2d origin = in_.vec2(n["origin"], key + ".origin");
    auto count = [&](const char* k) {
      if (!n[k]) in_.fail(n, key + "." + k, "is required");
      const auto v = in_.integer(n[k], key + "." + k);
      if (v < 1 || v > 100000000) in_.fail(n[k], key + "." + k, "must be between 1 and 1e8");
      return static_cast<int>(v);
    };
    const int nx = count("nx"), ny = count("ny");
    budget(n, key, static_cast<double>(nx) * ny);
    const double spacing = n["spacing"] ? in_.positive(n, key, "spacing") : 2 * t.r;
    bool hex = false;
    if (const auto p = n["pattern"]) {
      const std::string s = in_.text(p, key + ".pattern");
      if (s != "square" && s != "hexagonal")
        in_.fail(p, key + ".pattern", "must be 'square' or 'hexagonal' (got '" + s + "')");
      hex = s == "hexagonal";
    }
    append(rectangle_lattice(origin, nx, ny, spacing, hex, t, first_id(n, key)));
  }

  void line(const YAML::Node& n, const std::string& key) {
    in_.only_keys(n, key,
                  {"from", "to", "r", "spacing", "material", "group", "cde", "wall", "first_id"});
    ElementTemplateOf<D> t = element_template(n, key);
    t.wall = in_.boolean(n, key, "wall", true);
    t.cde = cde_of(n, key);
    if (!n["from"] || !n["to"]) in_.fail(n, key, "'from' and 'to' are required");
    const Vec<D> a = in_.template vec<D>(n["from"], key + ".from"),
                 b = in_.template vec<D>(n["to"], key + ".to");
    if ((b - a).norm() == 0) in_.fail(n, key, "'from' and 'to' are the same point");
    const double spacing = n["spacing"] ? in_.positive(n, key, "spacing") : 2 * t.r;
    budget(n, key, (b - a).norm() / spacing + 1);
    append(element_line<D>(a, b, spacing, t, first_id(n, key)));
  }

  int count(const YAML::Node& n, const std::string& key, const char* k, int lo, int hi,
            std::optional<int> fallback = std::nullopt) {
    if (!n[k]) {
      if (fallback) return *fallback;
      in_.fail(n, key + "." + k, "is required");
    }
    const auto v = in_.integer(n[k], key + "." + k);
    if (v < lo || v > hi)
      in_.fail(n[k], key + "." + k,
               "must be between " + std::to_string(lo) + " and " + std::to_string(hi));
    return static_cast<int>(v);
  }
  std::vector<Eigen::Vector2d> points(const YAML::Node& n, const std::string& key,
                                      std::size_t min) {
    if (!n) in_.fail(n, key, "is required");
    if (!n.IsSequence() || n.size() < min)
      in_.fail(n, key, "must be a list of at least " + std::to_string(min) + " points [x, y]");
    std::vector<Eigen::Vector2d> out;
    for (std::size_t k = 0; k < n.size(); ++k)
      out.push_back(in_.vec2(n[k], key + "[" + std::to_string(k) + "]"));
    return out;
  }
  // Shift a generator's local CDE labels (0, 1, ...) past every label used so far.
  void append_cdes(std::vector<ElementSpec<D>> made) {
    int top = -1;
    for (auto& e : made)
      if (e.cde >= 0) top = std::max(top, e.cde), e.cde += next_cde_;
    next_cde_ += top + 1;
    append(std::move(made));
  }

  void polyline(const YAML::Node& n, const std::string& key) {
    in_.only_keys(n, key, {"points", "r", "spacing", "material", "group", "wall", "first_id"});
    ElementTemplate t = element_template(n, key);
    t.wall = in_.boolean(n, key, "wall", true);
    const auto pts = points(n["points"], key + ".points", 2);
    const double spacing = n["spacing"] ? in_.positive(n, key, "spacing") : 2 * t.r;
    double length = 0;
    for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
      if ((pts[k + 1] - pts[k]).norm() == 0)
        in_.fail(n["points"], key + ".points", "repeats a point");
      length += (pts[k + 1] - pts[k]).norm();
    }
    budget(n, key, length / spacing + static_cast<double>(pts.size()));
    append(element_polyline(pts, spacing, t, first_id(n, key)));
  }

  void hollow(const YAML::Node& n, const std::string& key) {
    in_.only_keys(n, key, {"origin", "n", "r", "spacing", "material", "group", "v", "first_id"});
    ElementTemplate t = element_template(n, key);
    t.cde = next_cde_++;
    if (!n["origin"]) in_.fail(n, key + ".origin", "is required");
    const int side = count(n, key, "n", 2, 10000, 3);
    budget(n, key, 4.0 * side);
    const double spacing = n["spacing"] ? in_.positive(n, key, "spacing") : 2 * t.r;
    append(
        hollow_square(in_.vec2(n["origin"], key + ".origin"), side, spacing, t, first_id(n, key)));
  }

  // `radii`: a list of radii, largest first (polygon, polyhedron).
  std::vector<double> decreasing_radii(const YAML::Node& n, const std::string& key) {
    if (!n["radii"] || !n["radii"].IsSequence() || n["radii"].size() == 0)
      in_.fail(n, key + ".radii", "must be a list of radii, largest first");
    std::vector<double> radii;
    for (std::size_t k = 0; k < n["radii"].size(); ++k) {
      const std::string rk = key + ".radii[" + std::to_string(k) + "]";
      radii.push_back(in_.number(n["radii"][k], rk));
      if (radii.back() <= 0) in_.fail(n["radii"][k], rk, "must be > 0");
      if (k > 0 && radii[k] >= radii[k - 1]) in_.fail(n["radii"][k], rk, "radii must decrease");
    }
    return radii;
  }

  // ---- 3-D generators ----
  SphereLattice sphere_pattern(const YAML::Node& n, const std::string& key, SphereLattice dflt) {
    const auto p = n["pattern"];
    if (!p) return dflt;
    const std::string s = in_.text(p, key + ".pattern");
    if (s == "simple_cubic") return SphereLattice::SimpleCubic;
    if (s == "fcc") return SphereLattice::Fcc;
    if (s == "hcp") return SphereLattice::Hcp;
    in_.fail(p, key + ".pattern", "must be 'simple_cubic', 'fcc' or 'hcp' (got '" + s + "')");
  }

  void lattice3(const YAML::Node& n, const std::string& key) {
    in_.only_keys(n, key,
                  {"origin", "nx", "ny", "nz", "r", "spacing", "pattern", "material", "group",
                   "cde", "wall", "v", "first_id"});
    ElementTemplateOf<3> t = element_template(n, key);
    t.cde = cde_of(n, key);
    if (!n["origin"]) in_.fail(n, key + ".origin", "is required");
    const Vec<3> origin = in_.template vec<3>(n["origin"], key + ".origin");
    const int nx = count(n, key, "nx", 1, 1000000), ny = count(n, key, "ny", 1, 1000000),
              nz = count(n, key, "nz", 1, 1000000);
    budget(n, key, static_cast<double>(nx) * ny * nz);
    const double spacing = n["spacing"] ? in_.positive(n, key, "spacing") : 2 * t.r;
    append(sphere_lattice(origin, nx, ny, nz, spacing,
                          sphere_pattern(n, key, SphereLattice::SimpleCubic), t, first_id(n, key)));
  }

  void plane(const YAML::Node& n, const std::string& key) {
    in_.only_keys(
        n, key,
        {"origin", "edges", "r", "spacing", "material", "group", "cde", "wall", "first_id"});
    ElementTemplateOf<3> t = element_template(n, key);
    t.wall = in_.boolean(n, key, "wall", true);
    t.cde = cde_of(n, key);
    if (!n["origin"]) in_.fail(n, key + ".origin", "is required");
    const auto e = n["edges"];
    if (!e || !e.IsSequence() || e.size() != 2)
      in_.fail(e ? e : n, key + ".edges", "must be two edge vectors [[x, y, z], [x, y, z]]");
    const Vec<3> u = in_.template vec<3>(e[0], key + ".edges[0]"),
                 v = in_.template vec<3>(e[1], key + ".edges[1]");
    if (u.cross(v).norm() == 0) in_.fail(e, key + ".edges", "must not be parallel or zero");
    const double spacing = n["spacing"] ? in_.positive(n, key, "spacing") : 2 * t.r;
    budget(n, key, (u.norm() / spacing + 2) * (v.norm() / spacing + 2));
    append(element_plane(in_.template vec<3>(n["origin"], key + ".origin"), u, v, spacing, t,
                         first_id(n, key)));
  }

  void polyhedron(const YAML::Node& n, const std::string& key) {
    in_.only_keys(n, key,
                  {"vertices", "box", "radii", "bond_reach", "material", "group", "cde", "wall",
                   "v", "first_id"});
    const std::vector<double> radii = decreasing_radii(n, key);
    ElementTemplateOf<3> t = element_template_without_r(n, key);
    t.r = radii[0];
    t.cde = n["cde"] ? cde_of(n, key) : next_cde_++;
    std::vector<Vec<3>> vertices;
    if (n["box"] && n["vertices"]) in_.fail(n, key, "give 'box' or 'vertices', not both");
    if (const auto b = n["box"]) {
      if (!b.IsSequence() || b.size() != 2)
        in_.fail(b, key + ".box", "must be [[x0, y0, z0], [x1, y1, z1]]");
      const Vec<3> lo = in_.template vec<3>(b[0], key + ".box[0]"),
                   hi = in_.template vec<3>(b[1], key + ".box[1]");
      if (!(hi.array() > lo.array()).all())
        in_.fail(b, key + ".box", "must have x1 > x0, y1 > y0 and z1 > z0");
      for (int c = 0; c < 8; ++c)
        vertices.emplace_back(c & 1 ? hi.x() : lo.x(), c & 2 ? hi.y() : lo.y(),
                              c & 4 ? hi.z() : lo.z());
    } else {
      const auto v = n["vertices"];
      if (!v || !v.IsSequence() || v.size() < 4 || v.size() > 200)
        in_.fail(v ? v : n, key + ".vertices",
                 "must be a list of 4 to 200 points [x, y, z] (a convex polyhedron's corners)");
      for (std::size_t k = 0; k < v.size(); ++k)
        vertices.push_back(in_.template vec<3>(v[k], key + ".vertices[" + std::to_string(k) + "]"));
    }
    Vec<3> lo = vertices[0], hi = vertices[0];
    for (const auto& x : vertices) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
    const double rmin = radii.back();
    budget(n, key, ((hi - lo) / rmin + Vec<3>::Constant(2)).prod());
    const double reach = in_.non_negative_or(n, key, "bond_reach", 0.25 * rmin);
    std::vector<ElementSpec<3>> made;
    try {
      made = polyhedron_fill(vertices, radii, reach, t, first_id(n, key));
    } catch (const std::invalid_argument& e) {
      in_.fail(n, key, e.what());
    }
    if (made.empty())
      in_.fail(n, key, "no sphere of radius " + num(radii[0]) + " fits in the polyhedron");
    append(std::move(made));
  }

  void irregular3(const YAML::Node& n, const std::string& key) {
    in_.only_keys(n, key,
                  {"origin", "nx", "ny", "nz", "r", "spacing", "pattern", "cdes", "sizes",
                   "singles", "seed", "material", "group", "first_id"});
    const ElementTemplateOf<3> t = element_template(n, key);
    if (!n["origin"]) in_.fail(n, key + ".origin", "is required");
    const int nx = count(n, key, "nx", 1, 100000), ny = count(n, key, "ny", 1, 100000),
              nz = count(n, key, "nz", 1, 100000);
    budget(n, key, static_cast<double>(nx) * ny * nz);
    if (static_cast<double>(nx) * ny * nz > 200000)
      in_.fail(n, key, "more than 200,000 elements (the region growing is quadratic)");
    const double spacing = n["spacing"] ? in_.positive(n, key, "spacing") : 2 * t.r;
    IrregularPartition p = partition_of(n, key);
    p.rebalance = true;
    try {
      append_cdes(irregular_blocks(in_.template vec<3>(n["origin"], key + ".origin"), nx, ny, nz,
                                   spacing, sphere_pattern(n, key, SphereLattice::Fcc), p, t,
                                   first_id(n, key)));
    } catch (const std::invalid_argument& e) {
      in_.fail(n, key, e.what());
    }
  }

  IrregularPartition partition_of(const YAML::Node& n, const std::string& key) {
    IrregularPartition p;
    p.cdes = count(n, key, "cdes", 1, 1000000);
    p.singles = count(n, key, "singles", 0, 100000000, 0);
    if (const auto sz = n["sizes"]) {
      if (!sz.IsSequence() || sz.size() != 2) in_.fail(sz, key + ".sizes", "must be [min, max]");
      p.min_size = static_cast<int>(in_.integer(sz[0], key + ".sizes[0]"));
      p.max_size = static_cast<int>(in_.integer(sz[1], key + ".sizes[1]"));
    }
    p.seed = n["seed"] ? static_cast<std::uint64_t>(in_.integer(n["seed"], key + ".seed")) : 1;
    return p;
  }

  // element_template's fields but the radius (given by a generator's `radii`).
  ElementTemplateOf<D> element_template_without_r(const YAML::Node& n, const std::string& key) {
    ElementTemplateOf<D> t;
    t.material = material_ref(n, key);
    t.group = group_def(n, key);
    t.wall = in_.boolean(n, key, "wall", false);
    if (n["v"]) t.v = in_.template vec<D>(n["v"], key + ".v");
    t.mark = mark_of(n);
    return t;
  }

  void polygon(const YAML::Node& n, const std::string& key) {
    in_.only_keys(
        n, key,
        {"vertices", "radii", "bond_reach", "material", "group", "cde", "wall", "v", "first_id"});
    const std::vector<double> radii = decreasing_radii(n, key);
    ElementTemplate t = element_template_without_r(n, key);
    t.r = radii[0];
    t.cde = n["cde"] ? cde_of(n, key) : next_cde_++;
    const auto vertices = points(n["vertices"], key + ".vertices", 3);
    {
      // No more circles of the smallest radius fit than cover the bounding box.
      Eigen::Vector2d lo = vertices[0], hi = vertices[0];
      for (const auto& v : vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
      const double rmin = radii.back();
      budget(n, key, ((hi.x() - lo.x()) / rmin + 2) * ((hi.y() - lo.y()) / rmin + 2));
    }
    const double reach = in_.non_negative_or(n, key, "bond_reach", 0.25 * radii.back());
    auto made = polygon_fill(vertices, radii, reach, t, first_id(n, key));
    if (made.empty())
      in_.fail(n, key, "no circle of radius " + std::to_string(radii[0]) + " fits in the polygon");
    append(std::move(made));
  }

  BlockShape block_shape(const YAML::Node& n, const std::string& key) {
    in_.only_keys(n, key, {"shape", "nx", "ny", "n"});
    BlockShape b;
    const std::string shape = n["shape"] ? in_.text(n["shape"], key + ".shape") : "rectangle";
    if (shape == "hollow_square") {
      b.kind = BlockShape::Kind::HollowSquare;
      b.nx = count(n, key, "n", 2, 1000, 3);
    } else if (shape == "rectangle") {
      b.nx = count(n, key, "nx", 1, 1000);
      b.ny = count(n, key, "ny", 1, 1000);
    } else {
      in_.fail(n["shape"], key + ".shape", "must be 'rectangle' or 'hollow_square'");
    }
    return b;
  }

  void assembly(const YAML::Node& n, const std::string& key) {
    in_.only_keys(n, key,
                  {"pattern", "origin", "rows", "columns", "block", "r", "spacing", "block_gap",
                   "material", "group", "first_id"});
    const ElementTemplate t = element_template(n, key);
    const std::string pattern = n["pattern"] ? in_.text(n["pattern"], key + ".pattern") : "stacked";
    if (pattern != "stacked" && pattern != "running_bond")
      in_.fail(n["pattern"], key + ".pattern", "must be 'stacked' or 'running_bond'");
    if (!n["origin"]) in_.fail(n, key + ".origin", "is required");
    if (!n["block"]) in_.fail(n, key + ".block", "is required");
    const int rows = count(n, key, "rows", 1, 100000), cols = count(n, key, "columns", 1, 100000);
    const BlockShape shape = block_shape(n["block"], key + ".block");
    const double per_block = shape.kind == BlockShape::Kind::HollowSquare
                                 ? 4.0 * shape.nx
                                 : static_cast<double>(shape.nx) * shape.ny;
    budget(n, key, static_cast<double>(rows) * cols * per_block);
    const double spacing = n["spacing"] ? in_.positive(n, key, "spacing") : 2 * t.r;
    const double gap = in_.non_negative_or(n, key, "block_gap", 0);
    append_cdes(block_assembly(in_.vec2(n["origin"], key + ".origin"), rows, cols, shape, spacing,
                               gap, pattern == "running_bond", t, first_id(n, key)));
  }

  void irregular(const YAML::Node& n, const std::string& key) {
    in_.only_keys(n, key,
                  {"origin", "nx", "ny", "r", "spacing", "pattern", "cdes", "sizes", "singles",
                   "seed", "material", "group", "first_id"});
    const ElementTemplate t = element_template(n, key);
    if (!n["origin"]) in_.fail(n, key + ".origin", "is required");
    const int nx = count(n, key, "nx", 1, 100000), ny = count(n, key, "ny", 1, 100000);
    budget(n, key, static_cast<double>(nx) * ny);
    const double spacing = n["spacing"] ? in_.positive(n, key, "spacing") : 2 * t.r;
    bool hex = true;
    if (const auto pt = n["pattern"]) {
      const std::string s = in_.text(pt, key + ".pattern");
      if (s != "square" && s != "hexagonal")
        in_.fail(pt, key + ".pattern", "must be 'square' or 'hexagonal'");
      hex = s == "hexagonal";
    }
    const IrregularPartition p = partition_of(n, key);
    try {
      append_cdes(irregular_blocks(in_.vec2(n["origin"], key + ".origin"), nx, ny, spacing, hex, p,
                                   t, first_id(n, key)));
    } catch (const std::invalid_argument& e) {
      in_.fail(n, key, e.what());
    }
  }

  // A region: `box: [[x0, y0], [x1, y1]]` or `polygon: [[x, y], ...]` (3 or more points).
  std::vector<Eigen::Vector2d> region_of(const YAML::Node& n, const std::string& key) {
    if (n["box"] && n["polygon"]) in_.fail(n, key, "give 'box' or 'polygon', not both");
    if (const auto b = n["box"]) {
      const auto c = points(b, key + ".box", 2);
      if (c.size() != 2 || !(c[1].x() > c[0].x() && c[1].y() > c[0].y()))
        in_.fail(b, key + ".box", "must be [[x0, y0], [x1, y1]] with x1 > x0 and y1 > y0");
      return {c[0], {c[1].x(), c[0].y()}, c[1], {c[0].x(), c[1].y()}};
    }
    if (!n["polygon"]) in_.fail(n, key, "'box' or 'polygon' is required");
    return points(n["polygon"], key + ".polygon", 3);
  }

  // Polygons of regions from a file beside the scene: JSON (a list of polygons, each a
  // list of [x, y]; or GeoJSON-like, a FeatureCollection of Polygons, the outer ring of
  // each) or CSV (rows `region,x,y`, a region's vertices in order).
  std::vector<std::vector<Eigen::Vector2d>> region_file(const YAML::Node& f,
                                                        const std::string& key) {
    const std::filesystem::path name = in_.text(f, key);
    const auto path =
        name.is_absolute() ? name : std::filesystem::path(in_.file()).parent_path() / name;
    std::ifstream in(path);
    if (!in) in_.fail(f, key, "cannot read '" + path.string() + "'");
    std::vector<std::vector<Eigen::Vector2d>> polygons;
    auto bad = [&](const std::string& why) { in_.fail(f, key, path.string() + ": " + why); };
    if (path.extension() == ".csv") {
      std::string line;
      std::vector<std::string> order;
      std::map<std::string, std::vector<Eigen::Vector2d>> by_name;
      int row = 0;
      while (std::getline(in, line)) {
        ++row;
        if (line.empty() || line[0] == '#') continue;
        std::stringstream ss(line);
        std::string a, b, c;
        if (!std::getline(ss, a, ',') || !std::getline(ss, b, ',') || !std::getline(ss, c, ','))
          bad("row " + std::to_string(row) + ": expected region,x,y");
        double x, y;
        try {
          x = std::stod(b), y = std::stod(c);
        } catch (const std::exception&) {
          if (row == 1) continue;  // a header
          bad("row " + std::to_string(row) + ": x and y must be numbers");
        }
        if (!by_name.count(a)) order.push_back(a);
        by_name[a].emplace_back(x, y);
      }
      for (const auto& a : order) polygons.push_back(by_name[a]);
    } else {
      YAML::Node doc;
      try {
        doc = YAML::LoadFile(path.string());
      } catch (const YAML::Exception& e) {
        bad(std::string("not JSON: ") + e.what());
      }
      auto ring = [&](const YAML::Node& r) {
        std::vector<Eigen::Vector2d> poly;
        if (!r.IsSequence()) bad("a polygon must be a list of [x, y]");
        for (const auto& v : r) {
          if (!v.IsSequence() || v.size() < 2) bad("a vertex must be [x, y]");
          poly.emplace_back(v[0].as<double>(), v[1].as<double>());
        }
        // GeoJSON closes its rings by repeating the first vertex.
        if (poly.size() > 1 && poly.front() == poly.back()) poly.pop_back();
        return poly;
      };
      try {
        if (doc.IsMap() && doc["features"]) {
          for (const auto& feature : doc["features"]) {
            const auto g = feature["geometry"];
            if (!g || g["type"].as<std::string>() != "Polygon")
              bad("every feature must be a Polygon");
            polygons.push_back(ring(g["coordinates"][0]));
          }
        } else if (doc.IsSequence()) {
          for (const auto& r : doc) polygons.push_back(ring(r));
        } else {
          bad("expected a list of polygons or a FeatureCollection");
        }
      } catch (const YAML::Exception& e) {
        bad(e.what());
      }
    }
    if (polygons.empty()) bad("no polygons");
    for (std::size_t k = 0; k < polygons.size(); ++k)
      if (polygons[k].size() < 3)
        bad("polygon " + std::to_string(k) + " has fewer than 3 vertices");
    return polygons;
  }

  Regions regions_of(const YAML::Node& n, const std::string& key, double& bond_gap) {
    in_.only_keys(n, key, {"voronoi", "seed", "polygons", "file", "bond_gap"});
    Regions g;
    const int given = (n["voronoi"] ? 1 : 0) + (n["polygons"] ? 1 : 0) + (n["file"] ? 1 : 0);
    if (given != 1) in_.fail(n, key, "give exactly one of 'voronoi', 'polygons' or 'file'");
    if (n["voronoi"]) {
      g.kind = Regions::Kind::Voronoi;
      g.cells = count(n, key, "voronoi", 1, 1000000);
      g.seed = n["seed"] ? static_cast<std::uint64_t>(in_.integer(n["seed"], key + ".seed")) : 1;
    } else {
      g.kind = Regions::Kind::Polygons;
      if (n["seed"]) in_.fail(n["seed"], key + ".seed", "only with 'voronoi'");
      if (n["file"]) {
        g.polygons = region_file(n["file"], key + ".file");
      } else {
        in_.expect_list(n["polygons"], key + ".polygons");
        for (std::size_t k = 0; k < n["polygons"].size(); ++k)
          g.polygons.push_back(
              points(n["polygons"][k], key + ".polygons[" + std::to_string(k) + "]", 3));
      }
    }
    bond_gap = in_.non_negative_or(n, key, "bond_gap", bond_gap);
    return g;
  }

  // Polydisperse disks at random in a box or polygon (builders.hpp random_packing),
  // optionally cut into regions, each one CDE.
  void random(const YAML::Node& n, const std::string& key) {
    in_.only_keys(n, key,
                  {"box", "polygon", "radii", "fractions", "fraction", "seed", "tolerance",
                   "regions", "material", "group", "cde", "v", "first_id"});
    RandomPacking p;
    const auto region = region_of(n, key);
    if (!n["radii"]) in_.fail(n, key + ".radii", "is required: {range: [r_min, r_max]} or a list");
    const YAML::Node radii = n["radii"];
    if (radii.IsMap()) {
      in_.only_keys(radii, key + ".radii", {"range"});
      const auto rr = radii["range"];
      if (!rr || !rr.IsSequence() || rr.size() != 2)
        in_.fail(radii, key + ".radii.range", "must be [r_min, r_max]");
      p.r_min = in_.number(rr[0], key + ".radii.range[0]");
      p.r_max = in_.number(rr[1], key + ".radii.range[1]");
      if (!(p.r_min > 0 && p.r_max >= p.r_min))
        in_.fail(rr, key + ".radii.range", "must have 0 < r_min <= r_max");
      if (n["fractions"]) in_.fail(n["fractions"], key + ".fractions", "only with a list of radii");
    } else {
      in_.expect_list(radii, key + ".radii");
      if (radii.size() == 0) in_.fail(radii, key + ".radii", "must not be empty");
      for (std::size_t k = 0; k < radii.size(); ++k) {
        const std::string rk = key + ".radii[" + std::to_string(k) + "]";
        p.radii.push_back(in_.number(radii[k], rk));
        if (p.radii.back() <= 0) in_.fail(radii[k], rk, "must be > 0");
      }
      if (const auto f = n["fractions"]) {
        in_.expect_list(f, key + ".fractions");
        if (f.size() != radii.size())
          in_.fail(f, key + ".fractions", "must give one fraction per radius");
        for (std::size_t k = 0; k < f.size(); ++k) {
          const std::string fk = key + ".fractions[" + std::to_string(k) + "]";
          p.fractions.push_back(in_.number(f[k], fk));
          if (p.fractions.back() < 0) in_.fail(f[k], fk, "must be >= 0");
        }
        if (std::accumulate(p.fractions.begin(), p.fractions.end(), 0.0) <= 0)
          in_.fail(f, key + ".fractions", "must not all be 0");
      } else {
        p.fractions.assign(p.radii.size(), 1.0);
      }
    }
    p.fraction = in_.positive(n, key, "fraction");
    if (p.fraction > 0.9)
      in_.fail(n["fraction"], key + ".fraction",
               "must be <= 0.9 (random disk packings jam near 0.84)");
    p.seed = n["seed"] ? static_cast<std::uint64_t>(in_.integer(n["seed"], key + ".seed")) : 1;
    p.tolerance = n["tolerance"] ? in_.positive(n, key, "tolerance") : 1e-3;
    p.max_work = limits_.max_packing_work;
    ElementTemplate t;
    t.material = material_ref(n, key);
    t.group = group_def(n, key);
    if (n["v"]) t.v = in_.vec2(n["v"], key + ".v");
    t.mark = mark_of(n);
    const double r_small =
        p.radii.empty() ? p.r_min : *std::min_element(p.radii.begin(), p.radii.end());
    // The element budget: the generator stops drawing radii, before any disk is placed,
    // once they outnumber the room left.
    const std::size_t room =
        limits_.max_elements - std::min(limits_.max_elements, scene_.elements.size());
    std::vector<ElementSpec<D>> made;
    PackingReport report;
    try {
      made = random_packing(region, p, t, first_id(n, key), room, &report);
    } catch (const std::invalid_argument& e) {
      in_.fail(n, key, e.what());
    }
    GeneratorReport out{key, report.count, report.fraction, report.max_overlap, 0,
                        0,   report.sweeps};
    if (const auto rg = n["regions"]) {
      if (n["cde"]) in_.fail(n["cde"], key + ".cde", "not with 'regions' (each region is a CDE)");
      double gap = 0.1 * r_small;
      const Regions regions = regions_of(rg, key + ".regions", gap);
      out.region_moves = label_regions(made, regions, gap);
      int top = -1;
      for (const auto& e : made) top = std::max(top, e.cde);
      out.regions = top + 1;
      append_cdes(std::move(made));
    } else {
      const int cde = cde_of(n, key);
      for (auto& e : made) e.cde = cde;
      append(std::move(made));
    }
    scene_.generated.push_back(out);
  }

  // Ids unique; sizes, places and masses in a range the arithmetic can carry (a radius of
  // 1e-300 or a position of 1e300 validates as a number but breaks the grid and the
  // masses).
  void check_elements() {
    std::unordered_set<std::int64_t> seen;
    seen.reserve(scene_.elements.size());
    for (const auto& e : scene_.elements) {
      const std::string id = "element " + std::to_string(e.id);
      if (!seen.insert(e.id).second)
        in_.fail(e.mark, "id", "duplicate element id " + std::to_string(e.id));
      if (!(e.r >= 1e-9 && e.r <= 1e9))
        in_.fail(e.mark, "r", id + ": radius " + num(e.r) + " m is outside [1e-9, 1e9] m");
      if (!(e.x.cwiseAbs().maxCoeff() <= 1e12))
        in_.fail(e.mark, "x", id + ": position is more than 1e12 m from the origin");
      const double m = Dim<D>::mass(scene_.materials[e.material].rho, e.r);
      if (!(m >= 1e-200 && m <= 1e200))
        in_.fail(e.mark, "material", id + ": mass " + num(m) + " kg is out of range");
      double spin = 0;
      if constexpr (D == 2)
        spin = std::abs(e.omega);
      else
        spin = e.omega.norm();
      if (!(e.v.allFinite() && e.v.norm() <= 1e12 && spin <= 1e12))
        in_.fail(e.mark, "v", id + ": velocity out of range");
    }
  }

  void read_planar_walls() {
    each_item("planar_walls", [&](const YAML::Node& n, const std::string& key) {
      if constexpr (D == 2) {
        in_.only_keys(n, key, {"type", "point", "normal", "from", "to", "material"});
      } else {
        in_.expect_map(n, key);
        if (const auto t = n["type"]; t && t.IsScalar() && t.Scalar() == "segment")
          in_.fail(t, key + ".type", "'segment' is 2-D only; in 3-D use 'rectangle' or 'triangle'");
        in_.only_keys(n, key,
                      {"type", "point", "normal", "corner", "edges", "vertices", "material"});
      }
      PlanarWall<D> w;
      w.mark = mark_of(n);
      w.material = material_ref(n, key);
      const std::string type = n["type"] ? in_.text(n["type"], key + ".type") : "";
      if (type == "plane") {
        if (!n["point"] || !n["normal"]) in_.fail(n, key, "a plane needs 'point' and 'normal'");
        w.kind = PlanarWall<D>::Kind::Plane;
        w.a = in_.template vec<D>(n["point"], key + ".point");
        const Vec<D> normal = in_.template vec<D>(n["normal"], key + ".normal");
        if (normal.norm() == 0) in_.fail(n["normal"], key + ".normal", "must not be zero");
        w.normal = normal.normalized();
      } else if constexpr (D == 3) {
        if (type == "rectangle") {
          if (!n["corner"] || !n["edges"])
            in_.fail(n, key, "a rectangle needs 'corner' and 'edges'");
          const auto e = n["edges"];
          if (!e.IsSequence() || e.size() != 2)
            in_.fail(e, key + ".edges", "must be two edge vectors [[x, y, z], [x, y, z]]");
          w.kind = PlanarWall<D>::Kind::Rectangle;
          w.a = in_.template vec<3>(n["corner"], key + ".corner");
          w.b = in_.template vec<3>(e[0], key + ".edges[0]");
          w.c = in_.template vec<3>(e[1], key + ".edges[1]");
          if (w.b.norm() == 0 || w.c.norm() == 0 ||
              std::abs(w.b.dot(w.c)) > 1e-9 * w.b.norm() * w.c.norm())
            in_.fail(e, key + ".edges", "must be two non-zero perpendicular vectors");
        } else if (type == "triangle") {
          const auto v = n["vertices"];
          if (!v || !v.IsSequence() || v.size() != 3)
            in_.fail(v ? v : n, key + ".vertices", "a triangle needs 3 vertices [x, y, z]");
          w.kind = PlanarWall<D>::Kind::Triangle;
          w.a = in_.template vec<3>(v[0], key + ".vertices[0]");
          w.b = in_.template vec<3>(v[1], key + ".vertices[1]");
          w.c = in_.template vec<3>(v[2], key + ".vertices[2]");
          if ((w.b - w.a).cross(w.c - w.a).norm() == 0)
            in_.fail(v, key + ".vertices", "the three vertices are on one line");
        } else {
          in_.fail(n["type"] ? n["type"] : n, key + ".type",
                   "must be 'plane', 'rectangle' or 'triangle' (3-D)");
        }
      } else if (type == "segment") {
        if (!n["from"] || !n["to"]) in_.fail(n, key, "a segment needs 'from' and 'to'");
        w.kind = PlanarWall<D>::Kind::Segment;
        w.a = in_.vec2(n["from"], key + ".from");
        w.b = in_.vec2(n["to"], key + ".to");
        if ((w.b - w.a).norm() == 0) in_.fail(n, key, "'from' and 'to' are the same point");
      } else {
        in_.fail(n["type"] ? n["type"] : n, key + ".type", "must be 'plane' or 'segment'");
      }
      scene_.planar_walls.push_back(w);
    });
  }

  void read_pore_spring_rules() {
    each_item("pore_springs", [&](const YAML::Node& n, const std::string& key) {
      in_.only_keys(n, key, {"pairs", "groups", "gap", "set", "list"});
      PoreSpringRule rule;
      rule.mark = mark_of(n);
      if (!n["set"]) in_.fail(n, key + ".set", "is required");
      const std::string set = in_.text(n["set"], key + ".set");
      rule.set = index_by_name(scene_.pore_spring_sets, set);
      if (rule.set < 0)
        in_.fail(n["set"], key + ".set", "no pore_spring_sets entry named '" + set + "'");
      if (const auto l = n["list"]) {
        if (n["pairs"] || n["groups"] || n["gap"])
          in_.fail(n, key, "'list' cannot be combined with pairs, groups or gap");
        in_.expect_list(l, key + ".list");
        rule.pairs = PoreSpringRule::Pairs::List;
        for (std::size_t q = 0; q < l.size(); ++q) {
          const std::string pk = key + ".list[" + std::to_string(q) + "]";
          if (!l[q].IsSequence() || l[q].size() != 2) in_.fail(l[q], pk, "must be [id, id]");
          rule.list.emplace_back(in_.integer(l[q][0], pk), in_.integer(l[q][1], pk));
        }
      } else {
        const std::string pairs = n["pairs"] ? in_.text(n["pairs"], key + ".pairs") : "same_cde";
        if (pairs == "same_cde")
          rule.pairs = PoreSpringRule::Pairs::SameCde;
        else if (pairs == "different_cde")
          rule.pairs = PoreSpringRule::Pairs::DifferentCde;
        else if (pairs == "any")
          rule.pairs = PoreSpringRule::Pairs::Any;
        else
          in_.fail(n["pairs"], key + ".pairs", "must be same_cde, different_cde or any");
        rule.gap = in_.non_negative_or(n, key, "gap", 0);
        if (const auto g = n["groups"]) {
          if (!g.IsSequence() || g.size() < 1 || g.size() > 2)
            in_.fail(g, key + ".groups", "must be a list of one or two group names");
          rule.group_a = group_ref(g[0], key + ".groups[0]");
          rule.group_b = g.size() == 2 ? group_ref(g[1], key + ".groups[1]") : rule.group_a;
        }
        // Touching within round-off counts as touching.
        rule.gap += 1e-9 * min_radius();
      }
      scene_.pore_spring_rules.push_back(rule);
    });
  }

  double min_radius() const {
    double r = std::numeric_limits<double>::infinity();
    for (const auto& e : scene_.elements) r = std::min(r, e.r);
    return r;
  }

  void read_loads() {
    each_item("loads", [&](const YAML::Node& n, const std::string& key) {
      in_.only_keys(n, key, {"group", "acceleration", "from", "until"});
      Load<D> load;
      if (!n["group"]) in_.fail(n, key + ".group", "is required");
      load.group = group_ref(n["group"], key + ".group");
      if (!n["acceleration"]) in_.fail(n, key + ".acceleration", "is required");
      load.acceleration = in_.template vec<D>(n["acceleration"], key + ".acceleration");
      load.t0 = in_.non_negative_or(n, key, "from", 0);
      if (n["until"]) {
        load.t1 = in_.number(n["until"], key + ".until");
        if (load.t1 <= load.t0) in_.fail(n["until"], key + ".until", "must be later than 'from'");
      }
      scene_.loads.push_back(load);
    });
  }

  void read_gravity_and_damping() {
    if (const auto g = root_["gravity"]) {
      in_.only_keys(g, "gravity", {"vector", "magnitude", "slope_deg"});
      if (g["vector"]) {
        if (g["magnitude"] || g["slope_deg"])
          in_.fail(g, "gravity", "give either 'vector' or 'magnitude' with 'slope_deg'");
        scene_.gravity = in_.template vec<D>(g["vector"], "gravity.vector");
      } else {
        // A level model under gravity tilted by the slope angle: downslope is +x; up is
        // +y in 2-D and +z in 3-D.
        const double mag = in_.non_negative_or(g, "gravity", "magnitude", 9.81);
        const double slope = in_.number_or(g, "gravity", "slope_deg", 0);
        if (slope < -90 || slope > 90)
          in_.fail(g["slope_deg"], "gravity.slope_deg", "must be in [-90, 90]");
        const double a = slope * std::numbers::pi / 180;
        scene_.gravity = Vec<D>::Zero();
        scene_.gravity[0] = mag * std::sin(a);
        scene_.gravity[D - 1] = -mag * std::cos(a);
      }
    }
    if (const auto d = root_["damping"]) {
      in_.only_keys(d, "damping", {"translational", "rotational"});
      scene_.damping_translational = in_.non_negative_or(d, "damping", "translational", 0);
      scene_.damping_rotational = in_.non_negative_or(d, "damping", "rotational", 0);
    }
  }

  void read_perturbation() {
    const YAML::Node p = root_["perturb"];
    if (!p) return;
    in_.only_keys(p, "perturb", {"seed", "amplitude"});
    if (const auto seed = p["seed"]) {
      const auto v = in_.integer(seed, "perturb.seed");
      if (v < 0) in_.fail(seed, "perturb.seed", "must be an integer >= 0");
      scene_.perturb.seed = static_cast<std::uint64_t>(v);
    }
    scene_.perturb.amplitude = in_.non_negative_or(p, "perturb", "amplitude", 0);
    if (scene_.perturb.amplitude >= 0.5)
      in_.fail(p["amplitude"], "perturb.amplitude",
               "must be below 0.5 (a fraction of each element's radius)");
  }

  void read_numerics() {
    const YAML::Node t = root_["time"];
    if (!t) in_.fail(root_, "time", "is required (time.dt and time.end)");
    in_.only_keys(t, "time", {"dt", "end", "safety", "force_dt", "dashpots"});
    scene_.dt = in_.positive(t, "time", "dt");
    scene_.t_end = in_.positive(t, "time", "end");
    if (scene_.t_end / scene_.dt > 1e12) in_.fail(t["end"], "time.end", "more than 1e12 steps");
    if (scene_.dt > scene_.t_end) {
      std::ostringstream msg;
      msg << "time.end = " << scene_.t_end << " s is shorter than one step (time.dt = " << scene_.dt
          << " s)";
      in_.fail(t["end"], "time.end", msg.str());
    }
    if (t["safety"]) scene_.dt_safety = in_.positive(t, "time", "safety");
    scene_.force_dt = in_.boolean(t, "time", "force_dt", false);
    if (const auto d = t["dashpots"]) {
      const std::string scheme = in_.text(d, "time.dashpots");
      if (scheme == "half_step")
        scene_.dashpots = Scene<D>::DashpotScheme::HalfStep;
      else if (scheme == "second_order" && D == 3)
        in_.fail(d, "time.dashpots", "'second_order' is 2-D only; 3-D runs 'half_step'");
      else if (scheme == "second_order")
        scene_.dashpots = Scene<D>::DashpotScheme::SecondOrder;
      else
        in_.fail(d, "time.dashpots",
                 "must be 'half_step' or 'second_order' (got '" + scheme + "')");
    }

    scene_.series_interval = scene_.t_end / 100;
    scene_.frame_interval = scene_.t_end / 10;
    if (const auto o = root_["output"]) {
      in_.only_keys(o, "output", {"series_interval", "frame_interval", "vtk", "contacts"});
      scene_.vtk = in_.boolean(o, "output", "vtk", false);
      scene_.contacts = in_.boolean(o, "output", "contacts", false);
      if (o["series_interval"])
        scene_.series_interval = in_.positive(o, "output", "series_interval");
      if (o["frame_interval"]) scene_.frame_interval = in_.positive(o, "output", "frame_interval");
    }
    if (const auto nb = root_["neighbor"]) {
      in_.only_keys(nb, "neighbor", {"skin"});
      scene_.skin = in_.positive(nb, "neighbor", "skin");
    } else {
      scene_.skin = automatic_skin(scene_);
    }
    if (const auto s = root_["stability"]) {
      in_.only_keys(s, "stability",
                    {"energy_growth", "overlap_tolerance", "max_overlap", "check_every"});
      scene_.max_overlap = in_.number_or(s, "stability", "max_overlap", scene_.max_overlap);
      if (scene_.max_overlap <= 0 || scene_.max_overlap > 1)
        in_.fail(s["max_overlap"], "stability.max_overlap", "must be in (0, 1]");
      scene_.energy_growth = in_.number_or(s, "stability", "energy_growth", scene_.energy_growth);
      if (scene_.energy_growth <= 0)
        in_.fail(s["energy_growth"], "stability.energy_growth", "must be > 0");
      scene_.overlap_tolerance =
          in_.non_negative_or(s, "stability", "overlap_tolerance", scene_.overlap_tolerance);
      if (const auto c = s["check_every"]) {
        const auto every = in_.integer(c, "stability.check_every");
        if (every < 1 || every > 1000000)
          in_.fail(c, "stability.check_every", "must be an integer in [1, 1000000]");
        scene_.check_every = static_cast<int>(every);
      }
    }
  }

  void check_overlaps() {
    const auto state = make_state<D>(scene_);
    for (const auto& [i, j] : pairs_within(state, 0.0)) {
      const auto& a = scene_.elements[i];
      const auto& b = scene_.elements[j];
      const double d = (state.x[j] - state.x[i]).norm();  // where the run starts (perturbed)
      const double overlap = a.r + b.r - d;
      if (overlap > scene_.overlap_tolerance * std::min(a.r, b.r)) {
        std::ostringstream msg;
        msg << "elements " << a.id << " and " << b.id << " overlap by " << overlap
            << " m at the start (more than stability.overlap_tolerance = "
            << scene_.overlap_tolerance << " of the smaller radius)";
        in_.fail(b.mark, "elements", msg.str());
      }
    }
    // Planar walls are held to the same tolerance; a wall element never touches one.
    for (std::size_t w = 0; w < scene_.planar_walls.size(); ++w) {
      const auto& wall = scene_.planar_walls[w];
      for (std::size_t i = 0; i < scene_.elements.size(); ++i) {
        const auto& e = scene_.elements[i];
        if (e.wall) continue;
        const Vec<D>& x = state.x[i];
        const double d = wall.kind == PlanarWall<D>::Kind::Plane
                             ? (x - wall.a).dot(wall.normal)
                             : (x - nearest_point(wall, x)).norm();
        const double overlap = e.r - d;
        if (overlap > scene_.overlap_tolerance * e.r) {
          std::ostringstream msg;
          msg << "element " << e.id << " overlaps planar_walls[" << w << "] by " << overlap
              << " m at the start (more than stability.overlap_tolerance = "
              << scene_.overlap_tolerance << " of its radius)";
          in_.fail(wall.mark, "planar_walls[" + std::to_string(w) + "]", msg.str());
        }
      }
    }
  }

  void check_time_step() {
    const auto crit = critical_time_step(scene_);
    if (scene_.force_dt || !std::isfinite(crit.dt)) return;
    if (scene_.dt > scene_.dt_safety * crit.dt) {
      std::ostringstream msg;
      msg << "dt = " << scene_.dt << " s is above the critical time step " << crit.dt
          << " s x safety " << scene_.dt_safety << " (" << crit.limited_by << ", lightest element "
          << crit.lightest_mass << " kg); lower it or set time.force_dt: true";
      in_.fail(root_["time"]["dt"], "time.dt", msg.str());
    }
  }

  YAML::Node root_;
  Reader in_;
  SceneLimits limits_;
  Scene<D> scene_;
  std::int64_t next_id_ = 0;
  int next_cde_ = 0;
};

}  // namespace

namespace {

// YAML text is Unicode: the first byte that does not continue valid UTF-8, as a line and
// column, or none (a scene that is not UTF-8 could not be written back as it was read).
std::optional<SourceMark> invalid_utf8(const std::string& s) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < s.size(); ++column) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t extra;  // continuation bytes of this character
    if (c < 0x80)
      extra = 0;
    else if (c >= 0xC2 && c <= 0xDF)
      extra = 1;
    else if (c >= 0xE0 && c <= 0xEF)
      extra = 2;
    else if (c >= 0xF0 && c <= 0xF4)
      extra = 3;
    else
      return SourceMark{line, column};
    if (i + extra >= s.size() && extra > 0) return SourceMark{line, column};
    for (std::size_t k = 1; k <= extra; ++k)
      if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return SourceMark{line, column};
    if (c == '\n') ++line, column = 0;
    i += extra + 1;
  }
  return std::nullopt;
}

// The scene tree with the overrides applied, and where each overridden node came from.
struct SceneTree {
  YAML::Node root;
  std::vector<OverrideOrigin> origins;
};

SceneTree load_tree(const std::string& yaml_text, const std::string& name,
                    const std::vector<std::string>& overrides) {
  if (const auto bad = invalid_utf8(yaml_text))
    throw ConfigError(name, *bad, "", "the file is not valid UTF-8 text");
  for (const auto& o : overrides)
    if (invalid_utf8(o)) throw ConfigError(name, {}, "--set", "the override is not valid UTF-8");
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(name, {e.mark.line + 1, e.mark.column + 1}, "", "invalid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw ConfigError(name, mark_of(root), "", "a scene must be a YAML mapping");
  std::vector<OverrideOrigin> origins;
  for (const auto& o : overrides) apply_override(root, o, name, origins);
  // Escapes ("\xA0") can put bytes into a string that are not UTF-8 text; such a scene
  // could not be written back as it was read. Walk the tree with a stack (no recursion).
  std::vector<YAML::Node> todo{root};
  while (!todo.empty()) {
    const YAML::Node n = todo.back();
    todo.pop_back();
    if (n.IsScalar() && invalid_utf8(n.Scalar()))
      throw ConfigError(name, mark_of(n), "", "a string is not valid UTF-8 (check its escapes)");
    if (n.IsSequence())
      for (const auto& item : n) todo.push_back(item);
    if (n.IsMap())
      for (const auto& kv : n) todo.push_back(kv.first), todo.push_back(kv.second);
  }
  return {root, std::move(origins)};
}

template <int D>
Scene<D> build_scene(const SceneTree& tree, const std::string& name, const SceneLimits& limits) {
  try {
    return SceneBuilder<D>(tree.root, name, limits, tree.origins).build();
  } catch (const YAML::Exception& e) {
    // Anything yaml-cpp rejects that the checks above did not name.
    throw ConfigError(name, {e.mark.line + 1, e.mark.column + 1}, "", e.msg);
  }
}

std::string read_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ConfigError(path, {}, "", "is a directory, not a scene file (give its .yaml file)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, {}, "", "cannot open the scene file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// FNV-1a, 64 bit: a stable fingerprint of the scene file (not a security hash).
std::string fnv1a64(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return std::string("fnv1a64:") + buf;
}

template <int D>
YAML::Node flow_vector(const Vec<D>& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (int k = 0; k < D; ++k) n.push_back(num(v[k]));
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

// The tree with every parameter the solver resolved written out, defaults included.
// Geometry (elements, generators, walls, pore-spring rules, loads) is kept as written:
// it is expanded by the same code, so it gives the same elements.
// A parameter set's every coefficient, by its key table, as it resolved.
template <int D, class T, std::size_t N>
void write_parameters(YAML::Node n, const std::array<ParameterKey<T>, N>& keys, const T& value) {
  using Kind = typename ParameterKey<T>::Kind;
  for (const auto& k : keys) {
    if (!(k.dimensions & (1 << D))) continue;
    if (k.kind == Kind::Flag)
      n[k.name] = value.*k.flag;
    else if (k.kind == Kind::NumberOrAuto && value.*k.flag)
      n[k.name] = "auto";
    else
      n[k.name] = num(value.*k.number);
  }
}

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
  YAML::Node output = tree["output"];
  output["series_interval"] = num(s.series_interval);
  output["frame_interval"] = num(s.frame_interval);
  output["vtk"] = s.vtk;
  output["contacts"] = s.contacts;
  for (const auto& m : s.materials)
    write_parameters<D>(tree["materials"][m.name], kMaterialKeys, m);
  for (const auto& p : s.pore_spring_sets)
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

int dimension_of(const SceneTree& tree) {
  const YAML::Node d = tree.root["dimension"];
  // Anything but a 3 is read as 2-D, whose reader then names what is wrong with it.
  return d && d.IsScalar() && d.Scalar() == "3" ? 3 : 2;
}

template <int D>
ResolvedScene<D> resolve_tree(const SceneTree& loaded, const std::string& text,
                              const std::string& name, const std::vector<std::string>& overrides,
                              const SceneLimits& limits) {
  ResolvedScene<D> r{build_scene<D>(loaded, name, limits), fnv1a64(text), {}, {}};
  const YAML::Node tree = resolved_tree(YAML::Clone(loaded.root), r.scene);
  YAML::Emitter e;
  e.SetIndent(2);
  e << tree;
  std::string head = "# Resolved by edem from " + name;
  for (const auto& o : overrides) head += " --set " + o;
  r.yaml = head + "\n# (" + r.source_hash +
           "). Every parameter is written out; `edem run` on this file repeats the run.\n" +
           e.c_str() + "\n";
  std::ostringstream js;
  to_json(js, tree);
  r.json = js.str();
  return r;
}

template <int D>
ResolvedScene<D> resolve(const std::string& text, const std::string& name,
                         const std::vector<std::string>& overrides, const SceneLimits& limits) {
  return resolve_tree<D>(load_tree(text, name, overrides), text, name, overrides, limits);
}

AnyResolvedScene resolve_any(const std::string& text, const std::string& name,
                             const std::vector<std::string>& overrides, const SceneLimits& limits) {
  const SceneTree loaded = load_tree(text, name, overrides);
  if (dimension_of(loaded) == 3) return resolve_tree<3>(loaded, text, name, overrides, limits);
  return resolve_tree<2>(loaded, text, name, overrides, limits);
}

}  // namespace

template <int D>
Scene<D> parse_scene(const std::string& yaml_text, const std::string& name,
                     const std::vector<std::string>& overrides, const SceneLimits& limits) {
  return build_scene<D>(load_tree(yaml_text, name, overrides), name, limits);
}

template <int D>
Scene<D> load_scene(const std::string& path, const std::vector<std::string>& overrides,
                    const SceneLimits& limits) {
  return parse_scene<D>(read_file(path), path, overrides, limits);
}

template <int D>
ResolvedScene<D> resolve_scene_text(const std::string& yaml_text, const std::string& name,
                                    const std::vector<std::string>& overrides,
                                    const SceneLimits& limits) {
  return resolve<D>(yaml_text, name, overrides, limits);
}

template <int D>
ResolvedScene<D> resolve_scene(const std::string& path, const std::vector<std::string>& overrides,
                               const SceneLimits& limits) {
  return resolve<D>(read_file(path), path, overrides, limits);
}

AnyResolvedScene resolve_any_scene(const std::string& path,
                                   const std::vector<std::string>& overrides,
                                   const SceneLimits& limits) {
  return resolve_any(read_file(path), path, overrides, limits);
}

AnyResolvedScene resolve_any_scene_text(const std::string& yaml_text, const std::string& name,
                                        const std::vector<std::string>& overrides,
                                        const SceneLimits& limits) {
  return resolve_any(yaml_text, name, overrides, limits);
}

int scene_dimension_text(const std::string& yaml_text, const std::string& name,
                         const std::vector<std::string>& overrides) {
  return dimension_of(load_tree(yaml_text, name, overrides));
}

int scene_dimension(const std::string& path, const std::vector<std::string>& overrides) {
  return scene_dimension_text(read_file(path), path, overrides);
}

#define EDEM_SCENE_READERS(D)                                                                     \
  template Scene<D> parse_scene<D>(const std::string&, const std::string&,                        \
                                   const std::vector<std::string>&, const SceneLimits&);          \
  template Scene<D> load_scene<D>(const std::string&, const std::vector<std::string>&,            \
                                  const SceneLimits&);                                            \
  template ResolvedScene<D> resolve_scene_text<D>(const std::string&, const std::string&,         \
                                                  const std::vector<std::string>&,                \
                                                  const SceneLimits&);                            \
  template ResolvedScene<D> resolve_scene<D>(const std::string&, const std::vector<std::string>&, \
                                             const SceneLimits&);
EDEM_SCENE_READERS(2)
EDEM_SCENE_READERS(3)
#undef EDEM_SCENE_READERS

}  // namespace edem
