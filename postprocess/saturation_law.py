"""The saturation-based rheology from the wall-free periodic cell: candidate laws, cross-validated.

    /usr/bin/python3 -m postprocess.saturation_law [--runs runs]

Data: the periodic-cell runs of ``yade_scripts/tables/saturation_law.table`` (1000 grains, dense
random packing, the Table 1 sand), one point per (S, sigma, I). A point run with several seeds
takes their mean, with the larger of the seeds' standard error and the runs' own; a point run
with one seed takes its run's error times the median ratio of seed scatter to run error found
at the points run with several (``seed_scatter_factor``), so that every error bar carries the
seed scatter.

Candidate laws for tau/sigma (``FORMS``), each fitted by weighted least squares on tau/sigma:

- ``power``: the paper's Eq. 25 per saturation, apparent viscosity A I^-B, so that
  tau/sigma = A I^(1-B) / (d sqrt(rho_p sigma));
- ``mu_i``: mu(I) = mu_s + (mu_2 - mu_s) / (1 + I0 / I) per saturation (Jop, Forterre &
  Pouliquen 2006);
- ``cohesive``: tau = c(S) + mu(I) sigma per saturation;
- ``effective_stress``: tau = mu(I*) (sigma + k sigma_R) with the bridges' Rumpf stress
  sigma_R = phi Z_b F_cap / (pi d^2) of each run and I* = I sqrt(sigma / (sigma + k sigma_R));
  one mu(I) and one k for every saturation;
- ``rumpf_cohesion``: tau = mu(I) sigma + k sigma_R, a cohesion set by the bridge stress,
  independent of sigma (the Mohr-Coulomb picture Badetti et al. 2018, Eur. Phys. J. E 41, 68,
  report for P* >= 2); one mu(I) and one k for every saturation;
- ``contact_effective_stress``: the contacts obey the dry friction law under the contact
  pressure sigma + sigma_R, and the bridges add a shear stress a sigma_R (the split of the stress
  into contact and capillary parts of Badetti, Fall, Chevoir & Roux 2018, ibid.):
  tau = mu(I_c) (sigma + sigma_R) + a sigma_R with I_c = I sqrt(sigma / (sigma + sigma_R)); it
  rests on the capillary normal stress being -sigma_R, which ``stress_split`` checks run by run.

The law written to results/rheology.json is ``rumpf_cohesion`` (``LAW``): one mu(I) and a cohesion
per saturation, the collapse solver's ``cohesive-mu-i`` kind; the record gives its rank among the
forms, and the closure of ``postprocess.cohesion_closure`` that gives c(S) for a new material. It
is fitted on its Mohr-Coulomb domain (``law_domain``: the dry points and the pendular points at a
reduced pressure P* >= 2, where Badetti et al. find a cohesion independent of sigma), and so is
the closure; the record says how far off the law is at the points left out.

Each form is ranked by how well it predicts a normal stress left out of its fit
(``cross_validate``: fit on the other stresses, rms of ln(predicted / measured) tau/sigma at the
left-out one, over the points every form predicts: a per-S form predicts no saturation seen at
one stress only), on the law's domain and on every point (the ``domain`` column of the CV file).
Writes ``results/saturation_law_points.csv``, ``saturation_law_fits.csv``,
``saturation_law_cv.csv``, ``saturation_law_stress_split.csv`` (``stress_split``),
``table3_wall_free.csv`` (``table3_wall_free``), ``saturation_law_wet_increment.csv`` (the wet
increment of tau/sigma over dry at each stress and the cohesion it is, ``wet_increment``; its
range and mean at each stress printed) and ``saturation_law_claims.md`` (the paper's wet claims
at every normal stress, ``claims_markdown``).
"""
from __future__ import annotations

import argparse
import json
import math
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np
import pandas as pd

from base.dimensionless import reduced_pressure, rumpf_stress
from base.figures import save_figure
from base.materials import GrainMaterial, read_material_file
from base.paper import PAPER_POWER_LAWS, paper_law_key
from base.provenance import (ROOT, read_result, stop, write_text_with_provenance,
                             write_with_provenance)
from base.run_folder import RunFolderError
from base.run_params import read_table
from postprocess import claims
from postprocess.cohesion_closure import CohesionClosure, cohesion_curve, fit_closure
from postprocess.collect import load_summaries, near_any, select
from postprocess.fits import fit_model, friction_law

RESULTS = ROOT / "results"
POINT = ["saturation", "normal_stress_Pa", "inertia_number"]
CAMPAIGN = {"cell": "periodic", "packing": "random", "n_particles": 1000,
            "material": "table1_sand"}
"""The runs of the campaign: the wall-free cell, its standard specimen and grains."""
CAMPAIGN_TABLE = ROOT / "yade_scripts" / "tables" / "saturation_law.table"
"""The campaign's yade-batch table: its rows' normal stresses are the law's."""
HIGH_INERTIA, HIGH_INERTIA_DT_SAFETY, DT_SAFETY = 0.3, 0.2, 0.3
"""The campaign's time step (x Rayleigh): 0.3, and 0.2 at I >= 0.3, where the periodic time-step
check found the coordination 6 % lower at 0.3 than at 0.1 (tau/sigma within its errors)."""


