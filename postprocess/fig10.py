"""Fig. 10: size study of Table 2, apparent viscosity against shear rate, dry, sigma = 1 kPa.

Cases 1-3 in the paper's one-grain-thick cell (n_z = 1). ``--collect`` rebuilds
``results/fig10.csv`` from the run folders; without it the figure comes from the committed CSV.

    /usr/bin/python3 -m postprocess.fig10 [--collect] [--runs runs]
"""
from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import pandas as pd

from base.dimensionless import shear_rate
from base.paper import PAPER_NORMAL_STRESS_PA
from base.materials import GrainMaterial
from postprocess.collect import campaign_runs, load_summaries, select
from base.figures import save_figure
from base.provenance import ROOT
from postprocess.rheometer_plots import errorbar_series, figure_main, log_inertia, paper_law

CSV = ROOT / "results" / "fig10.csv"
COLUMNS = ["run_id", "case", "n_particles", "n_x", "n_y", "shear_rate_1_s", "inertia_number",
           "apparent_viscosity_Pa_s", "apparent_viscosity_stderr_Pa_s", "friction_coefficient",
           "friction_coefficient_stderr", "bulk_shear_rate_1_s", "profile_nonlinearity", "strain",
           "converged", "wall_time_s", "git_commit"]


def collect(runs: Path) -> pd.DataFrame:
    frame = select(campaign_runs(load_summaries(runs)), cell="walls", n_z=1, saturation=0.0,
                   normal_stress_Pa=PAPER_NORMAL_STRESS_PA)
    return frame[COLUMNS].sort_values(["case", "shear_rate_1_s"])


def plot(frame: pd.DataFrame) -> None:
    m = GrainMaterial.load()
    def rate_of(inertia):
        return shear_rate(inertia, m.particle_diameter_m, PAPER_NORMAL_STRESS_PA,
                          m.particle_density_kg_m3)
    fig, ax = plt.subplots(figsize=(6, 4.5), constrained_layout=True)
    for (case, group), marker in zip(frame.groupby("case"), "osd"):
        errorbar_series(ax, group, "shear_rate_1_s", "apparent_viscosity_Pa_s",
                        "apparent_viscosity_stderr_Pa_s",
                        f"case {case}: {group.n_particles.iloc[0]} grains, "
                        f"{group.n_x.iloc[0]} x {group.n_y.iloc[0]} mm", marker=marker, ls="-")
    paper_law(ax, "paper-dry", log_inertia(), rate_of, color="k", ls="--",
              label="paper Eq. 24 at sigma = 1 kPa")
    ax.set(xscale="log", yscale="log", xlabel="shear rate V / L_y (1/s)",
           ylabel="apparent viscosity (Pa s)", title="Fig. 10: size study, dry, sigma = 1 kPa")
    ax.legend(fontsize=8)
    save_figure(fig, ROOT / "figures" / "fig10")


def main(argv=None) -> None:
    figure_main(argv, __doc__.splitlines()[0], CSV, collect, plot, {"n_z": 1, "saturation": 0.0, "sigma_Pa": PAPER_NORMAL_STRESS_PA})


if __name__ == "__main__":
    main()
