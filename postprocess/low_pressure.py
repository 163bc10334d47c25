"""The cohesion of the periodic cell below the law's domain: how c falls as P* falls below 2.

    /usr/bin/python3 -m postprocess.low_pressure [--runs runs] [--law results/rheology.json]

The law of ``results/rheology.json`` is fitted at a reduced pressure P* = sigma d^2 / F_cap >= 2
(``postprocess.saturation_law``), where its cohesion does not depend on sigma; a DEM column's top
lies below that (an 8 cm column: P* < 2 over its upper half). The probes of
``yade_scripts/tables/low_pressure.table`` (dry and S = 20 % at sigma = 100 and 30 Pa) beside the
campaign's own points at S = 20 % give the cohesion each stress measures,
c = (tau/sigma - mu_dry) sigma (``saturation_law.wet_increment``: the wet point over the dry one
at the same sigma and I), with the campaign's errors (``saturation_law.campaign_points``: the
seed scatter carried by single-seed points). Writes ``results/cohesion_vs_stress.csv`` (one row
per sigma and I: ``COLUMNS``), ``figures/cohesion_vs_stress.png`` and
``results/cohesion_curve.json`` (``cohesion_curve``: the cohesion against pressure the collapse
solver takes, ``isph_fenicsx.rheology.Rheology.cohesion_curve``, with the law's c it ends at);
prints, per stress, the mean cohesion over the inertia numbers every stress has
(``SHARED_INERTIA``).

Every probe row must be done, and every stress must have its wet and dry points at each shared
I: a missing one is an error (exit 2) naming it, not a shorter table.
"""
from __future__ import annotations

import argparse
import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd

from base.figures import save_figure
from base.provenance import ROOT, require, stop, write_text_with_provenance, write_with_provenance
from base.run_folder import SUMMARY, RunFolderError, folder_of, is_done, steady_profile_nonlinearity
from base.run_params import read_table
from postprocess.collect import near_any
from postprocess.saturation_law import (MOHR_COULOMB_REDUCED_PRESSURE, POINT, campaign_points,
                                        campaign_runs, campaign_stresses,
                                        points_reduced_pressure, wet_increment)

PROBE_TABLE = ROOT / "yade_scripts" / "tables" / "low_pressure.table"
SATURATION = 0.2
"""The probes' saturation (that of the DEM column whose weakness they test)."""
SHARED_INERTIA = (0.03, 0.1)
"""The inertia numbers run at every stress (the probes at 30 Pa have no I = 0.01)."""
COLUMNS = ["normal_stress_Pa", "reduced_pressure", "inertia_number", "friction_coefficient",
           "dry_friction_coefficient", "wet_increment", "wet_increment_error", "cohesion_Pa",
           "cohesion_error_Pa", "rumpf_stress_Pa", "packing_fraction", "bridge_coordination",
           "law_cohesion_Pa"]
OUT = ROOT / "results" / "cohesion_vs_stress.csv"
CURVE_OUT = ROOT / "results" / "cohesion_curve.json"


def missing_probes(runs_dir: Path, probes: list) -> list[str]:
    """The run ids of the probe rows with no finished run under ``runs_dir``."""
    return [row.identifier() for row in probes
            if not is_done(replace(row, out_dir=str(runs_dir)))]


def profile_nonlinearities(runs_dir: Path, probes: list) -> dict[str, float]:
    """Per probe run, its steady profile's nonlinearity (``base.steady_state.
    profile_nonlinearity``: 0 homogeneous shear, 0.25 all of it in one slip plane); NaN where
    its profiles.csv, which is not committed, is absent (another machine's run)."""
    folders = [folder_of(replace(row, out_dir=str(runs_dir))) for row in probes]
    return {folder.name: steady_profile_nonlinearity(folder, json.loads((folder / SUMMARY).read_text()))
            for folder in folders}


def law_cohesion(law_file: Path, saturation: float) -> float:
    """The law's cohesion at ``saturation`` (results/rheology.json's row of that saturation)."""
    try:
        rows = json.loads(Path(law_file).read_text())["cohesion_Pa"]
        return next(float(r["cohesion_Pa"]) for r in rows if np.isclose(r["saturation"], saturation))
    except (ValueError, KeyError, TypeError, StopIteration):
        raise ValueError(f"{law_file} gives no cohesion at S = {saturation:g} (a cohesion_Pa list "
                         "of saturation and cohesion_Pa: make rheology)") from None


def cohesion_vs_stress(runs_dir: Path, law_file: Path, stresses: list[float]) -> pd.DataFrame:
    """``COLUMNS``: the S = ``SATURATION`` points at ``stresses``; every stress must have its
    points at each of ``SHARED_INERTIA``."""
    points, _ = campaign_points(campaign_runs(runs_dir, stresses))
    increment = wet_increment(points)
    wet = increment[np.isclose(increment.saturation, SATURATION)].merge(
        points[POINT + ["capillary_force_N", "packing_fraction", "bridge_coordination"]], on=POINT)
    for sigma in stresses:
        at = wet[near_any(wet.normal_stress_Pa, [sigma])].inertia_number
        lacking = [i for i, held in zip(SHARED_INERTIA, near_any(SHARED_INERTIA, at)) if not held]
        if lacking:
            raise ValueError(f"no wet and dry pair at S = {SATURATION:g}, sigma = {sigma:g} Pa, "
                             f"I = {', '.join(map('{:g}'.format, lacking))} under {runs_dir}")
    wet["reduced_pressure"] = points_reduced_pressure(wet)
    wet["cohesion_error_Pa"] = wet.wet_increment_error * wet.normal_stress_Pa
    wet["law_cohesion_Pa"] = law_cohesion(law_file, SATURATION)
    return wet[COLUMNS].reset_index(drop=True)


