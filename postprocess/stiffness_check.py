"""Gravity or grain stiffness: why the dry friction of the paper's cell falls with sigma at one I.

Collects the runs of ``yade_scripts/tables/stiffness_check.table`` into
``results/stiffness_check.csv``: per run its normal stress, gravity, material, the stiffness number
kappa = (E / sigma)^(2/3) and the gravity number phi rho_p g L_y / sigma (the specimen's weight
per unit area over sigma, with the run's packing fraction phi; 0 without gravity) beside the
steady tau / sigma. Two runs with equal kappa and gravity number and equal tau / sigma say that
these two numbers, not sigma itself, set the friction.

    /usr/bin/python3 -m postprocess.stiffness_check
"""
from __future__ import annotations

import pandas as pd

from base.materials import GrainMaterial
from postprocess.collect import load_summaries
from base.provenance import ROOT, stop, write_with_provenance
from base.run_params import read_table

TABLE = ROOT / "yade_scripts" / "tables" / "stiffness_check.table"
CSV = ROOT / "results" / "stiffness_check.csv"


def dimensionless_numbers(params, packing_fraction: float) -> dict:
    m = GrainMaterial.load(params.material)
    sigma = params.normal_stress_Pa
    weight = (packing_fraction * m.particle_density_kg_m3 * m.gravity_m_s2
              * params.geometry.height_y / sigma if params.gravity else 0.0)
    return {"youngs_modulus_Pa": m.youngs_modulus_Pa,
            "stiffness_number": (m.youngs_modulus_Pa / sigma) ** (2 / 3),
            "gravity_number": weight}


def collect(runs=ROOT / "runs", table=TABLE) -> pd.DataFrame:
    summaries = load_summaries(runs).set_index("run_id")
    rows = []
    for params in read_table(table):
        run_id = params.identifier()
        if run_id not in summaries.index:
            continue
        run = summaries.loc[run_id]
        rows.append({"run_id": run_id, "normal_stress_Pa": params.normal_stress_Pa,
                     "gravity": params.gravity, "material": params.material,
                     **dimensionless_numbers(params, run.packing_fraction),
                     "inertia_number": params.inertia_number,
                     "friction_coefficient": run.friction_coefficient,
                     "friction_coefficient_stderr": run.friction_coefficient_stderr,
                     "converged": run.converged, "packing_fraction": run.packing_fraction,
                     "bulk_to_nominal_shear_rate": run.bulk_shear_rate_1_s / run.shear_rate_1_s})
    return pd.DataFrame(rows)


def main(argv=None) -> None:
    frame = collect()
    if frame.empty:
        stop(f"no finished run of {TABLE.name}: make batch TABLE={TABLE.relative_to(ROOT)}")
    write_with_provenance(frame, CSV, {"table": str(TABLE.relative_to(ROOT))})
    print(frame.drop(columns=["run_id"]).to_string(index=False, float_format="%.4g"))


if __name__ == "__main__":
    main()
