"""The run option ``wet_law`` (rheometer and column collapse): validated before any run and tagged
in the run id; with the compiled ConstantBridge plugin (capillary_law/plugin) a wet periodic cell
carries Rumpf's capillary stress, as with YADE's capillary engine (tests/test_periodic_cell.py)."""
import math
import os
import subprocess

import pandas as pd
import pytest

from base.params_table import PLUGIN_LIBRARY
from base.run_params import RunParams
from base.run_folder import SUMMARY, check_runnable_unless_done, folder_of
from yade_scripts.collapse_params import CollapseParams, CollapseParamsError
from tests.conftest import ROOT

WET = dict(cell="periodic", saturation=0.1, inertia_number=0.01)


@pytest.mark.parametrize("params, values, committed_id", [
    (RunParams, WET, "periodic_N1000_random_S0.1_sig1000_I0.01_seed1"),
    (CollapseParams, dict(saturation=0.2, aspect_ratio=2.0), "a2_S0.2_L40d_W4d_seed1"),
])
def test_wet_law_is_validated_and_tags_the_run_id(params, values, committed_id, tmp_path,
                                                  monkeypatch):
    """The rheometer's runs and the column collapses take the same option."""
    engines = params(**values)
    assert engines.wet_law == "engines"
    assert engines.identifier() == committed_id  # as committed
    with pytest.raises(params.error, match="wet_law = 'tables': must be one of engines, plugin"):
        params(**values, wet_law="tables")
    monkeypatch.delenv("YADE_PREFIX", raising=False)
    plugin = params(**values, wet_law="plugin")  # a record of a plugin run reads anywhere
    with pytest.raises(params.error, match="wet_law = 'plugin': needs YADE_PREFIX"):
        plugin.check_runnable()  # but it runs only where the plugin is
    monkeypatch.setenv("YADE_PREFIX", str(tmp_path))  # a prefix without the library
    with pytest.raises(params.error, match="wet_law = 'plugin': needs YADE_PREFIX"):
        plugin.check_runnable()
    library = tmp_path / PLUGIN_LIBRARY
    library.parent.mkdir(parents=True)
    library.touch()
    plugin.check_runnable()
    assert plugin.identifier() == engines.identifier() + "_plugin"
    assert plugin.differences(engines.to_dict()) == ["wet_law = 'engines' (now 'plugin')"]
    # a params.json written before the option existed describes an engines run
    before = {k: v for k, v in engines.to_dict().items() if k != "wet_law"}
    assert params.from_mapping(before) == engines


def test_a_plugin_run_is_refused_where_it_cannot_run_unless_it_is_done(tmp_path, monkeypatch):
    """A done plugin run is skipped on any machine (a table holding it runs its other rows);
    one not done stops before anything is written; the plugin serves the pendular law only."""
    monkeypatch.delenv("YADE_PREFIX", raising=False)
    plugin = CollapseParams(saturation=0.2, wet_law="plugin", out_dir=str(tmp_path))
    with pytest.raises(CollapseParamsError, match="wet_law = 'plugin': needs YADE_PREFIX"):
        check_runnable_unless_done(plugin)
    assert list(tmp_path.iterdir()) == []
    done = folder_of(plugin)
    done.mkdir()
    (done / SUMMARY).write_text("{}\n")
    check_runnable_unless_done(plugin)  # done: no error
    for dry_or_saturated in (0.0, 1.0):
        with pytest.raises(CollapseParamsError, match="the plugin computes the pendular law only"):
            CollapseParams(saturation=dry_or_saturated, wet_law="plugin")