def shared_means(table: pd.DataFrame) -> pd.DataFrame:
    """Per stress: its reduced pressure and the mean cohesion over ``SHARED_INERTIA``."""
    shared = table[near_any(table.inertia_number, SHARED_INERTIA)]
    return shared.groupby("normal_stress_Pa").agg(
        reduced_pressure=("reduced_pressure", "mean"), cohesion_Pa=("cohesion_Pa", "mean")
    ).reset_index()


def domain_stress(table: pd.DataFrame) -> float:
    """The normal stress of P* = 2 at S = ``SATURATION`` (the cell's F_cap / d^2 times 2)."""
    return MOHR_COULOMB_REDUCED_PRESSURE * float((table.normal_stress_Pa / table.reduced_pressure).mean())


def cohesion_curve(table: pd.DataFrame) -> list[list[float]]:
    """[[sigma, c], ...]: below P* = 2 the cohesion measured at each stress (``shared_means``),
    from P* = 2 (``domain_stress``) up the law's c, as fitted there; a negative measured
    cohesion is an error (the solver's law takes c >= 0)."""
    means = shared_means(table)
    below = means[means.reduced_pressure < MOHR_COULOMB_REDUCED_PRESSURE]
    if (below.cohesion_Pa < 0).any():
        raise ValueError("a measured cohesion is negative: "
                         + ", ".join(f"{c:.0f} Pa at {s:g} Pa" for s, c in
                                     zip(below.normal_stress_Pa, below.cohesion_Pa)))
    return [[float(s), float(c)] for s, c in zip(below.normal_stress_Pa, below.cohesion_Pa)] + \
        [[domain_stress(table), float(table.law_cohesion_Pa.iloc[0])]]


def plot(table: pd.DataFrame) -> None:
    """figures/cohesion_vs_stress.png: the measured cohesion against sigma per I, the law's c
    and the law's lower bound of P*."""
    import matplotlib.pyplot as plt
    fig, axis = plt.subplots(figsize=(6.0, 4.2), constrained_layout=True)
    for inertia, group in table.groupby("inertia_number"):
        axis.errorbar(group.normal_stress_Pa, group.cohesion_Pa, group.cohesion_error_Pa,
                      marker="o", ls="-", lw=0.8, ms=4, capsize=2, label=f"I = {inertia:g}")
    axis.axhline(table.law_cohesion_Pa.iloc[0], color="k", ls="--", lw=1,
                 label=f"the law's c = {table.law_cohesion_Pa.iloc[0]:.0f} Pa")
    axis.axvline(domain_stress(table), color="grey", ls=":",
                 label=f"P* = {MOHR_COULOMB_REDUCED_PRESSURE:g} (the law's domain above)")
    axis.set(xscale="log", xlabel="normal stress sigma (Pa)",
             ylabel="cohesion (tau/sigma - mu_dry) sigma (Pa)",
             title=f"periodic cell, S = {100 * SATURATION:g} %")
    axis.set_ylim(bottom=0)
    axis.legend(fontsize=7)
    save_figure(fig, ROOT / "figures" / "cohesion_vs_stress")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="postprocess.low_pressure", description=__doc__.splitlines()[0])
    p.add_argument("--runs", type=Path, default=ROOT / "runs", help="folder of the run folders")
    p.add_argument("--law", type=Path, default=ROOT / "results" / "rheology.json")
    args = p.parse_args(argv)
    probes = read_table(PROBE_TABLE)
    missing = missing_probes(args.runs, probes)
    if missing:
        stop(f"low_pressure: {len(missing)} probe rows not done under {args.runs}: "
             f"{', '.join(missing)} (make sim-low-pressure)")
    require(args.law, "make rheology")
    stresses = sorted({*campaign_stresses(), *(row.normal_stress_Pa for row in probes)})
    try:
        table = cohesion_vs_stress(args.runs, args.law, stresses)
        curve = cohesion_curve(table)
    except (RunFolderError, ValueError) as err:
        stop(f"low_pressure: {err}")
    write_with_provenance(table, OUT, {"runs": str(args.runs), "law": str(args.law),
                                       "probes": str(PROBE_TABLE.relative_to(ROOT))})
    plot(table)
    write_text_with_provenance(
        json.dumps({"saturation": SATURATION, "inertia_numbers": list(SHARED_INERTIA),
                    "cohesion_curve_Pa": curve}, indent=2) + "\n",
        CURVE_OUT, {"source": str(OUT.relative_to(ROOT)), "law": str(args.law)})
    print("low_pressure: profile nonlinearity of the probes (NaN: no profiles.csv here): "
          + ", ".join(f"{run} {value:.3f}" for run, value in
                      profile_nonlinearities(args.runs, probes).items()))
    for row in shared_means(table).itertuples():
        print(f"low_pressure: sigma = {row.normal_stress_Pa:g} Pa (P* = {row.reduced_pressure:.2f}): "
              f"c = {row.cohesion_Pa:.0f} Pa, the mean over I = "
              f"{', '.join(map('{:g}'.format, SHARED_INERTIA))}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
