"""Two-grain check of the contact law: a touching pair pulled apart at constant speed (Eq. 23).

Grain 0 is fixed at the origin; grain 1 starts at a surface gap along x and moves at a prescribed
speed. The force on grain 0 along x is the attraction (positive towards grain 1). The run prints
the measured attraction beside F_cap of Eq. 8 and the gap at which the bridge broke beside the
rupture distance of Eq. 9, and writes the samples as CSV.

    /usr/bin/python3 -m yade_scripts.two_grain [--saturation 0.1] [--out runs/demo/two_grain.csv]
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import capillary_law.yade_env  # noqa: F401  (before yade: its path, quiet import)
import numpy as np
import pandas as pd
from yade import O, Bo1_Sphere_Aabb, ForceResetter, InsertionSortCollider, NewtonIntegrator, Vector3, utils

from base.cli import OneLineParser
from base.materials import GrainMaterial, MaterialError
from capillary_law.yade_contact import contact_law

TIME_STEP = 1e-6


def build_pair(omega, law, radius, gap, gravity=(0, 0, 0), second_fixed=True):
    """Grain 0 fixed at the origin, grain 1 at surface gap ``gap`` along x (negative: overlap)."""
    omega.materials.append(law.material)
    a = omega.bodies.append(utils.sphere((0, 0, 0), radius, fixed=True, material=law.material))
    b = omega.bodies.append(utils.sphere((2 * radius + gap, 0, 0), radius, fixed=second_fixed,
                                         material=law.material))
    omega.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                     law.interaction_loop, *law.after_interactions,
                     NewtonIntegrator(damping=0.0, gravity=gravity)]
    omega.dt = TIME_STEP
    return a, b


def drive(omega, a, b, speed, steps, every=10):
    """Move grain b along x at ``speed``; sample surface gap, force on a along x, bridges."""
    radii = omega.bodies[a].shape.radius + omega.bodies[b].shape.radius
    omega.bodies[b].state.vel = Vector3(speed, 0, 0)
    rows = []
    for _ in range(steps // every):
        for _ in range(every):
            omega.step()  # O.run(n, True) costs ~40 ms a call in waiting
        gap = (omega.bodies[b].state.pos - omega.bodies[a].state.pos).norm() - radii
        rows.append((gap, omega.forces.f(a)[0], omega.interactions.countReal()))
    return np.array(rows).T


def main(argv=None) -> int:
    p = OneLineParser(prog="yade_scripts.two_grain", description=__doc__.splitlines()[0],
                                formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    p.add_argument("--saturation", type=float, default=0.1,
                   help="water saturation S, a fraction in [0, 1]")
    p.add_argument("--material", default="table1_sand",
                   help="material file: a name in materials/ or a path to a .toml file")
    p.add_argument("--speed", type=float, default=0.05, help="separation speed (m/s), > 0")
    p.add_argument("--out", type=Path, default=Path("runs/demo/two_grain.csv"),
                   help="CSV of the samples (gap_m, attraction_N, bridges)")
    args = p.parse_args(argv)
    try:
        if not (math.isfinite(args.saturation) and 0.0 <= args.saturation <= 1.0):
            raise ValueError(f"saturation = {args.saturation!r} must lie in [0, 1] (a fraction)")
        if not (math.isfinite(args.speed) and args.speed > 0):
            raise ValueError(f"speed = {args.speed!r} must be > 0 (m/s)")
        material = GrainMaterial.load(args.material)
    except (ValueError, MaterialError) as err:
        sys.stderr.write(f"two_grain: error: {err}\n")
        return 2
    args.out.parent.mkdir(parents=True, exist_ok=True)
    law = contact_law(material, args.saturation, args.out.parent / "capillary_tables")
    water = law.water
    reach = max(water.rupture_distance_m, 0.2 * material.particle_radius_m)
    O.reset()
    a, b = build_pair(O, law, material.particle_radius_m, gap=-1e-7)
    gap, force, bridges = drive(O, a, b, args.speed, int(1.3 * reach / args.speed / TIME_STEP))
    pd.DataFrame({"gap_m": gap, "attraction_N": force, "bridges": bridges}).to_csv(
        args.out, index=False, float_format="%.10g")
    print(f"two-grain check at S = {100 * args.saturation:g} % ({water.regime}); samples: {args.out}")
    separated = gap > 0
    if water.capillary_force_N > 0:
        held = separated & (force > 0)
        print(f"  attraction while separated: {force[held].mean():.6e} N "
              f"(F_cap of Eq. 8: {water.capillary_force_N:.6e} N, ratio "
              f"{force[held].mean() / water.capillary_force_N:.5f})")
        print(f"  bridge broke at gap {1e3 * gap[held].max():.4f} mm "
              f"(rupture distance of Eq. 9: {1e3 * water.rupture_distance_m:.4f} mm)")
    else:
        print(f"  largest force once separated: {np.abs(force[separated]).max():.3e} N (no bridge)")
    O.reset()
    return 0


if __name__ == "__main__":
    sys.exit(main())
