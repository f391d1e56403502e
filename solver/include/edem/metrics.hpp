// Fracture metrics of a run: bodies, pore-springs broken inside and between CDEs by mode,
// the first crack inside a CDE and the first CDE split into parts, runout along the
// slope, and each CDE's rotation.
#pragma once

#include <array>
#include <iosfwd>
#include <limits>
#include <vector>

#include "edem/bodies.hpp"
#include "edem/simulation.hpp"

namespace edem {

class FractureMetrics {
 public:
  explicit FractureMetrics(const Simulation<2>& sim);

  static void write_header(std::ostream& metrics, std::ostream& cdes);
  // One row of metrics.csv; with `cdes`, also one row per CDE of cdes.csv.
  void sample(const Simulation<2>& sim, const Bodies& bodies, std::ostream& metrics,
              std::ostream* cdes);
  // The "metrics" object of summary.json.
  void write_json(std::ostream& js, const Simulation<2>& sim) const;

  // A pore-spring is inside a CDE when both its elements carry the same CDE label.
  bool inside(const Simulation<2>& sim, const PoreSpring<2>& p) const;

  // What the metrics have gathered so far, for checkpoints.
  void save(CheckpointWriter& out) const;
  void restore(CheckpointReader& in);

 private:
  Eigen::Vector2d downslope_;
  double front0_ = 0;
  std::vector<std::vector<int>> cde_members_;  // by CDE label
  double max_runout_ = 0;
  double first_split_ = std::numeric_limits<double>::quiet_NaN();
  int max_split_cdes_ = 0;
  int toppled_ = 0;
  double max_energy_error_ = 0;
};

}  // namespace edem
