"""Which state the paper's protocol selects in the true 3D wall cell (Table 2 case 2, n_z = 5,
dry, I = 0.01, 1 kPa): its lattice start with three seeds beside a disordered start
(``yade_scripts/tables/true3d_packing.table``, the committed seed-1 lattice run included).

The question: the seed-1 lattice run gives tau/sigma 0.331 at a packing fraction of 0.661, below
the wall-free cell's friction at the same I and above random close packing (``RCP``, 0.64 for
monodisperse spheres): a specimen ordered by its lattice start, sliding on it? Each run is read
against the wall-free cell's dry point at the same sigma and I (``results/saturation_law_points.
csv``, seed scatter in its error): ``below_wall_free`` when tau/sigma is lower by more than two
combined errors, ``ordered`` when the packing fraction exceeds ``RCP``. The runs that finished
since the wall cell records it also carry the specimen's bond-orientational order at the end
(``base.bond_order``: the fraction of crystal-like grains, global Q6), the direct reading of
"crystallised"; the others show none (NaN).

    /usr/bin/python3 -m postprocess.true3d_packing [--runs runs]

writes ``results/true3d_packing.csv`` (one row a run) and ``results/true3d_packing.md`` (each
start's runs and what the protocol selects); a row of the table not yet run is named as such.
"""
from __future__ import annotations

import argparse
from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd

from base.provenance import (ROOT, read_result, stop, write_text_with_provenance,
                             write_with_provenance)
from base.run_params import RunParams, read_table
from postprocess.collect import load_summaries

RESULTS = ROOT / "results"
TABLE = ROOT / "yade_scripts" / "tables" / "true3d_packing.table"
RCP = 0.64
"""Random close packing of monodisperse spheres: a denser specimen is (partly) ordered."""
COLUMNS = ["run_id", "friction_coefficient", "friction_coefficient_stderr",
           "packing_fraction", "coordination_number", "crystal_fraction",
           "global_bond_order_Q6", "converged", "strain", "cpu_time_s"]


def table_runs(table: Path = TABLE) -> dict[str, RunParams]:
    """The runs of the question by run id: the table's rows and the seed-1 lattice run beside
    them."""
    rows = read_table(table)
    return {p.identifier(): p for p in [replace(rows[0], seed=1, packing="lattice"), *rows]}


def verdicts(runs: pd.DataFrame, wall_free: pd.Series) -> pd.DataFrame:
    """``runs`` with the wall-free friction at their point and the two readings of the module
    docstring (``below_wall_free``, ``ordered``)."""
    gap = runs.friction_coefficient - wall_free.friction_coefficient
    error = np.hypot(runs.friction_coefficient_stderr, wall_free.error)
    return runs.assign(wall_free_friction=wall_free.friction_coefficient,
                       wall_free_error=wall_free.error,
                       below_wall_free=gap < -2 * error, ordered=runs.packing_fraction > RCP)


def _measured(value: float, spec: str) -> str:
    return "not recorded" if pd.isna(value) else format(value, spec)


def _percent_range(values: pd.Series) -> str:
    low, high = f"{values.min():.0%}", f"{values.max():.0%}"
    return low if low == high else f"{low}-{high}"


def _crystal_clause(lattice: pd.DataFrame, random: pd.DataFrame) -> str:
    """The crystal-like fractions of the runs that recorded them, by start."""
    parts = [f"{name} {_percent_range(recorded)}"
             for name, recorded in (("lattice", lattice.crystal_fraction.dropna()),
                                    ("disordered", random.crystal_fraction.dropna()))
             if len(recorded)]
    return f" (crystal-like grains where recorded: {', '.join(parts)})" if parts else ""


def _friction_clause(lattice: pd.DataFrame, random: pd.DataFrame) -> str:
    """Whether the ordered specimens slide below the wall-free friction, seed by seed."""
    if lattice.below_wall_free.all() and not random.below_wall_free.any():
        return "it slides below the wall-free friction, the disordered specimen flows at it"
    seeds = ", ".join(f"{f:.3f}" for f in lattice.friction_coefficient)
    return (f"its tau/sigma ({seeds}) is below the wall-free friction by more than two errors "
            f"in {int(lattice.below_wall_free.sum())} of {len(lattice)} lattice seeds, the "
            f"disordered start's in {int(random.below_wall_free.sum())} of {len(random)}: the "
            "low friction is a seed-dependent state of the ordered specimen, not its order alone")


