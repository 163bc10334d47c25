"""A user's material: its saturation-based law from a small preset table and the closure.

    make rheology MATERIAL=materials/<name>.toml [JOBS=2]
    /usr/bin/python3 -m postprocess.material_law materials/<name>.toml [--workers 2] [--no-run]

1. The material file is read and checked (a missing or bad field: one line naming it, exit
   status 2, before any run starts); results/rheology.json must hold the campaign's law with its
   cohesion closure (``make rheology``).
2. The preset table (``preset_table``), written to ``runs/materials/<name>.table``: the dry grains at
   I = 0.01, 0.03, 0.1 and 0.3, for their own mu(I), and S = 10 and 20 % at I = 0.01 and 0.1, to
   check the cohesion, all at 1 kPa in the campaign's wall-free cell (1000 grains, seed 1, its
   time steps). The campaign engine runs it (``yade_scripts.campaign``: rows done are skipped,
   interrupted rows resume); about half an hour of one job for sand-like grains.
3. mu(I) is fitted on the dry rows; the cohesion c(S) = k sigma_R(S) comes from the closure
   (``postprocess.cohesion_closure``: F_cap and the rupture distance of this material from
   Eqs 2-10, Z_b and phi of the closure, k of the campaign's law). No wet run enters the law:
   the wet rows only check it.
4. Writes ``results/materials/<name>/rheology.json`` (the schema and kind of results/rheology.json,
   readable by the collapse solver's ``file:`` law) and ``law_check.csv`` (each wet row beside the
   law).
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from base.materials import MATERIALS_DIR, GrainMaterial, MaterialError, read_material_file
from base.paper import PAPER_NORMAL_STRESS_PA
from base.provenance import ROOT, require, stop, write_text_with_provenance, write_with_provenance
from base.run_folder import RunFolderError
from base.run_params import RunParamsError, read_table
from postprocess.cohesion_closure import CohesionClosure, cohesion_curve
from postprocess.collect import load_summaries, select
from postprocess.fits import friction_law
from postprocess.saturation_law import (CAMPAIGN, FORMS, SCHEMA_VERSION, campaign_dt_safety,
                                        fit_form, reduced_pressure_range)

DRY_INERTIA = (0.01, 0.03, 0.1, 0.3)
WET_CHECKS = ((0.1, 0.01), (0.1, 0.1), (0.2, 0.01), (0.2, 0.1))
"""(S, I) of the wet rows that check the closure's cohesion."""
LAW_SATURATIONS = (0.0, 0.01, 0.02, 0.05, 0.1, 0.2, 0.3)
"""Saturations at which the law's cohesion is tabulated (the collapse solver interpolates)."""
MU_I = next(form for form in FORMS if form.name == "mu_i")


def material_label(path: Path) -> str:
    """How a table names the material: its name when the file is in materials/, else its path."""
    path = Path(path)
    return path.stem if path.resolve().parent == MATERIALS_DIR.resolve() else str(path)


def preset_table(label: str) -> str:
    """The preset yade-batch table of a material (step 2 of the module docstring)."""
    rows = [(0.0, inertia) for inertia in DRY_INERTIA] + list(WET_CHECKS)
    lines = ["# Preset table of postprocess.material_law: the dry mu(I) and the closure check",
             "description cell n_grains saturation normal_stress_Pa inertia_number dt_safety "
             "material"]
    for S, inertia in rows:
        lines.append(f"S{S:g}_I{inertia:g} 'periodic' {CAMPAIGN['n_particles']} {S:g} "
                     f"{PAPER_NORMAL_STRESS_PA:g} {inertia:g} {float(campaign_dt_safety(inertia)):g} "
                     f"'{label}'")
    return "\n".join(lines) + "\n"


def material_runs(runs_dir: Path, label: str) -> pd.DataFrame:
    """The finished rows of a material's preset table."""
    name = Path(label).stem
    runs = select(load_summaries(runs_dir), cell="periodic", packing="random",
                  n_particles=CAMPAIGN["n_particles"])
    runs = runs[(runs.material.map(lambda m: Path(str(m)).stem) == name)
                & np.isclose(runs.normal_stress_Pa, PAPER_NORMAL_STRESS_PA)
                & np.isclose(runs.dt_safety, campaign_dt_safety(runs.inertia_number))]
    return runs.assign(error=runs.friction_coefficient_stderr)


