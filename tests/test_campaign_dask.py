"""The Dask campaign runner (``yade_scripts.campaign``): a table's rows as Dask tasks.

- A real scheduler and two single-threaded workers on localhost (``dask scheduler``, ``dask
  worker`` subprocesses); one worker is killed (SIGKILL) while it runs a row: every row
  finishes, every run folder passes the integrity check, no window repeats, the killed row
  resumed from its checkpoint, its child died with its worker, and no row ever had two live
  processes at once (a watcher samples /proc every 50 ms).
- The embedded LocalCluster on a one-row table whose folder is locked by a live process: the row
  waits, is not counted as done, and runs once the lock is freed; a second call skips it.
- A bad row stops everything before anything starts; each row's command line rebuilds its row.
"""
import gzip
import json
import os
import re
import shutil
import signal
import subprocess
import threading
import time
from pathlib import Path

import pandas as pd
import pytest

from base.run_folder import check_integrity
from base.run_params import RunParams, RunParamsError, read_table
from tests.conftest import ROOT

pytest.importorskip("distributed")
PYTHON = "/usr/bin/python3"
ENV = dict({k: v for k, v in os.environ.items() if k != "YADE_PREFIX"}, PYTHONPATH=str(ROOT),
           OMP_NUM_THREADS="1")  # no compiled wet law: the plugin's rows cannot run
QUICK = "case inertia_number strain_limit min_strain"  # Table 2 case 1, dry: a few seconds a row


def quick_table(path: Path, seeds, strain: float = 3.0) -> Path:
    path.write_text("# quick rows of the campaign tests\n"
                    f"description {QUICK} seed run_id\n"
                    + "".join(f"seed{s} 1 0.05 {strain} {strain} {s} 'r{s}'\n" for s in seeds))
    return path


def campaign(*args, cwd, **kwargs):
    return subprocess.Popen([PYTHON, "-m", "yade_scripts.campaign", *map(str, args)], cwd=cwd,
                            env=ENV, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            **kwargs)


def proc_state(pid: int) -> str | None:
    """The state letter of a process (Z: a zombie, it runs nothing), None if it is gone."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except (FileNotFoundError, ProcessLookupError, IndexError):
        return None


def parent(pid: int) -> int:
    return int(Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[1])


class ChildWatcher(threading.Thread):
    """Samples /proc every 50 ms: the live shear_cell processes writing under ``out_dir``, by
    run id (their --run-id), leaving out their own forks."""

    def __init__(self, out_dir: Path):
        super().__init__(daemon=True)
        self.out_dir = str(out_dir).encode()
        self.samples = []
        self.halt = threading.Event()

    def live(self) -> dict:
        found = {}
        for entry in os.listdir("/proc"):
            if not entry.isdigit():
                continue
            try:
                cmd = Path(f"/proc/{entry}/cmdline").read_bytes().split(b"\0")
            except OSError:
                continue
            if b"yade_scripts.shear_cell" not in cmd or self.out_dir not in cmd or b"--run-id" not in cmd:
                continue
            if proc_state(int(entry)) in (None, "Z"):
                continue
            run_id = cmd[cmd.index(b"--run-id") + 1].decode()
            found.setdefault(run_id, set()).add(int(entry))
        # a run's own short-lived forks (git for the provenance, before exec) are not second runs
        for run_id, pids in found.items():
            forks = set()
            for pid in pids:
                try:
                    if parent(pid) in pids:
                        forks.add(pid)
                except (FileNotFoundError, ProcessLookupError, ValueError, IndexError):
                    forks.add(pid)  # gone already
            pids -= forks
        return {run_id: pids for run_id, pids in found.items() if pids}

    def run(self):
        while not self.halt.is_set():
            self.samples.append((time.time(), self.live()))
            time.sleep(0.05)

    def stop(self):
        self.halt.set()
        self.join()

    def most_at_once(self) -> dict:
        most = {}
        for _, live in self.samples:
            for run_id, pids in live.items():
                most[run_id] = max(most.get(run_id, 0), len(pids))
        return most

    def pids(self, run_id) -> set:
        return set().union(*(live.get(run_id, set()) for _, live in self.samples))


def whole_gzip(path: Path) -> bool:
    """A gzip file written to its end (an empty file reads as an empty gzip: not whole)."""
    try:
        size = 0
        with gzip.open(path) as fh:
            while chunk := fh.read(1 << 20):
                size += len(chunk)
        return size > 0
    except (OSError, EOFError):  # absent, or being written
        return False


def attempts(log: Path) -> list[tuple[int, float]]:
    """(attempt, start time) of each child a task started, from the row's log."""
    return [(int(n), float(t)) for n, t in
            re.findall(r"^campaign: attempt (\d+) of \S+ started \S+ \(t=([\d.]+)\)",
                       log.read_text(), flags=re.M)]


