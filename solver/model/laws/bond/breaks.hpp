// How a pore-spring breaks (paper Sec. 2): the two criteria, the modes they give and the
// event a break records. Both bond laws (pore_spring_2d.hpp, sphere_bond.hpp) decide
// with them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

namespace edem {

// Why a pore-spring broke. The paper's two criteria give three modes, told apart by
// which force decided: `tension`, d / d0 > beta; `shear`, the Coulomb line
// |F_s| > C + mu F_n with C + mu F_n >= 0, so the tangential force decided; `apex`, the
// same line passed in tension beyond its apex (F_n < -C / mu), where it holds with no
// tangential force at all: a tensile break at C / mu, not a shear one. `bending`: the
// optional extreme-fibre criterion (beta_bending).
enum class BreakMode { Tension, Shear, Apex, Bending };
inline const char* to_string(BreakMode m) {
  switch (m) {
    case BreakMode::Tension:
      return "tension";
    case BreakMode::Shear:
      return "shear";
    case BreakMode::Apex:
      return "apex";
    case BreakMode::Bending:
      return "bending";
  }
  return "?";
}
inline constexpr BreakMode kBreakModes[] = {BreakMode::Tension, BreakMode::Shear, BreakMode::Apex,
                                            BreakMode::Bending};

// What a bond law says of a break: its mode, d / d0 and the forces then.
struct BreakLoad {
  BreakMode mode = BreakMode::Tension;
  double ratio = 0;  // d / d0 at the break
  double fn = 0;     // normal force, compression positive, N
  double fs = 0;     // tangential force magnitude, N
};
// A break as a run logs it: when, which spring, the law's account, and where.
struct BreakEvent : BreakLoad {
  double time = 0;
  std::int64_t step = 0;
  std::size_t spring = 0;
  int i = 0, j = 0, set = 0;
  double at[3] = {0, 0, 0};  // where: the midpoint of the two centres (x, y; z in 3-D), m
};

// The Coulomb line of a pore-spring, C + mu F_n (F_n compressive positive): the largest
// |F_s| it holds. One number type or lanes (the short kernels).
template <class T>
[[gnu::always_inline]] inline T coulomb_line(const T& cohesion, const T& mu, const T& fn) {
  return cohesion + mu * fn;
}

// The Coulomb criterion on the bond's own line C + mu F_n (F_n compressive positive):
// `exceeds(line)` says whether |F_s| passes it; where it does, past the apex (line < 0)
// the bond breaks in tension at C / mu, else in shear.
template <class Exceeds>
inline std::optional<BreakMode> coulomb_break(double line, Exceeds&& exceeds) {
  if (exceeds(line)) return line < 0 ? BreakMode::Apex : BreakMode::Shear;
  return std::nullopt;
}

}  // namespace edem
