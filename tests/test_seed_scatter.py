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


def test_a_long_run_is_paired_with_the_standard_run_of_its_seed_only():
    from postprocess.collect import STANDARD_SETTINGS
    from postprocess.seed_scatter import long_runs, long_strain_pairs, seeded_runs, standard_runs

    def run(seed, mu, **settings):
        return {**STANDARD_SETTINGS, "cell": "walls", "case": 2, "n_z": 1,
                "normal_stress_Pa": 1000.0, "saturation": 0.1, "inertia_number": 0.005,
                "friction_coefficient": mu, "friction_coefficient_stderr": 0.01,
                "apparent_viscosity_Pa_s": 300 * mu, "apparent_viscosity_stderr_Pa_s": 3.0,
                "steady_from_strain": 2.0, "strain": 4.0, "converged": True,
                "run_id": f"seed{seed}_{mu}", "git_commit": "x", **settings, "seed": seed}

    frame = pd.DataFrame([run(1, 0.16), run(2, 1.0), run(3, 1.03),
                          run(2, 0.2, min_strain=10.0, strain=10.0),
                          run(2, 0.9, dt_safety=0.15)])  # another check: in neither set
    standard, long = seeded_runs(standard_runs(frame)), long_runs(frame)
    assert sorted(standard.friction_coefficient) == [0.16, 1.0, 1.03]
    pairs = long_strain_pairs(standard, long)
    assert len(pairs) == 1 and pairs.seed.iloc[0] == 2
    assert pairs.friction_coefficient_standard.iloc[0] == 1.0
    assert np.isclose(pairs.friction_coefficient_ratio_long_to_standard.iloc[0], 0.2)
