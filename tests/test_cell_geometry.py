"""Shear-cell lattice and run parameters (Table 2, Section 4.1.2): counts, sizes, refusals."""
import itertools
import math

import pytest

from base.materials import MATERIALS_DIR
from base.cell_geometry import CellGeometry
from base.run_params import RunParams, RunParamsError

D = 1e-3


@pytest.mark.parametrize("case, grains, lx, ly", [(1, 300, 25e-3, 12e-3), (2, 1250, 50e-3, 25e-3),
                                                  (3, 5000, 100e-3, 50e-3)])
def test_table2_counts_and_sizes(case, grains, lx, ly):
    g = CellGeometry.table2(case, 1, D)
    assert g.n_particles == grains == len(g.specimen_sites())
    assert g.length_x == pytest.approx(lx) and g.height_y == pytest.approx(ly)
    assert g.width_z == pytest.approx(D) and g.wall_area == pytest.approx(lx * D)
    assert len(g.bottom_wall_sites()) == len(g.top_wall_sites()) == g.n_x


def test_true_3d_cell_and_lattice_spacing():
    g = CellGeometry.table2(2, 5, D)
    assert g.n_particles == 6250 and g.n_wall_grains == 250
    sites = g.bottom_wall_sites() + g.specimen_sites() + g.top_wall_sites()
    assert len(set(sites)) == len(sites)
    closest = min(math.dist(a, b) for a, b in itertools.combinations(sites[:400], 2))
    assert closest == pytest.approx(D)  # touching grains of a simple cubic lattice
    lx, ly, lz = g.cell_size
    assert all(0 < x < lx and 0 < z < lz and 0 < y < ly for x, y, z in sites)
    # the walls' grain surfaces are L_y apart
    gap = g.top_wall_sites()[0][1] - g.bottom_wall_sites()[0][1]
    assert g.wall_gap_to_height(gap) == pytest.approx(g.height_y)
    # packing of the simple cubic lattice between the walls: pi / 6
    volume = g.n_particles * math.pi / 6 * D**3
    assert volume / (g.wall_area * g.height_y) == pytest.approx(math.pi / 6)


def test_wall_speed_from_inertia_number():
    p = RunParams(inertia_number=8e-3)
    rate = p.wall_speed() / p.geometry.height_y
    assert rate * 1e-3 / math.sqrt(1000 / 2660) == pytest.approx(8e-3, rel=1e-12)


@pytest.mark.parametrize("values, named", [
    ({"saturation": 1.2, "inertia_number": 0.01}, "saturation"),
    ({"normal_stress_Pa": -5.0, "inertia_number": 0.01}, "normal_stress_Pa"),
    ({"inertia_number": 0.0}, "inertia_number"),
    ({"inertia_number": 0.01, "wall_speed_m_s": 0.02}, "inertia_number"),
    ({"inertia_number": 0.01, "case": 4}, "case"),
    ({"inertia_number": 0.01, "n_z": 0}, "n_z"),
    ({"inertia_number": 0.01, "strain_limit": 0.5}, "strain_limit"),
    ({"inertia_number": 0.01, "material": "clay"}, "clay"),
    ({"inertia_number": 0.01, "colour": "red"}, "colour"),
    ({"inertia_number": float("nan")}, "inertia_number"),
])
def test_bad_parameters_are_named(values, named):
    with pytest.raises(RunParamsError, match=named):
        RunParams.from_mapping(values)


def test_run_id_names_the_physics():
    p = RunParams(saturation=0.1, inertia_number=8e-3, n_z=5)
    assert p.identifier() == "walls_case2_nz5_S0.1_sig1000_I0.008_seed1"
    assert RunParams(inertia_number=1e-3, run_id="mine").identifier() == "mine"


def test_runs_of_other_physics_get_other_folders(tmp_path):
    coarse = tmp_path / "coarse.toml"
    coarse.write_text((MATERIALS_DIR / "table1_sand.toml").read_text())
    base = RunParams(inertia_number=0.01)
    assert base.identifier() == "walls_case2_nz1_S0_sig1000_I0.01_seed1"
    others = [RunParams(inertia_number=0.01, gravity=False),
              RunParams(inertia_number=0.01, dt_safety=0.5),
              RunParams(inertia_number=0.01, strain_limit=20.0),
              RunParams(inertia_number=0.01, target_rel_error=0.02),
              RunParams(inertia_number=0.01, material=str(coarse))]
    names = {p.identifier() for p in others}
    assert len(names) == len(others) and base.identifier() not in names
    assert others[0].identifier().endswith("_nogravity")
    assert others[1].identifier().endswith("_dt0.5")
    assert others[4].identifier().endswith("_seed1_coarse")
    # where it is written and when it pauses do not change the result
    assert RunParams(inertia_number=0.01, out_dir="elsewhere", max_wall_time_s=60.0).identifier() \
        == base.identifier()
    assert others[0].differences(base.to_dict()) == ["gravity = True (now False)"]
    assert base.differences({**base.to_dict(), "out_dir": "x", "time_step_s": 1e-6}) == []
