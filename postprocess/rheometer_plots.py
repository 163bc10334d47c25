"""Helpers shared by the rheometer figures: error bars, the paper's power laws, the command line."""
from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from base.figures import save_figure
from base.paper import PAPER_POWER_LAWS
from base.provenance import ROOT, read_result, write_with_provenance
from base.steady_state import steady_part


UNCONVERGED = "open: not converged (strain limit)"


def errorbar_series(ax, frame, x, y, err, label, **style):
    """Runs with error bars; those that reached the strain limit unconverged (``converged`` is
    False) are drawn hollow, with one legend entry per axis saying so."""
    frame = frame.sort_values(x)
    line = ax.errorbar(frame[x], frame[y], yerr=frame[err], capsize=3, label=label, **style)
    if "converged" not in frame:
        return
    open_runs = frame[~frame.converged.astype(bool)]
    if len(open_runs):
        first = UNCONVERGED not in ax.get_legend_handles_labels()[1]
        ax.plot(open_runs[x], open_runs[y], ls="", marker=style.get("marker", "o"), mfc="white",
                color=line[0].get_color(), zorder=5, label=UNCONVERGED if first else None)


def friction_and_viscosity(cells, stem, friction_title: str, viscosity_title: str) -> None:
    """Two panels against I, tau / sigma and the apparent viscosity: one colour per saturation,
    one line style and marker per cell. ``cells`` lists (name, runs, line style, marker)."""
    fig, (fric, visc) = plt.subplots(1, 2, figsize=(11, 4.5), constrained_layout=True)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    saturations = sorted(set().union(*(set(runs.saturation) for _, runs, _, _ in cells)))
    for colour, S in zip(colours, saturations):
        for name, runs, ls, marker in cells:
            group = runs[runs.saturation == S]
            if group.empty:
                continue
            style = {"color": colour, "ls": ls, "marker": marker}
            label = f"S = {100 * S:g} %, {name}"
            errorbar_series(fric, group, "inertia_number", "friction_coefficient",
                            "friction_coefficient_stderr", label, **style)
            errorbar_series(visc, group, "inertia_number", "apparent_viscosity_Pa_s",
                            "apparent_viscosity_stderr_Pa_s", label, **style)
    fric.set(xscale="log", xlabel="inertia number I", ylabel="tau / sigma", ylim=(0, None),
             title=friction_title)
    visc.set(xscale="log", yscale="log", xlabel="inertia number I",
             ylabel="apparent viscosity tau / gamma_dot (Pa s)", title=viscosity_title)
    visc.legend(fontsize=7)
    save_figure(fig, stem)


def draw_strain_series(ax, run_dir: Path, normal_stress_Pa: float, steady_mean: float, ls: str,
                       label: str, colour=None):
    """One run's window means of tau/sigma against strain (its committed ``timeseries.csv``)
    and, thick over its steady part, its steady mean; returns the colour used."""
    series = pd.read_csv(Path(run_dir) / "timeseries.csv")
    line, = ax.plot(series.strain, series.shear_stress_Pa / normal_stress_Pa, lw=0.8, ls=ls,
                    color=colour, label=label)
    steady = steady_part(series.strain)
    ax.plot(series.strain[steady], [steady_mean] * int(steady.sum()), color=line.get_color(),
            lw=2)
    return line.get_color()


def paper_law(ax, key, inertia, x_of_inertia=lambda i: i, label=None, **style):
    """Draw the paper's mu = A I^-B (Eq. 24 for 'paper-dry', Table 3 for the others)."""
    A, B = PAPER_POWER_LAWS[key]
    ax.plot(x_of_inertia(inertia), A * inertia ** -B,
            label=label or f"paper: {A:g} I^-{B:g}", **style)


def log_inertia(lo=1e-3, hi=1e-1):
    return np.logspace(np.log10(lo), np.log10(hi), 50)


def collect_arguments(argv, description: str) -> argparse.Namespace:
    """The figures' command line: ``--collect`` (rebuild the CSVs from the run folders) and
    ``--runs`` (where the run folders are)."""
    p = argparse.ArgumentParser(description=description)
    p.add_argument("--collect", action="store_true", help="rebuild the CSVs from the run folders")
    p.add_argument("--runs", type=Path, default=ROOT / "runs")
    return p.parse_args(argv)


def figure_main(argv, description: str, csv, collect, plot, selection: dict) -> None:
    """Command line of a one-CSV figure: ``--collect`` rebuilds the CSV from the run folders
    (``collect(runs) -> frame``, provenance records ``selection``); then ``plot(frame)``."""
    args = collect_arguments(argv, description)
    if args.collect:
        write_with_provenance(collect(args.runs), csv, {"runs": str(args.runs), **selection})
    frame = read_result(csv)
    plot(frame)
    print(f"{Path(csv).stem}: {len(frame)} runs from {Path(csv).relative_to(ROOT)} -> figures/")
