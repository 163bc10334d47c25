"""Wall-driven against wall-free cell: tau/sigma and apparent viscosity against I per saturation.

``--collect`` rebuilds from the run folders ``results/periodic_sweep.csv`` (periodic cell, 1000
grains, random packing, sigma = 1 kPa), ``results/cell_comparison.csv`` (runs of both cells at
equal S and I, with their ratio; wall cell: Table 2 case 2, n_z = 1, sigma = 1 kPa),
``results/periodic_fits.csv`` (the mu(I) friction law per saturation) and
``results/cells_claims.md`` (the paper's claims in each cell). The figure is drawn from the CSVs.

    /usr/bin/python3 -m postprocess.cells [--collect] [--runs runs]
"""
from __future__ import annotations

from pathlib import Path

import pandas as pd

from postprocess import claims
from postprocess.collect import POINT, campaign_runs, load_summaries, paired, select
from postprocess.fits import fit_friction_law
from base.paper import PAPER_NORMAL_STRESS_PA
from base.provenance import (ROOT, read_result, write_text_with_provenance,
                             write_with_provenance)
from postprocess.rheometer_plots import collect_arguments, friction_and_viscosity

RESULTS = ROOT / "results"
VALUES = ["friction_coefficient", "friction_coefficient_stderr", "apparent_viscosity_Pa_s",
          "apparent_viscosity_stderr_Pa_s", "bulk_shear_rate_1_s", "shear_rate_1_s",
          "profile_nonlinearity", "packing_fraction", "coordination_number",
          "measured_normal_stress_Pa", "converged", "run_id", "git_commit"]


def both_cells(runs: Path) -> tuple[pd.DataFrame, pd.DataFrame]:
    frame = campaign_runs(load_summaries(runs))
    periodic = select(frame, cell="periodic", normal_stress_Pa=PAPER_NORMAL_STRESS_PA)
    periodic = periodic[(periodic.n_particles == 1000) & (periodic.packing == "random")]
    walls = select(frame, cell="walls", case=2, n_z=1, normal_stress_Pa=PAPER_NORMAL_STRESS_PA)
    return (periodic[["normal_stress_Pa", *POINT, *VALUES]].sort_values(POINT),
            walls[["normal_stress_Pa", *POINT, *VALUES]].sort_values(POINT))


def comparison(periodic: pd.DataFrame, walls: pd.DataFrame) -> pd.DataFrame:
    return paired(walls, periodic, POINT, ("walls", "periodic"),
                  ("friction_coefficient", "apparent_viscosity_Pa_s"))


def friction_fits(periodic: pd.DataFrame) -> pd.DataFrame:
    rows = []
    for S, group in periodic.groupby("saturation"):
        if len(group) >= 4:
            fit = fit_friction_law(group.inertia_number, group.friction_coefficient,
                                   group.friction_coefficient_stderr)
            rows.append({"saturation": S, **fit.to_dict()})
    return pd.DataFrame(rows)


def claims_table(periodic: pd.DataFrame, walls: pd.DataFrame) -> str:
    return "\n".join(claims.wet_markdown(frame, f"The paper's claims in the {name} (sigma = 1 kPa)")
                     for name, frame in (("wall-free periodic cell", periodic),
                                         ("wall-driven cell", walls)))


def plot(periodic: pd.DataFrame, walls: pd.DataFrame) -> None:
    friction_and_viscosity([("periodic", periodic, "-", "o"), ("walls", walls, "--", "s")],
                           ROOT / "figures" / "cells",
                           "friction coefficient (solid: wall-free, dashed: walls)",
                           "sigma = 1 kPa")


def main(argv=None) -> None:
    args = collect_arguments(argv, __doc__.splitlines()[0])
    if args.collect:
        periodic, walls = both_cells(args.runs)
        params = {"runs": str(args.runs), "sigma_Pa": PAPER_NORMAL_STRESS_PA}
        write_with_provenance(periodic, RESULTS / "periodic_sweep.csv", params)
        write_with_provenance(walls, RESULTS / "cell_walls.csv", params)
        write_with_provenance(comparison(periodic, walls), RESULTS / "cell_comparison.csv", params)
        write_with_provenance(friction_fits(periodic), RESULTS / "periodic_fits.csv", params)
        write_text_with_provenance(claims_table(periodic, walls), RESULTS / "cells_claims.md",
                                   params)
    periodic, walls = (read_result(RESULTS / name, "make sim-fig-cells (or python -m "
                                   "postprocess.cells --collect)")
                       for name in ("periodic_sweep.csv", "cell_walls.csv"))
    plot(periodic, walls)
    print(f"cells: {len(periodic)} periodic runs, {len(walls)} wall runs -> figures/cells.png")


if __name__ == "__main__":
    main()
