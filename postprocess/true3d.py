"""The paper's one-grain-thick cell against a true 3D one: tau/sigma and viscosity per saturation.

Table 2 case 2 at sigma = 1 kPa, n_z = 1 (the paper's cell, Figs 11-13) beside n_z = 5 (five
grains across the periodic depth, ``yade_scripts/tables/true3d.table``), at the saturations and
inertia numbers the true-3D table runs. ``--collect`` rebuilds from the run folders
``results/true3d.csv`` (both cells, one row a run), ``results/true3d_comparison.csv`` (the two
cells at equal S and I, with the ratio n_z = 5 / n_z = 1) and ``results/true3d_claims.md`` (the
paper's wet claims in each cell). The figure is drawn from the CSV.

    /usr/bin/python3 -m postprocess.true3d [--collect] [--runs runs]
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from postprocess import claims
from postprocess.collect import POINT, campaign_runs, load_summaries, paired, select
from base.paper import PAPER_NORMAL_STRESS_PA
from base.provenance import (ROOT, read_result, write_text_with_provenance,
                             write_with_provenance)
from postprocess.rheometer_plots import collect_arguments, friction_and_viscosity
from base.run_params import read_table

RESULTS = ROOT / "results"
CSV = RESULTS / "true3d.csv"
TABLE = ROOT / "yade_scripts" / "tables" / "true3d.table"
VALUES = ["run_id", "normal_stress_Pa", "friction_coefficient", "friction_coefficient_stderr",
          "apparent_viscosity_Pa_s", "apparent_viscosity_stderr_Pa_s", "bulk_shear_rate_1_s",
          "shear_rate_1_s", "profile_nonlinearity", "packing_fraction", "coordination_number",
          "bridges", "strain", "converged", "n_particles", "steps", "wall_time_s",
          "particle_steps_per_s", "git_commit"]
CELLS = {1: "nz1", 5: "nz5"}


def table_points(table: Path = TABLE) -> set[tuple[float, float]]:
    """The (S, I) pairs of the true-3D table."""
    return {(round(p.saturation, 6), round(p.inertia_number, 9)) for p in read_table(table)}


def collect(runs: Path, table: Path = TABLE) -> pd.DataFrame:
    """Runs of both cells at the table's (S, I) pairs; a pair not yet run in one cell is kept in
    the other's rows (the comparison pairs only those both cells ran)."""
    frame = select(campaign_runs(load_summaries(runs)), cell="walls", case=2,
                   normal_stress_Pa=PAPER_NORMAL_STRESS_PA)
    frame = frame[frame.n_z.isin(list(CELLS))]
    points = table_points(table)
    at_table = [(round(s, 6), round(i, 9)) in points
                for s, i in zip(frame.saturation, frame.inertia_number)]
    return frame[at_table][["n_z", *POINT, *VALUES]].sort_values(["n_z", *POINT])


def comparison(frame: pd.DataFrame) -> pd.DataFrame:
    thick, thin = (frame[frame.n_z == n].drop(columns="n_z") for n in (5, 1))
    return paired(thick, thin, POINT, (CELLS[5], CELLS[1]),
                  ("friction_coefficient", "apparent_viscosity_Pa_s"))


def claims_table(frame: pd.DataFrame) -> str:
    """The wet claims in each cell, over the (S, I) pairs both cells ran, so that the two
    verdicts rest on the same points."""
    both = comparison(frame)[POINT]
    return "\n".join(claims.wet_markdown(frame[frame.n_z == n_z].merge(both, on=POINT),
                                         f"The paper's claims in the n_z = {n_z} cell at the "
                                         f"true-3D table's points (sigma = 1 kPa)")
                     for n_z in CELLS)


def plot(frame: pd.DataFrame) -> None:
    friction_and_viscosity([(f"n_z = {n}", frame[frame.n_z == n], ls, marker)
                            for n, ls, marker in ((1, "-", "o"), (5, "--", "s"))],
                           ROOT / "figures" / "true3d",
                           "friction coefficient (solid: n_z = 1, dashed: n_z = 5)",
                           "sigma = 1 kPa, Table 2 case 2")


def summary_line(frame: pd.DataFrame) -> str:
    both = comparison(frame)
    ratio = both.friction_coefficient_ratio_nz5_to_nz1
    spread = (f", tau/sigma ratio n_z = 5 / n_z = 1 from {np.min(ratio):.3g} to "
              f"{np.max(ratio):.3g}" if len(both) else "")
    return (f"true3d: {int((frame.n_z == 5).sum())} n_z = 5 runs, {len(both)} paired with "
            f"n_z = 1{spread} -> figures/true3d.png")


def main(argv=None) -> None:
    args = collect_arguments(argv, __doc__.splitlines()[0])
    if args.collect:
        frame = collect(args.runs)
        params = {"runs": str(args.runs), "table": str(TABLE.relative_to(ROOT)),
                  "sigma_Pa": PAPER_NORMAL_STRESS_PA, "case": 2}
        write_with_provenance(frame, CSV, params)
        write_with_provenance(comparison(frame), RESULTS / "true3d_comparison.csv", params)
        write_text_with_provenance(claims_table(frame), RESULTS / "true3d_claims.md", params)
    frame = read_result(CSV)
    plot(frame)
    print(summary_line(frame))


if __name__ == "__main__":
    main()
