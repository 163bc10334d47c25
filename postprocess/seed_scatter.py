"""Run-to-run scatter of the wall cell: the same point with other seeds of the initial velocities.

Every (S, I) of the paper's geometry (Table 2 case 2, n_z = 1, sigma = 1 kPa, standard settings)
run with two or more seeds (``yade_scripts/tables/seed_check.table`` beside the campaign's seed
1). Writes ``results/seed_runs.csv`` (one row a run) and ``results/seed_scatter.csv`` (per point:
the seeds' mean and standard deviation of tau/sigma and of the apparent viscosity, the mean
batch-means standard error one run reports, and their ratio: above 1, one run's error bar
understates the uncertainty of the point), and ``figures/seed_states.png`` / ``.pdf``: at each
point, tau/sigma against strain for every seed, from the runs' committed ``timeseries.csv``, with
the steady-state mean over the steady part (the second half of the strain), so the flow state each
seed took can be seen. Runs of ``long_strain_check.table``, which go on past convergence to the
strain limit, are drawn beside the same seed's standard run, listed in ``results/long_runs.csv``
and set beside the standard run in ``results/long_strain_check.csv``.

    /usr/bin/python3 -m postprocess.seed_scatter
"""
from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import pandas as pd

from postprocess.collect import POINT, campaign_runs, load_summaries, paired, select
from postprocess.provenance import ROOT, write_with_provenance
from postprocess.rheometer_plots import save
from postprocess.steady_state import steady_part
from yade_scripts.run_params import DEFAULTS

RESULTS = ROOT / "results"
QUANTITIES = {"friction_coefficient": "friction_coefficient_stderr",
              "apparent_viscosity_Pa_s": "apparent_viscosity_stderr_Pa_s"}
COLUMNS = [*POINT, "normal_stress_Pa", "seed", *(c for pair in QUANTITIES.items() for c in pair),
           "steady_from_strain", "strain", "converged", "run_id", "git_commit"]


def paper_cell(frame: pd.DataFrame) -> pd.DataFrame:
    return select(frame, cell="walls", case=2, n_z=1, normal_stress_Pa=1000.0)


def standard_runs(frame: pd.DataFrame) -> pd.DataFrame:
    """The runs of the standard settings, any seed."""
    return campaign_runs(paper_cell(frame), vary=("seed",))[COLUMNS].sort_values([*POINT, "seed"])


def seeded_runs(standard: pd.DataFrame) -> pd.DataFrame:
    """The standard runs at every point run with two or more seeds."""
    return standard[standard.groupby(POINT).seed.transform("nunique") >= 2]


def long_runs(frame: pd.DataFrame) -> pd.DataFrame:
    """Runs made to go on past convergence (``long_strain_check.table``: a min_strain above the
    default), otherwise at the standard settings."""
    frame = campaign_runs(paper_cell(frame), vary=("seed", "min_strain"))
    return frame[frame.min_strain != DEFAULTS["min_strain"]][[*COLUMNS, "min_strain"]]


def long_strain_pairs(standard: pd.DataFrame, long: pd.DataFrame) -> pd.DataFrame:
    """Each long run beside the standard run of its point and seed, which stopped as soon as it
    converged (columns ``_long`` and ``_standard``, and their ratio of tau/sigma): does the flow
    state a standard run measured last?"""
    return paired(long, standard, [*POINT, "seed"], ("long", "standard"),
                  ("friction_coefficient",)).sort_values([*POINT, "seed"])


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
    """One panel per (S, I) of ``runs`` (the points run with several seeds or a long run): each
    seed's window means of tau/sigma against strain (dashed: the run reached the strain limit
    unconverged; dotted: a long run of that seed) and, over its steady part, the steady mean."""
    points = list(runs.groupby(POINT))
    columns = min(5, len(points))
    rows = -(-len(points) // columns)
    fig, axes = plt.subplots(rows, columns, figsize=(3.2 * columns, 2.8 * rows), sharex=True,
                             sharey=True, constrained_layout=True, squeeze=False)
    for ax, ((S, inertia), group) in zip(axes.flat, points):
        for run in group.itertuples():
            colour = draw_run(ax, run, run_dirs, "-" if run.converged else "--", f"seed {run.seed}")
            same_seed = select(long, saturation=S, inertia_number=inertia, seed=run.seed)
            for extra in same_seed.itertuples():
                draw_run(ax, extra, run_dirs, ":", f"seed {run.seed}, min strain "
                         f"{extra.min_strain:g}", colour=colour)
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
    save(fig, stem)


def draw_run(ax, run, run_dirs: Path, ls: str, label: str, colour=None):
    """One run's window means of tau/sigma against strain, and its steady mean over the steady
    part; returns the colour used."""
    series = pd.read_csv(run_dirs / run.run_id / "timeseries.csv")
    line, = ax.plot(series.strain, series.shear_stress_Pa / run.normal_stress_Pa, lw=0.8, ls=ls,
                    color=colour, label=label)
    steady = steady_part(series.strain)
    ax.plot(series.strain[steady], [run.friction_coefficient] * int(steady.sum()),
            color=line.get_color(), lw=2)
    return line.get_color()


def main(argv=None) -> None:
    frame = load_summaries(ROOT / "runs")
    standard = standard_runs(frame)
    runs = seeded_runs(standard)
    if runs.empty:
        raise SystemExit("no point run with two or more seeds: "
                         "make batch TABLE=yade_scripts/tables/seed_check.table")
    params = {"runs": "runs", "case": 2, "n_z": 1, "sigma_Pa": 1000.0}
    write_with_provenance(runs, RESULTS / "seed_runs.csv", params)
    table = scatter(runs)
    write_with_provenance(table, RESULTS / "seed_scatter.csv", params)
    long = long_runs(frame)
    if not long.empty:
        write_with_provenance(long, RESULTS / "long_runs.csv", params)
        pairs = long_strain_pairs(standard, long)
        write_with_provenance(pairs, RESULTS / "long_strain_check.csv", params)
        print(pairs[[*POINT, "seed", "friction_coefficient_standard", "strain_standard",
                     "friction_coefficient_long", "strain_long", "converged_long"]]
              .to_string(index=False, float_format="%.4g"))
    at_long_points = standard.set_index(POINT).index.isin(long.set_index(POINT).index)
    shown = standard[standard.index.isin(runs.index) | at_long_points]
    plot_states(shown, long, ROOT / "runs", ROOT / "figures" / "seed_states")
    print(table.to_string(index=False, float_format="%.4g"))


if __name__ == "__main__":
    main()
