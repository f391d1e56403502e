// Fracture metrics of a run: bodies, pore-springs broken inside and between CDEs by mode,
// the first crack inside a CDE and the first CDE split into parts, runout along the
// slope, and each CDE's rigid motion: its rotation from a least-squares rigid fit of its
// elements' positions against set-up, how far the elements are from that rigid shape
// (shape misfit) and how far their own rotations are from the fit's (spin deviation).
#pragma once

#include <array>
#include <iosfwd>
#include <limits>
#include <vector>

#include "analysis/bodies.hpp"
#include "engine/simulation.hpp"

namespace edem {

template <int D>
class FractureMetrics {
 public:
  explicit FractureMetrics(const Simulation<D>& sim);

  // One row of metrics.csv; with `cdes`, also one row per CDE of cdes.csv (their columns:
  // io/output_tables.cpp).
  void sample(const Simulation<D>& sim, const Bodies& bodies, std::ostream& metrics,
              std::ostream* cdes);
  // The "metrics" object of summary.json.
  void write_json(std::ostream& js, const Simulation<D>& sim) const;

  // A pore-spring is inside a CDE when both its elements carry the same CDE label.
  bool inside(const Simulation<D>& sim, const PoreSpring<D>& p) const;

  // The rigid motion that best maps a CDE's elements from set-up to now (mass-weighted
  // least squares): centre of mass, turn, rms residual and the largest turn between an
  // element's own rotation and the fit's. 2-D: the turn is signed, on the branch of the
  // elements' mean rotation (so whole turns count); 3-D: the fit is Kabsch's (the SVD of
  // the offsets' covariance), `turn` its quaternion and `rotation` its angle in [0, pi].
  struct RigidFit {
    Vec<D> centre = Vec<D>::Zero();
    double rotation = 0, misfit = 0, spin_deviation = 0;
    Rotation<D> turn = identity_rotation<D>();
  };
  static RigidFit rigid_fit(const Simulation<D>& sim, const std::vector<int>& members);

  // What the metrics have gathered so far, for checkpoints.
  void save(CheckpointWriter& out) const;
  void restore(CheckpointReader& in);

 private:
  Vec<D> downslope_;
  double front0_ = 0;
  std::vector<std::vector<int>> cde_members_;  // by CDE label
  double max_runout_ = 0;
  double first_split_ = std::numeric_limits<double>::quiet_NaN();
  int max_split_cdes_ = 0;
  int toppled_ = 0;
  double max_energy_error_ = 0;
  // Largest shape misfit and spin deviation of a CDE still in one piece, over the samples.
  double max_misfit_ = 0, max_spin_deviation_ = 0;
};

}  // namespace edem
