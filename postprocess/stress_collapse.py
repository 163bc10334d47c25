"""Which form of the law collapses runs taken at several normal stresses: the residuals.

The paper's law mu = A I^-B (Eqs 24-25) is an apparent viscosity against I alone. For a
material whose friction tau / sigma depends on I only, mu = tau / gamma_dot = (tau / sigma)
d sqrt(rho sigma) / I grows as sqrt(sigma) at fixed I, so one power law cannot hold at two
normal stresses; the friction form tau / sigma = mu(I) (with a cohesion c / sigma for wet
material) can. This module fits each saturation's runs, all normal stresses pooled, in the
three forms of Table 3 and writes each run's log residual log(observed / fitted) per form
(``results/stress_collapse.csv``), the power law fitted at each normal stress alone
(``results/power_law_by_stress.csv``: A grows as sigma^(1/2) when the friction form holds),
and a figure of the residuals against I, one marker per normal stress
(``figures/stress_collapse.png``).

Reads ``results/fig11.csv`` and ``results/fig13.csv`` (each run once).

    /usr/bin/python3 -m postprocess.stress_collapse
"""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from base.figures import save_figure
from base.provenance import ROOT, read_result, write_with_provenance
from postprocess.fits import fit_power_law
from postprocess.table3 import fit_saturation, log_residuals

RESULTS = ROOT / "results"
FORMS = ("power", "friction", "cohesive")
"""Table 3's forms: mu = A I^-B; tau / sigma = mu(I); tau / sigma = mu(I) + c / sigma."""


def residuals(group: pd.DataFrame) -> pd.DataFrame:
    """One saturation's runs with ``residual_<form>`` = log(observed / fitted) for each form
    the runs allow (NaN for the others); the fits pool every normal stress."""
    by_form = log_residuals(group, fit_saturation(group))
    return group.assign(**{f"residual_{form}": by_form.get(form, np.nan) for form in FORMS})


def power_law_by_stress(runs: pd.DataFrame) -> pd.DataFrame:
    """Eq. 25 fitted at each (saturation, normal stress) with three or more runs, and A over the
    A at the lowest stress beside sqrt(sigma / sigma_lowest), its value if mu(I) held alone."""
    rows = []
    for S, at_S in runs.groupby("saturation"):
        for sigma, group in at_S.groupby("normal_stress_Pa"):
            if len(group) >= 3:
                fit = fit_power_law(group.inertia_number, group.apparent_viscosity_Pa_s,
                                    group.apparent_viscosity_stderr_Pa_s)
                rows.append({"saturation": S, "normal_stress_Pa": sigma, **fit.to_dict()})
    table = pd.DataFrame(rows)
    if table.empty:
        return table
    table = table.sort_values(["saturation", "normal_stress_Pa"], ignore_index=True)
    lowest = table.groupby("saturation")[["normal_stress_Pa", "A"]].transform("first")
    table["A_ratio_to_lowest_stress"] = table.A / lowest.A
    table["sqrt_stress_ratio"] = np.sqrt(table.normal_stress_Pa / lowest.normal_stress_Pa)
    return table


def collapse(runs: pd.DataFrame) -> pd.DataFrame:
    """Per-run residuals of every saturation with three or more runs."""
    parts = [residuals(group) for _, group in runs.groupby("saturation") if len(group) >= 3]
    return pd.concat(parts) if parts else pd.DataFrame()


def rms_by_form(frame: pd.DataFrame) -> pd.DataFrame:
    """RMS log residual per saturation and form: the smaller, the better the collapse."""
    cols = [f"residual_{f}" for f in FORMS]
    return frame.groupby("saturation")[cols].apply(lambda g: np.sqrt((g ** 2).mean()))


def plot(frame: pd.DataFrame) -> None:
    saturations = sorted(frame.saturation.unique())
    fig, axes = plt.subplots(len(FORMS), len(saturations), sharex=True, sharey="row",
                             figsize=(2.8 * len(saturations) + 1, 7.5), squeeze=False,
                             constrained_layout=True)
    markers = dict(zip(sorted(frame.normal_stress_Pa.unique()), "osD^v"))
    for col, S in enumerate(saturations):
        at = frame[frame.saturation == S]
        for row, form in enumerate(FORMS):
            ax = axes[row, col]
            ax.axhline(0, color="0.6", lw=0.8)
            if at[f"residual_{form}"].isna().all():
                ax.text(0.5, 0.5, "too few runs\nor stresses", transform=ax.transAxes,
                        ha="center", va="center", color="0.5")
            for sigma, group in at.groupby("normal_stress_Pa"):
                ax.plot(group.inertia_number, group[f"residual_{form}"], markers[sigma], ls="",
                        label=f"{sigma / 1e3:g} kPa")
            ax.set_xscale("log")
            if row == 0:
                ax.set_title(f"S = {100 * S:g} %")
            if col == 0:
                ax.set_ylabel(f"log residual, {form}")
            if row == len(FORMS) - 1:
                ax.set_xlabel("inertia number I")
    axes[0, 0].legend(fontsize=7, title="sigma", title_fontsize=7)
    save_figure(fig, ROOT / "figures" / "stress_collapse")


def load_runs() -> pd.DataFrame:
    """The runs of ``results/fig11.csv`` and ``fig13.csv``, each once; a missing one stops."""
    return pd.concat([read_result(RESULTS / name) for name in ("fig11.csv", "fig13.csv")]) \
        .drop_duplicates("run_id")


def main(argv=None) -> None:
    runs = load_runs()
    frame = collapse(runs)
    source = {"source": "results/fig11.csv, results/fig13.csv"}
    write_with_provenance(frame, RESULTS / "stress_collapse.csv", source)
    write_with_provenance(power_law_by_stress(runs), RESULTS / "power_law_by_stress.csv", source)
    plot(frame)
    print("RMS log residual per saturation (all normal stresses pooled):")
    print(rms_by_form(frame).to_string(float_format="%.3f"))


if __name__ == "__main__":
    main()
