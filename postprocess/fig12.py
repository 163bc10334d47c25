"""Fig. 12: apparent viscosity against saturation at I = 8e-3, sigma = 1 kPa (paper geometry).

Beside each run, the paper's law at that I where the paper has one (Eq. 24 dry, Table 3 at
10, 20, 30 % and S >= S_crit) and our ratio to it. ``--collect`` rebuilds ``results/fig12.csv``.

    /usr/bin/python3 -m postprocess.fig12 [--collect] [--runs runs]
"""
from __future__ import annotations

import matplotlib.pyplot as plt
import pandas as pd

from base.paper import PAPER_NORMAL_STRESS_PA
from base.saturation import S_CRIT
from postprocess.collect import select
from postprocess.paper_geometry import paper_runs, with_paper
from base.figures import save_figure
from base.provenance import ROOT
from postprocess.rheometer_plots import errorbar_series, figure_main

CSV = ROOT / "results" / "fig12.csv"
INERTIA, SIGMA = 8e-3, PAPER_NORMAL_STRESS_PA


def collect(runs) -> pd.DataFrame:
    return with_paper(select(paper_runs(runs), inertia_number=INERTIA, normal_stress_Pa=SIGMA))


def plot(frame: pd.DataFrame) -> None:
    frame = frame.assign(S_percent=100 * frame.saturation,
                         mu_err=frame.apparent_viscosity_stderr_Pa_s)
    fig, ax = plt.subplots(figsize=(6.5, 4.5), constrained_layout=True)
    errorbar_series(ax, frame, "S_percent", "apparent_viscosity_Pa_s", "mu_err",
                    "this work (DEM, walls, n_z = 1)", marker="o", ls="-")
    paper = frame.dropna(subset=["paper_viscosity_Pa_s"])
    ax.plot(100 * paper.saturation, paper.paper_viscosity_Pa_s, "k^", ms=8,
            label="paper's laws at I = 8e-3 (Eq. 24, Table 3)")
    ax.axvline(100 * S_CRIT, color="0.5", ls=":", label=f"S_crit = {100 * S_CRIT:.1f} %")
    ax.set(xlabel="saturation S (%)", ylabel="apparent viscosity (Pa s)", yscale="log",
           title=f"Fig. 12: I = {INERTIA:g}, sigma = {SIGMA / 1e3:g} kPa")
    ax.legend(fontsize=8)
    save_figure(fig, ROOT / "figures" / "fig12")


def main(argv=None) -> None:
    figure_main(argv, __doc__.splitlines()[0], CSV, collect, plot,
                {"inertia_number": INERTIA, "sigma_Pa": SIGMA, "case": 2, "n_z": 1})


if __name__ == "__main__":
    main()
