// The scene builder: a YAML tree to a validated Scene, section by section (build()), with
// what the generators' readers (scene/generators/) share: the value reader, the scene so
// far, the next free id and CDE label, and the helpers below.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "core/output.hpp"
#include "model/scene.hpp"
#include "scene/builders.hpp"
#include "scene/reader.hpp"
#include "scene/values.hpp"

namespace edem {

template <int D>
class SceneBuilder {
 public:
  SceneBuilder(const YAML::Node& root, const std::string& file, const SceneLimits& limits_,
               std::vector<OverrideOrigin> origins = {})
      : in(file, std::move(origins)), limits(limits_), root_(root) {
    scene.source = file;
  }

  Scene<D> build();

  Reader in;
  SceneLimits limits;
  Scene<D> scene;
  std::int64_t next_id = 0;
  int next_cde = 0;

  // Call f(item, key) for each item of the top-level list `name` (absent: nothing).
  template <class F>
  void each_item(const char* name, F f) {
    const YAML::Node list = root_[name];
    if (!list) return;
    in.expect_list(list, name);
    for (std::size_t k = 0; k < list.size(); ++k)
      f(list[k], std::string(name) + "[" + std::to_string(k) + "]");
  }

  // "(there are: a, b)": the names a reference could have meant, for its error.
  template <class T>
  static std::string there_are(const std::vector<T>& items) {
    std::string out;
    for (const auto& i : items) {
      if constexpr (std::is_same_v<T, std::string>)
        out += (out.empty() ? "" : ", ") + i;
      else
        out += (out.empty() ? "" : ", ") + i.name;
    }
    return " (there are: " + (out.empty() ? std::string("none") : out) + ")";
  }

  int material_ref(const YAML::Node& map, const std::string& parent) {
    const YAML::Node n = map["material"];
    if (!n) in.fail(map, Reader::join(parent, "material"), "is required");
    const std::string name = in.text(n, Reader::join(parent, "material"));
    const int k = index_by_name(scene.materials, name);
    if (k < 0)
      in.fail(n, Reader::join(parent, "material"),
              "no material named '" + name + "'" + there_are(scene.materials));
    return k;
  }

  int group_def(const YAML::Node& map, const std::string& parent) {
    const YAML::Node n = map["group"];
    if (!n) return -1;
    const std::string name = in.text(n, Reader::join(parent, "group"));
    const auto it = std::find(scene.groups.begin(), scene.groups.end(), name);
    if (it != scene.groups.end()) return static_cast<int>(it - scene.groups.begin());
    scene.groups.push_back(name);
    return static_cast<int>(scene.groups.size()) - 1;
  }

  int group_ref(const YAML::Node& n, const std::string& key) {
    const std::string name = in.text(n, key);
    const auto it = std::find(scene.groups.begin(), scene.groups.end(), name);
    if (it == scene.groups.end())
      in.fail(n, key, "no element is in a group named '" + name + "'" + there_are(scene.groups));
    return static_cast<int>(it - scene.groups.begin());
  }

  ElementTemplateOf<D> element_template(const YAML::Node& n, const std::string& key) {
    const double r = in.positive(n, key, "r");  // first, so that its error is the first
    ElementTemplateOf<D> t = element_template_without_r(n, key);
    t.r = r;
    return t;
  }

  // element_template's fields but the radius (given by a generator's `radii`).
  ElementTemplateOf<D> element_template_without_r(const YAML::Node& n, const std::string& key) {
    ElementTemplateOf<D> t;
    t.material = material_ref(n, key);
    t.group = group_def(n, key);
    t.wall = in.boolean(n, key, "wall", false);
    if (n["v"]) t.v = in.template vec<D>(n["v"], key + ".v");
    t.mark = mark_of(n);
    return t;
  }

  // A generator's `cde`: true (a new CDE), false (independent elements) or an integer
  // label shared with other elements.
  int cde_of(const YAML::Node& n, const std::string& key) {
    const YAML::Node c = n["cde"];
    if (!c) return -1;
    bool flag;
    if (YAML::convert<bool>::decode(c, flag)) return flag ? next_cde++ : -1;
    const auto label = in.integer(c, key + ".cde");
    if (label < 0) in.fail(c, key + ".cde", "must be true, false or a label >= 0");
    next_cde = std::max(next_cde, static_cast<int>(label) + 1);
    return static_cast<int>(label);
  }

