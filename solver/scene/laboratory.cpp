// The virtual laboratory's sections: moving_walls (planar walls and groups of wall
// elements driven at a velocity, by a table or by a servo) and measure (the region and
// the strains a run measures). model/laboratory.hpp holds what they mean.
#include <cmath>
#include <sstream>

#include "model/wall_faces.hpp"
#include "scene/scene_builder.hpp"

namespace edem {

namespace {

// The servo's gain factor above which its stress error no longer decays monotonically
// (walls.hpp: the error is multiplied by 1 - factor each step when the medium is stiff).
constexpr double kMaxGainFactor = 1.0;

}  // namespace

template <int D>
void SceneBuilder<D>::read_moving_walls() {
  auto& walls = scene.moving_walls;
  std::vector<YAML::Node> spans;  // read once every wall's name is known
  each_item("moving_walls", [&](const YAML::Node& n, const std::string& key) {
    in.only_keys(
        n, key, {"name", "planar_wall", "group", "direction", "velocity", "servo", "area", "span"});
    MovingWall<D> w;
    w.mark = mark_of(n);
    if (!n["name"]) in.fail(n, key + ".name", "is required");
    w.name = in.text(n["name"], key + ".name");
    if (index_by_name(walls, w.name) >= 0)
      in.fail(n["name"], key + ".name", "another moving wall is named '" + w.name + "'");
    if (w.name.empty() || w.name.find_first_of(", \t\"") != std::string::npos)
      in.fail(n["name"], key + ".name", "must be a non-empty name without commas or spaces");
    read_wall_body(n, key, w);
    read_wall_drive(n, key, w);
    if (bool(n["area"]) == bool(n["span"]))
      in.fail(n, key,
              std::string("must give either 'area' (") +
                  (D == 2 ? "m, per metre of thickness" : "m^2") +
                  ") or 'span' (the moving walls across it)");
    if (n["area"]) w.area = in.positive(n, key, "area");
    spans.push_back(n["span"]);
    walls.push_back(w);
  });
  read_wall_spans(spans);
}

// What a moving wall moves (a planar wall, or a group of wall elements), and its direction.
template <int D>
void SceneBuilder<D>::read_wall_body(const YAML::Node& n, const std::string& key,
                                     MovingWall<D>& w) {
  const auto& walls = scene.moving_walls;
  if (bool(n["planar_wall"]) == bool(n["group"]))
    in.fail(n, key, "must name either 'planar_wall' (an index) or 'group' (of wall elements)");
  if (const auto p = n["planar_wall"]) {
    const auto k = in.integer(p, key + ".planar_wall");
    if (k < 0 || k >= static_cast<std::int64_t>(scene.planar_walls.size()))
      in.fail(p, key + ".planar_wall",
              "must be an index into planar_walls (0 to " +
                  std::to_string(static_cast<long>(scene.planar_walls.size()) - 1) + ")");
    w.planar_wall = static_cast<int>(k);
    for (const auto& other : walls)
      if (other.planar_wall == w.planar_wall)
        in.fail(p, key + ".planar_wall", "planar wall already moved by '" + other.name + "'");
  } else {
    w.group = group_ref(n["group"], key + ".group");
    int members = 0;
    for (const auto& e : scene.elements) {
      if (e.group != w.group) continue;
      ++members;
      if (!e.wall)
        in.fail(n["group"], key + ".group",
                "element " + std::to_string(e.id) +
                    " of the group is not a wall element (wall: true): a moving wall moves "
                    "wall elements only");
    }
    if (members == 0) in.fail(n["group"], key + ".group", "the group has no elements");
    for (const auto& other : walls)
      if (other.group == w.group)
        in.fail(n["group"], key + ".group", "group already moved by '" + other.name + "'");
  }
  if (const auto d = n["direction"]) {
    w.direction = in.template vec<D>(d, key + ".direction");
    if (w.direction.norm() == 0) in.fail(d, key + ".direction", "must not be zero");
    w.direction.normalize();
  } else if (w.planar_wall >= 0 &&
             scene.planar_walls[w.planar_wall].kind == PlanarWall<D>::Kind::Plane) {
    w.direction = scene.planar_walls[w.planar_wall].normal;
  } else {
    in.fail(n, key + ".direction",
            "is required (the unit vector from the wall into the sample; a plane's default "
            "is its normal)");
  }
}

// How it moves: a velocity, a table of velocities, or a servo on a stress.
template <int D>
void SceneBuilder<D>::read_wall_drive(const YAML::Node& n, const std::string& key,
                                      MovingWall<D>& w) {
  if (bool(n["velocity"]) == bool(n["servo"]))
    in.fail(n, key, "must give either 'velocity' (m/s, or a table [[t, v], ...]) or 'servo'");
  if (const auto v = n["velocity"]) {
    if (v.IsScalar()) {
      w.drive = MovingWall<D>::Drive::Velocity;
      w.velocity = in.number(v, key + ".velocity");
    } else {
      in.expect_list(v, key + ".velocity");
      if (v.size() == 0) in.fail(v, key + ".velocity", "a table needs at least one [t, v] row");
      w.drive = MovingWall<D>::Drive::Table;
      for (std::size_t q = 0; q < v.size(); ++q) {
        const std::string rk = key + ".velocity[" + std::to_string(q) + "]";
        if (!v[q].IsSequence() || v[q].size() != 2) in.fail(v[q], rk, "must be [t, v]");
        const double t = in.number(v[q][0], rk + "[0]");
        if (!w.table.empty() && t <= w.table.back().first)
          in.fail(v[q][0], rk + "[0]", "times must increase down the table");
        w.table.emplace_back(t, in.number(v[q][1], rk + "[1]"));
      }
    }
  } else {
    const auto s = n["servo"];
    const std::string sk = key + ".servo";
    in.only_keys(s, sk, {"stress", "gain_factor", "gain", "max_speed"});
    w.drive = MovingWall<D>::Drive::Servo;
    if (!s["stress"])
      in.fail(s, sk + ".stress", "is required (the target stress, Pa, compression positive)");
    w.stress = in.number(s["stress"], sk + ".stress");
    // A planar wall only pushes (a contact): it cannot hold a tension, and its servo
    // would chase the target away from the sample without a word.
    if (w.stress < 0 && w.planar_wall >= 0)
      in.fail(s["stress"], sk + ".stress",
              "is a tension (< 0), which a planar wall cannot hold: it only pushes; pull "
              "through a group of wall elements bonded to the sample (pore_springs)");
    if (s["gain"] && s["gain_factor"])
      in.fail(s, sk, "give either 'gain' (m/(s Pa)) or 'gain_factor', not both");
    if (s["gain"]) {
      w.gain = in.positive(s, sk, "gain");
      w.gain_factor = 0;
    } else {
      w.gain_factor = in.number_or(s, sk, "gain_factor", 0.5);
      if (w.gain_factor <= 0 || w.gain_factor > kMaxGainFactor) {
        std::ostringstream msg;
        msg << "must be in (0, " << kMaxGainFactor
            << "]: above 1 the servo overshoots its target every step, above 2 it diverges";
        in.fail(s["gain_factor"], sk + ".gain_factor", msg.str());
      }
    }
    w.max_speed = in.positive(s, sk, "max_speed");
  }
}

// Each wall's spans: D - 1 pairs of opposite moving walls across it, read once every
// wall's name is known.
template <int D>
void SceneBuilder<D>::read_wall_spans(const std::vector<YAML::Node>& spans) {
  auto& walls = scene.moving_walls;
  auto wall_ref = [&](const YAML::Node& n, const std::string& key) {
    const int k = index_by_name(walls, in.text(n, key));
    if (k < 0) in.fail(n, key, "no moving wall named '" + n.Scalar() + "'" + there_are(walls));
    return k;
  };
  auto opposite = [&](const YAML::Node& n, const std::string& key) {
    if (!n.IsSequence() || n.size() != 2) in.fail(n, key, "must be a pair [wall, wall]");
    const std::array<int, 2> p{wall_ref(n[0], key + "[0]"), wall_ref(n[1], key + "[1]")};
    if (walls[p[0]].direction.dot(walls[p[1]].direction) > -1 + 1e-9)
      in.fail(n, key, "the two walls must face each other (opposite directions)");
    return p;
  };
  for (std::size_t q = 0; q < walls.size(); ++q) {
    const YAML::Node s = spans[q];
    if (!s) continue;
    const std::string key = "moving_walls[" + std::to_string(q) + "].span";
    in.expect_list(s, key);
    if constexpr (D == 2) {
      walls[q].span.push_back(opposite(s, key));
    } else {
      if (s.size() != 2 || !s[0].IsSequence())
        in.fail(s, key, "must be two pairs of walls [[a, b], [c, d]] (3-D)");
      walls[q].span.push_back(opposite(s[0], key + "[0]"));
      walls[q].span.push_back(opposite(s[1], key + "[1]"));
    }
    for (const auto& p : walls[q].span)
      for (int k : p)
        if (std::abs(walls[k].direction.dot(walls[q].direction)) > 1e-9)
          in.fail(s, key,
                  "'" + walls[k].name + "' is not across '" + walls[q].name +
                      "' (its direction must be perpendicular)");
  }
}

template <int D>
void SceneBuilder<D>::read_measurement() {
  const YAML::Node m = root_["measure"];
  if (!m) return;
  in.only_keys(m, "measure", {"region", "strains"});
  auto& out = scene.measure;
  out.on = true;
  out.mark = mark_of(m);
  const auto& walls = scene.moving_walls;
  auto wall_ref = [&](const YAML::Node& n, const std::string& key) {
    const int k = index_by_name(walls, in.text(n, key));
    if (k < 0) in.fail(n, key, "no moving wall named '" + n.Scalar() + "'" + there_are(walls));
    return k;
  };
  const YAML::Node r = m["region"];
  if (!r) in.fail(m, "measure.region", "is required ({walls: [...]} or {box: [lo, hi]})");
  in.only_keys(r, "measure.region", {"walls", "box"});
  if (bool(r["walls"]) == bool(r["box"]))
    in.fail(r, "measure.region", "must give either 'walls' or 'box'");
  std::vector<double> faces;
  for (const auto& w : walls) faces.push_back(face_at_start(scene, w));
  if (const auto b = r["box"]) {
    if (!b.IsSequence() || b.size() != 2) in.fail(b, "measure.region.box", "must be [lo, hi]");
    out.lo = in.template vec<D>(b[0], "measure.region.box[0]");
    out.hi = in.template vec<D>(b[1], "measure.region.box[1]");
    if ((out.hi - out.lo).minCoeff() <= 0)
      in.fail(b, "measure.region.box", "hi must exceed lo in every coordinate");
  } else {
    const auto l = r["walls"];
    in.expect_list(l, "measure.region.walls");
    std::array<int, 2 * D> seen{};
    for (std::size_t q = 0; q < l.size(); ++q) {
      const std::string key = "measure.region.walls[" + std::to_string(q) + "]";
      const int k = wall_ref(l[q], key);
      const auto& d = walls[k].direction;
      int axis = -1;
      for (int a = 0; a < D; ++a)
        if (std::abs(std::abs(d[a]) - 1) < 1e-12) axis = 2 * a + (d[a] < 0);
      if (axis < 0) in.fail(l[q], key, "'" + walls[k].name + "' is not along a coordinate axis");
      if (seen[axis]++) in.fail(l[q], key, "two walls bound the same side of the region");
      out.walls.push_back(k);
    }
    if (l.size() != 2 * D)
      in.fail(l, "measure.region.walls",
              "must name " + std::to_string(2 * D) + " walls, two along each axis");
    box_between(walls, out.walls, faces, out.lo, out.hi);
    if ((out.hi - out.lo).minCoeff() <= 0)
      in.fail(l, "measure.region.walls", "the walls' faces enclose no volume");
  }
  int inside = 0;
  for (const auto& e : scene.elements)
    if (!e.wall && (e.x - out.lo).minCoeff() >= 0 && (out.hi - e.x).minCoeff() >= 0) ++inside;
  if (inside == 0) in.fail(r, "measure.region", "contains no element (by centre) at the start");
  if (const auto s = m["strains"]) {
    in.expect_map(s, "measure.strains");
    for (const auto& kv : s) {
      const std::string name = kv.first.as<std::string>(), key = "measure.strains." + name;
      if (!kv.second.IsSequence() || kv.second.size() != 2)
        in.fail(kv.second, key, "must be a pair of opposite moving walls [a, b]");
      const int a = wall_ref(kv.second[0], key + "[0]"), b = wall_ref(kv.second[1], key + "[1]");
      if (walls[a].direction.dot(walls[b].direction) > -1 + 1e-9)
        in.fail(kv.second, key, "the two walls must face each other (opposite directions)");
      out.strains.push_back({name, a, b});
    }
  }
}

template void SceneBuilder<2>::read_moving_walls();
template void SceneBuilder<3>::read_moving_walls();
template void SceneBuilder<2>::read_measurement();
template void SceneBuilder<3>::read_measurement();

}  // namespace edem
