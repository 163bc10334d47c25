"""Do the wall cell's points keep the flow state they converged in? Long runs beside standard runs.

A standard run stops as soon as its second half is steady to 3 % (after strain 3), so a wet run
of the one-grain-thick cell can stop in a state it would leave later. The runs of
``yade_scripts/tables/long_strain_check.table`` and ``fig13_long.table`` repeat standard runs of
the paper's geometry (Table 2 case 2, n_z = 1) with min_strain = strain_limit = 10, so they go
on to the strain limit; up to the strain a standard run stopped at, its long run is the same run.

Writes ``results/long_runs.csv`` (the long runs) and ``results/long_strain_check.csv`` (each
long run beside the standard run of its point, normal stress and seed: tau/sigma of both, their
ratio, and ``differ``: more than two combined standard errors apart); ``results/fig12_long.csv``
and ``fig13_long.csv``, the figures' runs with every seed-1 standard run that has a long run
replaced by it (``long_run`` marks those), from which ``make claims`` checks the paper's claims a
second time; ``results/table3_long.csv``, Table 3 refitted on ``fig13_long.csv`` beside the fit
of ``fig13.csv`` (ratios long / standard of A and B); and ``figures/long_strain.png`` / ``.pdf``:
left, the ratio long / standard of tau/sigma against I per saturation and normal stress; right,
tau/sigma against strain of the pairs that differ.

    /usr/bin/python3 -m postprocess.long_strain
"""
from __future__ import annotations

import itertools

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from postprocess.collect import POINT, load_summaries, paired, select
from postprocess.paper_geometry import COLUMNS, paper_cell, with_paper
from base.figures import save_figure
from base.provenance import ROOT, read_result, stop, write_with_provenance
from postprocess.rheometer_plots import draw_strain_series
from postprocess.table3 import table3
from base.run_params import DEFAULTS

RESULTS = ROOT / "results"
AT_STRESS = [*POINT, "normal_stress_Pa"]
"""The columns that name a point at one normal stress: a run of a figure."""
KEY = [*AT_STRESS, "seed"]
"""The columns that pair a long run with its standard run."""
RUN_COLUMNS = [*COLUMNS, "seed", "steady_from_strain"]


def standard_runs(frame: pd.DataFrame) -> pd.DataFrame:
    """The runs of the standard settings, any seed and normal stress."""
    return paper_cell(frame, ("seed",))[RUN_COLUMNS].sort_values(KEY)


def long_runs(frame: pd.DataFrame) -> pd.DataFrame:
    """Runs made to go on past convergence (a min_strain above the default), otherwise at the
    standard settings, any seed and normal stress."""
    frame = paper_cell(frame, ("seed", "min_strain"))
    return frame[frame.min_strain != DEFAULTS["min_strain"]][[*RUN_COLUMNS, "min_strain"]] \
        .sort_values(KEY)


def long_strain_pairs(standard: pd.DataFrame, long: pd.DataFrame) -> pd.DataFrame:
    """Each long run beside the standard run of its point, stress and seed (columns ``_long`` and
    ``_standard``, the ratio of tau/sigma) and ``differ``: the two tau/sigma more than two
    combined standard errors apart, the standard run measured a state its run did not keep."""
    pairs = paired(long, standard, KEY, ("long", "standard"), ("friction_coefficient",))
    gap = (pairs.friction_coefficient_long - pairs.friction_coefficient_standard).abs()
    pairs["differ"] = gap > 2 * np.hypot(pairs.friction_coefficient_stderr_long,
                                         pairs.friction_coefficient_stderr_standard)
    return pairs.sort_values(KEY)


def with_long_runs(figure_runs: pd.DataFrame, long: pd.DataFrame) -> pd.DataFrame:
    """A figure's runs (seed 1) with each run that has a seed-1 long run replaced by it, marked
    in ``long_run``; the paper's law columns recomputed for the replacements."""
    replacements = with_paper(select(long, seed=1)[COLUMNS])
    figure_points = figure_runs.set_index(AT_STRESS).index
    long_points = replacements.set_index(AT_STRESS).index
    out = pd.concat([figure_runs[~figure_points.isin(long_points)].assign(long_run=False),
                     replacements[long_points.isin(figure_points)].assign(long_run=True)])
    return out[[*figure_runs.columns, "long_run"]].sort_values(AT_STRESS).reset_index(drop=True)


def table3_long(fig13: pd.DataFrame, fig13_long: pd.DataFrame) -> pd.DataFrame:
    """Table 3 fitted on the long runs' figure beside the fit on the standard runs."""
    return paired(table3(fig13_long), table3(fig13), ["saturation"], ("long", "standard"),
                  ("A", "B"))