def campaign_dt_safety(inertia):
    """The time step (x Rayleigh) of the campaign's runs at inertia number ``inertia``."""
    return np.where(np.asarray(inertia) >= HIGH_INERTIA, HIGH_INERTIA_DT_SAFETY, DT_SAFETY)


STRESS_PARTS = ("contact_shear_stress_Pa", "contact_normal_stress_Pa",
                "capillary_shear_stress_Pa", "capillary_normal_stress_Pa")
"""The stress split of a run's summary (``yade_scripts.periodic_cell``; older runs lack it)."""
MIN_POINTS_PER_STRESS = 5
"""Points a normal stress needs to count in the validity domain; the cross-validation needs two
such stresses (on the law's domain) and leaves out every stress in turn."""
MOHR_COULOMB_REDUCED_PRESSURE = 2.0
"""Badetti et al. (2018) find the sheared pendular packing Mohr-Coulomb, with a cohesion
independent of sigma, for reduced pressures P* >= 2 ("typically"); below it the cohesion is
lower (ours at 0.3 kPa, P* about 1, too: ``wet_increment``). The law is fitted above it. Their
P* divides by the reference force F_0 = pi Gamma d, ours by the bridge force F_cap of Eqs 2-10
(F_0 / F_cap = 0.65-0.87 in the campaign): the threshold splits the campaign's stresses alike
in both (0.3 kPa below it, 1 kPa and more above)."""
DOMAIN_NAME = f"P* >= {MOHR_COULOMB_REDUCED_PRESSURE:g} or dry"
"""The ``domain`` of the law's rows in results/saturation_law_cv.csv."""
SCHEMA_VERSION = 2
"""Version of results/rheology.json (1: the wall cell's power laws per saturation)."""


def campaign_stresses() -> list[float]:
    """The normal stresses of the campaign's table (``CAMPAIGN_TABLE``): the cell's runs at other
    stresses (the probes of ``yade_scripts/tables/low_pressure.table``) are not the law's data."""
    return sorted({row.normal_stress_Pa for row in read_table(CAMPAIGN_TABLE)})


def campaign_runs(runs_dir: Path, stresses: list[float] | None = None) -> pd.DataFrame:
    """The campaign's finished runs at ``stresses`` (Pa; None: ``campaign_stresses``), with the
    bridge coordination Z_b = 2 bridges / N and the Rumpf stress
    (``base.dimensionless.rumpf_stress``) derived from the recorded bridge count, packing and
    F_cap where a run was made before its summary recorded them."""
    runs = select(load_summaries(runs_dir), **CAMPAIGN)
    wanted = campaign_stresses() if stresses is None else stresses
    runs = runs[near_any(runs.normal_stress_Pa, wanted)].copy()
    # the nominal I of the run's table row: a summary may carry it with round-off (0.03 as
    # 0.029999999999999995), which would split one point in two
    runs["inertia_number"] = runs.inertia_number.map(lambda inertia: float(f"{inertia:.6g}"))
    runs = runs[np.isclose(runs.dt_safety, campaign_dt_safety(runs.inertia_number))].copy()
    d = GrainMaterial.load(CAMPAIGN["material"]).particle_diameter_m
    z_b = 2.0 * runs.bridges / runs.n_particles
    runs["bridge_coordination"] = runs.get("bridge_coordination", z_b).fillna(z_b)
    sigma_r = rumpf_stress(runs.packing_fraction, runs.bridge_coordination, runs.capillary_force_N, d)
    runs["rumpf_stress_Pa"] = runs.get("rumpf_stress_Pa", sigma_r).fillna(sigma_r)
    return runs


def campaign_points(runs: pd.DataFrame) -> tuple[pd.DataFrame, float]:
    """One row per (S, sigma, I): mean tau/sigma over seeds, its error with the seed scatter,
    the mean Rumpf stress, bridge coordination and packing; and the seed-scatter factor."""
    rows, ratios = [], []
    for key, group in runs.groupby(POINT):
        mu, se = group.friction_coefficient.to_numpy(), group.friction_coefficient_stderr
        run_error = float(np.sqrt(np.mean(se.to_numpy() ** 2)))
        seed_error = float(mu.std(ddof=1) / math.sqrt(len(mu))) if len(mu) > 1 else math.nan
        if len(mu) > 1:
            ratios.append(mu.std(ddof=1) / run_error)
        rows.append({**dict(zip(POINT, key)), "seeds": len(mu),
                     "friction_coefficient": float(mu.mean()), "run_error": run_error,
                     "seed_error": seed_error,
                     "rumpf_stress_Pa": float(group.rumpf_stress_Pa.mean()),
                     "bridge_coordination": float(group.bridge_coordination.mean()),
                     "packing_fraction": float(group.packing_fraction.mean()),
                     "capillary_force_N": float(group.capillary_force_N.iloc[0]),
                     "rupture_distance_m": float(group.rupture_distance_m.iloc[0]),
                     "shear_rate_1_s": float(group.shear_rate_1_s.mean()),
                     **{part: float(group[part].mean()) if part in group else math.nan
                        for part in STRESS_PARTS}})
    points = pd.DataFrame(rows)
    factor = max(1.0, float(np.median(ratios))) if ratios else 1.0
    single = points.seeds == 1
    points["error"] = np.where(single, points.run_error * factor,
                               np.fmax(points.seed_error, points.run_error / np.sqrt(points.seeds)))
    return points, factor


