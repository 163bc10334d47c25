"""Cost of wetness, three laws in ONE run: dry Hertz-Mindlin, wet with YADE's tabulated capillary
engine (capillary_law.yade_contact, the current law) and wet with the compiled ConstantBridge Law2.

Same assembly and protocol as bench/bench_contact.py, whose functions it reuses: 1250 Table 1
grains compacted (dry) to packing 0.60 in a periodic cell, sheared at 5 1/s under each law in turn,
the laws alternating ``--repeats`` times; timed after ``steps // 4`` settling steps.

    YADE_PREFIX=<BUILD_DIR>/prefix PYTHONPATH=. /usr/bin/python3 capillary_law/plugin/bench_plugin.py \
        [--steps 4000] [--repeats 5] [--engine-timing] [--out bench_plugin.csv] [--interleave 200]

``--interleave CHUNK``: the three laws in three scenes of one process, CHUNK steps each in turn
(on a loaded machine the alternating runs scatter; this keeps the load the same for all three).
"""
from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path[:0] = [str(ROOT)]

import bench.bench_contact as B  # noqa: E402
from capillary_law.plugin.plugin_law import plugin_contact_law  # noqa: E402
from capillary_law.yade_contact import contact_law  # noqa: E402
from yade import O, Matrix3, timing, utils  # noqa: E402

LAWS = {"dry": (contact_law, False), "wet_engines": (contact_law, True),
        "wet_plugin": (plugin_contact_law, True)}


def measure(material, name, saturation, table_dir, assembly, shear_rate, steps, engine_timing):
    factory, wet = LAWS[name]
    B.build(material, saturation if wet else 0.0, table_dir, *assembly, law_of=factory)
    O.cell.velGrad = Matrix3(0, shear_rate, 0, 0, 0, 0, 0, 0, 0)
    O.run(steps // 4, True)
    O.timingEnabled = engine_timing
    timing.reset()
    start, start_cpu = time.perf_counter(), time.process_time()
    O.run(steps, True)
    wall, cpu = time.perf_counter() - start, time.process_time() - start_cpu
    if engine_timing:
        print(f"engine times, {name}:")
        timing.stats()
        O.timingEnabled = False
    return {"law": name, "saturation": saturation if wet else 0.0, "grains": len(O.bodies),
            "steps": steps, "wall_s": wall, "cpu_s": cpu,
            "particle_steps_per_s": len(O.bodies) * steps / wall,
            "particle_steps_per_cpu_s": len(O.bodies) * steps / cpu,
            "real_interactions": O.interactions.countReal(),
            "capillary_stress_xy_Pa": utils.getCapillaryStress(0, True)[0, 1] if wet else 0.0}


def interleaved(material, saturation, table_dir, assembly, shear_rate, steps, chunk):
    """The three laws in three YADE scenes of one process, advanced in turn ``chunk`` steps at a
    time (the order rotating), so that a change of machine load falls on all three alike."""
    scene = {}
    for i, name in enumerate(LAWS):
        if i:
            O.switchToScene(O.addScene())
        factory, wet = LAWS[name]
        B.build(material, saturation if wet else 0.0, table_dir, *assembly, law_of=factory, reset=(i == 0))
        scene[name] = O.thisScene
        O.cell.velGrad = Matrix3(0, shear_rate, 0, 0, 0, 0, 0, 0, 0)
        for _ in range(steps // 4):
            O.step()
    wall, cpu = dict.fromkeys(LAWS, 0.0), dict.fromkeys(LAWS, 0.0)
    order = list(LAWS)
    for c in range(steps // chunk):
        for name in order[c % 3:] + order[:c % 3]:
            O.switchToScene(scene[name])
            start, start_cpu = time.perf_counter(), time.process_time()
            for _ in range(chunk):
                O.step()
            wall[name] += time.perf_counter() - start
            cpu[name] += time.process_time() - start_cpu
    rows = []
    for name in LAWS:
        O.switchToScene(scene[name])
        n = len(O.bodies) * chunk * (steps // chunk)
        rows.append({"law": name, "wall_s": wall[name], "cpu_s": cpu[name],
                     "particle_steps_per_s": n / wall[name], "particle_steps_per_cpu_s": n / cpu[name],
                     "real_interactions": O.interactions.countReal()})
    O.switchToScene(0)
    return rows


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--grains", type=int, default=1250)
    p.add_argument("--packing", type=float, default=0.60)
    p.add_argument("--shear-rate", type=float, default=5.0, help="1/s")
    p.add_argument("--steps", type=int, default=4000)
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--saturation", type=float, default=0.1)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--engine-timing", action="store_true")
    p.add_argument("--out", type=Path, help="CSV of the rows (none by default)")
    p.add_argument("--interleave", type=int, metavar="CHUNK",
                   help="instead: the three laws side by side in one process, CHUNK steps in turn")
    args = p.parse_args(argv)
    material = B.GrainMaterial.load()
    assembly = B.compacted_assembly(material, args.grains, args.packing, args.seed)
    if args.interleave:
        with tempfile.TemporaryDirectory() as tables:
            rows = interleaved(material, args.saturation, Path(tables), assembly, args.shear_rate,
                               args.steps, args.interleave)
        print(f"{'law':12} {'p-steps/s (wall)':>17} {'vs dry':>7} {'p-steps/CPU s':>14} {'vs dry':>7} "
              f"{'interactions':>13}")
        dry = rows[0]
        for r in rows:
            print(f"{r['law']:12} {r['particle_steps_per_s']:17.4g} "
                  f"{dry['particle_steps_per_s'] / r['particle_steps_per_s']:7.3f} "
                  f"{r['particle_steps_per_cpu_s']:14.4g} "
                  f"{dry['particle_steps_per_cpu_s'] / r['particle_steps_per_cpu_s']:7.3f} "
                  f"{r['real_interactions']:13d}")
        return
    rows = []
    with tempfile.TemporaryDirectory() as tables:
        for repeat in range(args.repeats):
            for name in LAWS:
                rows.append({"repeat": repeat, **measure(material, name, args.saturation, Path(tables),
                                                         assembly, args.shear_rate, args.steps,
                                                         args.engine_timing)})
                print(rows[-1], flush=True)
    for key, what in (("particle_steps_per_s", "wall clock"), ("particle_steps_per_cpu_s", "CPU time")):
        median = {name: statistics.median(r[key] for r in rows if r["law"] == name) for name in LAWS}
        print(f"\nby {what}:\n{'law':12} {'median particle-steps/s':>24} {'cost vs dry':>12} "
              f"{'interactions':>13}")
        for name in LAWS:
            inter = statistics.median(r["real_interactions"] for r in rows if r["law"] == name)
            print(f"{name:12} {median[name]:24.4g} {median['dry'] / median[name]:12.3f} {int(inter):13d}")
        print("  per repeat, cost vs the dry run of the same repeat: " + ", ".join(
            f"{rep}: engines {rate['dry'] / rate['wet_engines']:.3f} plugin {rate['dry'] / rate['wet_plugin']:.3f}"
            for rep in range(args.repeats)
            for rate in [{r['law']: r[key] for r in rows if r['repeat'] == rep}]))
    if args.out:
        import pandas as pd
        pd.DataFrame(rows).to_csv(args.out, index=False)


if __name__ == "__main__":
    main()
