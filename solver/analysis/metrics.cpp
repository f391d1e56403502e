#include "analysis/metrics.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <numbers>
#include <ostream>
#include <set>

#include "core/output.hpp"

namespace edem {

namespace {

template <int D>
double front(const State<D>& s, const Vec<D>& d) {
  double f = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.size(); ++i)
    if (!s.wall[i]) f = std::max(f, s.x[i].dot(d));
  return f;
}

std::string json_time(double t, double dt) { return std::isfinite(t) ? num_time(t, dt) : "null"; }

}  // namespace

template <int D>
FractureMetrics<D>::FractureMetrics(const Simulation<D>& sim) {
  const auto& s = sim.state();
  // Downslope: the direction of gravity's component along x (the slope is tilted gravity
  // over a level model); +x when gravity has none.
  downslope_ = Vec<D>::Zero();
  downslope_[0] = sim.scene().gravity.x() < 0 ? -1.0 : 1.0;
  front0_ = front(s, downslope_);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.cde[i] < 0 || s.wall[i]) continue;
    if (static_cast<std::size_t>(s.cde[i]) >= cde_members_.size())
      cde_members_.resize(s.cde[i] + 1);
    cde_members_[s.cde[i]].push_back(static_cast<int>(i));
  }
}

template <int D>
bool FractureMetrics<D>::inside(const Simulation<D>& sim, const PoreSpring<D>& p) const {
  const auto& s = sim.state();
  return s.cde[p.i] >= 0 && s.cde[p.i] == s.cde[p.j];
}