@dataclass(frozen=True)
class Form:
    """A candidate law: ``model(points, *params)`` gives tau/sigma; fitted per saturation or
    once for all."""

    name: str
    params: tuple[str, ...]
    model: Callable
    per_saturation: bool
    p0: Callable[[pd.DataFrame], tuple]
    bounds: tuple
    min_stresses: int = 1
    """Distinct normal stresses a fit needs (a cohesion needs two)."""


def _power(points, A, B):
    m = GrainMaterial.load(CAMPAIGN["material"])
    return A * points.inertia_number ** (1 - B) / (
        m.particle_diameter_m * np.sqrt(m.particle_density_kg_m3 * points.normal_stress_Pa))


def _mu_i(points, mu_s, mu_2, I0):
    return friction_law(points.inertia_number, mu_s, mu_2, I0)


def _cohesive(points, mu_s, mu_2, I0, c):
    return _mu_i(points, mu_s, mu_2, I0) + c / points.normal_stress_Pa


def _effective_stress(points, mu_s, mu_2, I0, k):
    boost = 1.0 + k * points.rumpf_stress_Pa / points.normal_stress_Pa
    return friction_law(points.inertia_number / np.sqrt(boost), mu_s, mu_2, I0) * boost


def _rumpf_cohesion(points, mu_s, mu_2, I0, k):
    return _mu_i(points, mu_s, mu_2, I0) + k * points.rumpf_stress_Pa / points.normal_stress_Pa


def _contact_effective_stress(points, mu_s, mu_2, I0, a):
    bridges = points.rumpf_stress_Pa / points.normal_stress_Pa
    contact_inertia = points.inertia_number / np.sqrt(1.0 + bridges)
    return friction_law(contact_inertia, mu_s, mu_2, I0) * (1.0 + bridges) + a * bridges


def _mu_i_start(points):
    return (float(points.friction_coefficient.min()), float(points.friction_coefficient.max())
            + 0.1, float(points.inertia_number.median()))


FRICTION_BOUNDS = ([0.0, 0.0, 1e-6], [3.0, 5.0, 10.0])
FORMS = (
    Form("power", ("A", "B"), _power, True, lambda p: (1.0, 1.0), ([1e-9, -2.0], [1e6, 4.0])),
    Form("mu_i", ("mu_s", "mu_2", "I0"), _mu_i, True, _mu_i_start, FRICTION_BOUNDS),
    Form("cohesive", ("mu_s", "mu_2", "I0", "c_Pa"), _cohesive, True,
         lambda p: (*_mu_i_start(p), 0.0), ([0.0, 0.0, 1e-6, -1e5], [3.0, 5.0, 10.0, 1e5]), 2),
    Form("effective_stress", ("mu_s", "mu_2", "I0", "k"), _effective_stress, False,
         lambda p: (0.35, 0.7, 0.3, 0.5), ([0.0, 0.0, 1e-6, 0.0], [3.0, 5.0, 10.0, 20.0])),
    Form("rumpf_cohesion", ("mu_s", "mu_2", "I0", "k"), _rumpf_cohesion, False,
         lambda p: (0.35, 0.7, 0.3, 0.5), ([0.0, 0.0, 1e-6, 0.0], [3.0, 5.0, 10.0, 20.0])),
    Form("contact_effective_stress", ("mu_s", "mu_2", "I0", "a"), _contact_effective_stress,
         False, lambda p: (0.35, 0.7, 0.3, 0.1), ([0.0, 0.0, 1e-6, -5.0], [3.0, 5.0, 10.0, 5.0])),
)
LAW = next(form for form in FORMS if form.name == "rumpf_cohesion")
"""The form of results/rheology.json."""


def groups(form: Form, points: pd.DataFrame):
    """The data sets a form is fitted on: (saturation, its points) per saturation, or
    (None, all points) for a form with one fit for every saturation."""
    if form.per_saturation:
        yield from points.groupby("saturation")
    else:
        yield None, points


def fit_form(form: Form, points: pd.DataFrame) -> dict:
    """The form's fits on ``points``, keyed as ``groups`` names them; a data set too small for
    the form (too few points, or normal stresses where it needs a cohesion) gets none."""
    fits = {}
    for S, data in groups(form, points):
        if data.normal_stress_Pa.nunique() < form.min_stresses or len(data) <= len(form.params):
            continue
        fits[S] = fit_model(lambda _, *p, d=data: form.model(d, *p).to_numpy(),
                            np.arange(len(data)), data.friction_coefficient.to_numpy(),
                            data.error.to_numpy(), form.p0(data), form.params, form.bounds)
    return fits


