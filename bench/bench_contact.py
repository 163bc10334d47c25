"""Cost of wetness: particle-steps per second of one periodic assembly, dry and wet, in one run.

A random assembly of ``--grains`` Table 1 grains is compacted isotropically in a periodic cell
(dry) to packing fraction ``--packing``; the same positions are then sheared homogeneously
(``O.cell.velGrad``) under each contact law in turn, alternating the laws ``--repeats`` times so
that a change of machine load affects both alike. Prints a table and writes it as CSV.

    [OMP_NUM_THREADS=2] /usr/bin/python3 bench/bench_contact.py [--grains 1250] [--steps 4000]
"""
from __future__ import annotations

import argparse
import math
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT)]

import capillary_law.yade_env  # noqa: E402,F401  (before yade: its path, quiet import)
import pandas as pd  # noqa: E402
from yade import (O, Bo1_Sphere_Aabb, ForceResetter, InsertionSortCollider,  # noqa: E402
                  Matrix3, NewtonIntegrator, Vector3, pack, timing, utils)

from base.materials import GrainMaterial  # noqa: E402
from capillary_law.yade_contact import contact_law  # noqa: E402
from base.provenance import write_with_provenance  # noqa: E402

TIME_STEP_SAFETY = 0.3


def build(material, saturation, table_dir, positions, cell_size, law_of=contact_law, reset=True):
    """The assembly in a periodic cell under the law ``law_of(material, saturation, table_dir)``
    (``reset=False`` adds it to the current scene's ``O``)."""
    if reset:
        O.reset()
    law = law_of(material, saturation, table_dir)
    O.periodic = True
    O.cell.setBox(cell_size)
    O.materials.append(law.material)
    for center in positions:
        O.bodies.append(utils.sphere(center, material.particle_radius_m, material=law.material))
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                 law.interaction_loop, *law.after_interactions, NewtonIntegrator(damping=0.0)]
    O.dt = TIME_STEP_SAFETY * material.rayleigh_time_step_s
    return law


def packing_fraction(material):
    return len(O.bodies) * 4 / 3 * math.pi * material.particle_radius_m**3 / O.cell.volume


def compacted_assembly(material, grains, packing, seed):
    """Positions and cell size of a dry random assembly compacted to ``packing``."""
    R = material.particle_radius_m
    side = (grains * 4 / 3 * math.pi * R**3 / 0.25) ** (1 / 3)  # a cloud loose enough to place
    sp = pack.SpherePack()
    sp.makeCloud(Vector3(0, 0, 0), Vector3(side, side, side), rMean=R, rRelFuzz=0,
                 num=grains, periodic=True, seed=seed)
    build(material, 0.0, None, [c for c, _ in sp], Vector3(side, side, side))
    rate = -20.0
    O.cell.velGrad = Matrix3(rate, 0, 0, 0, rate, 0, 0, 0, rate)
    while packing_fraction(material) < packing:
        O.run(100, True)
    O.cell.velGrad = Matrix3.Zero
    return [b.state.pos for b in O.bodies], O.cell.size


def measure(material, saturation, table_dir, assembly, shear_rate, steps, engine_timing=False):
    build(material, saturation, table_dir, *assembly)
    O.cell.velGrad = Matrix3(0, shear_rate, 0, 0, 0, 0, 0, 0, 0)
    O.run(steps // 4, True)  # let contacts and bridges settle in before timing
    O.timingEnabled = engine_timing
    timing.reset()
    start = time.perf_counter()
    O.run(steps, True)
    wall = time.perf_counter() - start
    if engine_timing:
        print(f"engine times at S = {saturation}:")
        timing.stats()
        O.timingEnabled = False
    return {"saturation": saturation, "grains": len(O.bodies), "steps": steps,
            "wall_s": wall, "particle_steps_per_s": len(O.bodies) * steps / wall,
            "real_interactions": O.interactions.countReal()}


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--grains", type=int, default=1250)
    p.add_argument("--packing", type=float, default=0.60)
    p.add_argument("--shear-rate", type=float, default=5.0, help="1/s")
    p.add_argument("--steps", type=int, default=4000)
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--saturations", type=float, nargs="+", default=[0.0, 0.1])
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--engine-timing", action="store_true",
                   help="also print the time of each engine (O.timingEnabled; slows the run)")
    p.add_argument("--out", type=Path, default=ROOT / "results" / "bench_contact.csv")
    args = p.parse_args(argv)
    material = GrainMaterial.load()
    assembly = compacted_assembly(material, args.grains, args.packing, args.seed)
    rows = []
    with tempfile.TemporaryDirectory() as tables:
        for repeat in range(args.repeats):
            for S in args.saturations:
                rows.append({"repeat": repeat, **measure(material, S, Path(tables), assembly,
                                                         args.shear_rate, args.steps,
                                                         args.engine_timing)})
                print(rows[-1], flush=True)
    frame = pd.DataFrame(rows)
    dry = statistics.median(frame[frame.saturation == 0.0].particle_steps_per_s)
    print(f"\n{'S':>6} {'median particle-steps/s':>24} {'cost vs dry':>12} {'interactions':>13}")
    for S, group in frame.groupby("saturation"):
        rate = statistics.median(group.particle_steps_per_s)
        print(f"{S:6.2f} {rate:24.4g} {dry / rate:12.3f} {int(group.real_interactions.median()):13d}")
    write_with_provenance(frame, args.out, vars(args) | {"out": str(args.out)},
                          time_step_s=TIME_STEP_SAFETY * material.rayleigh_time_step_s)


if __name__ == "__main__":
    main()
