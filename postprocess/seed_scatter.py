"""Run-to-run scatter of the wall cell: the same point with other seeds of the initial velocities.

Every (S, I) of the paper's geometry (Table 2 case 2, n_z = 1, sigma = 1 kPa, standard settings)
run with two or more seeds (``yade_scripts/tables/seed_check.table`` beside the campaign's seed
1). Writes ``results/seed_runs.csv`` (one row a run) and ``results/seed_scatter.csv`` (per point:
the seeds' mean and standard deviation of tau/sigma and of the apparent viscosity, the mean
batch-means standard error one run reports, and their ratio: above 1, one run's error bar
understates the uncertainty of the point), and ``figures/seed_states.png`` / ``.pdf``: at each
point, tau/sigma against strain for every seed, from the runs' committed ``timeseries.csv``, with
the steady-state mean over the steady part (the second half of the strain), so the flow state each
seed took can be seen, and (dotted) the seed's long run where one exists (``long_strain``).

    /usr/bin/python3 -m postprocess.seed_scatter
"""
from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import pandas as pd

from postprocess import long_strain
from postprocess.collect import POINT, load_summaries, select
from base.paper import PAPER_NORMAL_STRESS_PA
from base.figures import save_figure
from base.provenance import ROOT, stop, write_with_provenance
from postprocess.rheometer_plots import draw_strain_series

RESULTS = ROOT / "results"
QUANTITIES = {"friction_coefficient": "friction_coefficient_stderr",
              "apparent_viscosity_Pa_s": "apparent_viscosity_stderr_Pa_s"}


def standard_runs(frame: pd.DataFrame) -> pd.DataFrame:
    """The runs of the standard settings at 1 kPa, any seed."""
    return select(long_strain.standard_runs(frame), normal_stress_Pa=PAPER_NORMAL_STRESS_PA)


def seeded_runs(standard: pd.DataFrame) -> pd.DataFrame:
    """The standard runs at every point run with two or more seeds."""
    return standard[standard.groupby(POINT).seed.transform("nunique") >= 2]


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


def plot_states(runs: pd.DataFrame, long: pd.DataFrame, run_dirs: Path, stem) -> None:
    """One panel per (S, I) of ``runs`` (the points run with several seeds): each
    seed's window means of tau/sigma against strain (dashed: the run reached the strain limit
    unconverged; dotted: a long run of that seed) and, over its steady part, the steady mean."""
    points = list(runs.groupby(POINT))
    columns = min(5, len(points))
    rows = -(-len(points) // columns)
    fig, axes = plt.subplots(rows, columns, figsize=(3.2 * columns, 2.8 * rows), sharex=True,
                             sharey=True, constrained_layout=True, squeeze=False)
    for ax, ((S, inertia), group) in zip(axes.flat, points):
        for run in group.itertuples():
            colour = draw_strain_series(ax, run_dirs / run.run_id, run.normal_stress_Pa,
                                        run.friction_coefficient, "-" if run.converged else "--",
                                        f"seed {run.seed}")
            same_seed = select(long, saturation=S, inertia_number=inertia, seed=run.seed,
                               normal_stress_Pa=run.normal_stress_Pa)
            for extra in same_seed.itertuples():
                draw_strain_series(ax, run_dirs / extra.run_id, extra.normal_stress_Pa,
                                   extra.friction_coefficient, ":",
                                   f"seed {run.seed}, min strain {extra.min_strain:g}", colour)
        ax.set_title(f"S = {100 * S:g} %, I = {inertia:g}", fontsize=9)
        ax.legend(fontsize=6)
    for ax in axes.flat[len(points):]:
        ax.set_axis_off()
    for ax in axes[-1]:
        ax.set_xlabel("strain")
    for ax in axes[:, 0]:
        ax.set_ylabel("tau / sigma")
    fig.suptitle("Wall cell, case 2, n_z = 1, 1 kPa: window means per seed (thick: steady mean; "
                 "dashed: unconverged; dotted: long run)", fontsize=10)
    save_figure(fig, stem)


def main(argv=None) -> None:
    frame = load_summaries(ROOT / "runs")
    standard = standard_runs(frame)
    runs = seeded_runs(standard)
    if runs.empty:
        stop("no point run with two or more seeds under runs/: "
             "make batch TABLE=yade_scripts/tables/seed_check.table")
    params = {"runs": "runs", "case": 2, "n_z": 1, "sigma_Pa": PAPER_NORMAL_STRESS_PA}
    write_with_provenance(runs, RESULTS / "seed_runs.csv", params)
    table = scatter(runs)
    write_with_provenance(table, RESULTS / "seed_scatter.csv", params)
    plot_states(runs, long_strain.long_runs(frame), ROOT / "runs", ROOT / "figures" / "seed_states")
    print(table.to_string(index=False, float_format="%.4g"))


if __name__ == "__main__":
    main()
