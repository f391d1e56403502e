// The plain scene description: what a YAML file says, after validation and after the
// generators have been expanded into elements. No behaviour lives here.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/errors.hpp"
#include "core/geometry.hpp"
#include "model/laboratory.hpp"
#include "model/laws/bond/pore_spring_set.hpp"
#include "model/laws/contact/element_spring.hpp"
#include "model/parameters.hpp"

namespace edem {

// Element and element-spring parameters of one parameter set (paper Tables 1, 3, 4): the
// element's density, and the contact law's slots' parameters (element_spring.hpp: each
// slot declares its own, with its keys).
struct Material : ContactParams {
  std::string name;
  double rho = 0;  // density, kg/m^3 (2-D: per metre of thickness)
};

using MaterialKey = ParameterKey<Material>;
inline constexpr std::array<MaterialKey, 1> kElementKeys{{
    {.name = "rho",
     .kind = MaterialKey::Kind::Number,
     .number = &Material::rho,
     .required = true,
     .above_min = true,
     .unit = "kg/m^3",
     .doc = "element density (2-D: per metre of thickness)"},
}};
// A material's keys: the element's, then the contact law's slots' (by rank).
inline constexpr auto kMaterialKeys = parameter_table<Material>(kElementKeys, kContactKeys);

struct GeneratorReport {
  std::string key;
  std::size_t elements = 0;
  double packing_fraction = 0;  // the disks' area over the region's
  double max_overlap = 0;       // largest overlap left by the relaxation, x the smaller radius
  int regions = 0;              // CDEs cut from it (0: no regions)
  int region_moves = 0;         // elements moved to another region or left single
  int sweeps = 0;               // relaxation sweeps the packing took
  int floaters = 0;             // elements removed as floaters (fewer bonds than asked)
};

template <int D>
struct ElementSpec {
  std::int64_t id = 0;
  Vec<D> x = Vec<D>::Zero();
  Vec<D> v = Vec<D>::Zero();
  Spin<D> omega = zero_spin<D>();
  double r = 0;
  int material = 0;
  int group = -1;  // index into Scene::groups, -1 = none
  int cde = -1;    // CDE label, -1 = independent element
  bool wall = false;
  SourceMark mark;
};

// How pore-springs are created at set-up. Candidate pairs are those whose surface gap
// is at most `gap`; a pair takes the first rule that matches it.
struct PoreSpringRule {
  enum class Pairs { SameCde, DifferentCde, Any, List };
  Pairs pairs = Pairs::SameCde;
  int group_a = -1, group_b = -1;  // optional filter: one element in each (-1 = any)
  double gap = 0;
  int set = 0;
  // The set's strength classes (pore_spring_set.hpp strength_cv), empty when it has
  // none: a spring takes classes[strength_class(...)] instead of `set`.
  std::vector<int> classes;
  std::uint64_t class_seed = 0;
  std::vector<std::pair<std::int64_t, std::int64_t>> list;  // Pairs::List only
  SourceMark mark;
};

// Which of n strength classes the spring between elements a and b falls in: a hash
// (splitmix64) of the two ids, smaller first, and the set's seed, so the same pair
// falls in the same class whatever the elements' order or the run's.
inline int strength_class(std::int64_t a, std::int64_t b, std::uint64_t seed, int n) {
  auto mix = [](std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  const auto lo = static_cast<std::uint64_t>(a < b ? a : b);
  const auto hi = static_cast<std::uint64_t>(a < b ? b : a);
  const std::uint64_t h = mix(mix(mix(seed) ^ lo) ^ hi);
  return static_cast<int>(h % static_cast<std::uint64_t>(n));
}

// A planar wall: a half-space boundary (point + normal into the model); in 2-D a segment;
// in 3-D a rectangle or a triangle. The finite ones are two-sided: an element is pushed
// away from its nearest point on them.
template <int D>
struct PlanarWall {
  enum class Kind { Plane, Segment, Rectangle, Triangle };
  Kind kind = Kind::Plane;
  Vec<D> a = Vec<D>::Zero();         // plane: a point on it; segment, triangle: first end or
                                     // vertex; rectangle: a corner
  Vec<D> b = Vec<D>::Zero();         // segment: second end; triangle: second vertex;
                                     // rectangle: the first edge (a vector)
  Vec<D> c = Vec<D>::Zero();         // triangle: third vertex; rectangle: the second edge,
                                     // perpendicular to the first
  Vec<D> normal = Vec<D>::Zero();    // plane: unit normal pointing into the model
  Vec<D> velocity = Vec<D>::Zero();  // a moving wall's (moving_walls), else at rest
  int material = 0;
  double mu = -1;  // the friction of its contacts, if given (a frictionless platen: 0)
  SourceMark mark;
};

// An external acceleration a(t) on every element of a group (paper eq. 3): constant
// when t0 = 0 and t1 = inf, a pulse on [t0, t1) otherwise (Simulation::load_weight
// samples it exactly on the integrator's time cells).
template <int D>
struct Load {
  int group = -1;
  Vec<D> acceleration = Vec<D>::Zero();
  double t0 = 0;
  double t1 = std::numeric_limits<double>::infinity();
};

// A seeded jitter of the initial positions (`perturb`), for ensembles of a chaotic run:
// each mobile element moves to a point drawn uniformly in a disc of radius amplitude x r
// about its place, from a hash of (seed, element id), so that the draw does not depend
// on element order. Pore-springs are chosen by their rules on the unperturbed places and
// are stress-free at the perturbed ones.
struct Perturbation {
  std::uint64_t seed = 0;
  double amplitude = 0;  // fraction of each element's radius; 0: none
};

// The displacement of element `id` of radius r under p (zero when p.amplitude is 0).
template <int D>
Vec<D> perturbation_of(const Perturbation& p, std::int64_t id, double r) {
  if (p.amplitude == 0) return Vec<D>::Zero();
  // splitmix64 of (seed, id): two independent uniforms in [0, 1).
  auto mix = [](std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  };
  const std::uint64_t h = mix(mix(p.seed) ^ static_cast<std::uint64_t>(id));
  const double u1 = static_cast<double>(h >> 11) * 0x1.0p-53;
  const double u2 = static_cast<double>(mix(h) >> 11) * 0x1.0p-53;
  if constexpr (D == 2) {
    // Uniform in the disc of radius amplitude x r.
    const double rho = p.amplitude * r * std::sqrt(u1), phi = 2 * 3.14159265358979323846 * u2;
    return Vec<D>(rho * std::cos(phi), rho * std::sin(phi));
  } else {
    // Uniform in the ball: a third uniform for the radius, cos(polar angle) uniform.
    const double u3 = static_cast<double>(mix(mix(h)) >> 11) * 0x1.0p-53;
    const double rho = p.amplitude * r * std::cbrt(u3), phi = 2 * 3.14159265358979323846 * u2;
    const double c = 2 * u1 - 1, sn = std::sqrt(std::max(0.0, 1 - c * c));
    return Vec<D>(rho * sn * std::cos(phi), rho * sn * std::sin(phi), rho * c);
  }
}

template <int D>
struct Scene {
  std::string source;  // file it was read from
  std::vector<Material> materials;
  ContactLaw contact_law;  // the element-spring's slots (contact_law; default the paper's)
  std::vector<PoreSpringSet> pore_spring_sets;
  std::vector<std::string> groups;
  std::vector<ElementSpec<D>> elements;
  std::vector<PoreSpringRule> pore_spring_rules;
  std::vector<PlanarWall<D>> planar_walls;
  std::vector<Load<D>> loads;
  std::vector<MovingWall<D>> moving_walls;
  Measurement<D> measure;
  // What the generators that report made (random_packing): for `edem check` and
  // summary.json.
  std::vector<GeneratorReport> generated;

  Vec<D> gravity = Vec<D>::Zero();
  double damping_translational = 0;  // C / m, 1/s (eq. 1, mass-proportional)
  double damping_rotational = 0;     // D / I, 1/s (eq. 2)
  Perturbation perturb;

  double dt = 0;
  double t_end = 0;
  // time.stop_at_rest: the run ends before time.end at the first series sample, at or
  // after `after` seconds, where fewer than `fraction` of the mobile elements move faster
  // than `speed` m/s: the medium has come to rest, and the steps to time.end would change
  // nothing a deposit's metrics read. `after` keeps a medium released from rest from
  // ending at once.
  struct RestStop {
    bool on = false;
    double speed = 0, fraction = 0, after = 0;
  };
  RestStop stop_at_rest;
  // How dashpot forces are sampled (time.dashpots). HalfStep: at the half-step velocity,
  // and whole steps in contact (first order in dt for damped contacts). SecondOrder: at
  // a velocity predicted at the full step, v + dt/2 a_previous, with a contact's onset
  // and end resolved within the step (element_spring.hpp): second order.
  enum class DashpotScheme { HalfStep, SecondOrder };
  DashpotScheme dashpots = DashpotScheme::HalfStep;
  double dt_safety = 1.0;  // refuse dt > dt_safety * critical dt ...
  bool force_dt = false;   // ... unless the scene forces it
  // Where time.dt was given, for that refusal: set by the scene reader, whose scenes the
  // simulation checks when it has their critical step (a scene built in code is not).
  std::optional<ValueOrigin> dt_origin;
  double series_interval = 0;
  double frame_interval = 0;
  bool vtk = false;          // also write ParaView files (vtk/*.vtp, vtk/frames.pvd) at frame times
  bool vtk_binary = true;    // output.vtk_format: binary (appended, zlib) or ascii
  bool vtk_contacts = true;  // output.vtk_contacts: also contacts_*.vtp (the pair forces)
  bool tables_hdf5 = false;  // output.tables: frames (and contacts) in frames.h5, not CSV
  bool contacts = false;     // every pair force at frame times into contacts.csv (large)
  double skin = 0;           // neighbour-list skin, m (0: automatic_skin)
  // From this many elements on, the run renumbers them in cell order at set-up
  // (Simulation, cell_order); the environment's EDEM_RENUMBER_FROM may say another count.
  std::size_t renumber_from = 50000;
  double overlap_tolerance = 0.01;  // initial overlap allowed, fraction of the smaller radius
  double energy_growth = 0.5;       // stop when created energy exceeds this fraction of the budget
  double max_overlap = 0.5;         // stop when two elements overlap by more than this x smaller r
  // Steps between energy-balance checks (and at every output): the kinetic and elastic
  // sums cost a pass over elements and contacts, which the steps in between skip.
  int check_every = 10;
};

// Steps to time.end: the nearest whole number when t_end is one (to round-off), else
// rounded up, so that a run never stops short of its end; the end reached is then
// steps x dt (reported by the run).
template <int D>
std::int64_t step_count(const Scene<D>& scene) {
  const double n = scene.t_end / scene.dt;
  const double whole = std::round(n);
  return static_cast<std::int64_t>(std::abs(n - whole) <= 1e-9 * whole ? whole : std::ceil(n));
}

// The neighbour-list skin a scene gets unless it names one: a quarter of the mean radius.
template <int D>
double automatic_skin(const Scene<D>& scene) {
  if (scene.elements.empty()) return 0;
  double r_sum = 0;
  for (const auto& e : scene.elements) r_sum += e.r;
  return 0.25 * r_sum / static_cast<double>(scene.elements.size());
}

}  // namespace edem