def assert_runs_finished_and_intact(out: Path, run_ids, strain: float):
    for run_id in run_ids:
        folder = out / run_id
        assert (folder / "summary.json").exists(), run_id
        check_integrity(folder)  # raises naming a damaged file
        series = pd.read_csv(folder / "timeseries.csv")
        window = json.loads((folder / "params.json").read_text())["window_steps"]
        assert series.step.is_unique, run_id
        assert (series.step == window * (series.index + 1)).all(), run_id  # no window lost or doubled
        assert series.strain.iloc[-1] == pytest.approx(strain, abs=0.05), run_id
        assert not (folder / "lock").exists() and not (folder / "checkpoint.yade.gz").exists()


@pytest.fixture
def dask_cluster(tmp_path):
    """A scheduler and two single-threaded workers (each under its nanny, which restarts it if it
    dies), subprocesses on localhost in sessions of their own, ended at the end; the workers run
    without the project on PYTHONPATH, in another folder, as on a cluster node."""
    started = []
    sched_file = tmp_path / "sched.json"
    env = dict(ENV, DASK_DISTRIBUTED__SCHEDULER__WORKER_SATURATION="1.0")
    logs = tmp_path / "dask_logs"
    logs.mkdir()

    def start(name, *args, environ):
        with open(logs / f"{name}.log", "w") as fh:
            proc = subprocess.Popen(["dask", *args], cwd=tmp_path, env=environ, stdout=fh,
                                    stderr=subprocess.STDOUT, start_new_session=True)
        started.append(proc)
        return proc

    dask = shutil.which("dask")
    if dask is None:
        pytest.skip("the dask command is not installed")
    start("scheduler", "scheduler", "--host", "127.0.0.1", "--port", "0", "--dashboard-address",
          ":0", "--scheduler-file", str(sched_file), environ=env)
    worker_env = {k: v for k, v in env.items() if k != "PYTHONPATH"}
    workers = [start(f"worker{i}", "worker", "--scheduler-file", str(sched_file), "--nthreads", "1",
                     "--nworkers", "1", "--dashboard-address", ":0",
                     "--local-directory", str(tmp_path / f"w{i}"), "--name", f"w{i}",
                     environ=worker_env)
               for i in range(2)]
    deadline = time.time() + 60
    from distributed import Client
    while not sched_file.exists():
        assert time.time() < deadline, (logs / "scheduler.log").read_text()
        time.sleep(0.2)
    with Client(scheduler_file=str(sched_file), timeout=30) as client:
        client.wait_for_workers(2, timeout=60)
    try:
        yield sched_file, workers
    finally:
        for proc in started:
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGTERM)
        for proc in started:
            try:
                proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()


