// Energy terms of a run. Dissipation is summed from each dissipative mechanism
// (dashpots, Coulomb slip, global damping, broken pore-springs, released contact
// history), never inferred from the balance, so the balance is a real check.
#pragma once

namespace edem {

// What one force evaluation adds up over all springs.
struct SpringTally {
  double elastic_element = 0;  // stored in element-springs now, J
  double elastic_pore = 0;     // stored in pore-springs now, J
  double dissipated = 0;       // dissipated during this step, J
};

struct EnergyLedger {
  double kinetic_translational = 0;
  double kinetic_rotational = 0;
  double gravitational = 0;  // -sum m g.x, relative to the origin
  double elastic_element = 0;
  double elastic_pore = 0;
  double external_work = 0;  // work of the external accelerations of eq. (3)
  double dissipated = 0;

  double mechanical() const {
    return kinetic_translational + kinetic_rotational + gravitational + elastic_element +
           elastic_pore;
  }
  // Energy present + dissipated - work put in: constant for an exact integrator.
  double balance() const { return mechanical() + dissipated - external_work; }
};

}  // namespace edem
