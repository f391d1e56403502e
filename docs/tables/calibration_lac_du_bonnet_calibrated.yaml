name: Lac du Bonnet granite
source: 'Potyondy, D.O. and Cundall, P.A. (2004), A bonded-particle model for rock,
  Int. J. Rock Mech. Min. Sci. 41, 1329-1364, Table 2 (the laboratory properties of
  Lac du Bonnet granite from Martin 1997 and Martin & Chandler 1994): E = 69 +- 5.8
  GPa, nu = 0.26 +- 0.04, UCS = 200 +- 22 MPa, Brazilian sigma_t = 9.3 +- 1.3 MPa,
  Hoek-Brown m_i = 28.9, and a Mohr-Coulomb fit of phi = 59 deg, c = 30 MPa for sigma_3
  of 0-10 MPa. sigma_ci / UCS: 0.3-0.5 (Martin & Chandler 1994). Transcribed from
  the paper''s table; the spreads are its +- one standard deviation.'
target:
  E:
    value: 69000000000.0
    sd: 5800000000.0
    tolerance: 0.05
    unit: Pa
  nu:
    value: 0.26
    sd: 0.04
    tolerance: 0.05
  ucs:
    value: 200000000.0
    sd: 22000000.0
    tolerance: 0.05
    unit: Pa
  tensile_strength:
    value: 9300000.0
    sd: 1300000.0
    tolerance: 0.05
    unit: Pa
  phi:
    value: 59.0
    tolerance: 3.0
    unit: deg
  c:
    value: 30000000.0
    unit: Pa
  m_i:
    value: 28.9
  sigma_ci_ratio:
    range:
    - 0.3
    - 0.5
tests:
- ucs
- brazilian
- tension
- biaxial
confinements:
- 0.05
- 0.1
- 0.25
- 0.5
sizes:
  small: configs/rock/small/ucs.yaml
  large: configs/rock/large/ucs.yaml
rates:
- 0.5
parameters:
  stiffness: 92115507049.68987
  shear_ratio: 0.8
  tension_strain: 0.00015721019189382708
  cohesion: 101270.96697725235
  friction: 1.0
search:
  method: nelder-mead
  simplex: 0.1
  start:
    stiffness: 60000000000.0
    tension_strain: 0.0001369
    cohesion: 58790.0
  moves:
    tension_strain:
      range:
      - 5.0e-05
      - 0.002
      log: true
    cohesion:
      range:
      - 10000.0
      - 1000000.0
      log: true
  match:
  - E
  - ucs
  - tensile_strength
  seeds:
  - 7
  - 8
  - 9
  max_evaluations: 30
calibrated:
  evaluations: 31
  method: nelder-mead
  achieved:
    E: 63470000000.0
    nu: 0.7198
    ucs: 194600000.0
    tensile_strength: 8988000.0
