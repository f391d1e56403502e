// What the virtual laboratory measures of a medium at one instant (scene key `measure`),
// over the mobile elements whose centres lie in the region (model/laboratory.hpp):
//
// - the average stress by the Love-Weber sum, sigma = -(1/V) sum_p sum_c (x_c - x_p) (x)
//   f_c, over the region's elements p and each force f_c on p at the point x_c (element-
//   springs, pore-springs and planar walls), compression positive as rock and soil
//   mechanics report it. For a pair with both elements inside, the two terms make
//   -(x_j - x_i) (x) f_on_j: the branch vector, whatever the force's point. In static
//   equilibrium it equals the boundary's traction average, and it is symmetric because
//   the couples (rolling, a pore-spring's rotational spring) act in equal and opposite
//   pairs;
// - the porosity, 1 - (the elements' area or volume) / V;
// - the mechanical coordination number (Thornton 2000): the mean number of force-carrying
//   contacts (touching element-springs, intact pore-springs, planar walls; a pair with
//   both counts once) of the elements with two or more, the rattlers (none or one) left
//   out;
// - the contact fabric tensor, the mean n (x) n over those pairs between elements;
// - the strains from pairs of opposite moving walls, compression positive;
// - the strain of the region's elements themselves, free of the walls' contact
//   compliance: the symmetric part of the displacement gradient that fits the
//   displacements of the elements in the region at the start best (least squares),
//   compression positive.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/simulation.hpp"

namespace edem {

template <int D>
struct LabSample {
  Eigen::Matrix<double, D, D> stress = Eigen::Matrix<double, D, D>::Zero();
  Eigen::Matrix<double, D, D> fabric = Eigen::Matrix<double, D, D>::Zero();
  double volume = 0, porosity = 0, coordination = 0;
  int elements = 0, rattlers = 0;
  std::vector<double> strains;
  Eigen::Matrix<double, D, D> fit_strain = Eigen::Matrix<double, D, D>::Zero();
};

template <int D>
class Laboratory {
 public:
  explicit Laboratory(const Simulation<D>& sim);
  LabSample<D> sample(const Simulation<D>& sim) const;

 private:
  std::vector<int> fit_;    // the elements in the region at the start
  std::vector<Vec<D>> x0_;  // ... their places then
  Vec<D> centre0_ = Vec<D>::Zero();
  Eigen::Matrix<double, D, D> spread_inverse_ = Eigen::Matrix<double, D, D>::Zero();
};

}  // namespace edem
