#include "edem/metrics.hpp"

#include <cmath>
#include <numbers>
#include <ostream>
#include <set>

#include "edem/output.hpp"

namespace edem {

namespace {

double front(const State<2>& s, const Eigen::Vector2d& d) {
  double f = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.size(); ++i)
    if (!s.wall[i]) f = std::max(f, s.x[i].dot(d));
  return f;
}

std::string json_number(double v) { return std::isfinite(v) ? num(v) : "null"; }

}  // namespace

FractureMetrics::FractureMetrics(const Simulation<2>& sim) {
  const auto& s = sim.state();
  // Downslope: the direction of gravity's component along x (the slope is tilted gravity
  // over a level model); +x when gravity has none.
  downslope_ = {sim.scene().gravity.x() < 0 ? -1.0 : 1.0, 0.0};
  front0_ = front(s, downslope_);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.cde[i] < 0 || s.wall[i]) continue;
    if (static_cast<std::size_t>(s.cde[i]) >= cde_members_.size())
      cde_members_.resize(s.cde[i] + 1);
    cde_members_[s.cde[i]].push_back(static_cast<int>(i));
  }
}

bool FractureMetrics::inside(const Simulation<2>& sim, const PoreSpring<2>& p) const {
  const auto& s = sim.state();
  return s.cde[p.i] >= 0 && s.cde[p.i] == s.cde[p.j];
}

void FractureMetrics::write_header(std::ostream& metrics, std::ostream& cdes) {
  metrics << "time,bodies,broken_inside_tension,broken_inside_shear,broken_between_tension,"
             "broken_between_shear,split_cdes,runout,max_cde_rotation,energy_error\n";
  cdes << "time,cde,elements,x,y,rotation,parts\n";
}

void FractureMetrics::sample(const Simulation<2>& sim, const Bodies& bodies, std::ostream& m,
                             std::ostream* cdes) {
  std::array<long, 4> broken{};  // inside tension, inside shear, between tension, between shear
  for (const auto& e : sim.breaks()) {
    const auto& p = sim.pore_springs()[e.spring];
    broken[(inside(sim, p) ? 0 : 2) + (e.mode == BreakMode::Shear ? 1 : 0)]++;
  }
  const auto& s = sim.state();
  int split = 0, toppled = 0;
  double max_rot = 0;
  for (std::size_t c = 0; c < cde_members_.size(); ++c) {
    const auto& members = cde_members_[c];
    if (members.empty()) continue;
    std::set<int> parts;
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    double rot = 0;
    for (int i : members) {
      parts.insert(bodies.body_of[i]);
      centre += s.x[i];
      rot += s.rotation[i];
    }
    const double n = static_cast<double>(members.size());
    centre /= n;
    rot /= n;  // an intact CDE turns as one body: its elements share this angle
    if (parts.size() > 1) ++split;
    if (std::abs(rot) > std::numbers::pi / 4) ++toppled;
    max_rot = std::max(max_rot, std::abs(rot));
    if (cdes)
      *cdes << num(sim.time()) << ',' << c << ',' << members.size() << ',' << num(centre.x()) << ','
            << num(centre.y()) << ',' << num(rot) << ',' << parts.size() << '\n';
  }
  const double runout = front(s, downslope_) - front0_;
  max_runout_ = std::max(max_runout_, runout);
  if (split > 0 && std::isnan(first_split_)) first_split_ = sim.time();
  max_split_cdes_ = std::max(max_split_cdes_, split);
  toppled_ = toppled;
  max_energy_error_ = std::max(max_energy_error_, sim.balance_error());
  m << num(sim.time()) << ',' << bodies.count;
  for (long b : broken) m << ',' << b;
  m << ',' << split << ',' << num(runout) << ',' << num(max_rot) << ',' << num(sim.balance_error())
    << '\n';
}

void FractureMetrics::write_json(std::ostream& js, const Simulation<2>& sim) const {
  double first_inside = std::numeric_limits<double>::quiet_NaN();
  long inside_breaks = 0, between_breaks = 0;
  for (const auto& e : sim.breaks()) {
    if (inside(sim, sim.pore_springs()[e.spring])) {
      if (inside_breaks++ == 0) first_inside = e.time;
    } else {
      ++between_breaks;
    }
  }
  js << "{\n    \"cdes\": " << cde_members_.size() << ",\n    \"broken_inside\": " << inside_breaks
     << ",\n    \"broken_between\": " << between_breaks
     << ",\n    \"first_inside_break_time\": " << json_number(first_inside)
     << ",\n    \"first_cde_split_time\": " << json_number(first_split_)
     << ",\n    \"max_split_cdes\": " << max_split_cdes_
     << ",\n    \"cdes_rotated_over_45deg\": " << toppled_
     << ",\n    \"max_runout\": " << num(max_runout_)
     << ",\n    \"max_energy_error\": " << num(max_energy_error_) << "\n  }";
}

void FractureMetrics::save(CheckpointWriter& out) const {
  out.pod(front0_);
  out.pod(max_runout_);
  out.pod(first_split_);
  out.pod(max_split_cdes_);
  out.pod(toppled_);
  out.pod(max_energy_error_);
}

void FractureMetrics::restore(CheckpointReader& in) {
  in.pod(front0_);
  in.pod(max_runout_);
  in.pod(first_split_);
  in.pod(max_split_cdes_);
  in.pod(toppled_);
  in.pod(max_energy_error_);
}

}  // namespace edem
