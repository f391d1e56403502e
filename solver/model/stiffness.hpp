// What each law declares once for the time-step bound (critical_step.cpp): its stiffness
// and dashpot along each mode of a pair, at set-up. The bound assembles these and reads no
// law's coefficients itself, so a law's change of stiffness reaches the critical step
// through its declaration alone.
#pragma once

namespace edem {

// One mode of a pair's linearised law: force (or moment) -k u - c du/dt.
struct ModeStiffness {
  double k = 0, c = 0;
};

// A pair's modes: normal along the line, shear across it (at the common point, with the
// lever arms), and the relative rotations: 2-D `rotation` is the rotational spring;
// 3-D `rotation` is bending (about both axes across the line) and `twist` the turn about
// the line. Unused modes stay zero.
struct PairStiffness {
  ModeStiffness normal, shear, rotation, twist;
  bool rotational() const { return rotation.k > 0 || rotation.c > 0; }
  bool twisting() const { return twist.k > 0 || twist.c > 0; }
};

}  // namespace edem
