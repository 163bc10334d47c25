"""Runs that follow a friction law mu(I) at two normal stresses: the friction form collapses them,
the paper's power law in I alone cannot, and its A grows as sqrt(sigma)."""
import numpy as np
import pandas as pd
import pytest

from postprocess import stress_collapse
from postprocess.fits import friction_law

RHO, D = 2660.0, 1e-3
MU_S, MU_2, I0 = 0.36, 0.9, 0.3


def friction_runs(rng, cohesion=0.0):
    rows = []
    for sigma in (1000.0, 10000.0):
        for inertia in (0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.3):
            friction = (friction_law(inertia, MU_S, MU_2, I0) + cohesion / sigma) * (
                1 + rng.normal(0, 0.005))
            rate = inertia * np.sqrt(sigma / RHO) / D
            mu = friction * sigma / rate
            rows.append({"run_id": f"S0_sig{sigma}_I{inertia}", "saturation": 0.0,
                         "normal_stress_Pa": sigma, "inertia_number": inertia,
                         "shear_rate_1_s": rate, "friction_coefficient": friction,
                         "friction_coefficient_stderr": 0.005 * friction,
                         "apparent_viscosity_Pa_s": mu,
                         "apparent_viscosity_stderr_Pa_s": 0.005 * mu})
    return pd.DataFrame(rows)


def test_friction_form_collapses_two_stresses_and_the_power_law_does_not():
    frame = stress_collapse.collapse(friction_runs(np.random.default_rng(3)))
    rms = stress_collapse.rms_by_form(frame).loc[0.0]
    assert rms.residual_friction < 0.02
    # mu ~ sqrt(sigma) at fixed I: half of log(10) splits between the stresses
    assert rms.residual_power > 0.5 * np.log(np.sqrt(10.0)) * 0.9
    by_stress = stress_collapse.power_law_by_stress(friction_runs(np.random.default_rng(4)))
    high = by_stress[by_stress.normal_stress_Pa == 10000.0].iloc[0]
    assert high.A_ratio_to_lowest_stress == pytest.approx(np.sqrt(10.0), rel=0.02)
    assert high.sqrt_stress_ratio == pytest.approx(np.sqrt(10.0))


def test_a_cohesion_is_what_the_cohesive_form_absorbs():
    frame = stress_collapse.collapse(friction_runs(np.random.default_rng(5), cohesion=300.0))
    rms = stress_collapse.rms_by_form(frame).loc[0.0]
    assert rms.residual_cohesive < 0.02
    assert rms.residual_friction > 5 * rms.residual_cohesive
