# YADE twin of edem's bonded throughput lattices (bench/bench_settling.cpp): every touching
# pair bonded (CohFrictMat, cohesion with moments: YADE's pore-spring), settling on a floor
# under gravity, dt = 1e-4 s; 300 steps, then 200 timed.
# - 2-D (BM_SettlingBonded): a side x side hexagonal lattice of touching r = 0.1 m
#   spheres held to the xy plane;
# - 3-D (BM_Settling3DBonded): a side^3 simple cubic lattice of them.
#   yade -n -x configs/yade/bonded_lattice.py SIDE [DIMENSION]
# Prints one line: YADE_RATE <element-steps per second> <elements> <bonds>.
import math
import sys
import time

from yade import O, utils
from yade.wrapper import (Bo1_Sphere_Aabb, Bo1_Wall_Aabb, CohFrictMat, ForceResetter, FrictMat,
                          Ip2_FrictMat_FrictMat_FrictPhys,
                          Ig2_Sphere_Sphere_ScGeom6D, Ig2_Wall_Sphere_ScGeom,
                          InsertionSortCollider, InteractionLoop,
                          Ip2_CohFrictMat_CohFrictMat_CohFrictPhys,
                          Law2_ScGeom6D_CohFrictPhys_CohesionMoment,
                          Law2_ScGeom_FrictPhys_CundallStrack, NewtonIntegrator)

args = [a for a in sys.argv[1:] if a.isdigit()]
side = int(args[0]) if args else 100
dimension = int(args[1]) if len(args) > 1 else 2
r = 0.1
# k_n = 2 E r1 r2 / (r1 + r2) = E r: E = 6e8 gives edem's k_en = 6e7 N/m.
mat = O.materials.append(CohFrictMat(young=6.0e8, poisson=0.25, density=2500,
                                     frictionAngle=math.atan(1.0), isCohesive=True,
                                     normalCohesion=1e12, shearCohesion=1e12,
                                     momentRotationLaw=True))
if dimension == 2:
    for j in range(side):
        for i in range(side):
            x = 0.1 + 2 * r * i + (r if j % 2 else 0.0)
            y = 0.1 + math.sqrt(3) * r * j
            O.bodies.append(utils.sphere((x, y, 0), r, material=mat, fixed=False))
    for b in O.bodies:
        b.state.blockedDOFs = "zXY"  # held to the plane, turning about z only
else:
    for i in range(side):
        for j in range(side):
            for k in range(side):
                O.bodies.append(utils.sphere((0.1 + 2 * r * i, 0.1 + 2 * r * j, 0.1 + 2 * r * k),
                                             r, material=mat, fixed=False))
# The floor in plain friction (a CohFrictMat wall meets the spheres in ScGeom, which the
# cohesive law does not take).
floor = O.materials.append(FrictMat(young=6.0e8, poisson=0.25, density=2500,
                                    frictionAngle=math.atan(1.0)))
up = 1 if dimension == 2 else 2  # the floor's normal axis, against gravity
O.bodies.append(utils.wall(0, axis=up, sense=1, material=floor))
n = side ** dimension
O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(aabbEnlargeFactor=1.01), Bo1_Wall_Aabb()]),
    InteractionLoop(
        [Ig2_Sphere_Sphere_ScGeom6D(interactionDetectionFactor=1.01), Ig2_Wall_Sphere_ScGeom()],
        [Ip2_CohFrictMat_CohFrictMat_CohFrictPhys(setCohesionNow=True,
                                                  setCohesionOnNewContacts=False),
         Ip2_FrictMat_FrictMat_FrictPhys()],
        [Law2_ScGeom6D_CohFrictPhys_CohesionMoment(useIncrementalForm=True,
                                                   always_use_moment_law=True),
         Law2_ScGeom_FrictPhys_CundallStrack()]),
    NewtonIntegrator(gravity=tuple(-9.81 if a == up else 0.0 for a in range(3)), damping=0.0),
]
O.dt = 1.0e-4
O.run(1, True)  # the bonds form on the touching pairs
bonds = sum(1 for i in O.interactions if i.isReal and hasattr(i.phys, "cohesionBroken")
            and not i.phys.cohesionBroken)
O.run(299, True)
start = time.perf_counter()
O.run(200, True)
wall = time.perf_counter() - start
print(f"YADE_RATE {n * 200 / wall} {n} {bonds}", flush=True)
