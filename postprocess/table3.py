"""Table 3: the power law mu = A I^-B (Eq. 25) fitted per saturation, beside the paper's values.

Reads the committed ``results/fig13.csv`` (all normal stresses pooled, as the paper fitted) and
writes ``results/table3.csv`` (A, B with 95 % intervals, the paper's A, B and our ratios; the
friction law mu_s, mu_2, I0 per saturation, and with a cohesion c where runs at two or more
normal stresses allow it; the RMS log residual of each form, the measure of which form collapses
the data of several normal stresses better) and ``results/rheology/S<S>.json`` (one law each,
the form the collapse solver's ``file:`` preset reads, for the comparison with the paper; the
project's law, from the wall-free cell, is ``results/rheology.json``: postprocess.saturation_law).

    /usr/bin/python3 -m postprocess.table3
"""
from __future__ import annotations

import json

import numpy as np
import pandas as pd

from base.materials import GrainMaterial
from base.paper import PAPER_POWER_LAWS, paper_law_key
from postprocess.fits import (cohesive_friction_law, fit_cohesive_friction_law, fit_friction_law,
                              fit_power_law, friction_law)
from base.provenance import ROOT, read_result, write_if_changed, write_with_provenance

RESULTS = ROOT / "results"


def log_residuals(group: pd.DataFrame, row: dict) -> dict[str, np.ndarray]:
    """log(observed / fitted) per run for each form ``row`` (``fit_saturation``'s) holds: the
    power law on the viscosity, the friction forms on tau / sigma (the log residual of tau / sigma
    equals that of the viscosity of the same run, so the forms compare on one measure)."""
    inertia, stress = group.inertia_number.to_numpy(), group.normal_stress_Pa.to_numpy()
    friction = group.friction_coefficient.to_numpy()
    out = {"power": np.log(group.apparent_viscosity_Pa_s.to_numpy()
                           / (row["A"] * inertia ** -row["B"]))}
    if "friction_mu_s" in row:
        out["friction"] = np.log(friction / friction_law(
            inertia, row["friction_mu_s"], row["friction_mu_2"], row["friction_I0"]))
    if "cohesive_mu_s" in row:
        out["cohesive"] = np.log(friction / cohesive_friction_law(
            (inertia, stress), row["cohesive_mu_s"], row["cohesive_mu_2"], row["cohesive_I0"],
            row["cohesive_cohesion"]))
    return out


def fit_saturation(group: pd.DataFrame) -> dict:
    """One saturation's runs fitted in every form they allow, with each form's RMS log residual
    (the measure of which form collapses the runs of several normal stresses better)."""
    inertia = group.inertia_number.to_numpy()
    friction = group.friction_coefficient
    power = fit_power_law(inertia, group.apparent_viscosity_Pa_s,
                          group.apparent_viscosity_stderr_Pa_s)
    row = {"n_runs": len(group), "normal_stresses_Pa": " ".join(
        f"{s:g}" for s in sorted(group.normal_stress_Pa.unique())), **power.to_dict()}
    if len(group) >= 4:
        fric = fit_friction_law(inertia, friction, group.friction_coefficient_stderr)
        row.update({f"friction_{k}": v for k, v in fric.to_dict().items()})
    stress = group.normal_stress_Pa.to_numpy()
    if len(group) >= 5 and np.unique(stress).size >= 2:
        cohesive = fit_cohesive_friction_law(inertia, stress, friction,
                                             group.friction_coefficient_stderr)
        row.update({f"cohesive_{k}": v for k, v in cohesive.to_dict().items()})
    for form, residual in log_residuals(group, row).items():
        row[f"rms_log_residual_{form}"] = float(np.sqrt(np.mean(residual ** 2)))
    key = paper_law_key(float(group.saturation.iloc[0]))
    if key:
        row["paper_A"], row["paper_B"] = PAPER_POWER_LAWS[key]
        row["A_ratio_to_paper"] = row["A"] / row["paper_A"]
        row["B_ratio_to_paper"] = row["B"] / row["paper_B"]
    return row


def table3(fig13: pd.DataFrame) -> pd.DataFrame:
    rows = [{"saturation": S, **fit_saturation(group)}
            for S, group in fig13.groupby("saturation") if len(group) >= 3]
    return pd.DataFrame(rows)


def write_rheology(table: pd.DataFrame, results=RESULTS) -> None:
    m = GrainMaterial.load()
    common = {"grain_diameter_m": m.particle_diameter_m,
              "grain_density_kg_m3": m.particle_density_kg_m3,
              "fitted_to": "results/fig13.csv (wall cell, Table 2 case 2, n_z = 1)"}
    for row in table.itertuples():
        law = {"saturation": row.saturation, "A": row.A, "B": row.B,
               "A_ci95": [row.A_ci95_low, row.A_ci95_high],
               "B_ci95": [row.B_ci95_low, row.B_ci95_high], **common}
        write_if_changed(results / "rheology" / f"S{row.saturation:g}.json",
                   json.dumps(law, indent=2) + "\n")


def main(argv=None) -> None:
    table = table3(read_result(RESULTS / "fig13.csv"))
    write_with_provenance(table, RESULTS / "table3.csv", {"source": "results/fig13.csv"})
    write_rheology(table)
    print(table[["saturation", "A", "B", "A_ratio_to_paper", "B_ratio_to_paper"]].to_string(
        index=False))


if __name__ == "__main__":
    main()
