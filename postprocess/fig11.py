"""Fig. 11: dry apparent viscosity against shear rate at three normal stresses (paper geometry).

The paper's Eq. 24 is drawn at each stress (it depends on sigma through I). ``--collect``
rebuilds ``results/fig11.csv`` (runs with the paper's law at their I and our ratio to it).

    /usr/bin/python3 -m postprocess.fig11 [--collect] [--runs runs]
"""
from __future__ import annotations


import matplotlib.pyplot as plt
import pandas as pd

from base.dimensionless import shear_rate
from base.materials import GrainMaterial
from postprocess.collect import select
from postprocess.paper_geometry import paper_runs, with_paper
from base.figures import save_figure
from base.provenance import ROOT
from postprocess.rheometer_plots import errorbar_series, figure_main, log_inertia, paper_law

CSV = ROOT / "results" / "fig11.csv"


def collect(runs) -> pd.DataFrame:
    return with_paper(select(paper_runs(runs), saturation=0.0))


def plot(frame: pd.DataFrame) -> None:
    m = GrainMaterial.load()
    fig, ax = plt.subplots(figsize=(6.5, 4.5), constrained_layout=True)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for colour, (sigma, group) in zip(colours, frame.groupby("normal_stress_Pa")):
        errorbar_series(ax, group, "shear_rate_1_s", "apparent_viscosity_Pa_s",
                        "apparent_viscosity_stderr_Pa_s", f"sigma = {sigma / 1e3:g} kPa",
                        marker="o", ls="-", color=colour)
        paper_law(ax, "paper-dry", log_inertia(1e-3, 0.2),
                  lambda i, s=sigma: shear_rate(i, m.particle_diameter_m, s, m.particle_density_kg_m3),
                  label=f"paper Eq. 24 at {sigma / 1e3:g} kPa", color=colour, ls=":")
    ax.set(xscale="log", yscale="log", xlabel="shear rate V / L_y (1/s)",
           ylabel="apparent viscosity (Pa s)", title="Fig. 11: dry, case 2, n_z = 1")
    ax.legend(fontsize=7)
    save_figure(fig, ROOT / "figures" / "fig11")


def main(argv=None) -> None:
    figure_main(argv, __doc__.splitlines()[0], CSV, collect, plot,
                {"saturation": 0.0, "case": 2, "n_z": 1})


if __name__ == "__main__":
    main()
