"""Same assembly, same shear, wet: per-body forces with the engines law vs the plugin law after n steps.

    YADE_PREFIX=<BUILD_DIR>/prefix PYTHONPATH=. /usr/bin/python3 capillary_law/plugin/check_equivalence.py 1 10 100 300
Agreement to round-off at first (the two laws add the same forces in another order), then the
usual exponential divergence of a sheared granular assembly.
"""
import sys
import tempfile
from pathlib import Path

import numpy as np

from capillary_law.plugin import bench_plugin as P
from yade import O, Matrix3, utils

material = P.B.GrainMaterial.load()
assembly = P.B.compacted_assembly(material, 1250, 0.60, 1)
tables = Path(tempfile.mkdtemp())


def run(name, steps):
    P.B.build(material, 0.1, tables, *assembly, law_of=P.LAWS[name][0])
    O.cell.velGrad = Matrix3(0, 5.0, 0, 0, 0, 0, 0, 0, 0)
    O.run(steps, True)
    forces = np.array([O.forces.f(i) for i in range(len(O.bodies))])
    positions = np.array([O.bodies[i].state.pos for i in range(len(O.bodies))])
    return forces, positions, O.interactions.countReal(), utils.getCapillaryStress(0, True)[0, 1]


for n in [int(a) for a in sys.argv[1:]] or [1, 10, 100]:
    fe, xe, ie, ce = run("wet_engines", n)
    fp, xp, ip, cp = run("wet_plugin", n)
    print(f"n={n:5d}: max|f_e - f_p|/max|f_e| = {np.abs(fe - fp).max() / np.abs(fe).max():.3e}, "
          f"max|x_e - x_p| = {np.abs(xe - xp).max():.3e} m, interactions {ie} vs {ip}, "
          f"capillary stress xy {ce:.6g} vs {cp:.6g} Pa", flush=True)
