// Energy terms of a run. Dissipation is summed from each dissipative mechanism
// (dashpots, Coulomb slip, global damping, broken pore-springs, released contact
// history), never inferred from the balance, so the balance is a real check.
#pragma once

namespace edem {

// The rolling and twisting couples' loss, J: their sliders', their dashpots' and their
// springs' released at a contact's end (ContactForce::rolling_lost).
struct CoupleLoss {
  double rolling = 0, twisting = 0;
  void add(const CoupleLoss& o) { rolling += o.rolling, twisting += o.twisting; }
};

// What one force evaluation adds up over all springs.
struct SpringTally {
  double elastic_element = 0;  // stored in element-springs now, J
  double elastic_pore = 0;     // stored in pore-springs now, J
  double dissipated = 0;       // dissipated during this step, J
  CoupleLoss couples;          // this step's loss of the couples (their dashpots' too)
};

struct EnergyLedger {
  double kinetic_translational = 0;
  double kinetic_rotational = 0;
  double gravitational = 0;  // -sum m g.x, relative to the origin
  double elastic_element = 0;
  double elastic_pore = 0;
  double external_work = 0;  // work of the external accelerations of eq. (3)
  double dissipated = 0;
  // Of `dissipated`, the rolling and the twisting couples' share (contact_law.rolling,
  // .twisting): their sliders, their dashpots' work at the dashpots' spins (the kicks book
  // it exactly, element_step.hpp; this share agrees to O(dt^2) a step), and their springs
  // released at a contact's end. An account of the total, not a term of the balance.
  double dissipated_rolling = 0;
  double dissipated_twisting = 0;

  double mechanical() const {
    return kinetic_translational + kinetic_rotational + gravitational + elastic_element +
           elastic_pore;
  }
  // Energy present + dissipated - work put in: constant for an exact integrator.
  double balance() const { return mechanical() + dissipated - external_work; }
};

}  // namespace edem
