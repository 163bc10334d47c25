"""The wall-driven shear cell, end to end on a quick cell (Table 2 case 1, 300 grains)."""
import json
import math

import pandas as pd
import pytest

from tests.conftest import require_yade

require_yade()
from yade_scripts import runner  # noqa: E402
from base.run_folder import RunFolderError  # noqa: E402
from base.run_params import RunParams, RunParamsError, read_table  # noqa: E402

QUICK = dict(case=1, inertia_number=0.05, strain_limit=3.0, min_strain=3.0)


def quick(tmp, **extra):
    return RunParams(**{**QUICK, "out_dir": str(tmp), **extra})


@pytest.fixture(scope="module")
def dry_run(tmp_path_factory):
    params = quick(tmp_path_factory.mktemp("runs"))
    summary = runner.run(params, quiet=True)
    run_dir = tmp_path_factory.getbasetemp() / params.out_dir / params.identifier()
    return params, summary, pd.read_csv(run_dir / "timeseries.csv")


def test_grain_count_is_constant(dry_run):
    _, summary, series = dry_run
    assert (series.n_specimen == 300).all() and summary["n_particles"] == 300


def test_top_wall_holds_the_normal_stress(dry_run):
    params, summary, series = dry_run
    steady = series[series.strain > 0.5 * series.strain.max()]
    assert steady.normal_stress_Pa.mean() == pytest.approx(params.normal_stress_Pa, rel=0.02)
    assert summary["measured_normal_stress_Pa"] == pytest.approx(1000, rel=0.02)


def test_summary_is_consistent(dry_run):
    params, s, _ = dry_run
    d, rho, sigma = 1e-3, 2660.0, 1000.0
    assert s["shear_rate_1_s"] == pytest.approx(s["wall_speed_m_s"] / 12e-3, rel=1e-12)
    assert s["inertia_number"] == pytest.approx(
        s["shear_rate_1_s"] * d / math.sqrt(sigma / rho), rel=1e-12)
    assert s["inertia_number"] == pytest.approx(params.inertia_number, rel=1e-12)
    assert s["apparent_viscosity_Pa_s"] == pytest.approx(s["shear_stress_Pa"] / s["shear_rate_1_s"])
    assert s["friction_coefficient"] == pytest.approx(s["shear_stress_Pa"] / sigma)
    assert s["apparent_viscosity_stderr_Pa_s"] == pytest.approx(
        s["shear_stress_stderr_Pa"] / s["shear_rate_1_s"])
    # a frictional granular flow: tau / sigma of order tan(34 deg), packing below the cubic 0.52+
    assert 0.2 < s["friction_coefficient"] < 1.2
    assert 0.5 < s["packing_fraction"] < 0.66
    assert s["steps"] > 0 and s["particle_steps_per_s"] > 0 and s["cell"] == "walls"


def test_same_seed_same_result_other_seed_other_result(tmp_path):
    def series(seed, sub):
        p = quick(tmp_path / sub, seed=seed, strain_limit=1.0, min_strain=1.0)
        runner.run(p, quiet=True)
        return pd.read_csv(tmp_path / sub / p.identifier() / "timeseries.csv")
    a, b, c = series(7, "a"), series(7, "b"), series(8, "c")
    pd.testing.assert_frame_equal(a, b)
    assert not a.shear_stress_Pa.equals(c.shear_stress_Pa)