def test_a_lost_worker_moves_its_row_to_another_worker_where_it_resumes(tmp_path, dask_cluster):
    sched_file, workers = dask_cluster
    out = tmp_path / "runs"
    seeds, strain = (1, 2, 3, 4), 3.0
    table = quick_table(tmp_path / "four.table", seeds, strain)
    run_ids = [f"r{s}" for s in seeds]
    watcher = ChildWatcher(out)
    watcher.start()
    start = time.time()
    proc = campaign(table, "--scheduler-file", sched_file, "--out-dir", out, "--lock-poll-s", 1,
                    "--progress-s", 5, cwd=tmp_path)
    try:
        # the first row with a whole checkpoint whose child still runs: kill its worker (the
        # runner writes its checkpoint in place: a kill while it writes one damages it)
        victim = child = None
        while victim is None:
            assert proc.poll() is None and time.time() - start < 90, proc.communicate()
            for run_id in run_ids:
                folder = out / run_id
                if whole_gzip(folder / "checkpoint.yade.gz") and (folder / "lock").exists():
                    try:
                        child = int((folder / "lock").read_text())
                    except (ValueError, FileNotFoundError):
                        continue
                    victim = run_id
                    break
            time.sleep(0.05)
        worker_pid = parent(child)  # the worker process, under its nanny (the dask worker command)
        assert parent(worker_pid) in {w.pid for w in workers}, "the child is not a worker's"
        os.kill(worker_pid, signal.SIGKILL)
        killed_at = time.time()
        while proc_state(child) not in (None, "Z"):  # it dies with its worker: no orphan
            assert time.time() - killed_at < 5, f"child {child} of the killed worker still runs"
            time.sleep(0.05)
        stdout, stderr = proc.communicate(timeout=180)
    finally:
        if proc.poll() is None:
            proc.kill()
        watcher.stop()
    assert proc.returncode == 0, (victim, stdout, stderr)
    assert f"all {len(seeds)} rows of {table} ran" in stdout
    assert_runs_finished_and_intact(out, run_ids, strain)
    # the killed row: started again after the kill, resumed from its checkpoint
    log = out / "logs" / f"four.{victim}.log"
    text = log.read_text()
    why = f"killed {victim}\nstdout:\n{stdout}\nstderr:\n{stderr[-3000:]}\nits log:\n{text}"
    assert "resumed at strain" in text, why
    starts = [t > killed_at for _, t in attempts(log)]
    assert len(starts) >= 2 and starts == [False] + [True] * (len(starts) - 1), why
    assert re.search(rf"{victim}: attempt [2-9] started", stdout), why
    # never two live processes for one row; the killed row had two, one after the other
    most = watcher.most_at_once()
    assert watcher.samples and set(most) == set(run_ids), (most, why)
    assert max(most.values()) == 1, (most, why)
    assert child in watcher.pids(victim) and len(watcher.pids(victim)) >= 2, why
    others = {r: len(attempts(out / "logs" / f"four.{r}.log")) for r in run_ids if r != victim}
    assert set(others.values()) == {1}, (others, why)
    print(stdout, f"campaign with a lost worker: {time.time() - start:.0f} s; killed {victim}")


