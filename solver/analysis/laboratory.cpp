#include "analysis/laboratory.hpp"

#include <algorithm>
#include <numbers>
#include <utility>

#include "model/setup.hpp"
#include "model/wall_faces.hpp"

namespace edem {

namespace {

// The region's box now (model/laboratory.hpp: between walls, or fixed).
template <int D>
std::pair<Vec<D>, Vec<D>> region_box(const Simulation<D>& sim) {
  const auto& m = sim.scene().measure;
  Vec<D> lo = m.lo, hi = m.hi;
  if (!m.walls.empty()) box_between(sim.scene().moving_walls, m.walls, sim.walls().faces(), lo, hi);
  return {lo, hi};
}

}  // namespace

// From the set-up state (not the one now: a resumed run fits against the same start).
template <int D>
Laboratory<D>::Laboratory(const Simulation<D>& sim) {
  const auto& m = sim.scene().measure;
  const State<D> s = make_state<D>(sim.scene());
  Vec<D> lo = m.lo, hi = m.hi;
  if (!m.walls.empty())
    box_between(sim.scene().moving_walls, m.walls, sim.walls().faces_at_start(), lo, hi);
  for (std::size_t i = 0; i < s.size(); ++i)
    if (!s.wall[i] && (s.x[i] - lo).minCoeff() >= 0 && (hi - s.x[i]).minCoeff() >= 0) {
      fit_.push_back(static_cast<int>(i));
      x0_.push_back(s.x[i]);
      centre0_ += s.x[i];
    }
  if (fit_.empty()) return;
  centre0_ /= static_cast<double>(fit_.size());
  Eigen::Matrix<double, D, D> spread = Eigen::Matrix<double, D, D>::Zero();
  for (const auto& x : x0_) spread += (x - centre0_) * (x - centre0_).transpose();
  // A region one element wide along an axis has no gradient along it: none is fitted.
  if (std::abs(spread.determinant()) > 0) spread_inverse_ = spread.inverse();
}

template <int D>
LabSample<D> Laboratory<D>::sample(const Simulation<D>& sim) const {
  const auto& scene = sim.scene();
  const auto& m = scene.measure;
  const auto& s = sim.state();
  LabSample<D> out;
  const std::vector<double> faces = sim.walls().faces();
  const auto [lo, hi] = region_box(sim);
  out.volume = (hi - lo).prod();
  std::vector<std::uint8_t> in(s.size(), 0);
  double solid = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.wall[i] || (s.x[i] - lo).minCoeff() < 0 || (hi - s.x[i]).minCoeff() < 0) continue;
    in[i] = 1;
    ++out.elements;
    const double r = s.radius[i];
    solid += D == 2 ? std::numbers::pi * r * r : 4.0 / 3.0 * std::numbers::pi * r * r * r;
  }
  out.porosity = out.volume > 0 ? 1 - solid / out.volume : 0;

  // Love-Weber, and the pairs that carry force.
  std::vector<std::pair<int, int>> pairs;  // between elements, i < j
  std::vector<int> wall_contacts(s.size(), 0);
  for (const auto& f : sim.pair_forces()) {
    const int i = f.i;
    if (f.kind == PairForce<D>::Kind::PlanarWall) {
      if (!in[i]) continue;
      out.stress -= (f.point - s.x[i]) * f.on_i.transpose();
      ++wall_contacts[i];
      continue;
    }
    const int j = f.j;
    if (in[i]) out.stress -= (f.point - s.x[i]) * f.on_i.transpose();
    if (in[j]) out.stress += (f.point - s.x[j]) * f.on_i.transpose();
    if (in[i] || in[j]) pairs.emplace_back(std::min(i, j), std::max(i, j));
  }
  if (out.volume > 0) out.stress /= out.volume;
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());

  std::vector<int> z(wall_contacts);
  for (const auto& [i, j] : pairs) {
    ++z[i], ++z[j];
    const Vec<D> n = (s.x[j] - s.x[i]).normalized();
    out.fabric += n * n.transpose();
  }
  if (!pairs.empty()) out.fabric /= static_cast<double>(pairs.size());
  long sum = 0, counted = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!in[i]) continue;
    if (z[i] < 2) {
      ++out.rattlers;
      continue;
    }
    sum += z[i], ++counted;
  }
  out.coordination = counted ? static_cast<double>(sum) / static_cast<double>(counted) : 0;

  const std::vector<double> start = sim.walls().faces_at_start();
  for (const auto& e : m.strains) {
    const double l0 = face_distance(start[e.a], start[e.b]);
    out.strains.push_back((l0 - face_distance(faces[e.a], faces[e.b])) / l0);
  }
  // The displacement gradient G fitting u = c + G (x0 - centre0): sum u' x'^T spread^-1.
  if (!fit_.empty()) {
    Vec<D> mean_u = Vec<D>::Zero();
    for (std::size_t q = 0; q < fit_.size(); ++q) mean_u += s.x[fit_[q]] - x0_[q];
    mean_u /= static_cast<double>(fit_.size());
    Eigen::Matrix<double, D, D> moment = Eigen::Matrix<double, D, D>::Zero();
    for (std::size_t q = 0; q < fit_.size(); ++q)
      moment += (s.x[fit_[q]] - x0_[q] - mean_u) * (x0_[q] - centre0_).transpose();
    const Eigen::Matrix<double, D, D> g = moment * spread_inverse_;
    out.fit_strain = -0.5 * (g + g.transpose());
  }
  return out;
}

template class Laboratory<2>;
template class Laboratory<3>;

}  // namespace edem