def test_interrupted_run_resumes_where_it_stopped(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # a relative output folder, as yade-batch tables give
    p = quick("runs", strain_limit=1.5, min_strain=1.5, max_wall_time_s=1e-3)
    first = runner.run(p, quiet=True)
    run_dir = tmp_path / "runs" / p.identifier()
    assert first["interrupted"] and (run_dir / "checkpoint.yade.gz").exists()
    assert not (run_dir / "summary.json").exists()
    while "interrupted" in runner.run(p, quiet=True):
        pass
    summary = json.loads((run_dir / "summary.json").read_text())
    series = pd.read_csv(run_dir / "timeseries.csv")
    assert series.step.is_unique and series.strain.is_monotonic_increasing
    assert series.strain.iloc[-1] == pytest.approx(1.5, abs=0.05)
    window = json.loads((run_dir / "params.json").read_text())["window_steps"]
    assert (series.step == window * (series.index + 1)).all()  # no window lost or doubled
    assert not (run_dir / "checkpoint.yade.gz").exists()
    assert summary["strain"] == pytest.approx(1.5, abs=0.05)
    # a finished run is not run again
    assert runner.run(p, quiet=True)["wall_time_s"] == summary["wall_time_s"]


def test_wet_run_has_liquid_bridges(tmp_path):
    p = quick(tmp_path, saturation=0.1, strain_limit=1.0, min_strain=1.0)
    s = runner.run(p, quiet=True)
    assert s["regime"] == "pendular" and s["bridges"] > 0
    assert s["capillary_force_N"] == pytest.approx(3.0623e-4, rel=1e-4)


def test_batch_table_rows_are_checked(tmp_path):
    good = tmp_path / "good.table"
    good.write_text("description saturation inertia_number case\n"
                    "dry 0.0 8e-3 2\nwet 0.1 8e-3 2\n")
    assert [r.saturation for r in read_table(good)] == [0.0, 0.1]
    short = tmp_path / "short.table"
    short.write_text("description saturation inertia_number\nrow1 0.1\n")
    with pytest.raises(RunParamsError, match="line 2: 2 values for 3 columns"):
        read_table(short)
    bad = tmp_path / "bad.table"
    bad.write_text("saturation inertia_number\n0.1 8e-3\n1.4 8e-3\n")
    with pytest.raises(RunParamsError, match="line 3: saturation = 1.4"):
        read_table(bad)


def test_a_run_folder_held_by_a_live_process_is_skipped(tmp_path):
    import os
    p = quick(tmp_path, strain_limit=1.0, min_strain=1.0)
    run_dir = tmp_path / p.identifier()
    run_dir.mkdir(parents=True)
    (run_dir / "lock").write_text(str(os.getppid()))  # a live process that is not us
    assert runner.run(p, quiet=True) == {"run_id": p.identifier(), "skipped": True}
    (run_dir / "lock").write_text("999999999")  # a dead one: the lock is taken over
    assert runner.run(p, quiet=True)["n_particles"] == 300
    assert not (run_dir / "lock").exists()


def test_a_folder_that_holds_other_physics_is_refused_before_anything_is_written(tmp_path):
    held = quick(tmp_path, run_id="shared")
    run_dir = tmp_path / "shared"
    run_dir.mkdir(parents=True)
    (run_dir / "params.json").write_text(json.dumps({**held.to_dict(), "gravity": False}))
    with pytest.raises(RunFolderError, match="gravity = False"):
        runner.run(held, quiet=True)
    assert sorted(p.name for p in run_dir.iterdir()) == ["params.json"]


def test_a_random_wall_specimen_settles_disordered_under_the_load(tmp_path):
    """packing = 'random': the cloud settles under gravity and the loaded top wall before the
    shear starts; then the wall carries sigma, the grains sit off the lattice's layers, and the
    strain counts from the start of the shear."""
    import numpy as np
    from yade import O
    from yade_scripts.wall_cell import WallCell
    p = RunParams(**{**QUICK, "n_z": 1, "packing": "random", "strain_limit": 1.0,
                     "min_strain": 1.0}, out_dir=str(tmp_path))
    assert p.identifier().startswith("walls_case1_nz1_random_")
    assert "random" not in RunParams(**QUICK).identifier()  # the paper's lattice keeps its ids
    cell = WallCell(p, tmp_path)
    O.reset()
    cell.build()
    assert cell.shearing and 0.0 <= cell.strain() < 1e-3  # the shear began one step ago
    assert len(cell.free_grains()) == cell.geometry.n_particles
    carried = cell._force_sum(cell.top)[1] / cell.geometry.wall_area
    assert carried == pytest.approx(p.normal_stress_Pa, rel=0.1)
    d = cell.material.particle_diameter_m
    y = np.array([O.bodies[i].state.pos[1] for i in cell.free_grains()])
    offset = np.abs((y - cell.bottom_y) / d - np.round((y - cell.bottom_y) / d))
    assert np.mean(offset < 0.05) < 0.3  # on the lattice every grain sits on a layer
    s = runner.run(p, quiet=True)
    series = pd.read_csv(tmp_path / p.identifier() / "timeseries.csv")
    assert series.strain.iloc[0] == pytest.approx(0.05, rel=0.15)
    assert s["packing"] == "random" and s["n_particles"] == cell.geometry.n_particles


def test_the_specimen_order_tells_the_lattice_start(tmp_path):
    """The paper's lattice start is a simple cubic crystal of one orientation: global Q6 at the
    crystal's 0.354 (a little off for the layers on the walls), six neighbours a grain at most,
    so none crystal-like by ten Wolde's seven solid bonds; a cell one grain across records no
    order (its periodic width is below two neighbour distances)."""
    from yade import O
    from yade_scripts.wall_cell import WallCell
    p = RunParams(**{**QUICK, "n_z": 3}, out_dir=str(tmp_path))
    cell = WallCell(p, tmp_path)
    O.reset()
    cell.build()
    order = cell.specimen_order()
    assert 5.0 < order["neighbours_per_grain"] <= 6.0
    assert order["global_bond_order_Q6"] == pytest.approx(2 ** 0.5 / 4, abs=0.03)
    assert order["crystal_fraction"] == 0.0
    flat = WallCell(RunParams(**QUICK, out_dir=str(tmp_path)), tmp_path)
    O.reset()
    flat.build()
    assert flat.specimen_order() == {}
