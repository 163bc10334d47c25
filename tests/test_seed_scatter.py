"""The seed scatter compares the spread between seeds with the error bar one run reports."""
import numpy as np
import pandas as pd

from postprocess.seed_scatter import scatter


def test_scatter_of_gaussian_seeds_matches_their_standard_deviation():
    rng = np.random.default_rng(3)
    sigma_between_seeds, run_stderr = 0.03, 0.01
    mu = 0.6 + sigma_between_seeds * rng.standard_normal(400)
    runs = pd.DataFrame({"saturation": 0.1, "inertia_number": 0.005, "seed": np.arange(400),
                         "friction_coefficient": mu,
                         "friction_coefficient_stderr": run_stderr,
                         "apparent_viscosity_Pa_s": 100 * mu,
                         "apparent_viscosity_stderr_Pa_s": 100 * run_stderr,
                         "converged": True})
    row = scatter(runs).iloc[0]
    assert row.seeds == 400 and row.converged_runs == 400
    assert abs(row.friction_coefficient_seed_std / sigma_between_seeds - 1) < 0.1
    assert abs(row.friction_coefficient_std_to_stderr - 3) < 0.3
    # the ratio is that of a dimensionless scatter: the viscosity's equals tau/sigma's
    assert np.isclose(row.apparent_viscosity_Pa_s_std_to_stderr,
                      row.friction_coefficient_std_to_stderr)