def test_a_table_with_a_plugin_row_not_done_is_refused_before_any_row_runs(tmp_path, monkeypatch,
                                                                            capsys):
    from yade_scripts import column_collapse  # imports YADE
    monkeypatch.delenv("YADE_PREFIX", raising=False)
    table = tmp_path / "wet.table"
    table.write_text(f"description saturation wet_law out_dir\n"
                     f"engines 0.2 'engines' '{tmp_path}'\nplugin 0.2 'plugin' '{tmp_path}'\n")
    assert column_collapse.main(["--check-table", str(table)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "wet.table line 3: wet_law = 'plugin'" in err[0]
    # the engines row alone runs here (make sim-collapse-dem LINES=2)
    assert column_collapse.main(["--check-table", str(table), "--lines", "2"]) == 0
    assert "2 rows, all valid; 1 selected" in capsys.readouterr().out
    assert column_collapse.main(["--check-table", str(table), "--lines", "2-3"]) == 2
    assert "wet.table line 3: wet_law = 'plugin'" in capsys.readouterr().err
    done = tmp_path / "a0.5_S0.2_L40d_W4d_seed1_plugin"
    done.mkdir()
    (done / SUMMARY).write_text("{}\n")
    assert column_collapse.main(["--check-table", str(table)]) == 0


@pytest.mark.parametrize("command", [
    ["yade_scripts.shear_cell", "--cell", "periodic", "--inertia-number", "0.01"],
    ["yade_scripts.column_collapse", "--aspect-ratio", "1", "--column-length-d", "6"],
])
def test_the_command_line_refuses_the_plugin_without_its_prefix(command, tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "YADE_PREFIX"}
    proc = subprocess.run(["/usr/bin/python3", "-m", *command, "--saturation", "0.1", "--wet-law",
                           "plugin", "--out-dir", str(tmp_path)], cwd=tmp_path,
                          env={**env, "PYTHONPATH": str(ROOT)}, capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 2 and proc.stdout == "" and list(tmp_path.iterdir()) == []
    label = command[0].split(".")[1]
    assert proc.stderr.startswith(f"{label}: error: wet_law = 'plugin': needs YADE_PREFIX")
    assert len(proc.stderr.strip().splitlines()) == 1, proc.stderr


def plugin_loaded() -> bool:
    try:
        from capillary_law.plugin.plugin_law import plugin_available
    except ImportError:  # no YADE
        return False
    return plugin_available()


@pytest.mark.skipif(not plugin_loaded(), reason="the ConstantBridge plugin is not loaded: build "
                    "it with capillary_law/plugin/build.sh and export YADE_PREFIX=<BUILD_DIR>/prefix")
def test_with_the_plugin_the_capillary_stress_is_rumpfs_and_the_servo_holds_the_total(tmp_path):
    """tests/test_periodic_cell.py's Rumpf check with wet_law = 'plugin': the Love-Weber stress
    of the bridges (from the fCap the plugin's Law2 stores) is phi Z_b F_cap / (pi d^2) window by
    window, and the servo holds contact plus capillary stress at sigma."""
    from yade import O
    from yade_scripts import runner
    from capillary_law.bridge import half_filling_angle
    from capillary_law.plugin.plugin_law import LAW2

    p = RunParams(cell="periodic", n_grains=400, inertia_number=0.05, strain_limit=1.0,
                  min_strain=1.0, saturation=0.2, wet_law="plugin", out_dir=str(tmp_path))
    s = runner.run(p, quiet=True)
    names = [type(e).__name__ for e in O.engines]
    assert "Law2_ScGeom_CapillaryPhys_Capillarity" not in names
    assert [type(f).__name__ for f in O.engines[names.index("InteractionLoop")].lawDispatcher.functors] \
        == [LAW2]
    series = pd.read_csv(tmp_path / p.identifier() / "timeseries.csv")
    R, d, theta, psi = 0.5e-3, 1e-3, math.radians(30.0), 0.0728
    f_cap = 2 * math.pi * R * psi * (math.cos(theta) + math.cos(half_filling_angle(0.2) + theta))
    rumpf = series.packing_fraction * (2 * series.bridges / 400) * f_cap / (math.pi * d**2)
    steady = series.strain > 0.5 * series.strain.max()
    assert steady.sum() >= 8 and (series.bridges[steady] > 400).all()
    ratio = -series.capillary_normal_stress_Pa[steady] / rumpf[steady]
    assert ratio.min() > 0.95 and ratio.max() < 1.05, ratio.describe()
    assert s["measured_normal_stress_Pa"] == pytest.approx(p.normal_stress_Pa, rel=0.06)
