#include "engine/walls.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.hpp"
#include "model/wall_faces.hpp"

namespace edem {

namespace {

// A planar wall moved by dx: its points move, its edge vectors (a rectangle's) do not.
template <int D>
void translate(PlanarWall<D>& w, const Vec<D>& dx) {
  using Kind = typename PlanarWall<D>::Kind;
  w.a += dx;
  if (w.kind == Kind::Segment || w.kind == Kind::Triangle) w.b += dx;
  if (w.kind == Kind::Triangle) w.c += dx;
}

}  // namespace

template <int D>
Walls<D>::Walls(const Scene<D>& scene, const State<D>& s) : specs_(scene.moving_walls) {
  for (const auto& spec : specs_) {
    Wall w;
    if (spec.planar_wall >= 0) {
      w.start = scene.planar_walls[spec.planar_wall];
    } else {
      w.mask.assign(s.size(), 0);
      for (std::size_t i = 0; i < s.size(); ++i)
        if (s.group[i] == spec.group) w.members.push_back(static_cast<int>(i)), w.mask[i] = 1;
    }
    w.face0 = face_at_start(scene, spec);
    walls_.push_back(std::move(w));
  }
}

template <int D>
std::vector<double> Walls<D>::faces() const {
  std::vector<double> f;
  for (const auto& w : walls_) f.push_back(w.face0 + w.u);
  return f;
}

template <int D>
std::vector<double> Walls<D>::faces_at_start() const {
  std::vector<double> f;
  for (const auto& w : walls_) f.push_back(w.face0);
  return f;
}

template <int D>
double Walls<D>::area(int w) const {
  return wall_area(specs_, w, faces());
}

// The sample's push against the wall along -d over its area: compression positive.
template <int D>
double Walls<D>::stress(int w) const {
  return -walls_[w].force.dot(specs_[w].direction) / area(w);
}

template <int D>
double Walls<D>::velocity(int w, double t, double dt, std::int64_t step) const {
  const auto& spec = specs_[w];
  const auto& m = walls_[w];
  if (spec.drive != MovingWall<D>::Drive::Servo) return spec.velocity_at(t + 0.5 * dt);
  const double a = area(w), error = spec.stress - stress(w);
  if (m.stiffness <= 0) return std::copysign(error == 0 ? 0.0 : spec.max_speed, error);
  const double limit = a / (m.stiffness * dt);  // the gain at which the error is gone in a step
  double gain = spec.gain_factor * limit;
  if (spec.gain > 0) {
    if (spec.gain > limit) {
      std::ostringstream msg;
      msg << "unstable: servo wall '" << spec.name << "' has gain " << spec.gain
          << " m/(s Pa), above its stability limit A / (k_c dt) = " << limit << " (A = " << a
          << ", k_c = " << m.stiffness << " N/m over " << m.contacts << " contacts) at t = " << t
          << " s (step " << step
          << "): its stress error would grow every step; lower servo.gain or give "
             "servo.gain_factor (in (0, 1]) instead";
      throw StabilityError(msg.str());
    }
    gain = spec.gain;
  }
  return std::clamp(gain * error, -spec.max_speed, spec.max_speed);
}

template <int D>
typename Walls<D>::Moved Walls<D>::move(Scene<D>& scene, State<D>& s, double t, double dt,
                                        std::int64_t step) {
  Moved out;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    auto& m = walls_[w];
    const auto& spec = specs_[w];
    m.v = velocity(static_cast<int>(w), t, dt, step);
    m.du = m.v * dt;
    m.u += m.du;
    const Vec<D> vel = m.v * spec.direction, dx = m.du * spec.direction;
    if (spec.planar_wall >= 0) {
      auto& p = scene.planar_walls[spec.planar_wall];
      // From the start, so that round-off does not build up over a run's steps.
      p = m.start;
      translate(p, Vec<D>(m.u * spec.direction));
      p.velocity = vel;
    } else {
      for (int i : m.members) s.x[i] += dx, s.v[i] = vel;
    }
    out.step2 = std::max(out.step2, m.du * m.du);
    out.since_build2 = std::max(out.since_build2, (m.u - m.u_build) * (m.u - m.u_build));
  }
  return out;
}

template <int D>
void Walls<D>::list_rebuilt() {
  for (auto& m : walls_) m.u_build = m.u;
}

template <int D>
typename Walls<D>::Reading Walls<D>::reading(int w, const State<D>& s,
                                             const Scene<D>& scene) const {
  const auto& m = walls_[w];
  Reading r;
  if (m.members.empty()) {
    r.position = scene.planar_walls[specs_[w].planar_wall].a;
  } else {
    for (int i : m.members) r.position += s.x[i];
    r.position /= static_cast<double>(m.members.size());
  }
  r.u = m.u, r.v = m.v, r.force = m.force;
  r.area = area(w);
  r.stress = stress(w);
  r.contacts = m.contacts, r.stiffness = m.stiffness;
  return r;
}

template <int D>
void Walls<D>::save(CheckpointWriter& out) const {
  for (const auto& m : walls_) {
    out.pod(m.u), out.pod(m.v), out.pod(m.u_build), out.pod(m.du);
    out.pod(m.force), out.pod(m.dashpot), out.pod(m.stiffness), out.pod(m.contacts);
  }
}

template <int D>
void Walls<D>::restore(CheckpointReader& in, Scene<D>& scene) {
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    auto& m = walls_[w];
    in.pod(m.u), in.pod(m.v), in.pod(m.u_build), in.pod(m.du);
    in.pod(m.force), in.pod(m.dashpot), in.pod(m.stiffness), in.pod(m.contacts);
    if (specs_[w].planar_wall >= 0) {
      auto& p = scene.planar_walls[specs_[w].planar_wall];
      p = m.start;
      translate(p, Vec<D>(m.u * specs_[w].direction));
      p.velocity = m.v * specs_[w].direction;
    }
  }
}

template class Walls<2>;
template class Walls<3>;

}  // namespace edem