  std::int64_t first_id(const YAML::Node& n, const std::string& key) {
    return n["first_id"] ? in.integer(n["first_id"], key + ".first_id") : next_id;
  }

  // Refuse a generator before it builds more elements than the scene may hold.
  void budget(const YAML::Node& n, const std::string& key, double count) {
    const double room =
        static_cast<double>(limits.max_elements) - static_cast<double>(scene.elements.size());
    if (!(count <= room))
      in.fail(n, key,
              "would make the scene more than " + std::to_string(limits.max_elements) +
                  " elements (about " + num(std::round(count)) + " more)");
  }

  void append(std::vector<ElementSpec<D>> made) {
    for (const auto& e : made) next_id = std::max(next_id, e.id + 1);
    scene.elements.insert(scene.elements.end(), made.begin(), made.end());
  }

  int count(const YAML::Node& n, const std::string& key, const char* k, int lo, int hi,
            std::optional<int> fallback = std::nullopt) {
    if (!n[k]) {
      if (fallback) return *fallback;
      in.fail(n, key + "." + k, "is required");
    }
    const auto v = in.integer(n[k], key + "." + k);
    if (v < lo || v > hi)
      in.fail(n[k], key + "." + k,
              "must be between " + std::to_string(lo) + " and " + std::to_string(hi));
    return static_cast<int>(v);
  }

  std::vector<Eigen::Vector2d> points(const YAML::Node& n, const std::string& key,
                                      std::size_t min) {
    if (!n) in.fail(n, key, "is required");
    if (!n.IsSequence() || n.size() < min)
      in.fail(n, key, "must be a list of at least " + std::to_string(min) + " points [x, y]");
    std::vector<Eigen::Vector2d> out;
    for (std::size_t k = 0; k < n.size(); ++k)
      out.push_back(in.vec2(n[k], key + "[" + std::to_string(k) + "]"));
    return out;
  }

  // Shift a generator's local CDE labels (0, 1, ...) past every label used so far.
  void append_cdes(std::vector<ElementSpec<D>> made) {
    int top = -1;
    for (auto& e : made)
      if (e.cde >= 0) top = std::max(top, e.cde), e.cde += next_cde;
    next_cde += top + 1;
    append(std::move(made));
  }

  // `radii`: a list of radii, largest first (polygon, polyhedron).
  std::vector<double> decreasing_radii(const YAML::Node& n, const std::string& key) {
    if (!n["radii"] || !n["radii"].IsSequence() || n["radii"].size() == 0)
      in.fail(n, key + ".radii", "must be a list of radii, largest first");
    std::vector<double> radii;
    for (std::size_t k = 0; k < n["radii"].size(); ++k) {
      const std::string rk = key + ".radii[" + std::to_string(k) + "]";
      radii.push_back(in.number(n["radii"][k], rk));
      if (radii.back() <= 0) in.fail(n["radii"][k], rk, "must be > 0");
      if (k > 0 && radii[k] >= radii[k - 1]) in.fail(n["radii"][k], rk, "radii must decrease");
    }
    return radii;
  }

  // ---- 3-D generators ----
  SphereLattice sphere_pattern(const YAML::Node& n, const std::string& key, SphereLattice dflt) {
    const auto p = n["pattern"];
    if (!p) return dflt;
    const std::string s = in.text(p, key + ".pattern");
    if (s == "simple_cubic") return SphereLattice::SimpleCubic;
    if (s == "fcc") return SphereLattice::Fcc;
    if (s == "hcp") return SphereLattice::Hcp;
    in.fail(p, key + ".pattern", "must be 'simple_cubic', 'fcc' or 'hcp' (got '" + s + "')");
  }

  IrregularPartition partition_of(const YAML::Node& n, const std::string& key) {
    IrregularPartition p;
    p.cdes = count(n, key, "cdes", 1, 1000000);
    p.singles = count(n, key, "singles", 0, 100000000, 0);
    if (const auto sz = n["sizes"]) {
      if (!sz.IsSequence() || sz.size() != 2) in.fail(sz, key + ".sizes", "must be [min, max]");
      p.min_size = static_cast<int>(in.integer(sz[0], key + ".sizes[0]"));
      p.max_size = static_cast<int>(in.integer(sz[1], key + ".sizes[1]"));
    }
    p.seed = n["seed"] ? static_cast<std::uint64_t>(in.integer(n["seed"], key + ".seed")) : 1;
    return p;
  }