def predict(form: Form, fits: dict, points: pd.DataFrame) -> np.ndarray:
    """tau/sigma the fitted form predicts at ``points`` (NaN where it has no fit)."""
    out = pd.Series(np.nan, index=points.index)
    for S, data in groups(form, points):
        if S in fits:
            out[data.index] = form.model(data, *fits[S].values)
    return out.to_numpy()


def left_out_predictions(form: Form, points: pd.DataFrame) -> pd.Series:
    """tau/sigma the form predicts at each point from its fit on the other normal stresses (NaN
    where it predicts none: a saturation it has no fit for)."""
    out = pd.Series(np.nan, index=points.index)
    for sigma in sorted(points.normal_stress_Pa.unique()):
        train, test = points[points.normal_stress_Pa != sigma], points[points.normal_stress_Pa == sigma]
        out[test.index] = predict(form, fit_form(form, train), test)
    return out


def cross_validate(forms, points: pd.DataFrame) -> pd.DataFrame:
    """Per form and left-out normal stress: the points predicted and the rms of
    ln(predicted / measured), over the points it predicts and over the points every form of
    ``forms`` predicts (``common_``: the same points for all, the ranking's measure)."""
    predicted = {form.name: left_out_predictions(form, points) for form in forms}
    common = np.logical_and.reduce([(p > 0).to_numpy() for p in predicted.values()])
    rows = []
    for name, prediction in predicted.items():
        log_error = np.log(prediction / points.friction_coefficient).to_numpy()
        for sigma in sorted(points.normal_stress_Pa.unique()):
            at = (points.normal_stress_Pa == sigma).to_numpy()
            ok, shared = at & np.isfinite(log_error), at & common
            rows.append({"form": name, "left_out_stress_Pa": sigma, "points": int(ok.sum()),
                         "points_not_predicted": int((at & ~ok).sum()),
                         "rms_log_error": _rms(log_error[ok]),
                         "common_points": int(shared.sum()),
                         "common_rms_log_error": _rms(log_error[shared])})
    return pd.DataFrame(rows)


def _rms(values: np.ndarray) -> float:
    return float(np.sqrt(np.mean(values ** 2))) if len(values) else math.nan


def ranking(cv: pd.DataFrame) -> pd.DataFrame:
    """The forms, best first, by the rms log error over the left-out points every form predicts
    (``common_``); beside it each form's rms over all the points it predicts."""
    pooled = cv.assign(sq=cv.rms_log_error.fillna(0.0) ** 2 * cv.points,
                       common_sq=cv.common_rms_log_error.fillna(0.0) ** 2 * cv.common_points)
    pooled = pooled.groupby("form").agg(
        points=("points", "sum"), not_predicted=("points_not_predicted", "sum"), sq=("sq", "sum"),
        common_points=("common_points", "sum"), common_sq=("common_sq", "sum"))
    pooled["out_of_sample_rms_log_error"] = np.sqrt(pooled.sq / pooled.points)
    pooled["common_out_of_sample_rms_log_error"] = np.sqrt(pooled.common_sq / pooled.common_points)
    return (pooled.drop(columns=["sq", "common_sq"])
            .sort_values("common_out_of_sample_rms_log_error").reset_index())


def fits_table(points: pd.DataFrame) -> pd.DataFrame:
    rows = []
    for form in FORMS:
        for S, fit in fit_form(form, points).items():
            rows.append({"form": form.name, "saturation": "all" if S is None else S,
                         **fit.to_dict()})
    return pd.DataFrame(rows)


def table3_wall_free(fits: pd.DataFrame, wall_cell: pd.DataFrame) -> pd.DataFrame:
    """The paper's Table 3 (mu = A I^-B per S, Eq. 25) in the wall-free cell: its ``power`` fits
    beside the wall cell's (results/table3.csv) and the paper's, with the ratios, at the
    saturations the paper gives a law for."""
    power = fits[fits.form == "power"].copy()
    power["saturation"] = power.saturation.astype(float)
    rows = []
    for S in sorted(power.saturation):
        key = paper_law_key(S)
        if key is None:
            continue
        ours = power[np.isclose(power.saturation, S)].iloc[0]
        walls = wall_cell[np.isclose(wall_cell.saturation, S)]
        paper_A, paper_B = PAPER_POWER_LAWS[key]
        rows.append({"saturation": S, "paper_law": key, "n_points": int(ours.n_points),
                     **{f"{name}{end}": ours[f"{name}{end}"] for name in ("A", "B")
                        for end in ("", "_ci95_low", "_ci95_high")},
                     "wall_cell_A": float(walls.A.iloc[0]) if len(walls) else math.nan,
                     "wall_cell_B": float(walls.B.iloc[0]) if len(walls) else math.nan,
                     "paper_A": paper_A, "paper_B": paper_B,
                     "A_ratio_to_paper": ours.A / paper_A, "B_ratio_to_paper": ours.B / paper_B})
    return pd.DataFrame(rows)


