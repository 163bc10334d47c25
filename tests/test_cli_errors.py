"""Bad command-line input is refused before any work: exit status 2, one line on stderr naming
the value, no traceback, nothing written (capillary_law, isph_fenicsx); a given value is never
replaced by a default (--t-end 0); the collapse run-folder rule (a rerun replaces the folder's
outputs) and its lock; make batch fails when a row fails."""
import json
import os
import shutil
import subprocess
from pathlib import Path

import pytest

from tests.conftest import ROOT

PYTHON = "/usr/bin/python3"
ENV = dict(os.environ, PYTHONPATH=str(ROOT), OMP_NUM_THREADS="1")
RUN_OUTPUTS = {"fields.xdmf", "fields.h5", "series.csv", "surfaces.csv", "summary.json"}
TINY = ("--cells-per-metre", "100", "--t-end", "0.01")   # a 5-step collapse, seconds


def cli(module, *args, cwd, timeout=120):
    return subprocess.run([PYTHON, "-m", module, *args], cwd=cwd, env=ENV, capture_output=True,
                          text=True, timeout=timeout)


def files_under(path: Path) -> list:
    return sorted(str(p.relative_to(path)) for p in path.rglob("*"))


def assert_refused(proc, named, prefix):
    assert proc.returncode == 2, (proc.returncode, proc.stdout, proc.stderr)
    assert "Traceback" not in proc.stderr
    assert proc.stdout == ""
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    assert lines[0].startswith(prefix) and named in lines[0], lines[0]


# --- capillary_law -----------------------------------------------------------------------------
@pytest.mark.parametrize("args, named", [
    (("--water-density", "-1000"), "-1000"),
    (("--water-density", "0"), "--water-density: 0"),
    (("--water-density", "-1e3"), "-1e3"),
    (("--gravity", "-9.81"), "-9.81"),
    (("--gravity", "inf"), "inf"),
    (("--radius", "0"), "--radius: 0"),
    (("--radius", "-5e-4"), "-5e-4"),
    (("--radius", "nan"), "nan"),
    (("--surface-tension", "0"), "--surface-tension: 0"),
    (("--contact-angle", "90"), "90"),
    (("--contact-angle", "-1"), "-1"),
    (("--saturation", "1.01"), "1.01"),
    (("--saturation", "-1e-3"), "-1e-3"),
    (("--water-density", "heavy"), "heavy"),
    (("--saturation", "0.3", "--contact-angle", "80"), "contact angle 80"),  # phi + theta >= 90
])
def test_capillary_law_refuses(tmp_path, args, named):
    argv = args if "--saturation" in args else ("--saturation", "0.5", *args)
    proc = cli("capillary_law", *argv, cwd=tmp_path)
    assert_refused(proc, named, "capillary_law: error: ")
    assert files_under(tmp_path) == []


@pytest.mark.parametrize("args", [("--gravity", "0"), ("--contact-angle", "0"),
                                  ("--saturation", "1"), ("--saturation", "0")])
def test_capillary_law_accepts_range_ends(tmp_path, args):
    argv = args if "--saturation" in args else ("--saturation", "0.5", *args)
    assert cli("capillary_law", *argv, "--json", cwd=tmp_path).returncode == 0


def test_capillary_law_help_has_units_and_defaults(tmp_path):
    text = " ".join(cli("capillary_law", "--help", cwd=tmp_path).stdout.split())
    for piece in ("kg/m^3", "(default: 1000.0)", "m/s^2", "(default: 9.81)", "N/m",
                  "(default: 0.0728)", "[0, 90)", "(default: 30.0)", "in m", "(default: 0.0005)"):
        assert piece in text, piece


# --- isph_fenicsx: bad values ------------------------------------------------------------------
@pytest.fixture
def bad_fit(tmp_path):
    path = tmp_path / "inputs" / "fit.json"
    path.parent.mkdir()
    path.write_text(json.dumps({"A": [1], "B": 1, "grain_diameter_m": 1e-3,
                                "grain_density_kg_m3": 2600}))
    return path


@pytest.mark.parametrize("args, named", [
    (("--t-end", "0"), "t_end = 0.0"),
    (("--t-end", "-1e-3"), "t_end = -0.001"),
    (("--t-end", "soon"), "soon"),
    (("--slip-length", "0"), "slip_length = 0.0"),
    (("--cells-per-metre", "5"), "cells_per_metre = 5.0"),
    (("--cells-per-metre", "inf"), "inf"),
    (("--stop-speed", "-1"), "stop_speed = -1.0"),
    (("--saturation", "0.2"), "--saturation 0.2"),                     # fig15 is dry
    (("--case", "fig17", "--saturation", "1.5"), "saturation 1.5"),
    (("--case", "fig17", "--rheology", "mu-i:0.38,0.64,0.28"), "give its saturation"),
    (("--mu-max", "0"), "mu_max = 0.0"),
    (("--inertia-min", "-0.1"), "inertia_min = -0.1"),
    (("--gamma-dot-min", "0"), "gamma_dot_min = 0.0"),
    (("--p-min", "-10"), "p_min = -10.0"),
    (("--rheology", "paper-S40"), "paper-S40"),
    (("--rheology", "FIT"), "fit.json"),
    (("--id", "a/b"), "'a/b'"),
    (("--case", "fig16"), "fig16"),
])
def test_isph_run_refuses(tmp_path, bad_fit, args, named):
    args = tuple(f"file:{bad_fit}" if a == "FIT" else a for a in args)
    work = tmp_path / "work"
    work.mkdir()
    proc = cli("isph_fenicsx", "run", *args, "--runs-dir", str(tmp_path / "runs"), cwd=work)
    assert_refused(proc, named, "isph_fenicsx: error: ")
    assert not (tmp_path / "runs").exists()
    assert files_under(work) == []


