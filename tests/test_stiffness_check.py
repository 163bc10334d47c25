"""The stiffness and gravity numbers of the stiffness check: analytic values and the design of its
table (the soft sand at 1 kPa has the Table 1 sand's stiffness number at 10 kPa)."""
from pathlib import Path

import pytest

from postprocess.stiffness_check import TABLE, dimensionless_numbers
from base.run_params import RunParams, read_table


def test_numbers_of_the_table1_sand_at_1_kPa():
    n = dimensionless_numbers(RunParams(inertia_number=0.01), packing_fraction=0.6)
    assert n["stiffness_number"] == pytest.approx((50e6 / 1e3) ** (2 / 3))
    # 25 grains of 1 mm at rho_p = 2660 and phi = 0.6 weigh 0.39 kPa
    assert n["gravity_number"] == pytest.approx(0.6 * 2660 * 9.81 * 0.025 / 1e3)
    assert dimensionless_numbers(RunParams(inertia_number=0.01, gravity=False),
                                 0.6)["gravity_number"] == 0.0


def test_the_soft_sand_at_1_kPa_matches_the_stiffness_number_at_10_kPa():
    rows = {(p.normal_stress_Pa, p.gravity, p.material): p for p in read_table(Path(TABLE))}
    soft = dimensionless_numbers(rows[1000.0, False, "table1_sand_E5MPa"], 0.6)
    stiff = dimensionless_numbers(rows[10000.0, True, "table1_sand"], 0.6)
    assert soft["stiffness_number"] == pytest.approx(stiff["stiffness_number"])