namespace {

// Kabsch: the rotation R maximising sum m (R a) . b over the offsets a (set-up) and b (now)
// from the centres is V diag(1, 1, det(V U^T)) U^T for the SVD U S V^T of sum m a b^T.
template <class Fit>
Fit rigid_fit_3d(const Simulation<3>& sim, const std::vector<int>& members) {
  const auto& s = sim.state();
  const auto& initial = sim.scene().elements;  // set-up positions; orientations start at 1
  Fit fit;
  double mass = 0;
  Eigen::Vector3d c0 = Eigen::Vector3d::Zero();
  for (int i : members) {
    mass += s.mass[i];
    c0 += s.mass[i] * initial[i].x;
    fit.centre += s.mass[i] * s.x[i];
  }
  c0 /= mass;
  fit.centre /= mass;
  if (members.size() < 3) {
    // Too few points to fix a turn: the elements' own (that of the first).
    fit.turn = s.rotation[members[0]];
  } else {
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    for (int i : members) h += s.mass[i] * (initial[i].x - c0) * (s.x[i] - fit.centre).transpose();
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d fix = Eigen::Matrix3d::Identity();
    fix(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
    fit.turn = Eigen::Quaterniond(svd.matrixV() * fix * svd.matrixU().transpose()).normalized();
  }
  // The angle of a unit quaternion q: 2 atan2(|q.vec|, |q.w|), in [0, pi].
  auto angle = [](const Eigen::Quaterniond& q) {
    return 2 * std::atan2(q.vec().norm(), std::abs(q.w()));
  };
  fit.rotation = angle(fit.turn);
  double residual2 = 0;
  for (int i : members) {
    residual2 += s.mass[i] * (fit.turn * (initial[i].x - c0) - (s.x[i] - fit.centre)).squaredNorm();
    fit.spin_deviation = std::max(fit.spin_deviation, angle(fit.turn.conjugate() * s.rotation[i]));
  }
  fit.misfit = std::sqrt(residual2 / mass);
  return fit;
}

}  // namespace

template <int D>
typename FractureMetrics<D>::RigidFit FractureMetrics<D>::rigid_fit(
    const Simulation<D>& sim, const std::vector<int>& members) {
  if constexpr (D == 3) {
    return rigid_fit_3d<RigidFit>(sim, members);
  } else {
    const auto& s = sim.state();
    const auto& initial = sim.scene().elements;  // set-up positions; rotations start at 0
    RigidFit fit;
    double mass = 0, mean_rot = 0;
    Eigen::Vector2d c0 = Eigen::Vector2d::Zero();
    for (int i : members) {
      mass += s.mass[i];
      c0 += s.mass[i] * initial[i].x;
      fit.centre += s.mass[i] * s.x[i];
      mean_rot += s.mass[i] * s.rotation[i];
    }
    c0 /= mass;
    fit.centre /= mass;
    mean_rot /= mass;
    // 2-D Procrustes: the angle that maximises sum m (R a) . b is atan2(sum m a x b,
    // sum m a . b), a and b the offsets from the centres then and now.
    double sx = 0, sd = 0;
    for (int i : members) {
      const Eigen::Vector2d a = initial[i].x - c0, b = s.x[i] - fit.centre;
      sx += s.mass[i] * cross(a, b);
      sd += s.mass[i] * a.dot(b);
    }
    // One element has no shape to fit: it turns with its own rotation.
    fit.rotation =
        members.size() < 2 ? mean_rot : mean_rot + wrap_angle(std::atan2(sx, sd) - mean_rot);
    const Eigen::Rotation2Dd turn(fit.rotation);
    double residual2 = 0;
    for (int i : members) {
      residual2 += s.mass[i] * (turn * (initial[i].x - c0) - (s.x[i] - fit.centre)).squaredNorm();
      fit.spin_deviation = std::max(fit.spin_deviation, std::abs(s.rotation[i] - fit.rotation));
    }
    fit.misfit = std::sqrt(residual2 / mass);
    fit.turn = fit.rotation;
    return fit;
  }
}

template <int D>
void FractureMetrics<D>::sample(const Simulation<D>& sim, const Bodies& bodies, std::ostream& m,
                                std::ostream* cdes) {
  constexpr std::size_t modes = std::size(kBreakModes);
  std::array<long, 2 * modes> broken{};  // inside by mode, then between by mode
  for (const auto& e : sim.breaks()) {
    const auto& p = sim.pore_springs()[e.spring];
    broken[(inside(sim, p) ? 0 : modes) + static_cast<std::size_t>(e.mode)]++;
  }
  const auto& s = sim.state();
  int split = 0, toppled = 0;
  double max_rot = 0, misfit = 0, spin_dev = 0;
  for (std::size_t c = 0; c < cde_members_.size(); ++c) {
    const auto& members = cde_members_[c];
    if (members.empty()) continue;
    std::set<int> parts;
    for (int i : members) parts.insert(bodies.body_of[i]);
    const auto fit = rigid_fit(sim, members);
    if (parts.size() > 1) {
      ++split;
    } else {
      // Rigidity is a property of a CDE in one piece; a split one has no single shape.
      misfit = std::max(misfit, fit.misfit);
      spin_dev = std::max(spin_dev, fit.spin_deviation);
    }
    if (std::abs(fit.rotation) > std::numbers::pi / 4) ++toppled;
    max_rot = std::max(max_rot, std::abs(fit.rotation));
    if (cdes) {
      *cdes << num_time(sim.time(), sim.scene().dt) << ',' << c << ',' << members.size();
      for (int k = 0; k < D; ++k) *cdes << ',' << num(fit.centre[k]);
      *cdes << ',' << num(fit.rotation) << ',' << parts.size() << ',' << num(fit.misfit) << ','
            << num(fit.spin_deviation) << '\n';
    }
  }
  const double runout = front(s, downslope_) - front0_;
  max_runout_ = std::max(max_runout_, runout);
  if (split > 0 && std::isnan(first_split_)) first_split_ = sim.time();
  max_split_cdes_ = std::max(max_split_cdes_, split);
  toppled_ = toppled;
  max_energy_error_ = std::max(max_energy_error_, sim.balance_error());
  max_misfit_ = std::max(max_misfit_, misfit);
  max_spin_deviation_ = std::max(max_spin_deviation_, spin_dev);
  m << num_time(sim.time(), sim.scene().dt) << ',' << bodies.count;
  for (long b : broken) m << ',' << b;
  m << ',' << split << ',' << num(runout) << ',' << num(max_rot) << ',' << num(misfit) << ','
    << num(spin_dev) << ',' << num(sim.balance_error()) << '\n';
}

template <int D>
void FractureMetrics<D>::write_json(std::ostream& js, const Simulation<D>& sim) const {
  double first_inside = std::numeric_limits<double>::quiet_NaN();
  long inside_breaks = 0, between_breaks = 0;
  constexpr std::size_t modes = std::size(kBreakModes);
  std::array<long, 2 * modes> by_mode{};
  for (const auto& e : sim.breaks()) {
    const bool in = inside(sim, sim.pore_springs()[e.spring]);
    by_mode[(in ? 0 : modes) + static_cast<std::size_t>(e.mode)]++;
    if (in) {
      if (inside_breaks++ == 0) first_inside = e.time;
    } else {
      ++between_breaks;
    }
  }
  js << "{\n    \"cdes\": " << cde_members_.size() << ",\n    \"broken_inside\": " << inside_breaks
     << ",\n    \"broken_between\": " << between_breaks;
  for (std::size_t w = 0; w < 2; ++w)
    for (std::size_t k = 0; k < modes; ++k)
      js << ",\n    \"broken_" << (w == 0 ? "inside" : "between") << '_'
         << to_string(kBreakModes[k]) << "\": " << by_mode[w * modes + k];
  js << ",\n    \"first_inside_break_time\": " << json_time(first_inside, sim.scene().dt)
     << ",\n    \"first_cde_split_time\": " << json_time(first_split_, sim.scene().dt)
     << ",\n    \"max_split_cdes\": " << max_split_cdes_
     << ",\n    \"cdes_rotated_over_45deg\": " << toppled_
     << ",\n    \"max_runout\": " << num(max_runout_)
     << ",\n    \"max_shape_misfit\": " << num(max_misfit_)
     << ",\n    \"max_spin_deviation\": " << num(max_spin_deviation_)
     << ",\n    \"max_energy_error\": " << num(max_energy_error_) << "\n  }";
}

template <int D>
void FractureMetrics<D>::save(CheckpointWriter& out) const {
  out.pod(front0_);
  out.pod(max_runout_);
  out.pod(first_split_);
  out.pod(max_split_cdes_);
  out.pod(toppled_);
  out.pod(max_energy_error_);
  out.pod(max_misfit_);
  out.pod(max_spin_deviation_);
}

template <int D>
void FractureMetrics<D>::restore(CheckpointReader& in) {
  in.pod(front0_);
  in.pod(max_runout_);
  in.pod(first_split_);
  in.pod(max_split_cdes_);
  in.pod(toppled_);
  in.pod(max_energy_error_);
  in.pod(max_misfit_);
  in.pod(max_spin_deviation_);
}

template class FractureMetrics<2>;
template class FractureMetrics<3>;

}  // namespace edem