@pytest.mark.parametrize("args, named", [
    (("sim-fig15", "--t-end", "0"), "t_end = 0.0"),
    (("sim-fig15", "--grain-diameter", "0"), "--grain-diameter: 0"),
    (("sim-fig15", "--cells-per-metre", "10"), "cells_per_metre = 10.0"),
    (("sim-fig17", "--t-end", "0"), "t_end = 0.0"),
    (("sim-fig17", "--cases", "paper-dry,paper-dry"), "paper-dry more than once"),
    (("sim-fig17", "--cases", "paper-dry,paper-S40"), "paper-S40"),  # before paper-dry runs
    (("plot-fig17", "--tag", "../x"), "'../x'"),
])
def test_isph_campaign_commands_refuse(tmp_path, args, named):
    tag = () if "--tag" in args else ("--tag", "_cli_error_test")
    proc = cli("isph_fenicsx", *args, *tag, cwd=tmp_path)
    assert_refused(proc, named, "isph_fenicsx: error: ")
    assert files_under(tmp_path) == []
    assert not list((ROOT / "results").glob("fig1*_cli_error_test*"))
    assert not list((ROOT / "runs" / "collapse").glob("fig1*_cli_error_test*"))


def test_isph_help_of_every_command_has_units_and_defaults(capsys):
    main = pytest.importorskip("isph_fenicsx.__main__")   # in-process: --help only prints
    for command, pieces in {
            "run": ["in m", "(default: 0.016)", "(default: 250.0)", "0.5 for fig15", "m/s",
                    "(default: 10000.0)", "Pa s", "emptied and rerun", "--verbose"],
            "sim-fig15": ["(default: 250.0)", "(default: 0.5)", "d in I of Eq. (24), m"],
            "sim-fig17": ["(default: 200.0)", "(default: 1.0)", "paper-S30"],
            "plot-fig15": ["--tag"], "plot-fig17": ["--tag"], "demo": ["runs/collapse/demo"]}.items():
        with pytest.raises(SystemExit) as stop:
            main.main([command, "--help"])
        assert stop.value.code == 0
        text = " ".join(capsys.readouterr().out.split())
        for piece in pieces:
            assert piece in text, (command, piece)


# --- isph_fenicsx: the run folder, its replacement and its lock ------------------------------------
def test_folder_held_by_a_live_process_is_refused_untouched(tmp_path):
    folder = tmp_path / "runs" / "held"
    folder.mkdir(parents=True)
    (folder / "lock").write_text(f"{os.getpid()}\n")         # this test process: alive
    (folder / "summary.json").write_text('{"old": true}\n')
    before = {p.name: p.read_bytes() for p in folder.iterdir()}
    proc = cli("isph_fenicsx", "run", *TINY, "--id", "held", "--runs-dir", str(tmp_path / "runs"),
               cwd=tmp_path)
    assert_refused(proc, str(folder), "isph_fenicsx: error: ")
    assert f"process {os.getpid()}" in proc.stderr and "--id" in proc.stderr
    assert {p.name: p.read_bytes() for p in folder.iterdir()} == before


def test_rerun_replaces_the_folder_and_takes_over_a_dead_lock(tmp_path):
    folder = tmp_path / "runs" / "rerun"
    (folder / "old_subfolder").mkdir(parents=True)
    (folder / "summary.json").write_text('{"old": true}\n')
    (folder / "fields.h5").write_text("old fields")
    (folder / "notes_of_the_old_run.txt").write_text("old")
    dead = subprocess.Popen(["true"])
    dead.wait()
    (folder / "lock").write_text(f"{dead.pid}\n")
    proc = cli("isph_fenicsx", "run", *TINY, "--id", "rerun", "--runs-dir",
               str(tmp_path / "runs"), cwd=tmp_path, timeout=600)
    assert proc.returncode == 0, proc.stderr
    assert "Traceback" not in proc.stderr
    assert "build_ext" not in proc.stdout + proc.stderr        # the compiler log stays quiet
    assert {p.name for p in folder.iterdir()} == RUN_OUTPUTS   # nothing old, no lock left
    summary = json.loads((folder / "summary.json").read_text())
    assert "old" not in summary
    assert summary["parameters"]["t_end_s"] == 0.01            # the value given, not a default
    assert summary["run"]["final_time_s"] == pytest.approx(0.01)


