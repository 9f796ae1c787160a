# YADE's concrete model (CpmMat / Law2_ScGeom_CpmPhys_Cpm, "ConcretePM") on the spheres of a
# dem_specimen data file: the same centres and radii, interaction radius = our gamma (links between
# all pairs with D <= gamma (Ri + Rj), as create_links), the same top-centre patch launched at vimp.
# Run by bench/run_bench.py as:
#   yade -n -x -j THREADS bench/yade_cpm.py DATA GAMMA STEPS REPEAT VIMP DT LX LY LZ
# (DT <= 0: 0.2 PWaveTimeStep(); LX LY LZ: the slab, whose top-centre patch is launched)
# and prints one line "BENCH_YADE {json}" (per-repeat wall times of O.run(STEPS), counts).
import json
import math
import sys
import time

import numpy as np

data, gamma, steps, repeat, vimp, dt = (sys.argv[1], float(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]),
                                        float(sys.argv[5]), float(sys.argv[6]))
lx, ly, lz = (float(x) for x in sys.argv[7:10]) if len(sys.argv) >= 10 else (1.0, 1.0, 0.1)
t_load = time.time()
rows = []
with open(data) as f:
    for line in f:
        if line.startswith("Atoms"):
            break
    for line in f:
        s = line.split()
        if not s:
            if rows:
                break
            continue
        if not s[0].isdigit():
            break
        rows.append(s)
a = np.array(rows, dtype=float)     # id mol type diameter density x y z
del rows
rho = float(a[0, 4])
# CPM parameters of YADE's examples/concrete/uniax.py, with our concrete's E, T (3.5 MPa)
mat = O.materials.append(CpmMat(young=30e9, poisson=0.2, frictionAngle=math.atan(0.8), sigmaT=3.5e6,
                                epsCrackOnset=1e-4, relDuctility=30, density=rho))
O.bodies.append([sphere((float(x), float(y), float(z)), 0.5 * float(d), material=mat)
                 for d, x, y, z in zip(a[:, 3], a[:, 5], a[:, 6], a[:, 7])])
# the patch of bench/inputs/in.slab: a disc of radius 0.1 lx about the centre, above z = 0.7 lz
inpatch = ((a[:, 5] - 0.5 * lx) ** 2 + (a[:, 6] - 0.5 * ly) ** 2 < (0.1 * lx) ** 2) & (a[:, 7] > 0.7 * lz)
for i in np.nonzero(inpatch)[0]:
    O.bodies[int(i)].state.vel = Vector3(0, 0, -vimp)
O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(aabbEnlargeFactor=gamma, label='is2aabb')]),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom(interactionDetectionFactor=gamma, label='ss2sc')],
                    [Ip2_CpmMat_CpmMat_CpmPhys()],
                    [Law2_ScGeom_CpmPhys_Cpm()]),
    NewtonIntegrator(damping=0.0),
]
# fixed step: DT > 0 as given, else 0.2 PWaveTimeStep() (GlobalStiffnessTimeStepper gave 4e-6 s
# here, 3.5x our critical step, and the run exploded; 0.5 PWaveTimeStep() explodes too, 0.2 keeps
# the kinetic energy bounded: ke_end is reported)
O.dt = dt if dt > 0 else 0.2 * PWaveTimeStep()
t_load = time.time() - t_load
t0 = time.time()
O.step()                               # creates the links (D <= gamma (Ri + Rj))
ss2sc.interactionDetectionFactor = 1.0
is2aabb.aabbEnlargeFactor = 1.0
first_step_s = time.time() - t0
links0 = O.interactions.countReal()
ke0 = kineticEnergy()
runs = []
for r in range(repeat):
    t0 = time.time()
    O.run(steps, True)
    runs.append(time.time() - t0)
print("BENCH_YADE " + json.dumps({"atoms": len(O.bodies), "links": links0, "links_end": O.interactions.countReal(),
                                  "steps": steps, "dt": O.dt, "dt_mode": "given" if dt > 0 else "0.2 PWaveTimeStep", "threads": O.numThreads, "ke0": ke0, "ke_end": kineticEnergy(), "loop_s": runs,
                                  "load_s": t_load, "first_step_s": first_step_s,
                                  "yade_version": version}), flush=True)