def markdown(frame: pd.DataFrame, missing: list[str]) -> str:
    """Each start's runs and, when both starts have run, which state the lattice start selects."""
    lines = ["# The true 3D wall cell (n_z = 5, dry, I = 0.01, 1 kPa): lattice against disordered "
             "start", "", "| start | seed | tau/sigma | wall-free tau/sigma | packing fraction | "
             f"coordination | crystal-like grains | global Q6 | below wall-free | ordered (phi > "
             f"{RCP:g}) |", "|---|---|---|---|---|---|---|---|---|---|"]
    lines += [f"| {r.packing} | {r.seed} | {r.friction_coefficient:.3f} +- "
              f"{r.friction_coefficient_stderr:.3f} | {r.wall_free_friction:.3f} +- "
              f"{r.wall_free_error:.3f} | {r.packing_fraction:.3f} | {r.coordination_number:.2f} "
              f"| {_measured(r.crystal_fraction, '.0%')} | {_measured(r.global_bond_order_Q6, '.3f')} "
              f"| {'yes' if r.below_wall_free else 'no'} | {'yes' if r.ordered else 'no'} |"
              for r in frame.itertuples()]
    starts = dict(tuple(frame.groupby("packing")))
    if missing:
        lines += ["", "Not yet run: " + ", ".join(missing) + " (make sim-true3d-packing)."]
    if {"lattice", "random"} <= set(starts):
        lattice, random = starts["lattice"], starts["random"]
        if lattice.ordered.all() and not random.ordered.any():
            verdict = ("every lattice start orders and no disordered start does: the paper's "
                       "protocol selects an ordered specimen, not the disordered bulk"
                       f"{_crystal_clause(lattice, random)}; {_friction_clause(lattice, random)}")
        elif not (lattice.ordered.any() or random.ordered.any()):
            verdict = "no start orders: the low friction is not the lattice's"
        else:
            verdict = ("the starts do not separate cleanly: see the rows (ordered and below "
                       "wall-free, start by start)")
        lines += ["", f"**What the protocol selects**: {verdict}."]
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="postprocess.true3d_packing",
                                description=__doc__.splitlines()[0])
    p.add_argument("--runs", type=Path, default=ROOT / "runs", help="folder of the run folders")
    args = p.parse_args(argv)
    wanted = table_runs()
    summaries = load_summaries(args.runs)
    done = summaries[summaries.run_id.isin(list(wanted))]
    if done.empty:
        stop(f"true3d_packing: none of {', '.join(wanted)} has run under {args.runs} "
             "(make sim-true3d-packing)")
    points = read_result(RESULTS / "saturation_law_points.csv", "make rheology")
    point = next(iter(wanted.values()))
    wall_free = points[(points.saturation == 0) & np.isclose(points.normal_stress_Pa, point.normal_stress_Pa)
                       & np.isclose(points.inertia_number, point.inertia_number)]
    if wall_free.empty:
        stop("true3d_packing: results/saturation_law_points.csv has no dry point at "
             f"sigma = {point.normal_stress_Pa:g} Pa, I = {point.inertia_number:g} (make rheology)")
    start = done.reindex(columns=COLUMNS).assign(packing=[wanted[r].packing for r in done.run_id],
                                 seed=[wanted[r].seed for r in done.run_id])
    frame = verdicts(start.sort_values(["packing", "seed"]).reset_index(drop=True),
                     wall_free.iloc[0])
    params = {"runs": str(args.runs), "table": str(TABLE.relative_to(ROOT)),
              "wall_free": "results/saturation_law_points.csv"}
    write_with_provenance(frame, RESULTS / "true3d_packing.csv", params)
    missing = [run_id for run_id in wanted if run_id not in set(done.run_id)]
    write_text_with_provenance(markdown(frame, missing), RESULTS / "true3d_packing.md", params)
    print(f"true3d_packing: {len(frame)} of {len(wanted)} runs -> results/true3d_packing.md")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
