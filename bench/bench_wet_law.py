"""Cost of wetness in the rheometer cells, side by side in ONE process: dry, wet with YADE's
capillary engine (run option ``wet_law = 'engines'``) and wet with the compiled ConstantBridge Law2
(``wet_law = 'plugin'``, when its plugin is loaded), in each cell as a run builds it.

The variants of a cell are three YADE scenes of the same process (``bench_shear_cell.build_cell``),
sheared ``--warmup`` steps each, then advanced in turn ``--chunk`` steps at a time, the order
rotating, so that a change of the machine's load falls on all of them alike; wall-clock and CPU
time per variant, the number of real interactions (contacts and bridges) at the end, and the cost
against the dry variant. Writes ``results/bench_wet_law.csv`` with provenance.

    YADE_PREFIX=<BUILD_DIR>/prefix OMP_NUM_THREADS=1 PYTHONPATH=. /usr/bin/python3 \\
        bench/bench_wet_law.py [--cells walls periodic] [--saturation 0.1] [--steps 10000]
"""
from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT)]

from bench.bench_shear_cell import build_cell  # noqa: E402
from capillary_law.plugin.plugin_law import plugin_available  # noqa: E402  (imports YADE)
from yade import O  # noqa: E402

CELL_OPTIONS = {"walls": {"case": 2, "n_z": 1, "inertia_number": 8e-3},
                "periodic": {"n_grains": 1000, "inertia_number": 0.01}}
"""The cells as the campaigns run them: Table 2 case 2 (the Fig. 12 point), the periodic cell."""


def variants(saturation: float) -> dict:
    out = {"dry": {"saturation": 0.0}, "wet_engines": {"saturation": saturation, "wet_law": "engines"}}
    if plugin_available():
        out["wet_plugin"] = {"saturation": saturation, "wet_law": "plugin"}
    return out


def interleaved(cell: str, saturation: float, warmup: int, steps: int, chunk: int, folder: Path):
    """Rows of one cell: each variant built in its own scene, then timed in turn."""
    scenes = {}
    for i, (name, options) in enumerate(variants(saturation).items()):
        if i:
            O.switchToScene(O.addScene())
        built = build_cell(folder / name, reset=(i == 0), cell=cell, **CELL_OPTIONS[cell], **options)
        O.run(warmup, True)
        scenes[name] = (O.thisScene, built)
    wall, cpu = dict.fromkeys(scenes, 0.0), dict.fromkeys(scenes, 0.0)
    order = list(scenes)
    for c in range(steps // chunk):
        for name in order[c % len(order):] + order[:c % len(order)]:
            scene, built = scenes[name]
            O.switchToScene(scene)
            built.activate()
            start, start_cpu = time.perf_counter(), time.process_time()
            O.run(chunk, True)
            wall[name] += time.perf_counter() - start
            cpu[name] += time.process_time() - start_cpu
    rows = []
    for name, (scene, built) in scenes.items():
        O.switchToScene(scene)
        spheres = sum(1 for b in O.bodies if not b.isClump)
        n = spheres * chunk * (steps // chunk)
        rows.append({"cell": cell, "variant": name, "saturation": built.params.saturation,
                     "spheres": spheres, "steps": chunk * (steps // chunk), "wall_s": wall[name],
                     "cpu_s": cpu[name], "particle_steps_per_s": n / wall[name],
                     "particle_steps_per_cpu_s": n / cpu[name],
                     "real_interactions": O.interactions.countReal()})
    for row in rows:
        row["cost_vs_dry_wall"] = rows[0]["particle_steps_per_s"] / row["particle_steps_per_s"]
        row["cost_vs_dry_cpu"] = rows[0]["particle_steps_per_cpu_s"] / row["particle_steps_per_cpu_s"]
        row["interactions_vs_dry"] = row["real_interactions"] / rows[0]["real_interactions"]
    O.switchToScene(0)
    return rows


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--cells", nargs="+", choices=list(CELL_OPTIONS), default=list(CELL_OPTIONS))
    p.add_argument("--saturation", type=float, default=0.1)
    p.add_argument("--warmup", type=int, default=10000)
    p.add_argument("--steps", type=int, default=10000)
    p.add_argument("--chunk", type=int, default=500)
    p.add_argument("--out", type=Path, default=ROOT / "results" / "bench_wet_law.csv")
    args = p.parse_args(argv)
    import pandas as pd
    from base.provenance import write_with_provenance
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for cell in args.cells:
            rows += interleaved(cell, args.saturation, args.warmup, args.steps, args.chunk,
                                Path(tmp) / cell)
    frame = pd.DataFrame(rows)
    print(frame[["cell", "variant", "particle_steps_per_s", "particle_steps_per_cpu_s",
                 "cost_vs_dry_wall", "cost_vs_dry_cpu", "real_interactions"]].to_string(index=False))
    write_with_provenance(frame, args.out, {k: str(v) for k, v in vars(args).items()},
                          plugin_loaded=plugin_available())


if __name__ == "__main__":
    main()
