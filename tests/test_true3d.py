"""The true-3D comparison pairs the two cells where both ran and judges both on those points."""
import pandas as pd

from postprocess import true3d
from tests.test_claims import PAPER_LIKE


def cell(n_z, runs, scale=1.0):
    out = runs.copy()
    out["n_z"] = n_z
    out["apparent_viscosity_Pa_s"] *= scale
    out["apparent_viscosity_stderr_Pa_s"] *= scale
    out["friction_coefficient"] = out.apparent_viscosity_Pa_s * out.inertia_number
    out["run_id"] = [f"nz{n_z}_S{s}_I{i}" for s, i in zip(out.saturation, out.inertia_number)]
    return out


def test_ratio_and_claims_use_only_the_points_both_cells_ran():
    # n_z = 1 has one more I, where its wet runs fall below dry: it would break "exceeds dry"
    extra = pd.DataFrame([dict(saturation=s, inertia_number=0.05, normal_stress_Pa=1000.0,
                               apparent_viscosity_Pa_s=mu, apparent_viscosity_stderr_Pa_s=0.1)
                          for s, mu in ((0.0, 20.0), (0.1, 10.0), (0.2, 5.0))])
    frame = pd.concat([cell(1, pd.concat([PAPER_LIKE, extra])), cell(5, PAPER_LIKE, scale=0.5)])
    both = true3d.comparison(frame)
    assert len(both) == len(PAPER_LIKE) and 0.05 not in set(both.inertia_number)
    assert (both.apparent_viscosity_Pa_s_ratio_nz5_to_nz1 - 0.5).abs().max() < 1e-12
    assert (both.friction_coefficient_ratio_nz5_to_nz1 - 0.5).abs().max() < 1e-12
    text = true3d.claims_table(frame)
    assert "does not hold" not in text and text.count("| holds |") == 8


def test_the_table_points_are_those_of_the_true3d_table():
    points = true3d.table_points()
    assert len(points) == 12
    assert {s for s, _ in points} == {0.0, 0.1, 0.3, 0.5}
    assert {i for _, i in points} == {0.005, 0.02, 0.1}
