// The moving walls of a run (model/laboratory.hpp): each step their velocities (given,
// from a table, or from a servo), their moves, and after the force evaluation their
// forces, stresses and work.
//
// A wall moves along its direction d by v dt in each step's drift, with v taken at the
// time cell's midpoint, as the elements' half-step velocities are. It is a rigid body
// with no inertia: what the elements push on it is measured, never integrated.
//
// Work and energy. The wall's work on the medium in a step is -(F_n + F_n+1)/2 . dx by the
// trapezoid rule, with F the elements' force on the wall, as the loads' work is booked
// (Simulation::step_once). The kicks book a dashpot's loss as the kinetic energy its
// force takes from the element, -f_d . v; a dashpot against a moving wall loses
// -f_d . (v - v_wall), so the wall's step adds -(Fd_n + Fd_n+1)/2 . dx to the loss,
// with Fd the dashpots' share of F. The balance then closes as with fixed walls.
//
// The servo (PFC's): v = G (sigma_target - sigma), sigma the wall's stress now. With k_c
// the summed normal stiffness of the wall's touching contacts, a step moves the stress
// by about -k_c v dt / A, so the error is multiplied by 1 - G k_c dt / A each step. The
// gain G = alpha A / (k_c dt) with alpha in (0, 1] (servo.gain_factor) decays it without
// overshoot; a medium softer than its contacts with the wall only slows the decay. A fixed
// gain (servo.gain) is held to the same limit, G k_c dt / A <= 1, at every step: above
// it the run stops (StabilityError, exit 3). With no contact the wall moves at max_speed
// towards its target.
#pragma once

#include <cstdint>
#include <vector>

#include "core/checkpoint.hpp"
#include "core/state.hpp"
#include "engine/element_sum.hpp"
#include "engine/pair_target.hpp"
#include "model/energy.hpp"
#include "model/scene.hpp"

namespace edem {

template <int D>
class Walls {
 public:
  // What a wall is doing now (series.csv): its reference point (a planar wall's first
  // point, a group's centroid), its displacement and velocity along its direction, the
  // elements' force on it, its stress (compression positive) and area, and its touching
  // contacts with their summed normal stiffness.
  struct Reading {
    Vec<D> position = Vec<D>::Zero();
    double u = 0, v = 0;
    Vec<D> force = Vec<D>::Zero();
    double stress = 0, area = 0;
    int contacts = 0;
    double stiffness = 0;
  };

  Walls() = default;
  Walls(const Scene<D>& scene, const State<D>& s);
  bool empty() const { return walls_.empty(); }
  std::size_t size() const { return walls_.size(); }

  // The step's move over [t, t + dt]: each wall's velocity at t + dt/2, then its
  // planar wall or its elements moved by v dt along d. Returns the largest move, squared,
  // and the largest move since `since_build` was last reset, squared (the Verlet list's
  // skin must cover the walls' moves as it covers the elements').
  struct Moved {
    double step2 = 0, since_build2 = 0;
  };
  // A servo whose fixed gain is above its limit stops the run here (StabilityError).
  Moved move(Scene<D>& scene, State<D>& s, double t, double dt, std::int64_t step);
  void list_rebuilt();

  // After a force evaluation: the planar walls' loads (one per planar wall) and the
  // sums (a group's wall elements), the contacts' stiffness for the servos (`stiffness`
  // of a group: count and stiffness), then the work of the step's move into e.
  template <class GroupStiffness>
  void measure(const std::vector<WallLoad<D>>& planar, const ElementSum<D>* sum,
               GroupStiffness&& group_stiffness, EnergyLedger& e, bool book);

  Reading reading(int w, const State<D>& s, const Scene<D>& scene) const;
  // Each wall's face now (model/wall_faces.hpp: the sample lies at x . d >= face).
  std::vector<double> faces() const;
  std::vector<double> faces_at_start() const;
  const std::vector<std::uint8_t>& members_mask(int w) const { return walls_[w].mask; }
  bool is_group(int w) const { return !walls_[w].members.empty(); }

  // The walls' state; restore() also puts the planar walls back where they were (the
  // wall elements' places come with the state).
  void save(CheckpointWriter& out) const;
  void restore(CheckpointReader& in, Scene<D>& scene);

 private:
  struct Wall {
    std::vector<int> members;          // a group's wall elements
    std::vector<std::uint8_t> mask;    // ... as a mask over all elements (servo groups)
    PlanarWall<D> start;               // a planar wall as the scene set it up
    double face0 = 0;                  // the face at the start
    double u = 0, v = 0, u_build = 0;  // displacement and velocity along d
    double du = 0;                     // the last step's move
    Vec<D> force = Vec<D>::Zero(), dashpot = Vec<D>::Zero();
    double stiffness = 0;
    int contacts = 0;
  };
  double area(int w) const;
  double stress(int w) const;
  double velocity(int w, double t, double dt, std::int64_t step) const;
  std::vector<MovingWall<D>> specs_;  // as the scene gives them
  std::vector<Wall> walls_;
};

// The walls' forces from the last evaluation; the work of the last move booked by the
// trapezoid rule (see above). `book`: false at set-up, when no move precedes it.
template <int D>
template <class GroupStiffness>
void Walls<D>::measure(const std::vector<WallLoad<D>>& planar, const ElementSum<D>* sum,
                       GroupStiffness&& group_stiffness, EnergyLedger& e, bool book) {
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    auto& m = walls_[w];
    Vec<D> force = Vec<D>::Zero(), dashpot = Vec<D>::Zero();
    if (m.members.empty()) {
      const auto& load = planar[specs_[w].planar_wall];
      force = load.force, dashpot = load.dashpot;
      m.stiffness = load.stiffness, m.contacts = load.contacts;
    } else {
      for (int i : m.members) force += sum[i].force, dashpot += sum[i].dashpot_force;
      if (specs_[w].drive == MovingWall<D>::Drive::Servo) {
        const auto [count, k] = group_stiffness(static_cast<int>(w));
        m.contacts = count, m.stiffness = k;
      }
    }
    if (book && m.du != 0) {
      const Vec<D> dx = m.du * specs_[w].direction;
      e.external_work -= 0.5 * (m.force + force).dot(dx);
      e.dissipated -= 0.5 * (m.dashpot + dashpot).dot(dx);
    }
    m.force = force, m.dashpot = dashpot;
  }
}

}  // namespace edem