def points_reduced_pressure(points: pd.DataFrame) -> pd.Series:
    """P* = sigma d^2 / F_cap of each point (``base.dimensionless``; infinite without bridges,
    dry or saturated); a point with no recorded F_cap is an error, not a silent exclusion."""
    if points.capillary_force_N.isna().any():
        raise ValueError("a point has no capillary_force_N: its reduced pressure is unknown")
    d = GrainMaterial.load(CAMPAIGN["material"]).particle_diameter_m
    return reduced_pressure(points.capillary_force_N, points.normal_stress_Pa, d)


def reduced_pressure_range(points: pd.DataFrame, diameter_m: float) -> list[float] | None:
    """[min, max] of P* = sigma d^2 / F_cap over the points with bridges (None without one)."""
    wet = points[points.capillary_force_N > 0]
    if wet.empty:
        return None
    reduced = reduced_pressure(wet.capillary_force_N, wet.normal_stress_Pa, diameter_m)
    return [float(reduced.min()), float(reduced.max())]


def law_domain(points: pd.DataFrame) -> pd.DataFrame:
    """The points the law is fitted on: those without bridges (dry or saturated) and the
    pendular ones at P* >= ``MOHR_COULOMB_REDUCED_PRESSURE``."""
    return points[points_reduced_pressure(points) >= MOHR_COULOMB_REDUCED_PRESSURE]


def validity(points: pd.DataFrame) -> dict:
    """The ranges of I, sigma and S the law rests on: the points at normal stresses with
    ``MIN_POINTS_PER_STRESS`` points or more (a stress with fewer is not a measured range); and
    the reduced pressure P* of its pendular points."""
    counts = points.normal_stress_Pa.value_counts()
    kept = points[points.normal_stress_Pa.isin(counts[counts >= MIN_POINTS_PER_STRESS].index)]
    domain = {name: [float(kept[name].min()), float(kept[name].max())]
              for name in ("inertia_number", "normal_stress_Pa", "saturation")}
    wet = reduced_pressure_range(kept, GrainMaterial.load(CAMPAIGN["material"]).particle_diameter_m)
    if wet is not None:
        domain["reduced_pressure"] = wet
    return domain


def law_record(points: pd.DataFrame, closure: CohesionClosure, cv: pd.DataFrame | None,
               outside: pd.DataFrame | None = None) -> dict:
    """results/rheology.json (schema 2): the law the collapse solver uses, tau = c(S) + mu(I) p
    with c(S) = k sigma_R(S) (``LAW``) fitted on ``points`` (its domain), its coefficients with
    95 % intervals, the closure that gives c(S) for a new material, the material, the
    instrument, the domain of validity, how the law was checked, and its rms log error at the
    measured points ``outside`` its domain."""
    fits = fit_form(LAW, points)
    fit = fits[None]
    material = GrainMaterial.load(CAMPAIGN["material"])
    sigma_r = points.groupby("saturation").rumpf_stress_Pa.mean()
    k, (k_low, k_high) = fit["k"], fit.interval("k")
    return {
        "schema_version": SCHEMA_VERSION, "kind": "cohesive-mu-i", "form": LAW.name,
        "law": "tau = c(S) + mu(I) p, mu(I) = mu_s + (mu_2 - mu_s) / (1 + I0 / I), "
               "c(S) = k sigma_R(S), sigma_R = phi Z_b F_cap / (pi d^2)",
        "coefficients": {name: {"value": value, "ci95": list(fit.interval(name))}
                         for name, value in zip(fit.names, fit.values)},
        "at_bound": list(fit.at_bound), "reduced_chi2": fit.reduced_chi2,
        "cohesion_Pa": [{"saturation": float(S), "rumpf_stress_Pa": float(s_r),
                         "cohesion_Pa": k * float(s_r), "ci95": [k_low * float(s_r), k_high * float(s_r)]}
                        for S, s_r in sigma_r.items()],
        "cohesion_closure": closure.to_dict(),
        "grain_diameter_m": material.particle_diameter_m,
        "grain_density_kg_m3": material.particle_density_kg_m3,
        "material": {"name": CAMPAIGN["material"], **read_material_file(CAMPAIGN["material"])},
        "instrument": "wall-free periodic cell in simple shear at constant sigma_yy, 1000 grains, "
                      f"dense random packing, time step {DT_SAFETY} x Rayleigh "
                      f"({HIGH_INERTIA_DT_SAFETY} x at I >= {HIGH_INERTIA:g})",
        "fit_domain": f"the dry points and the pendular points at P* = sigma d^2 / F_cap >= "
                      f"{MOHR_COULOMB_REDUCED_PRESSURE:g} (Badetti et al. 2018's Mohr-Coulomb "
                      "domain)",
        "outside_domain": _outside_error(fits, outside),
        "validity": validity(points),
        "checked": (f"cross-validated by normal stress on the law's domain: the rows of "
                    f"results/saturation_law_cv.csv with domain '{DOMAIN_NAME}'" if cv is not None
                    else f"provisional: fewer than two normal stresses with "
                         f"{MIN_POINTS_PER_STRESS} points or more, not cross-validated"),
        "ranking": [] if cv is None else ranking(cv).to_dict("records"),
    }


