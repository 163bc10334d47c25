"""Run-to-run scatter of the wall cell: the same point with other seeds of the initial velocities.

Every (S, I) of the paper's geometry (Table 2 case 2, n_z = 1, sigma = 1 kPa, standard settings)
run with two or more seeds (``yade_scripts/tables/seed_check.table`` beside the campaign's seed
1). Writes ``results/seed_runs.csv`` (one row a run) and ``results/seed_scatter.csv`` (per point:
the seeds' mean and standard deviation of tau/sigma and of the apparent viscosity, the mean
batch-means standard error one run reports, and their ratio: above 1, one run's error bar
understates the uncertainty of the point).

    /usr/bin/python3 -m postprocess.seed_scatter
"""
from __future__ import annotations

from pathlib import Path

import pandas as pd

from postprocess.collect import POINT, campaign_runs, load_summaries, select
from postprocess.provenance import ROOT, write_with_provenance

RESULTS = ROOT / "results"
QUANTITIES = {"friction_coefficient": "friction_coefficient_stderr",
              "apparent_viscosity_Pa_s": "apparent_viscosity_stderr_Pa_s"}


def seeded_runs(runs: Path) -> pd.DataFrame:
    frame = select(campaign_runs(load_summaries(runs), vary=("seed",)), cell="walls", case=2,
                   n_z=1, normal_stress_Pa=1000.0)
    seeds = frame.groupby(POINT).seed.transform("nunique")
    columns = [*POINT, "normal_stress_Pa", "seed",
               *(c for pair in QUANTITIES.items() for c in pair), "strain", "converged", "run_id",
               "git_commit"]
    return frame[seeds >= 2][columns].sort_values([*POINT, "seed"])


def scatter(runs: pd.DataFrame) -> pd.DataFrame:
    """Per (S, I): seeds, and for each quantity the seeds' mean and standard deviation, the mean
    of the runs' own standard errors, and the ratio of the two."""
    rows = []
    for (S, inertia), group in runs.groupby(POINT):
        row = {"saturation": S, "inertia_number": inertia, "seeds": len(group),
               "converged_runs": int(group.converged.astype(bool).sum())}
        for q, err in QUANTITIES.items():
            row[f"{q}_mean"] = group[q].mean()
            row[f"{q}_seed_std"] = group[q].std(ddof=1)
            row[f"{q}_run_stderr_mean"] = group[err].mean()
            row[f"{q}_std_to_stderr"] = row[f"{q}_seed_std"] / row[f"{q}_run_stderr_mean"]
        rows.append(row)
    return pd.DataFrame(rows)


def main(argv=None) -> None:
    runs = seeded_runs(ROOT / "runs")
    if runs.empty:
        raise SystemExit("no point run with two or more seeds: "
                         "make batch TABLE=yade_scripts/tables/seed_check.table")
    params = {"runs": "runs", "case": 2, "n_z": 1, "sigma_Pa": 1000.0}
    write_with_provenance(runs, RESULTS / "seed_runs.csv", params)
    table = scatter(runs)
    write_with_provenance(table, RESULTS / "seed_scatter.csv", params)
    print(table.to_string(index=False, float_format="%.4g"))


if __name__ == "__main__":
    main()
