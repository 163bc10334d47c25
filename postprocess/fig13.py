"""Fig. 13: apparent viscosity against I per saturation, one panel per normal stress.

The paper's Table 3 laws (and Eq. 24 for the dry runs) are drawn beside the runs. ``--collect``
rebuilds ``results/fig13.csv`` (runs at ``SATURATIONS``, with the paper's law at their I and our
ratio to it).

    /usr/bin/python3 -m postprocess.fig13 [--collect] [--runs runs]
"""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from base.paper import paper_law_key
from postprocess.paper_geometry import paper_runs, with_paper
from base.figures import save_figure
from base.provenance import ROOT
from postprocess.rheometer_plots import errorbar_series, figure_main, log_inertia, paper_law

CSV = ROOT / "results" / "fig13.csv"
SATURATIONS = (0.0, 0.1, 0.2, 0.3, 0.5)
"""The dry state, Table 3's pendular saturations and the campaign's saturated one (every
S >= S_crit is one law in our model, and the runs of Fig. 12 at 35-100 % are equal)."""


def collect(runs) -> pd.DataFrame:
    frame = paper_runs(runs)
    return with_paper(frame[np.isin(frame.saturation.round(6), SATURATIONS)])


def plot(frame: pd.DataFrame) -> None:
    stresses = sorted(frame.normal_stress_Pa.unique())
    fig, axes = plt.subplots(1, len(stresses), figsize=(5.5 * len(stresses), 4.5),
                             constrained_layout=True, squeeze=False)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for ax, sigma in zip(axes[0], stresses):
        at = frame[frame.normal_stress_Pa == sigma]
        for colour, (S, group) in zip(colours, at.groupby("saturation")):
            errorbar_series(ax, group, "inertia_number", "apparent_viscosity_Pa_s",
                            "apparent_viscosity_stderr_Pa_s", f"S = {100 * S:g} %",
                            marker="o", ls="-", color=colour)
            paper_law(ax, paper_law_key(S), log_inertia(1e-3, 0.2), color=colour, ls=":",
                      label=f"paper, S = {100 * S:g} %")
        ax.set(xscale="log", yscale="log", xlabel="inertia number I",
               ylabel="apparent viscosity (Pa s)", title=f"sigma = {sigma / 1e3:g} kPa")
        ax.legend(fontsize=7, ncol=2)
    save_figure(fig, ROOT / "figures" / "fig13")


def main(argv=None) -> None:
    figure_main(argv, __doc__.splitlines()[0], CSV, collect, plot, {"case": 2, "n_z": 1})


if __name__ == "__main__":
    main()