def test_a_locked_row_waits_and_runs_once_the_lock_is_freed(tmp_path):
    """The embedded LocalCluster (one worker): the row's folder is locked by a live process, so
    the task waits (no child, not done); freed, the row runs; a second call skips it."""
    out = tmp_path / "runs"
    table = quick_table(tmp_path / "one.table", [5], strain=1.5)
    (out / "r5").mkdir(parents=True)
    holder = subprocess.Popen(["sleep", "300"])
    (out / "r5" / "lock").write_text(str(holder.pid))
    watcher = ChildWatcher(out)
    watcher.start()
    proc = campaign(table, "--workers", 1, "--out-dir", out, "--lock-poll-s", 0.5,
                    "--progress-s", 1, cwd=tmp_path)
    lines = []
    reader = threading.Thread(target=lambda: lines.extend(proc.stdout), daemon=True)
    reader.start()
    try:
        log = out / "logs" / "one.r5.log"
        deadline = time.time() + 90
        # the task waits: its log says so, then a progress line counts the row as waiting
        while not any("1 waiting for a lock" in line for line in lines):
            assert proc.poll() is None and time.time() < deadline, (lines, proc.stderr.read())
            time.sleep(0.1)
        assert "is held by pid" in log.read_text()
        assert proc.poll() is None  # still waiting: a locked row is not done
        assert not (out / "r5" / "summary.json").exists() and not watcher.pids("r5")
        holder.kill()
        holder.wait()
        proc.wait(timeout=120)
        reader.join(timeout=10)
        stdout, stderr = "".join(lines), proc.stderr.read()
    finally:
        if proc.poll() is None:
            proc.kill()
        if holder.poll() is None:
            holder.kill()
        watcher.stop()
    assert proc.returncode == 0, (stdout, stderr)
    assert f"r5: its folder is locked by pid {holder.pid}" in stdout
    assert "0 of 1 rows done, 0 running, 1 waiting for a lock, 0 left; " in stdout
    assert "embedded LocalCluster" in stdout and "dashboard http://" in stdout
    assert re.search(r"\d+ of 1 rows done, \d+ running, \d+ left; ", stdout)
    assert_runs_finished_and_intact(out, ["r5"], 1.5)
    assert len(attempts(log)) == 1 and watcher.most_at_once() == {"r5": 1}
    again = campaign(table, "--workers", 1, "--out-dir", out, cwd=tmp_path)
    stdout, _ = again.communicate(timeout=60)
    assert again.returncode == 0 and "1 done already (skipped), 0 to run" in stdout
    assert len(attempts(log)) == 1


@pytest.mark.parametrize("column, values, named", [
    ("saturation", ("0.0", "1.5"), "1.5"),
    ("saturation wet_law", ("0.0 'engines'", "0.1 'plugin'"), "needs YADE_PREFIX"),  # ENV has none
])
def test_a_bad_row_stops_the_campaign_before_anything_starts(column, values, named, tmp_path):
    table = tmp_path / "bad.table"
    table.write_text(f"description {QUICK} {column}\n"
                     f"ok 1 0.05 1.5 1.5 {values[0]}\nbad 1 0.05 1.5 1.5 {values[1]}\n")
    proc = campaign(table, "--out-dir", tmp_path / "runs", cwd=tmp_path)
    stdout, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 2 and stdout == ""
    assert stderr.strip().count("\n") == 0 and "line 3" in stderr and named in stderr, stderr
    assert not (tmp_path / "runs").exists()


def test_a_row_that_fails_is_named_with_its_exit_status_and_log(tmp_path):
    out = tmp_path / "runs"
    (out / "broken").mkdir(parents=True)
    (out / "broken" / "params.json").write_text("not json\n")
    table = tmp_path / "two.table"
    table.write_text(f"description {QUICK} run_id\nbroken 1 0.05 1.5 1.5 'broken'\n")
    proc = campaign(table, "--workers", 1, "--out-dir", out, cwd=tmp_path)
    stdout, stderr = proc.communicate(timeout=120)
    assert proc.returncode == 1, (stdout, stderr)
    log = out / "logs" / "two.broken.log"
    assert f"1 of 1 rows of {table} failed" in stderr
    assert f"line 2 (broken): exit status 2, log {log}" in stderr
    assert "params.json is not valid JSON" in log.read_text()


def test_each_row_command_line_rebuilds_its_row():
    from yade_scripts.campaign import command_args
    from yade_scripts.shear_cell import parse_cli
    checked = 0
    for table in sorted((ROOT / "yade_scripts" / "tables").glob("*.table")):
        try:
            rows = read_table(table)
        except RunParamsError:  # a table of another script (not a shear_cell table)
            continue
        checked += 1
        for row in rows:
            row = RunParams.from_mapping({**row.to_dict(), "out_dir": "/shared/runs"})
            values = parse_cli(command_args(row))
            for name in ("quiet", "verbose", "check_table", "lines"):
                values.pop(name)
            assert RunParams.from_mapping(values) == row, table
    assert checked >= 10
