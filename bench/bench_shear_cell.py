"""Speed of the rheometer cells: particle-steps per second, dry and wet, 1 and 2 threads.

Each measurement runs in its own process (OpenMP reads its thread count at start): the cell is
built exactly as a run builds it (walls or the periodic cell's preparation, sampling engines
included), sheared ``--warmup`` steps so that the lattice has broken up, then timed over
``--steps`` steps. Writes ``results/bench_shear_cell.csv`` (``--out`` to change it).

    /usr/bin/python3 bench/bench_shear_cell.py [--cell walls] [--case 2] [--threads 1 2]
        [--saturations 0 0.1]
    /usr/bin/python3 bench/bench_shear_cell.py --cell periodic --n-grains 1000 --threads 1
    YADE_PREFIX=<BUILD_DIR>/prefix /usr/bin/python3 bench/bench_shear_cell.py --threads 1 \
        --wet-laws engines plugin        (the wet runs with each pendular law, run option wet_law)

Both the wall-clock and the CPU time of the timed steps are recorded: on a machine shared with
other jobs the CPU time is the steadier measure of the cost.
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT)]


def build_cell(folder: Path, reset: bool = True, **run_params):
    """A cell built in YADE's current scene exactly as a run builds it (walls or the periodic
    cell's preparation, loads, sampling engines), its tables in ``folder`` (imports YADE)."""
    from base.run_params import RunParams
    from yade_scripts.runner import CELL_TYPES  # imports YADE
    from yade import O
    params = RunParams(out_dir=str(folder), **run_params)
    cell = CELL_TYPES[params.cell](params, Path(folder) / params.identifier())
    cell.run_dir.mkdir(parents=True, exist_ok=True)  # the contact law wrote its tables there
    if reset:
        O.reset()
    cell.build()
    cell.apply_loads()
    cell.activate()
    return cell


def measure(cell_type: str, case: int, n_z: int, n_grains: int, saturation: float, inertia: float,
            warmup: int, steps: int, verlet_dist: float | None = None,
            wet_law: str = "engines") -> dict:
    """One measurement in this process (imports YADE)."""
    with tempfile.TemporaryDirectory() as tmp:
        build_cell(Path(tmp), cell=cell_type, case=case, n_z=n_z, n_grains=n_grains,
                   saturation=saturation, inertia_number=inertia, wet_law=wet_law)
        from yade import O, InsertionSortCollider  # on the path once build_cell imported YADE
        collider = next(e for e in O.engines if isinstance(e, InsertionSortCollider))
        if verlet_dist is not None:
            collider.verletDist = verlet_dist
        O.run(warmup, True)
        start, start_cpu = time.perf_counter(), time.process_time()
        O.run(steps, True)
        wall, cpu = time.perf_counter() - start, time.process_time() - start_cpu
        spheres = sum(1 for b in O.bodies if not b.isClump)
    return {"cell": cell_type, "case": case, "n_z": n_z, "saturation": saturation,
            "wet_law": wet_law if saturation > 0 else "", "inertia_number": inertia,
            "threads": int(os.environ.get("OMP_NUM_THREADS", "0")), "spheres": spheres,
            "steps": steps, "wall_s": wall, "particle_steps_per_s": spheres * steps / wall,
            "cpu_s": cpu, "particle_steps_per_cpu_s": spheres * steps / cpu,
            "time_step_s": O.dt, "verlet_dist": collider.verletDist,
            "pairs": len(O.interactions), "contacts": O.interactions.countReal(),
            "collider_runs": collider.numAction}


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--cell", choices=["walls", "periodic"], default="walls")
    p.add_argument("--case", type=int, default=2)
    p.add_argument("--n-grains", type=int, default=1000, help="periodic cell only")
    p.add_argument("--n-z", type=int, default=1)
    p.add_argument("--inertia-number", type=float, default=8e-3)
    p.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    p.add_argument("--saturations", type=float, nargs="+", default=[0.0, 0.1])
    p.add_argument("--wet-laws", nargs="+", default=["engines"],
                   help="pendular law of the wet runs (run option wet_law): engines, plugin")
    p.add_argument("--warmup", type=int, default=20000)
    p.add_argument("--steps", type=int, default=10000)
    p.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    p.add_argument("--verlet-dist", type=float,
                   help="collider Verlet distance (negative: times the smallest radius); "
                        "default YADE's")
    p.add_argument("--out", type=Path, default=ROOT / "results" / "bench_shear_cell.csv")
    args = p.parse_args(argv)
    if args.child:
        print(json.dumps(measure(args.cell, args.case, args.n_z, args.n_grains,
                                 args.saturations[0], args.inertia_number, args.warmup,
                                 args.steps, args.verlet_dist, args.wet_laws[0])))
        return
    import pandas as pd
    from base.provenance import write_with_provenance
    rows = []
    runs = [(S, law) for S in args.saturations for law in (args.wet_laws if S > 0 else ["engines"])]
    for threads in args.threads:
        for S, law in runs:
            env = {**os.environ, "OMP_NUM_THREADS": str(threads), "PYTHONPATH": str(ROOT)}
            out = subprocess.run(
                [sys.executable, __file__, "--child", "--cell", args.cell, "--case", str(args.case),
                 "--n-z", str(args.n_z), "--n-grains", str(args.n_grains),
                 "--inertia-number", str(args.inertia_number), "--saturations",
                 str(S), "--wet-laws", law, "--warmup", str(args.warmup), "--steps", str(args.steps),
                 *(["--verlet-dist", str(args.verlet_dist)] if args.verlet_dist is not None
                   else [])],
                env=env, capture_output=True, text=True, check=True)
            rows.append(json.loads(out.stdout.strip().splitlines()[-1]))
            print(rows[-1], flush=True)
    frame = pd.DataFrame(rows)
    print(frame[["threads", "saturation", "wet_law", "spheres", "particle_steps_per_s",
                 "particle_steps_per_cpu_s"]].to_string(index=False))
    write_with_provenance(frame, args.out, {k: str(v) for k, v in vars(args).items()})


if __name__ == "__main__":
    main()