def plot(pairs: pd.DataFrame, run_dirs, stem) -> None:
    """Left: tau/sigma long / standard against I, coloured by S, one marker per stress, the
    error bar the two runs' standard errors combined. Right: the pairs that differ, tau/sigma
    against strain (solid: standard run, dotted: long run)."""
    differ = pairs[pairs.differ]
    fig = plt.figure(figsize=(12, 4.8), constrained_layout=True)
    left, right = fig.subfigures(1, 2, width_ratios=(1, 1.3))
    ax = left.subplots()
    saturation_colour = plt.cm.ScalarMappable(plt.Normalize(0.0, 100.0), "viridis")
    markers = dict(zip(sorted(pairs.normal_stress_Pa.unique()), itertools.cycle("osD^v")))
    for (S, sigma), group in pairs.groupby(["saturation", "normal_stress_Pa"]):
        ratio = group.friction_coefficient_ratio_long_to_standard
        err = ratio * np.hypot(group.friction_coefficient_stderr_long
                               / group.friction_coefficient_long,
                               group.friction_coefficient_stderr_standard
                               / group.friction_coefficient_standard)
        ax.errorbar(group.inertia_number, ratio, yerr=err, ls="", marker=markers[sigma],
                    color=saturation_colour.to_rgba(100 * S), capsize=2)
    for sigma, marker in markers.items():
        ax.plot([], [], ls="", marker=marker, color="grey", label=f"{sigma / 1e3:g} kPa")
    ax.axhline(1.0, color="grey", lw=0.8)
    ax.set(xscale="log", xlabel="inertia number I", ylabel="tau/sigma: long run / standard run",
           title="Wall cell, case 2, n_z = 1: long runs (strain 10)")
    ax.legend(fontsize=7)
    left.colorbar(saturation_colour, ax=ax, label="saturation S (%)")
    if len(differ):
        columns = min(3, len(differ))
        axes = list(right.subplots(-(-len(differ) // columns), columns, sharex=True,
                                   squeeze=False).flat)
        for panel, pair in zip(axes, differ.itertuples()):
            for suffix, ls in (("standard", "-"), ("long", ":")):
                draw_strain_series(panel, run_dirs / getattr(pair, f"run_id_{suffix}"),
                                   pair.normal_stress_Pa,
                                   getattr(pair, f"friction_coefficient_{suffix}"), ls, suffix)
            panel.set_title(f"S = {100 * pair.saturation:g} %, I = {pair.inertia_number:g}, "
                            f"{pair.normal_stress_Pa / 1e3:g} kPa, seed {pair.seed}", fontsize=8)
            panel.legend(fontsize=6)
        for panel in axes[len(differ):]:
            panel.set_axis_off()
        right.supxlabel("strain", fontsize=9)
        right.supylabel("tau / sigma", fontsize=9)
        right.suptitle("pairs more than two standard errors apart", fontsize=9)
    save_figure(fig, stem)


def main(argv=None) -> None:
    figures = {name: read_result(RESULTS / f"{name}.csv") for name in ("fig12", "fig13")}
    frame = load_summaries(ROOT / "runs")
    long = long_runs(frame)
    if long.empty:
        stop("no long run under runs/: make batch TABLE=yade_scripts/tables/fig13_long.table")
    params = {"runs": "runs", "case": 2, "n_z": 1}
    write_with_provenance(long, RESULTS / "long_runs.csv", params)
    pairs = long_strain_pairs(standard_runs(frame), long)
    write_with_provenance(pairs, RESULTS / "long_strain_check.csv", params)
    for name, runs in figures.items():
        write_with_provenance(with_long_runs(runs, long), RESULTS / f"{name}_long.csv",
                              {"source": f"results/{name}.csv, results/long_runs.csv"})
    # fitted as written (10 digits), the table its provenance names
    fits = table3_long(figures["fig13"], read_result(RESULTS / "fig13_long.csv"))
    write_with_provenance(fits, RESULTS / "table3_long.csv",
                          {"source": "results/fig13.csv, results/fig13_long.csv"})
    plot(pairs, ROOT / "runs", ROOT / "figures" / "long_strain")
    print(pairs[[*KEY, "friction_coefficient_standard", "strain_standard",
                 "friction_coefficient_long", "differ"]].to_string(index=False, float_format="%.4g"))
    print(fits[["saturation", "A_standard", "A_long", "B_standard", "B_long"]]
          .to_string(index=False, float_format="%.4g"))


if __name__ == "__main__":
    main()
