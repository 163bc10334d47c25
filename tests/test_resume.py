"""Fault injection on a run: kill -9 after a checkpoint, resume, and damaged run folders.

A run killed after its checkpoint has written windows past it; the resumed run must drop them and
write each window once, as an uninterrupted run of the same seed does up to the checkpoint (the
dynamics after a resume may part from it: YADE's saved scene is not bit-identical in every
engine state). A damaged folder must stop the resume with one line and exit status 2.
"""
import os
import shutil
import signal
import subprocess
import sys
import time

import numpy as np
import pandas as pd
import pytest

from base import run_folder
from base.run_folder import CHECKPOINT, PARAMS, SERIES, RunFolderError
from tests.conftest import ROOT, require_yade

require_yade()

ARGS = ["--case", "1", "--inertia-number", "0.05", "--strain-limit", "4", "--min-strain", "4",
        "--quiet"]
ENV = {**os.environ, "PYTHONPATH": str(ROOT), "OMP_NUM_THREADS": "1"}


def shear_cell(out_dir, run_id, wait=True):
    cmd = [sys.executable, "-m", "yade_scripts.shear_cell", *ARGS, "--out-dir", str(out_dir),
           "--run-id", run_id]
    if wait:
        return subprocess.run(cmd, env=ENV, capture_output=True, text=True, timeout=300)
    return subprocess.Popen(cmd, env=ENV, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def kill_after_checkpoint(out_dir, run_id):
    """Start a run, kill -9 it once it has written a window past its first checkpoint."""
    proc = shear_cell(out_dir, run_id, wait=False)
    folder = out_dir / run_id
    deadline = time.time() + 240
    while time.time() < deadline and proc.poll() is None:
        if (folder / CHECKPOINT).exists() and len(pd.read_csv(folder / SERIES)) > 11:
            break
        time.sleep(0.05)
    assert proc.poll() is None, "the run ended before it could be killed"
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    return folder


@pytest.fixture(scope="module")
def killed_and_resumed(tmp_path_factory):
    out = tmp_path_factory.mktemp("resume")
    folder = kill_after_checkpoint(out, "killed")
    rows_before = pd.read_csv(folder / SERIES)
    finished = shear_cell(out, "killed")
    assert finished.returncode == 0, finished.stderr
    reference = shear_cell(out, "uninterrupted")
    assert reference.returncode == 0, reference.stderr
    return folder, rows_before, out / "uninterrupted"


def test_a_resumed_run_writes_each_window_once(killed_and_resumed):
    folder, rows_before, _ = killed_and_resumed
    series = pd.read_csv(folder / SERIES)
    window = run_folder.read_json(folder / PARAMS)["window_steps"]
    assert len(rows_before) > 11  # the killed process had written past its checkpoint
    assert series.step.is_unique
    assert (np.diff(series.step) == window).all()
    run_folder.check_integrity(folder)  # the summary follows from the series


def test_a_resumed_run_repeats_the_uninterrupted_one_up_to_the_checkpoint(killed_and_resumed):
    folder, _, reference = killed_and_resumed
    a, b = pd.read_csv(folder / SERIES), pd.read_csv(reference / SERIES)
    window = run_folder.read_json(folder / PARAMS)["window_steps"]
    checkpoint_step = 10 * window  # the first checkpoint: ten windows
    before = a.step <= checkpoint_step  # with the window that ends at the checkpoint's step
    pd.testing.assert_frame_equal(a[before].reset_index(drop=True),
                                  b[b.step <= checkpoint_step].reset_index(drop=True))


@pytest.fixture(scope="module")
def killed_folder(tmp_path_factory):
    """A run folder killed after its first checkpoint (a template the tests copy)."""
    return kill_after_checkpoint(tmp_path_factory.mktemp("killed"), "damaged")


def resume_damaged(killed_folder, tmp_path, damage):
    """Resume a copy of the killed folder after ``damage(folder)``."""
    folder = tmp_path / killed_folder.name
    shutil.copytree(killed_folder, folder)
    damage(folder)
    return shear_cell(tmp_path, "damaged")


@pytest.mark.parametrize("damage, named", [
    (lambda f: (f / SERIES).unlink(), SERIES),
    (lambda f: (f / SERIES).write_text((f / SERIES).read_text().splitlines()[0] + "\n"), SERIES),
    (lambda f: (f / PARAMS).unlink(), PARAMS),
    (lambda f: (f / PARAMS).write_text("{not json"), PARAMS),
    (lambda f: (f / CHECKPOINT).write_bytes((f / CHECKPOINT).read_bytes()[:1000]), CHECKPOINT),
], ids=["series deleted", "series truncated", "params deleted", "params garbage",
        "checkpoint truncated"])
def test_a_damaged_folder_stops_the_resume_with_one_line(killed_folder, tmp_path, damage, named):
    result = resume_damaged(killed_folder, tmp_path, damage)
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and named in lines[0] and "Traceback" not in result.stderr
    assert not (tmp_path / "damaged" / "summary.json").exists()


def test_integrity_check_names_a_repeated_step(tmp_path, killed_and_resumed):
    folder, _, _ = killed_and_resumed
    copy = tmp_path / folder.name
    copy.mkdir()
    for name in (PARAMS, SERIES, "summary.json"):
        (copy / name).write_bytes((folder / name).read_bytes())
    series = pd.read_csv(copy / SERIES)
    pd.concat([series.iloc[:5], series.iloc[4:]]).to_csv(copy / SERIES, index=False)
    with pytest.raises(RunFolderError, match=f"step {series.step.iloc[4]} .* repeats"):
        run_folder.check_integrity(copy)
