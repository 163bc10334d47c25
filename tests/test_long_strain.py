"""Long runs are paired with the standard run of their own point, stress and seed, and replace
only that run in a figure's runs."""
import numpy as np
import pandas as pd

from postprocess.collect import STANDARD_SETTINGS
from postprocess.long_strain import long_runs, long_strain_pairs, standard_runs, with_long_runs
from postprocess.paper_geometry import with_paper


def run(seed, mu, sigma=1000.0, err=0.01, **settings):
    return {**STANDARD_SETTINGS, "cell": "walls", "case": 2, "n_z": 1, "regime": "pendular",
            "normal_stress_Pa": sigma, "saturation": 0.1, "inertia_number": 0.005,
            "shear_rate_1_s": 1.0, "bulk_shear_rate_1_s": 1.0, "shear_stress_Pa": mu * sigma,
            "shear_stress_stderr_Pa": err * sigma, "friction_coefficient": mu,
            "friction_coefficient_stderr": err, "apparent_viscosity_Pa_s": mu * sigma,
            "apparent_viscosity_stderr_Pa_s": err * sigma, "packing_fraction": 0.6,
            "coordination_number": 4.0, "bridges": 10, "profile_nonlinearity": np.nan,
            "steady_from_strain": 2.0, "strain": 4.0, "converged": True, "wall_time_s": 1.0,
            "run_id": f"seed{seed}_{sigma:g}_{mu}", "git_commit": "x", **settings, "seed": seed}


FRAME = pd.DataFrame([run(1, 0.16), run(2, 1.0), run(1, 0.4, sigma=1e4),
                      run(2, 0.2, min_strain=10.0, strain=10.0),
                      run(1, 0.41, sigma=1e4, min_strain=10.0, strain=10.0),
                      run(2, 0.9, dt_safety=0.15)])  # another check: in neither set


def test_a_long_run_is_paired_with_the_standard_run_of_its_stress_and_seed_only():
    pairs = long_strain_pairs(standard_runs(FRAME), long_runs(FRAME)).set_index(
        ["normal_stress_Pa", "seed"])
    assert len(pairs) == 2
    low = pairs.loc[(1000.0, 2)]
    assert low.friction_coefficient_standard == 1.0
    assert np.isclose(low.friction_coefficient_ratio_long_to_standard, 0.2)
    assert low.differ  # 0.8 apart, 0.014 combined error
    assert not pairs.loc[(1e4, 1)].differ  # 0.01 apart


def test_long_runs_replace_only_the_seed_1_run_of_their_point_and_stress():
    figure = with_paper(standard_runs(FRAME).query("seed == 1"))
    replaced = with_long_runs(figure, long_runs(FRAME))
    assert len(replaced) == len(figure) == 2
    by_stress = replaced.set_index("normal_stress_Pa")
    assert by_stress.loc[1e4].long_run and by_stress.loc[1e4].friction_coefficient == 0.41
    # the seed-2 long run at 1 kPa does not stand in for seed 1
    assert not by_stress.loc[1000.0].long_run
    assert by_stress.loc[1000.0].friction_coefficient == 0.16
    assert list(replaced.columns) == [*figure.columns, "long_run"]
