"""First dry sweep of the shear cell: apparent viscosity and tau/sigma against I (Section 4.1.2).

Table 2 case 2 at sigma = 1 kPa, in the paper's one-grain-thick cell (n_z = 1) and in a true 3D
cell (n_z = 5), with Eq. 24 fitted to each (``results/dry_sweep_fit.csv``). ``--collect``
rebuilds ``results/dry_sweep.csv`` from the run folders; without it the figure is drawn from the
committed CSV.

    /usr/bin/python3 -m postprocess.dry_sweep [--collect] [--runs runs]
"""
from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import pandas as pd

from postprocess.collect import campaign_runs, load_summaries, select
from postprocess.fits import fit_power_law
from base.paper import PAPER_NORMAL_STRESS_PA
from base.figures import save_figure
from base.provenance import ROOT, write_with_provenance
from postprocess.rheometer_plots import errorbar_series, figure_main, log_inertia, paper_law

CSV = ROOT / "results" / "dry_sweep.csv"
FIT_CSV = ROOT / "results" / "dry_sweep_fit.csv"
COLUMNS = ["run_id", "n_z", "inertia_number", "bulk_inertia_number", "shear_rate_1_s",
           "bulk_shear_rate_1_s", "profile_nonlinearity", "normal_stress_Pa",
           "measured_normal_stress_Pa", "shear_stress_Pa", "shear_stress_stderr_Pa",
           "friction_coefficient", "friction_coefficient_stderr", "apparent_viscosity_Pa_s",
           "apparent_viscosity_stderr_Pa_s", "bottom_shear_stress_Pa", "packing_fraction",
           "coordination_number", "strain", "steady", "converged", "n_particles", "steps",
           "wall_time_s", "particle_steps_per_s", "git_commit"]


def collect(runs: Path) -> pd.DataFrame:
    frame = select(campaign_runs(load_summaries(runs)), cell="walls", case=2, saturation=0.0,
                   normal_stress_Pa=PAPER_NORMAL_STRESS_PA)
    return frame[COLUMNS].sort_values(["n_z", "inertia_number"])


def eq24_fits(frame: pd.DataFrame) -> pd.DataFrame:
    """Eq. 24, mu = a I^-b, fitted to each cell thickness with three or more runs."""
    return pd.DataFrame([{"n_z": n_z, **fit_power_law(
        g.inertia_number, g.apparent_viscosity_Pa_s, g.apparent_viscosity_stderr_Pa_s).to_dict()}
        for n_z, g in frame.groupby("n_z") if len(g) >= 3])


def plot(frame: pd.DataFrame) -> None:
    """The figure, and the Eq. 24 fits beside it in ``results/dry_sweep_fit.csv``."""
    fits = eq24_fits(frame).set_index("n_z")
    write_with_provenance(fits.reset_index(), FIT_CSV, {"source": "results/dry_sweep.csv"})
    fig, (visc, fric) = plt.subplots(1, 2, figsize=(10, 4), constrained_layout=True)
    for (n_z, group), marker in zip(frame.groupby("n_z"), "osd^"):
        label = f"n_z = {n_z}" + (" (paper's cell)" if n_z == 1 else " (3D)")
        if n_z in fits.index:
            a, b = fits.loc[n_z, "A"], fits.loc[n_z, "B"]
            label += f", fit {a:.2g} I^-{b:.2f}"
        errorbar_series(visc, group, "inertia_number", "apparent_viscosity_Pa_s",
                        "apparent_viscosity_stderr_Pa_s", label, marker=marker, ls="-")
        errorbar_series(fric, group, "inertia_number", "friction_coefficient",
                        "friction_coefficient_stderr", label, marker=marker, ls="-")
        fric.plot(group.bulk_inertia_number, group.friction_coefficient, marker=marker,
                  ls="none", mfc="none", color="0.5",
                  label=f"n_z = {n_z} against bulk I (velocity profile)")
    paper_law(visc, "paper-dry", log_inertia(), color="k", ls="--", label="paper Eq. 24")
    visc.set(xscale="log", yscale="log", xlabel="inertia number I = (V/L_y) d / sqrt(sigma/rho)",
             ylabel="apparent viscosity tau / (V/L_y) (Pa s)", title="dry, case 2, sigma = 1 kPa")
    fric.set(xscale="log", xlabel="inertia number I", ylabel="tau / sigma", ylim=(0, None),
             title="friction coefficient")
    visc.legend(fontsize=8)
    fric.legend(fontsize=7)
    save_figure(fig, ROOT / "figures" / "dry_sweep")


def main(argv=None) -> None:
    figure_main(argv, __doc__.splitlines()[0], CSV, collect, plot, {"case": 2, "saturation": 0.0, "sigma_Pa": PAPER_NORMAL_STRESS_PA})


if __name__ == "__main__":
    main()