def material_law(material_file: Path, runs: pd.DataFrame, campaign: dict) -> tuple[dict, pd.DataFrame]:
    """(rheology.json record, law check) of the material of ``material_file`` from its finished
    preset rows and the campaign's law ``campaign`` (results/rheology.json)."""
    material = GrainMaterial.load(material_file)
    dry = runs[runs.saturation == 0]
    if len(dry) < len(MU_I.params) + 1:
        raise ValueError(f"{len(dry)} dry rows finished; the mu(I) fit needs "
                         f"{len(MU_I.params) + 1} (run the preset table)")
    fit = fit_form(MU_I, dry)[0.0]
    k = campaign["coefficients"]["k"]["value"]
    closure = CohesionClosure.from_dict(campaign["cohesion_closure"])
    cohesion = cohesion_curve(closure, material, k, LAW_SATURATIONS)
    record = {
        "schema_version": SCHEMA_VERSION, "kind": "cohesive-mu-i", "form": "rumpf_cohesion",
        "law": campaign["law"],
        "coefficients": {**{name: {"value": value, "ci95": list(fit.interval(name))}
                            for name, value in zip(fit.names, fit.values)},
                         "k": campaign["coefficients"]["k"]},
        "at_bound": list(fit.at_bound), "reduced_chi2": fit.reduced_chi2,
        "cohesion_Pa": [{"saturation": row.saturation, "rumpf_stress_Pa": row.rumpf_stress_Pa,
                         "cohesion_Pa": row.cohesion_Pa,
                         "ci95": [row.rumpf_stress_Pa * bound
                                  for bound in campaign["coefficients"]["k"]["ci95"]]}
                        for row in cohesion.itertuples()],
        "cohesion_closure": campaign["cohesion_closure"],
        "grain_diameter_m": material.particle_diameter_m,
        "grain_density_kg_m3": material.particle_density_kg_m3,
        "material": {"name": material.name, **read_material_file(material_file)},
        "instrument": campaign["instrument"] + "; mu(I) from the material's dry rows, c(S) from "
                      "the closure of the campaign (postprocess.material_law)",
        "validity": {"inertia_number": [float(dry.inertia_number.min()),
                                        float(dry.inertia_number.max())],
                     "normal_stress_Pa": [PAPER_NORMAL_STRESS_PA, PAPER_NORMAL_STRESS_PA],
                     "saturation": [0.0, float(max(LAW_SATURATIONS))],
                     "reduced_pressure": reduced_pressure_range(runs, material.particle_diameter_m)},
        "fit_domain": "mu(I): the material's dry rows; k: "
                      + campaign.get("fit_domain", "the campaign's points"),
        "checked": "the wet rows of the preset table: law_check.csv",
    }
    wet = runs[runs.saturation > 0]
    predicted_c = [closure.cohesion(material, S, k)["cohesion_Pa"] for S in wet.saturation]
    law = friction_law(wet.inertia_number, *fit.values) + np.array(predicted_c) / wet.normal_stress_Pa
    check = pd.DataFrame({"run_id": wet.run_id, "saturation": wet.saturation,
                          "inertia_number": wet.inertia_number,
                          "friction_coefficient": wet.friction_coefficient,
                          "friction_coefficient_stderr": wet.friction_coefficient_stderr,
                          "law_friction_coefficient": law,
                          "law_over_measured": law / wet.friction_coefficient})
    return record, check.reset_index(drop=True)


def parse_args(argv):
    from base.cli import DefaultsHelpFormatter, OneLineParser
    p = OneLineParser(prog="postprocess.material_law", formatter_class=DefaultsHelpFormatter,
                      description=__doc__)
    p.add_argument("material", type=Path, help="the material file, materials/<name>.toml")
    p.add_argument("--runs", type=Path, default=ROOT / "runs", help="folder of the run folders")
    p.add_argument("--workers", type=int, default=2, help="jobs on this machine")
    p.add_argument("--no-run", action="store_true",
                   help="fit from the rows already finished; run nothing")
    args = p.parse_args(argv)
    if args.workers < 1:
        p.error(f"--workers {args.workers}: must be >= 1")
    return args


def main(argv=None) -> int:
    args = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        material = GrainMaterial.load(args.material)
    except MaterialError as err:
        stop(f"material_law: {err}")
    law_file = require(ROOT / "results" / "rheology.json", "make rheology")
    campaign = json.loads(law_file.read_text())
    if campaign.get("schema_version") != SCHEMA_VERSION or "cohesion_closure" not in campaign:
        stop(f"material_law: {law_file} holds no cohesion closure (schema {SCHEMA_VERSION}): "
             "rebuild it with make rheology")
    label = material_label(args.material)
    table = args.runs / "materials" / f"{material.name}.table"
    table.parent.mkdir(parents=True, exist_ok=True)
    table.write_text(preset_table(label))
    try:
        read_table(table)
    except RunParamsError as err:
        stop(f"material_law: {err}")
    if not args.no_run:
        from yade_scripts import campaign as engine
        status = engine.main([str(table), "--workers", str(args.workers),
                              "--out-dir", str(args.runs)])
        if status != 0:
            return status
    try:
        record, check = material_law(args.material, material_runs(args.runs, label), campaign)
    except (RunFolderError, ValueError) as err:
        stop(f"material_law: {err}")
    out = ROOT / "results" / "materials" / material.name
    write_text_with_provenance(json.dumps(record, indent=2) + "\n", out / "rheology.json",
                               {"runs": str(args.runs), "table": str(table),
                                "campaign_law": "results/rheology.json"})
    write_with_provenance(check, out / "law_check.csv", {"law": str(out / "rheology.json")})
    mu_s = record["coefficients"]["mu_s"]
    print(f"material_law: {material.name}: mu_s = {mu_s['value']:.3f} "
          f"[{mu_s['ci95'][0]:.3f}, {mu_s['ci95'][1]:.3f}], c(10 %) = "
          f"{record['cohesion_Pa'][LAW_SATURATIONS.index(0.1)]['cohesion_Pa']:.0f} Pa; "
          f"wet rows, law / measured: "
          + (", ".join(f"{r:.3f}" for r in check.law_over_measured) or "none finished")
          + f" -> {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