  double min_radius() const {
    double r = std::numeric_limits<double>::infinity();
    for (const auto& e : scene.elements) r = std::min(r, e.r);
    return r;
  }

  // One parameter set's coefficients, by its key table (scene.hpp), for a scene whose
  // contact law has the kLaw* bits `law` (a key of a slot the law lacks is an error).
  template <class T, std::size_t N>
  void read_parameters(const YAML::Node& n, const std::string& key,
                       const std::array<ParameterKey<T>, N>& keys, T& out, int law = kLawAll) {
    // A key of a slot the scene's law lacks says which option it needs; an unknown key
    // lists the keys the law takes.
    std::vector<const char*> allowed;
    in.expect_map(n, key);
    for (const auto& k : keys) {
      if (!(k.dimensions & (1 << D))) {
        // A key of the other dimension's law says so (k_pb in a 2-D scene, k_pr in 3-D).
        if (const YAML::Node v = n[k.name])
          in.fail(v, key + "." + k.name,
                  std::string("is a ") + (D == 2 ? "3-D" : "2-D") + " key (" + k.doc +
                      "); this is a " + std::to_string(D) + "-D scene" +
                      (D == 2 ? " (dimension: 3 for spheres)" : ""));
        continue;
      }
      if (k.law == 0 || (k.law & law))
        allowed.push_back(k.name);
      else if (const YAML::Node v = n[k.name])
        in.fail(v, key + "." + k.name, law_needed(k.law));
    }
    in.only_keys(n, key, allowed);
    using Kind = typename ParameterKey<T>::Kind;
    for (const auto& k : keys) {
      if (!(k.dimensions & (1 << D))) continue;
      if (k.law != 0 && !(k.law & law)) continue;
      const YAML::Node v = n[k.name];
      const std::string where = key + "." + k.name;
      if (!v) {
        if (k.required) in.fail(n, where, "is required");
        continue;
      }
      if (k.kind == Kind::Flag) {
        out.*k.flag = in.boolean(n, key, k.name, out.*k.flag);
      } else if (k.kind == Kind::NumberOrAuto) {
        // A number (0: a bond without that moment) or `auto`.
        if (v.IsScalar() && v.Scalar() == "auto") continue;
        double x = 0;
        if (!v.IsScalar() || !YAML::convert<double>::decode(v, x) || !std::isfinite(x) || x < 0)
          in.fail(v, where, std::string("must be a number >= 0 (") + k.unit + ") or auto");
        out.*k.flag = false;
        out.*k.number = x;
      } else {
        const double x = in.number(v, where);
        if (k.above_min ? !(x > k.min) : !(x >= k.min))
          in.fail(v, where,
                  std::string("must be ") + (k.above_min ? "> " : ">= ") + num(k.min) + " (" +
                      (k.why ? std::string(k.why) : "got " + v.Scalar()) + ")");
        out.*k.number = x;
      }
    }
  }

 private:
  template <class T, std::size_t N>
  void read_sets(const char* section, bool required, const std::array<ParameterKey<T>, N>& keys,
                 std::vector<T>& out, int law = kLawAll);
  static std::string law_needed(int bits) {
    if (bits & kLawRolling)
      return "is a rolling-resistance key: the scene's contact_law has no rolling slot (set "
             "contact_law.rolling: elastic_plastic or constant)";
    if (bits & kLawHertz)
      return "is a Hertz-Mindlin key: the scene's contact_law.normal is linear (set "
             "contact_law.normal: hertz)";
    return "is a linear-spring key: the scene's contact_law.normal is hertz, which takes E, nu "
           "and restitution";
  }
  void read_contact_law();
  void read_materials();
  void read_pore_spring_sets();
  void read_elements();
  void check_elements();
  void read_planar_walls();
  void read_moving_walls();  // laboratory.cpp
  void read_wall_body(const YAML::Node& n, const std::string& key, MovingWall<D>& w);
  void read_wall_drive(const YAML::Node& n, const std::string& key, MovingWall<D>& w);
  void read_wall_spans(const std::vector<YAML::Node>& spans);
  void read_measurement();
  void read_pore_spring_rules();
  void read_loads();
  void read_gravity_and_damping();
  void read_perturbation();
  void read_numerics();
  void check_overlaps();
  void read_generators();

  YAML::Node root_;
  std::size_t listed_elements_ = 0;  // the `elements` list's share of scene.elements
};

}  // namespace edem