def _outside_error(fits: dict, outside: pd.DataFrame | None) -> dict:
    """The law's points and rms of ln(predicted / measured) tau/sigma at ``outside``."""
    if outside is None or outside.empty:
        return {"points": 0, "rms_log_error": None, "mean_log_error": None}
    log_error = np.log(predict(LAW, fits, outside) / outside.friction_coefficient.to_numpy())
    return {"points": len(outside), "rms_log_error": _rms(log_error),
            "mean_log_error": float(np.mean(log_error))}


def stress_split(points: pd.DataFrame) -> pd.DataFrame:
    """The wet points' stress split against the dry law: the contacts' friction
    tau_cont / sigma_cont beside the dry mu(I) at the contact inertia number
    I_c = I sqrt(sigma / sigma_cont), and the capillary stresses in units of sigma_R
    (-sigma_cap / sigma_R = 1 if Rumpf's stress is the bridges' normal stress)."""
    dry = fit_form(next(f for f in FORMS if f.name == "mu_i"), points).get(0.0)
    wet = points[(points.saturation > 0) & points.capillary_normal_stress_Pa.notna()]
    if dry is None or wet.empty:
        return pd.DataFrame()
    contact_inertia = wet.inertia_number * np.sqrt(wet.normal_stress_Pa / wet.contact_normal_stress_Pa)
    contact_friction = wet.contact_shear_stress_Pa / wet.contact_normal_stress_Pa
    dry_friction = friction_law(contact_inertia, *dry.values)
    return pd.DataFrame({
        **{name: wet[name] for name in POINT},
        "contact_friction": contact_friction, "contact_inertia_number": contact_inertia,
        "dry_friction_at_contact_inertia": dry_friction,
        "contact_friction_ratio_to_dry": contact_friction / dry_friction,
        "capillary_normal_stress_over_rumpf": -wet.capillary_normal_stress_Pa / wet.rumpf_stress_Pa,
        "capillary_shear_stress_over_rumpf": wet.capillary_shear_stress_Pa / wet.rumpf_stress_Pa,
    }).reset_index(drop=True)


def wet_increment(points: pd.DataFrame) -> pd.DataFrame:
    """Each pendular point's tau/sigma over the dry point at the same sigma and I, and the
    cohesion that increment is, c = (tau/sigma - mu_dry) sigma: with a cohesion independent of
    sigma (the Mohr-Coulomb picture of Badetti et al. 2018 for P* >= 2) the increment falls as
    1/sigma and c is the same at every stress."""
    dry = points[points.saturation == 0][["normal_stress_Pa", "inertia_number",
                                          "friction_coefficient", "error"]]
    wet = points[(points.saturation > 0) & (points.rumpf_stress_Pa > 0)].merge(
        dry, on=["normal_stress_Pa", "inertia_number"], suffixes=("", "_dry"))
    increment = wet.friction_coefficient - wet.friction_coefficient_dry
    return pd.DataFrame({**{name: wet[name] for name in POINT},
                         "friction_coefficient": wet.friction_coefficient,
                         "dry_friction_coefficient": wet.friction_coefficient_dry,
                         "wet_increment": increment,
                         "wet_increment_error": np.hypot(wet.error, wet.error_dry),
                         "cohesion_Pa": increment * wet.normal_stress_Pa,
                         "rumpf_stress_Pa": wet.rumpf_stress_Pa}).sort_values(
        ["normal_stress_Pa", "saturation", "inertia_number"]).reset_index(drop=True)


def claims_markdown(points: pd.DataFrame) -> str:
    """The paper's wet claims (``claims.WET_CLAIMS``) at every normal stress of the campaign,
    on its points: the apparent viscosity tau / gamma_dot = (tau / sigma) sigma / gamma_dot with
    gamma_dot the imposed shear rate (``shear_rate_1_s``, set by I and sigma: the same for every
    S and seed at one sigma and I, so that two saturations' viscosities compare as their
    tau / sigma), and its error the point's, seed scatter included, in the same ratio."""
    scale = points.normal_stress_Pa / points.shear_rate_1_s
    frame = points.assign(**{claims.MU: points.friction_coefficient * scale,
                             claims.ERR: points.error * scale})
    return claims.markdown(claims.wet_checks(frame), "The paper's claims in the wall-free "
                           "periodic cell at each normal stress (the points of "
                           "results/saturation_law_points.csv, seed scatter in the errors)") + (
        "\nAbove S_crit this cell, without gravity, has no buoyancy: its saturated runs are its "
        "dry runs, window for window, so \"above S_crit, viscosity drops below the dry one\" "
        "cannot hold in it by construction.\n")