def test_lock_is_exclusive_and_taken_over_only_when_stale(tmp_path):
    main = pytest.importorskip("isph_fenicsx.__main__")
    folder = tmp_path / "f"
    first, second = main.RunFolders(), main.RunFolders()
    first.claim(folder)
    assert (folder / "lock").read_text().strip() == str(os.getpid())
    with pytest.raises(main.FolderBusy, match="being run by process"):
        second.claim(folder)                                   # a live holder, even this process
    first.release()
    assert not folder.exists()                 # made by the claim, never run in: removed again
    folder.mkdir()
    second.claim(folder)                                       # free again
    second.release()
    assert folder.is_dir() and not (folder / "lock").exists()  # a folder that was there stays
    (folder / "lock").write_text("")                           # being written: busy ...
    with pytest.raises(main.FolderBusy):
        main.RunFolders().claim(folder)
    old = os.stat(folder / "lock").st_mtime - 2 * main.STALE_EMPTY_LOCK_S
    os.utime(folder / "lock", (old, old))                      # ... unless its writer died long ago
    third = main.RunFolders()
    third.claim(folder)
    assert (folder / "lock").read_text().strip() == str(os.getpid())
    third.release()


# --- make batch ----------------------------------------------------------------------------------
needs_batch = pytest.mark.skipif(not (shutil.which("yade-batch") and shutil.which("make")),
                                 reason="yade-batch or make not installed")


def make_batch(tmp_path, table):
    return subprocess.run(
        ["make", "-s", "-f", str(ROOT / "Makefile"), "-I", str(ROOT), "batch", f"TABLE={table}",
         "JOBS=1", f"SHEAR_CELL={ROOT / 'yade_scripts' / 'shear_cell.py'}", f"PYTHONPATH={ROOT}"],
        cwd=tmp_path, env=ENV, capture_output=True, text=True, timeout=300)


@needs_batch
def test_batch_fails_naming_the_row_that_failed(tmp_path):
    """A row that passes --check-table and fails when it runs (its folder holds a damaged
    params.json: the shear cell stops with exit status 2 before any simulation)."""
    (tmp_path / "runs" / "broken").mkdir(parents=True)
    (tmp_path / "runs" / "broken" / "params.json").write_text("not json\n")
    table = tmp_path / "one_bad_row.table"
    table.write_text("description inertia_number out_dir run_id\n"
                     f"broken 0.05 '{tmp_path / 'runs'}' 'broken'\n")
    proc = make_batch(tmp_path, table)
    assert proc.returncode != 0
    assert "1 of 1 rows" in proc.stderr and "line 2 (broken): exit status 2" in proc.stderr
    assert "runs/logs/one_bad_row.broken.log" in proc.stderr
    assert "params.json is not valid JSON" in (tmp_path / "runs/logs/one_bad_row.broken.log").read_text()
    assert (tmp_path / "runs" / "broken" / "params.json").read_text() == "not json\n"


@needs_batch
def test_batch_with_an_invalid_row_stops_before_yade_batch(tmp_path):
    table = tmp_path / "invalid.table"
    table.write_text("description inertia_number saturation\nwet 0.05 1.5\n")
    proc = make_batch(tmp_path, table)
    assert proc.returncode != 0
    assert "line 2" in proc.stderr and "1.5" in proc.stderr
    assert not (tmp_path / "runs").exists()


# --- the table commands' line lists (yade-batch's format) ---------------------------------------
@pytest.mark.parametrize("lines", ["5-3", "x", "2,", "3--4", "3-", "0", "0-2"])
@pytest.mark.parametrize("command", [
    ("yade_scripts.campaign", "yade_scripts.campaign", "yade_scripts/tables/fig12.table"),
    ("yade_scripts.column_collapse", "column_collapse", "--check-table",
     "yade_scripts/collapse/collapse_dem.table"),
])
def test_a_bad_line_list_is_refused_naming_it(tmp_path, command, lines):
    module, label, *args = command
    proc = cli(module, *(str(ROOT / a) if a.endswith(".table") else a for a in args),
               "--lines", lines, cwd=tmp_path)
    assert_refused(proc, f"{lines!r}", f"{label}: error: ")
    assert files_under(tmp_path) == []


@pytest.mark.parametrize("args, named", [
    (["--check-table", "yade_scripts/collapse/collapse_dem.table", "--lines", "10,99"],
     "line(s) 99 of"),
    (["--check-table", "yade_scripts/collapse/collapse_dem.table", "--lines", "1-3"],
     "line(s) 1, 2, 3 of"),  # the comments and the heading
    (["--lines", "10"], "--lines selects the lines of --check-table"),
])
def test_a_line_list_that_selects_no_row_or_no_table_is_refused(tmp_path, args, named):
    args = [str(ROOT / a) if a.endswith(".table") else a for a in args]
    proc = cli("yade_scripts.column_collapse", *args, cwd=tmp_path)
    assert_refused(proc, named, "column_collapse: error: ")
    assert files_under(tmp_path) == []


def test_a_line_list_names_its_lines():
    from base.cli import batch_lines
    assert batch_lines("2,3-5,8") == [2, 3, 4, 5, 8]
    assert batch_lines("7") == [7]
