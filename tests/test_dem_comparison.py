"""The DEM column collapse as a continuum collapse (isph_fenicsx.dem_comparison): the same column,
the same grains' bulk density and weight (net of buoyancy when saturated), a no-slip bed, the
law of the rheology file at the run's saturation, and the cohesion number c / (rho g H0)."""
import json
import math
import subprocess

import pytest

from isph_fenicsx import cases, dem_comparison as D
from isph_fenicsx.campaign import dem_comparison_cases
from tests.conftest import ROOT

MATERIAL = {"particle_radius_m": 5e-4, "particle_density_kg_m3": 2660.0,
            "water_density_kg_m3": 1000.0, "gravity_m_s2": 9.81}
LAW = {"schema_version": 2, "kind": "cohesive-mu-i", "grain_diameter_m": 1e-3,
       "grain_density_kg_m3": 2660.0,
       "coefficients": {"mu_s": {"value": 0.37}, "mu_2": {"value": 0.7}, "I0": {"value": 0.3}},
       "cohesion_Pa": [{"saturation": 0.0, "cohesion_Pa": 0.0},
                       {"saturation": 0.1, "cohesion_Pa": 200.0},
                       {"saturation": 0.3, "cohesion_Pa": 300.0},
                       {"saturation": 0.5, "cohesion_Pa": 0.0}]}


def dem_run(folder, saturation=0.1, aspect_ratio=0.5, packing=0.6):
    L0 = 0.04
    folder.mkdir(parents=True)
    (folder / "params.json").write_text(json.dumps(
        {"saturation": saturation, "bed_end_m": 0.16, "material_values": MATERIAL}))
    (folder / "summary.json").write_text(json.dumps(
        {"run_id": folder.name, "saturation": saturation, "aspect_ratio": aspect_ratio,
         "column_length_m": L0, "column_height_m": aspect_ratio * L0, "packing_fraction": packing,
         "time_scale_s": math.sqrt(aspect_ratio * L0 / 9.81), "runout": 0.8, "height_ratio": 0.9,
         "at_rest": True}))
    (folder / "timeseries.csv").write_text("step,time_s,time_tau,runout\n1,0,0,0\n2,0.2,4.4,0.8\n")
    return folder


@pytest.fixture
def law_file(tmp_path):
    path = tmp_path / "rheology.json"
    path.write_text(json.dumps(LAW))
    return path


def test_a_wet_dem_column_becomes_the_same_cohesive_column(tmp_path, law_file):
    dem = D.DemCollapse.read(dem_run(tmp_path / "wet", saturation=0.2))
    config = D.continuum_config(dem, law_file)
    L0, H0 = 0.04, 0.02
    assert config.shape.toe == pytest.approx(L0) and config.shape.height == pytest.approx(H0)
    assert config.granular_density == pytest.approx(0.6 * 2660.0)   # phi0 rho_p, no water mass
    assert config.gravity == 9.81
    assert config.slip_length * config.cells_per_metre == pytest.approx(cases.NO_SLIP_CELLS)
    assert cases.NO_SLIP_CELLS < 1e-2  # a slip length far below the cell: no slip
    assert config.cells_per_metre * H0 == pytest.approx(D.CELLS_PER_HEIGHT)
    assert config.domain.length == 0.16 and config.t_end == pytest.approx(0.2)
    assert config.rheology.kind == "cohesive-mu-i"
    assert config.rheology.coefficients == pytest.approx((0.37, 0.7, 0.3, 250.0))  # c(0.2) linear
    assert D.cohesion_number(config, H0) == pytest.approx(250.0 / (0.6 * 2660.0 * 9.81 * H0))


def test_dry_has_no_cohesion_and_saturated_grains_weigh_less(tmp_path, law_file):
    dry = D.continuum_config(D.DemCollapse.read(dem_run(tmp_path / "dry", saturation=0.0)), law_file)
    assert dry.rheology.coefficients[3] == 0.0 and D.cohesion_number(dry, 0.02) == 0.0
    saturated = D.DemCollapse.read(dem_run(tmp_path / "sat", saturation=1.0))
    config = D.continuum_config(saturated, law_file)
    assert config.gravity == pytest.approx(9.81 * (1.0 - 1000.0 / 2660.0))  # Eq. 22 per grain
    assert config.granular_density == pytest.approx(0.6 * 2660.0)           # inertia unchanged
    assert config.rheology.coefficients[3] == 0.0


def test_an_unfinished_dem_run_is_refused(tmp_path, law_file):
    folder = dem_run(tmp_path / "runs" / "a", saturation=0.0)
    (folder / "summary.json").unlink()
    with pytest.raises(D.DemRunError, match="no finished DEM collapse"):
        dem_comparison_cases(tmp_path / "runs", law_file)
    with pytest.raises(D.DemRunError, match="not a finished DEM collapse"):
        D.DemCollapse.read(folder)


def test_the_command_line_names_an_empty_dem_folder_in_one_line(tmp_path):
    proc = subprocess.run(["/usr/bin/python3", "-m", "isph_fenicsx", "sim-dem-comparison",
                           "--dem-runs", str(tmp_path)], cwd=ROOT, capture_output=True, text=True,
                          env={"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"}, timeout=300)
    assert proc.returncode == 2 and proc.stdout == ""
    assert proc.stderr.strip() == f"isph_fenicsx: error: no finished DEM collapse in {tmp_path} (make sim-collapse-dem)"