def closure_check(runs_dir: Path, record: dict, points: pd.DataFrame) -> pd.DataFrame:
    """The law on materials it was not fitted to (``yade_scripts/tables/closure_check.table``):
    each such run's tau/sigma beside the law's prediction with its own measured sigma_R, and with
    the closure's sigma_R (``postprocess.cohesion_closure``: F_cap and D of the run's material
    from Eqs 2-10, Z_b and phi from the fitted material), as a new material gets it without a
    run; and the measured cohesion over the fitted material's at the same S, I and sigma."""
    summaries = load_summaries(runs_dir)
    other = select(summaries, cell="periodic", packing="random", n_particles=1000)
    other = other[(other.material != CAMPAIGN["material"]) & (other.saturation > 0)]
    other = other[np.isclose(other.dt_safety, campaign_dt_safety(other.inertia_number))]
    if other.empty:
        return pd.DataFrame()
    c = {k: v["value"] for k, v in record["coefficients"].items()}
    closure = CohesionClosure.from_dict(record["cohesion_closure"])
    rows = []
    for run in other.itertuples():
        here = points[np.isclose(points.saturation, run.saturation)
                      & np.isclose(points.normal_stress_Pa, run.normal_stress_Pa)
                      & np.isclose(points.inertia_number, run.inertia_number)]
        predicted = closure.cohesion(GrainMaterial.load(run.material), run.saturation, c["k"])
        mu = friction_law(run.inertia_number, c["mu_s"], c["mu_2"], c["I0"])
        rows.append({"run_id": run.run_id, "material": run.material, "saturation": run.saturation,
                     "normal_stress_Pa": run.normal_stress_Pa, "inertia_number": run.inertia_number,
                     "friction_coefficient": run.friction_coefficient,
                     "friction_coefficient_stderr": run.friction_coefficient_stderr,
                     "capillary_force_N": run.capillary_force_N,
                     "bridge_coordination": run.bridge_coordination,
                     "closure_bridge_coordination": predicted["bridge_coordination"],
                     "rumpf_stress_Pa": run.rumpf_stress_Pa,
                     "closure_rumpf_stress_Pa": predicted["rumpf_stress_Pa"],
                     "law_with_measured_sigma_R": mu + c["k"] * run.rumpf_stress_Pa / run.normal_stress_Pa,
                     "law_with_closure_sigma_R": mu + predicted["cohesion_Pa"] / run.normal_stress_Pa,
                     "fitted_material_friction_coefficient": float(here.friction_coefficient.iloc[0])
                     if len(here) else math.nan})
    out = pd.DataFrame(rows)
    out["cohesion_ratio_to_fitted_material"] = (
        (out.friction_coefficient - friction_law(out.inertia_number, c["mu_s"], c["mu_2"], c["I0"]))
        / (out.fitted_material_friction_coefficient
           - friction_law(out.inertia_number, c["mu_s"], c["mu_2"], c["I0"])))
    return out


