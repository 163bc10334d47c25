"""From run summaries to the collapse solver: synthetic runs that follow mu = A I^-B give back
A and B in Table 3, and the written rheology file loads in the collapse solver."""
import json

import numpy as np
import pytest

from isph_fenicsx.rheology import parse_rheology
from postprocess import fig13, table3
from postprocess.collect import STANDARD_SETTINGS

LAWS = {0.0: (0.5, 0.9), 0.1: (2e-3, 2.2), 0.5: (0.2, 0.85)}


def fake_runs(root, rng):
    for S, (A, B) in LAWS.items():
        fake_law_runs(root, rng, S, A, B, dict(STANDARD_SETTINGS))
    # a diagnostic run without gravity, far off the law: not one of the campaign's runs
    fake_law_runs(root, rng, 0.0, 50.0, 0.0, {**STANDARD_SETTINGS, "gravity": False}, "_nogravity")


def fake_law_runs(root, rng, S, A, B, settings, tag=""):
    for sigma in (1000.0, 10000.0):
        for inertia in (0.002, 0.005, 0.01, 0.02, 0.05, 0.1):
            mu = A * inertia**-B * (1 + rng.normal(0, 0.02))
            rate = inertia * np.sqrt(sigma / 2660) / 1e-3
            run_id = f"walls_S{S}_sig{sigma}_I{inertia}{tag}"
            (root / run_id).mkdir()
            (root / run_id / "summary.json").write_text(json.dumps({
                "run_id": run_id, "cell": "walls", "case": 2, "n_z": 1, "saturation": S,
                "regime": "x", "normal_stress_Pa": sigma, "inertia_number": inertia,
                "shear_rate_1_s": rate, "bulk_shear_rate_1_s": rate,
                "shear_stress_Pa": mu * rate, "shear_stress_stderr_Pa": 0.02 * mu * rate,
                "friction_coefficient": mu * rate / sigma,
                "friction_coefficient_stderr": 0.02 * mu * rate / sigma,
                "apparent_viscosity_Pa_s": mu, "apparent_viscosity_stderr_Pa_s": 0.02 * mu,
                "packing_fraction": 0.6, "coordination_number": 4.0, "bridges": 0.0,
                "strain": 5.0, "converged": True, "wall_time_s": 1.0,
                "seed": 1, "provenance": {"git_commit": "test", "parameters": settings}}))


def test_table3_recovers_the_laws_and_the_solver_reads_them(tmp_path):
    runs = tmp_path / "runs"
    runs.mkdir()
    fake_runs(runs, np.random.default_rng(5))
    frame = fig13.collect(runs)
    assert set(frame.saturation) == set(LAWS)
    assert not frame.run_id.str.endswith("_nogravity").any()
    table = table3.table3(frame)
    for row in table.itertuples():
        A, B = LAWS[row.saturation]
        assert row.B_ci95_low <= B <= row.B_ci95_high
        assert row.A_ci95_low <= A <= row.A_ci95_high
    assert table.set_index("saturation").loc[0.1, "paper_B"] == pytest.approx(2.39)
    table3.write_rheology(table, tmp_path)
    law = parse_rheology(f"file:{tmp_path / 'rheology' / 'S0.1.json'}")
    assert law.coefficients[1] == pytest.approx(table.set_index("saturation").loc[0.1, "B"])
    assert law.grain_diameter_m == pytest.approx(1e-3)
    assert law.saturation == pytest.approx(0.1)  # read from the file, not asked again
    assert sorted(p.name for p in (tmp_path / "rheology").glob("S*.json")) == \
        ["S0.1.json", "S0.5.json", "S0.json"]
    assert not (tmp_path / "rheology.json").exists()  # the project's law is the wall-free cell's