def plot(points: pd.DataFrame, record: dict) -> None:
    """figures/saturation_law.png: tau/sigma against I per S, one panel a normal stress, with the
    law at that stress (its Rumpf stress interpolated in ln I between the points' own, held
    beyond them); every point collapsed on mu(I) once the cohesion is taken off,
    (tau - c) / sigma; the cohesion c(S) beside the closure."""
    import matplotlib.pyplot as plt
    from matplotlib import colormaps
    coefficients = {k: v["value"] for k, v in record["coefficients"].items()}
    mu = (coefficients["mu_s"], coefficients["mu_2"], coefficients["I0"])
    k = coefficients["k"]
    stresses = sorted(points.normal_stress_Pa.unique())
    fig, axes = plt.subplots(1, len(stresses) + 2, figsize=(4.6 * (len(stresses) + 2), 4.5),
                             constrained_layout=True, squeeze=False)
    *raw, collapsed, cohesion = axes[0]
    colour = colormaps["viridis"]
    saturations = sorted(points.saturation.unique())
    colours = {S: colour(j / max(1, len(saturations) - 1)) for j, S in enumerate(saturations)}
    markers = dict(zip(stresses, "osD^v"))
    curve = np.logspace(np.log10(points.inertia_number.min()), np.log10(points.inertia_number.max()))
    for axis, sigma in zip(raw, stresses):
        for S, group in points[points.normal_stress_Pa == sigma].groupby("saturation"):
            axis.errorbar(group.inertia_number, group.friction_coefficient, group.error,
                          color=colours[S], marker=markers[sigma], ls="", ms=5)
            by_inertia = group.sort_values("inertia_number")
            sigma_r = np.interp(np.log(curve), np.log(by_inertia.inertia_number),
                                by_inertia.rumpf_stress_Pa)
            axis.plot(curve, friction_law(curve, *mu) + k * sigma_r / sigma, color=colours[S],
                      lw=0.8, label=f"S = {100 * S:g} %")
        axis.set(xscale="log", xlabel="inertia number I", ylabel="tau / sigma",
                 title=f"sigma = {sigma / 1e3:g} kPa; lines: the law")
        axis.legend(fontsize=7)
    for (S, sigma), group in points.groupby(["saturation", "normal_stress_Pa"]):
        collapsed.errorbar(group.inertia_number, group.friction_coefficient
                           - k * group.rumpf_stress_Pa / group.normal_stress_Pa, group.error,
                           color=colours[S], marker=markers[sigma], ls="", ms=5)
    collapsed.plot(curve, friction_law(curve, *mu), "k-", label="mu(I) of the law")
    rows = pd.DataFrame(record["cohesion_Pa"])
    cohesion.errorbar(100 * rows.saturation, rows.cohesion_Pa,
                      [rows.cohesion_Pa - rows.ci95.str[0], rows.ci95.str[1] - rows.cohesion_Pa],
                      marker="o", ls="", color="k", capsize=3, label="c = k sigma_R, measured sigma_R (95 %)")
    closure = cohesion_curve(CohesionClosure.from_dict(record["cohesion_closure"]),
                             GrainMaterial.load(CAMPAIGN["material"]), k,
                             np.linspace(0.005, float(rows.saturation.max()), 60))
    cohesion.plot(100 * closure.saturation, closure.cohesion_Pa, "k--", lw=1,
                  label="closure: Eqs 2-10 and Z_b(D/d)")
    collapsed.set(xscale="log", xlabel="inertia number I", ylabel="(tau - c) / sigma",
                  title="cohesion taken off: one mu(I)")
    provisional = "" if record["checked"].startswith("cross") else " (provisional: not cross-validated)"
    cohesion.set(xlabel="saturation S (%)", ylabel="cohesion c (Pa)",
                 title=f"c(S) = k sigma_R{provisional}")
    collapsed.legend([plt.Line2D([], [], color="grey", marker=m, ls="") for m in markers.values()],
                     [f"{s / 1e3:g} kPa" for s in markers], fontsize=7)
    cohesion.legend(fontsize=7)
    save_figure(fig, ROOT / "figures" / "saturation_law")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="postprocess.saturation_law", description=__doc__.splitlines()[0])
    p.add_argument("--runs", type=Path, default=ROOT / "runs", help="folder of the run folders")
    args = p.parse_args(argv)
    try:
        runs = campaign_runs(args.runs)
    except RunFolderError as err:
        stop(f"saturation_law: {err}")
    if runs.empty:
        stop(f"saturation_law: no run of the campaign under {args.runs} (make sim-rheology)")
    points, factor = campaign_points(runs)
    write_with_provenance(points, RESULTS / "saturation_law_points.csv",
                          {"runs": str(args.runs), "seed_scatter_factor": factor})
    fits = fits_table(points)
    write_with_provenance(fits, RESULTS / "saturation_law_fits.csv",
                          {"source": "results/saturation_law_points.csv"})
    write_with_provenance(table3_wall_free(fits, read_result(RESULTS / "table3.csv", "make table3")),
                          RESULTS / "table3_wall_free.csv",
                          {"source": "results/saturation_law_fits.csv, results/table3.csv"})
    domain = law_domain(points)
    cv = None
    stresses = domain.normal_stress_Pa.value_counts()
    if (stresses >= MIN_POINTS_PER_STRESS).sum() >= 2:
        cv = pd.concat([cross_validate(FORMS, data).assign(domain=name) for name, data in
                        ((DOMAIN_NAME, domain), ("all points", points))], ignore_index=True)
        write_with_provenance(cv, RESULTS / "saturation_law_cv.csv",
                              {"source": "results/saturation_law_points.csv"})
        for name, group in cv.groupby("domain", sort=False):
            print(f"saturation_law: ranking on {name}\n{ranking(group).to_string(index=False)}")
        cv = cv[cv.domain == DOMAIN_NAME]
    closure = fit_closure(domain, GrainMaterial.load(CAMPAIGN["material"]).particle_diameter_m)
    record = law_record(domain, closure, cv, points.drop(domain.index))
    split = stress_split(points)
    if not split.empty:
        write_with_provenance(split, RESULTS / "saturation_law_stress_split.csv",
                              {"source": "results/saturation_law_points.csv"})
    increment = wet_increment(points)
    write_with_provenance(increment, RESULTS / "saturation_law_wet_increment.csv",
                          {"source": "results/saturation_law_points.csv"})
    for sigma, group in increment.groupby("normal_stress_Pa"):
        print(f"saturation_law: wet increment of tau/sigma at {sigma:g} Pa: "
              f"{group.wet_increment.min():.3f} to {group.wet_increment.max():.3f}, mean "
              f"{group.wet_increment.mean():.3f} over {len(group)} points (c = "
              f"{group.cohesion_Pa.mean():.0f} Pa)")
    write_text_with_provenance(claims_markdown(points), RESULTS / "saturation_law_claims.md",
                               {"source": "results/saturation_law_points.csv"})
    write_text_with_provenance(json.dumps(record, indent=2) + "\n", RESULTS / "rheology.json",
                               {"source": "results/saturation_law_points.csv"})
    plot(points, record)
    closure = closure_check(args.runs, record, points)
    if not closure.empty:
        write_with_provenance(closure, RESULTS / "closure_check.csv",
                              {"runs": str(args.runs), "law": "results/rheology.json"})
    print(f"saturation_law: {len(points)} points at {points.normal_stress_Pa.nunique()} normal "
          f"stress(es) -> results/rheology.json ({record['checked']})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
