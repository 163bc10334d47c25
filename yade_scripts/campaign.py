"""Run the rows of a yade-batch table as Dask tasks, on this machine or on a cluster.

    /usr/bin/python3 -m yade_scripts.campaign TABLE [--lines 5-8] [--workers 2]
        [--scheduler tcp://host:8786 | --scheduler-file FILE] [--out-dir DIR] [--log-dir DIR]
    make batch TABLE=yade_scripts/tables/<name>.table [LINES=5-8] [JOBS=2]
        [SCHEDULER=tcp://host:8786 | SCHEDULER_FILE=sched.json]

Every row of the table is validated first (``base.run_params.read_table``), and each selected row
not done yet checked runnable on this machine (``base.run_folder.check_runnable_unless_done``: the
compiled wet law present): a bad row stops the command with one line naming it and exit status 2,
and nothing starts. A row whose run folder
holds a ``summary.json`` is done and skipped. Each other row is one Dask task; rows with equal
parameters share one run folder and are one task. The task runs the row in a process of its own,
``python -m yade_scripts.shear_cell --<param> <value> ...`` (YADE has one scene per process),
with its stdout and stderr appended to ``<log dir>/<table stem>.<run id>.log`` (``runs/logs``),
between a start line and an end line of the attempt.

- Without ``--scheduler`` or ``--scheduler-file``, the command starts an embedded
  ``distributed.LocalCluster`` of ``--workers`` single-threaded worker processes on this machine
  and stops it at the end.
- The task's key is the run id (``shear_cell-<run id>``, ``@<out dir>`` added for a folder of run
  folders other than the project's ``runs/``) and the task is pure with respect to its row: when
  a worker is lost, the scheduler runs the task again on another worker, where the run resumes
  from its last checkpoint (``yade_scripts.runner``). After
  ``distributed.scheduler.allowed-failures`` (3) lost workers the row is reported as failed.
- The child process is killed (SIGKILL, Linux ``prctl(PR_SET_PDEATHSIG)``) when its worker dies,
  so a lost worker leaves no orphan that holds the run's lock and keeps running.
- A row whose folder is locked by a live process (another campaign, a ``yade-batch`` job, a
  command line run) is not counted as done and never run twice at once: the task waits
  (``--lock-poll-s``) and tries again until the lock is free, or reports the row after
  ``--lock-wait-s`` (0: wait as long as it takes).
- Progress lines: rows done, running and left, an estimate of the time left (from the wall times
  of the table's finished rows of the same size and wetness, over the worker threads), the
  dashboard address (its ``/status`` page needs bokeh, which Debian 12 does not package; the
  scheduler's ``/info/main/workers.html`` works without).
- The exit status is 1 if a row failed (its child's exit status was non-zero, or its worker died
  too often, or its lock stayed held), naming each such row, its exit status and its log; 0 if
  every row ran or was done (a row paused by its ``max_wall_time_s`` is listed, not failed).

File-system assumption: the project checkout (the ``yade_scripts`` package, the tables, the
materials), the folder of the run folders (``runs/`` or ``--out-dir``) and the log folder are
visible to every worker at the same absolute paths as on the machine that runs this command, as
on a cluster file system; the child runs in this command's working directory with this
command's Python (``/usr/bin/python3``). The run lock (``base.run_folder.run_lock``) records a
process id and tells a live holder by that id on the host that reads it: on a cluster, a lock
left by a node that died is taken over by a worker of another node (correct), but a run whose
node is cut off from the scheduler while it still runs could be taken over too; a worker whose
lock holder's pid happens to be in use on its own host waits for it. The runner writes its
checkpoint in place: a worker killed while its run writes one leaves a damaged checkpoint, and
the retried row fails with a message to delete it.

On SLURM: start a scheduler and the workers inside an allocation, then this command anywhere
that sees the scheduler file (documented, not tested):

    dask scheduler --scheduler-file $HOME/sched.json &
    srun dask worker --scheduler-file $HOME/sched.json --nthreads 1 --nworkers 1 &
    /usr/bin/python3 -m yade_scripts.campaign yade_scripts/tables/<name>.table \\
        --scheduler-file $HOME/sched.json

Set ``DASK_DISTRIBUTED__SCHEDULER__WORKER_SATURATION=1.0`` where the scheduler starts, so that a
worker holds one row at a time (the embedded cluster sets it).
"""
from __future__ import annotations

import argparse
import os
import signal
import sys
import time
from dataclasses import replace
from pathlib import Path
from statistics import median

from base.cli import OneLineParser, batch_lines, selected_lines
from base import run_folder
from base.run_params import DEFAULTS, RunParams, RunParamsError, read_table
from base.saturation import S_CRIT

ROOT = Path(__file__).resolve().parent.parent
LOCKED_LINE = "being run by another process, skipped"
"""What ``runner.run`` prints (``run_lifecycle.run_in_folder``) when the run's folder is locked by
a live process."""
PAUSED_LINE = "wall-time limit reached"
"""What ``runner.run`` prints when a run pauses at its ``max_wall_time_s``."""
ATTEMPT = "campaign: attempt "
"""Start of the lines a task writes into a row's log before and after each child process."""
EVENT_TOPIC = "campaign"
PR_SET_PDEATHSIG = 1


# --- the task (runs on a worker; standard library only: it is pickled by value) ----------------
def _die_with_parent(prctl, parent_pid: int, nice: int) -> None:
    """preexec_fn of the child: SIGKILL when the worker thread that started it dies."""
    import os
    import signal
    if prctl is not None and prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0) != 0:
        os._exit(125)
    if os.getppid() != parent_pid:  # the worker died before prctl took effect
        os._exit(125)
    if nice:
        os.nice(nice)


def _lock_holder(lock) -> str | None:
    """The lock's holder (its pid) if the lock file exists and names a live process here, or
    cannot be read (being written); None when there is no lock or its holder is dead."""
    import os
    try:
        text = lock.read_text().strip()
    except FileNotFoundError:
        return None
    try:
        os.kill(int(text), 0)
    except ProcessLookupError:
        return None
    except (ValueError, PermissionError):
        return text or "(empty lock file)"
    return text


def _event(**msg) -> None:
    try:
        from distributed import get_worker
        get_worker().log_event(EVENT_TOPIC, msg)
    except Exception:  # not in a worker (called directly), or the worker is closing
        pass


def _exit_text(returncode: int) -> str:
    return (f"killed by signal {-returncode}" if returncode < 0
            else f"exit status {returncode}")


def _attempt(spec: dict) -> dict:
    """Run the row's child process once; return its outcome."""
    import ctypes
    import datetime
    import os
    import socket
    import subprocess
    import time
    from functools import partial
    from pathlib import Path

    log, run_dir = Path(spec["log"]), Path(spec["run_dir"])
    host = socket.gethostname()
    try:
        from distributed import get_worker
        worker = get_worker().address
    except Exception:
        worker = "none"
    import re
    earlier = log.read_text(errors="replace") if log.exists() else ""
    number = 1 + len(re.findall(rf"^{ATTEMPT}\d+ of \S+ started ", earlier, flags=re.M))
    try:
        prctl = ctypes.CDLL("libc.so.6", use_errno=True).prctl
    except (OSError, AttributeError):  # not Linux: no parent-death signal
        prctl = None
    env = {k: v for k, v in os.environ.items() if k != "YADE_BATCH"}
    env.update(spec["env"])
    command = [spec["python"], "-m", "yade_scripts.shear_cell", *spec["args"]]

    def stamp(t):
        return datetime.datetime.fromtimestamp(t).isoformat(timespec="seconds")

    with open(log, "ab") as fh:
        start = time.time()
        fh.write(f"{ATTEMPT}{number} of {spec['run_id']} started {stamp(start)} (t={start:.3f}) "
                 f"on {host}, worker {worker}, pid {os.getpid()}: {' '.join(command)}\n".encode())
        fh.flush()
        offset = fh.tell()
        proc = subprocess.Popen(command, cwd=spec["cwd"], env=env, stdin=subprocess.DEVNULL,
                                stdout=fh, stderr=subprocess.STDOUT,
                                preexec_fn=partial(_die_with_parent, prctl, os.getpid(),
                                                   spec["nice"]))
        _event(run_id=spec["run_id"], what="started", attempt=number, host=host, worker=worker,
               pid=proc.pid, time=start)
        returncode = proc.wait()
        end = time.time()
        fh.write(f"{ATTEMPT}{number} of {spec['run_id']} ended {stamp(end)} (t={end:.3f}), "
                 f"child pid {proc.pid}, {_exit_text(returncode)}, {end - start:.1f} s\n".encode())
    with open(log, "rb") as fh:
        fh.seek(offset)
        output = fh.read().decode(errors="replace")
    outcome = {"run_id": spec["run_id"], "log": str(log), "host": host, "worker": worker,
               "attempt": number, "returncode": returncode, "wall_s": end - start}
    if returncode != 0:
        return {**outcome, "status": "failed"}
    if LOCKED_LINE in output:
        return {**outcome, "status": "locked", "holder": _lock_holder(run_dir / "lock") or "?"}
    if (run_dir / "summary.json").exists():
        return {**outcome, "status": "done"}
    if PAUSED_LINE in output:
        return {**outcome, "status": "paused"}
    return {**outcome, "status": "failed", "why": "exit status 0 but no summary.json"}


def run_row(spec: dict) -> dict:
    """The Dask task of one row: run it in a child process until it is done, has failed, or
    its lock has been held by another live process for ``lock_wait_s`` (0: no limit).

    Returns a dict with ``status`` (``done``, ``failed``, ``paused``, ``locked``), the child's
    ``returncode``, the ``log`` path and the ``attempt`` number (counted in the log)."""
    import time
    from pathlib import Path

    run_dir, log = Path(spec["run_dir"]), Path(spec["log"])
    log.parent.mkdir(parents=True, exist_ok=True)
    waited, noted = 0.0, None
    while True:
        if (run_dir / "summary.json").exists():
            return {"run_id": spec["run_id"], "status": "done", "log": str(log), "ran": False}
        holder = _lock_holder(run_dir / "lock")
        if holder is None:
            outcome = _attempt(spec)
            if outcome["status"] != "locked":
                return outcome
            holder = outcome["holder"]
        if spec["lock_wait_s"] > 0 and waited >= spec["lock_wait_s"]:
            return {"run_id": spec["run_id"], "status": "locked", "holder": holder,
                    "log": str(log), "waited_s": waited}
        if holder != noted:
            with open(log, "a") as fh:
                fh.write(f"campaign: {run_dir}/lock is held by pid {holder} (another process "
                         f"runs this row); trying again every {spec['lock_poll_s']:g} s\n")
            _event(run_id=spec["run_id"], what="waiting", holder=holder, time=time.time())
            noted = holder
        time.sleep(spec["lock_poll_s"])
        waited += spec["lock_poll_s"]


# --- the rows -------------------------------------------------------------------------------------
class Row:
    """One task: a run folder and the table lines that name it."""

    def __init__(self, params: RunParams, line: int, description: str):
        self.params, self.lines, self.descriptions = params, [line], [description]
        self.run_dir = run_folder.folder_of(params)

    @property
    def run_id(self) -> str:
        return self.params.identifier()

    @property
    def label(self) -> str:
        return ", ".join(f"line {n} ({d})" for n, d in zip(self.lines, self.descriptions))

    def done(self) -> bool:
        return run_folder.is_done(self.params)

    def cost_key(self) -> tuple:
        p = self.params
        wet = "dry" if p.saturation == 0 else ("pendular" if p.saturation < S_CRIT else "saturated")
        shape = (p.case, p.n_z) if p.cell == "walls" else (p.n_grains,)
        return (p.cell, *shape, wet)


def table_rows(table: Path, lines: list[int] | None,
               out_dir: Path | None) -> tuple[list[Row], list[int]]:
    """The selected rows of a table, validated, one ``Row`` per run folder; and the selected
    lines that hold no row. Run folders are absolute (a relative ``out_dir`` is taken from the
    working directory, as a run started there takes it)."""
    params = read_table(table)  # raises naming the first bad row
    numbered = [(n, ln.split("#")[0].split()) for n, ln in
                enumerate(Path(table).read_text().splitlines(), start=1)]
    numbered = [(n, cols) for n, cols in numbered if cols]
    heading = numbered[0][1]
    described = "description" in heading
    data = [(n, (cols, p)) for (n, cols), p in zip(numbered[1:], params)]
    chosen, missing = selected_lines(data, lines)
    rows: dict[Path, Row] = {}
    for n, (cols, p) in chosen:
        folder = Path(out_dir) if out_dir else Path(p.out_dir)
        p = replace(p, out_dir=str(folder.resolve()))
        try:
            run_folder.check_runnable_unless_done(p)  # here, before any row starts (a worker checks again)
        except RunParamsError as err:
            raise RunParamsError(f"table {table} line {n}: {err}") from None
        description = cols[heading.index("description")] if described else p.identifier()
        row = Row(p, n, description)
        if row.run_dir in rows:
            rows[row.run_dir].lines.append(n)
            rows[row.run_dir].descriptions.append(description)
        else:
            rows[row.run_dir] = row
    return list(rows.values()), missing


def command_args(p: RunParams) -> list[str]:
    """The shear_cell options of a row: each parameter off its default, and the output folder."""
    args = []
    for name, default in DEFAULTS.items():
        value = getattr(p, name)
        if name == "out_dir":
            args += ["--out-dir", str(value)]
        elif name == "gravity":
            args += [] if value else ["--no-gravity"]
        elif value != default:
            args += ["--" + name.replace("_", "-"),
                     repr(float(value)) if isinstance(value, float) else str(value)]
    return args


def task_key(row: Row) -> str:
    default_runs = (ROOT / "runs").resolve()
    suffix = "" if Path(row.params.out_dir) == default_runs else f"@{row.params.out_dir}"
    return f"shear_cell-{row.run_id}{suffix}"


def task_spec(row: Row, table: Path, log_dir: Path, args) -> dict:
    return {"run_id": row.run_id, "run_dir": str(row.run_dir),
            "log": str(log_dir / f"{Path(table).stem}.{row.run_id}.log"),
            "args": command_args(row.params), "python": sys.executable, "cwd": os.getcwd(),
            "env": {"PYTHONPATH": os.pathsep.join(filter(None, [str(ROOT),
                                                                os.environ.get("PYTHONPATH")])),
                    "PYTHONUNBUFFERED": "1",
                    "OMP_NUM_THREADS": os.environ.get("OMP_NUM_THREADS", "1")},
            "nice": args.nice, "lock_poll_s": args.lock_poll_s, "lock_wait_s": args.lock_wait_s}


# --- the client ---------------------------------------------------------------------------------
def parse_cli(argv) -> argparse.Namespace:
    p = OneLineParser(prog="yade_scripts.campaign",
                      formatter_class=argparse.ArgumentDefaultsHelpFormatter,
                      description="Run the rows of a yade-batch table as Dask tasks (one child "
                                  "process per row); rows done are skipped, interrupted rows "
                                  "resume from their checkpoints.")
    p.add_argument("table", type=Path, help="the yade-batch table")
    p.add_argument("--lines", type=batch_lines,
                   help="table lines to run, yade-batch's format 2,3-5,8 (default: every row)")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--scheduler", metavar="ADDRESS",
                       help="a running Dask scheduler, tcp://host:8786 (default: an embedded "
                            "LocalCluster on this machine)")
    where.add_argument("--scheduler-file", type=Path, metavar="FILE",
                       help="the scheduler file of a running Dask scheduler")
    p.add_argument("--workers", type=int, default=2,
                   help="worker processes (one thread each) of the embedded LocalCluster")
    p.add_argument("--out-dir", type=Path,
                   help="folder of the run folders for every row (default: each row's out_dir)")
    p.add_argument("--log-dir", type=Path,
                   help="folder of the row logs (default: <out-dir>/logs, or runs/logs)")
    p.add_argument("--lock-poll-s", type=float, default=10.0,
                   help="seconds between two tries of a row whose folder is locked by a live "
                        "process")
    p.add_argument("--lock-wait-s", type=float, default=0.0,
                   help="report a row as failed once its lock has been held this long (0: wait)")
    p.add_argument("--progress-s", type=float, default=60.0,
                   help="seconds between two progress lines")
    p.add_argument("--nice", type=int, default=10, help="niceness of the row processes "
                                                         "(yade-batch's default)")
    p.add_argument("--dashboard-address", default=":8787",
                   help="dashboard of the embedded LocalCluster (needs bokeh)")
    args = p.parse_args(argv)
    if args.workers < 1:
        p.error(f"--workers {args.workers}: must be >= 1")
    for name in ("lock_poll_s", "progress_s"):
        if not getattr(args, name) > 0:
            p.error(f"--{name.replace('_', '-')} {getattr(args, name)}: must be > 0")
    if args.lock_wait_s < 0:
        p.error(f"--lock-wait-s {args.lock_wait_s}: must be >= 0")
    return args


def say(text: str, err: bool = False) -> None:
    print(f"campaign: {text}", file=sys.stderr if err else sys.stdout, flush=True)


def plural(n: int, word: str) -> str:
    return f"{n} {word}{'' if n == 1 else 's'}"


def duration(seconds: float) -> str:
    if seconds < 120:
        return f"{seconds:.0f} s"
    if seconds < 7200:
        return f"{seconds / 60:.0f} min"
    return f"{seconds / 3600:.1f} h"


def dashboard(client) -> str:
    try:
        info = client.scheduler_info()
        port = info.get("services", {}).get("dashboard")
        if port:
            host = info["address"].split("://")[-1].rsplit(":", 1)[0]
            link = f"http://{host}:{port}/status"
            try:
                import bokeh  # noqa: F401
            except ImportError:  # Debian 12 has no python3-bokeh: the scheduler's plain pages
                link += f" (no bokeh here: http://{host}:{port}/info/main/workers.html)"
            return link
    except Exception:
        pass
    return "none"


def worker_threads(client) -> int:
    try:
        return sum(w.get("nthreads", 1) for w in client.scheduler_info()["workers"].values())
    except Exception:
        return 0


class Progress:
    """Rows done, running, left, and the time left from the finished rows' wall times."""

    def __init__(self, rows: list[Row]):
        self.rows = rows
        self.walls: dict[Path, tuple[tuple, float]] = {}
        self.started: dict[str, float] = {}
        self.waiting: dict[str, str] = {}
        self.refresh()

    def refresh(self) -> None:
        import json
        for row in self.rows:
            if row.run_dir not in self.walls and row.done():
                try:
                    summary = json.loads((row.run_dir / "summary.json").read_text())
                    wall = float(summary["wall_time_s"])
                except (ValueError, KeyError, OSError, TypeError):
                    continue
                self.walls[row.run_dir] = (row.cost_key(), wall)

    def estimate(self, row: Row) -> float | None:
        same = [w for key, w in self.walls.values() if key == row.cost_key()]
        every = [w for _, w in self.walls.values()]
        return median(same) if same else (median(every) if every else None)

    def line(self, pending: list[Row], threads: int, link: str, failed: int = 0,
             processing: set | None = None) -> str:
        """``D of N rows done, R running[, W waiting for a lock], L left[, F failed]; ETA ...``:
        running rows have started a child and are on a worker (``processing``: the keys the
        scheduler has on workers, None if unknown), waiting ones are locked by another process."""
        self.refresh()
        done = sum(row.done() for row in self.rows)
        waiting = [row for row in pending if row.run_id in self.waiting]
        running = [row for row in pending if row.run_id in self.started and row not in waiting
                   and (processing is None or task_key(row) in processing)]
        left = max(len(self.rows) - done - len(running) - len(waiting) - failed, 0)
        text = f"{done} of {len(self.rows)} rows done, {len(running)} running"
        text += f", {len(waiting)} waiting for a lock" if waiting else ""
        text += f", {left} left" + (f", {failed} failed" if failed else "")
        total, unknown = 0.0, 0
        now = time.time()
        for row in pending:
            cost = self.estimate(row)
            if cost is None:
                unknown += 1
                continue
            since = now - self.started.get(row.run_id, now) if row in running else 0.0
            total += max(cost - since, 0.1 * cost)
        if not pending:
            eta = "none left"
        elif unknown == len(pending):
            eta = "ETA unknown until a row finishes"
        else:
            eta = f"ETA {duration(total / max(threads, 1))} on {plural(threads, 'worker thread')}"
            eta += f" (+{unknown} rows of unknown cost)" if unknown else ""
        return f"{text}; {eta}; dashboard {link}"


def start_client(args):
    """(client, cluster or None): connect to the scheduler, or start an embedded LocalCluster."""
    import cloudpickle
    import dask
    from distributed import Client, LocalCluster
    cloudpickle.register_pickle_by_value(sys.modules[__name__])  # workers need not import us
    if args.scheduler:
        return Client(args.scheduler), None
    if args.scheduler_file:
        return Client(scheduler_file=str(args.scheduler_file)), None
    # the workers' statistical profiler costs each of them 3 % of a core while it waits on its
    # YADE child (bench/bench_dask_idle.py, BENCHMARKS.md); nothing here reads its profiles
    dask.config.set({"distributed.scheduler.worker-saturation": 1.0,
                     "distributed.worker.profile.enabled": False})
    cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                           dashboard_address=args.dashboard_address)
    return Client(cluster), cluster


def describe_failure(row: Row, outcome: dict) -> str:
    status = outcome.get("status")
    log = outcome.get("log", "")
    if status == "locked":
        return (f"{row.label}: its folder stayed locked by pid {outcome.get('holder')} "
                f"(another process runs it) for {outcome.get('waited_s', 0):.0f} s, log {log}")
    if "error" in outcome:
        return f"{row.label}: {outcome['error']}, log {log}"
    if "why" in outcome:
        return f"{row.label}: {outcome['why']}, log {log}"
    return f"{row.label}: {_exit_text(outcome['returncode'])}, log {log}"


def run_campaign(args) -> int:
    try:
        rows, missing = table_rows(args.table, args.lines, args.out_dir)
    except RunParamsError as err:
        say(f"error: {err}", err=True)
        return 2
    for line in missing:
        say(f"warning: line {line} of {args.table} holds no row; skipped", err=True)
    if not rows:
        say(f"error: no row of {args.table} selected", err=True)
        return 2
    log_dir = (args.log_dir or (args.out_dir / "logs" if args.out_dir else Path("runs/logs")))
    log_dir = log_dir.resolve()
    done = [row for row in rows if row.done()]
    todo = [row for row in rows if not row.done()]
    say(f"{args.table}: {plural(len(rows), 'row')}, {len(done)} done already (skipped), "
        f"{len(todo)} to run; logs in {log_dir}")
    if not todo:
        say(f"all {len(rows)} rows of {args.table} ran (or were done)")
        return 0

    def stop(signum, frame):
        raise KeyboardInterrupt
    signal.signal(signal.SIGTERM, stop)  # as Ctrl-C: stop the embedded cluster, and its rows
    try:
        client, cluster = start_client(args)
    except (OSError, TimeoutError, ValueError) as err:
        where = args.scheduler or args.scheduler_file or "an embedded LocalCluster"
        text = str(err).strip("'\"").splitlines()
        say(f"error: cannot reach {where}: {text[0] if text else type(err).__name__}", err=True)
        return 2
    log_dir.mkdir(parents=True, exist_ok=True)
    try:
        return _drive(client, args, rows, todo, log_dir, cluster)
    except KeyboardInterrupt:
        say("interrupted: " + ("the rows stop with the embedded cluster; they resume from their "
                               "checkpoints on the next run" if cluster is not None else
                               "rows running on the cluster's workers carry on to their end"),
            err=True)
        return 130
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def _drive(client, args, rows, todo, log_dir, cluster) -> int:
    from distributed import KilledWorker
    described = dashboard(client)
    link = described.split(" (")[0]
    where = "an embedded LocalCluster" if cluster is not None else "the scheduler"
    threads = worker_threads(client)
    say(f"{where} {client.scheduler.address}, {plural(threads, 'worker thread')}; "
        f"dashboard {described}")
    specs = {task_key(row): task_spec(row, args.table, log_dir, args) for row in todo}
    futures = {task_key(row): (row, client.submit(run_row, specs[task_key(row)],
                                                  key=task_key(row), retries=0))
               for row in todo}
    progress = Progress(rows)
    pending = dict(futures)
    failed, paused = [], []
    seen_events, last_line = 0, time.monotonic()
    while pending:
        time.sleep(1.0)
        try:
            events = client.get_events(EVENT_TOPIC)
        except Exception:
            events = ()
        for _, msg in list(events)[seen_events:]:
            run_id = msg.get("run_id")
            if msg.get("what") == "started":
                progress.started[run_id] = msg.get("time", time.time())
                progress.waiting.pop(run_id, None)
                again = ""
                if msg.get("attempt", 1) > 1:
                    again = (" (again: it resumes from its checkpoint)"
                             if any((row.run_dir / "checkpoint.yade.gz").exists()
                                    for row, _ in futures.values() if row.run_id == run_id)
                             else " (again: no checkpoint, it starts from strain 0)")
                say(f"{run_id}: attempt {msg.get('attempt')} started on {msg.get('host')} "
                    f"({msg.get('worker')}){again}")
            elif msg.get("what") == "waiting":
                progress.waiting[run_id] = msg.get("holder")
                say(f"{run_id}: its folder is locked by pid {msg.get('holder')} (another process "
                    "runs it): waiting")
        seen_events = len(events)
        now_threads = worker_threads(client)
        if now_threads != threads:
            say(f"worker threads: {threads} -> {now_threads}"
                + (" (a worker left: the scheduler moves its row to another worker)"
                   if now_threads < threads else ""))
            threads = now_threads
        finished_now = False
        for key, (row, future) in list(pending.items()):
            if not future.done():
                continue
            del pending[key]
            finished_now = True
            try:
                outcome = future.result()
            except KilledWorker:
                outcome = {"status": "failed", "log": specs[key]["log"],
                           "error": "its worker died too often (KilledWorker)"}
            except Exception as err:
                outcome = {"status": "failed", "log": specs[key]["log"],
                           "error": f"{type(err).__name__}: {err}"}
            status = outcome["status"]
            if status == "done" and not row.done():
                outcome = {**outcome, "status": "failed",
                           "why": f"reported done but {row.run_dir}/summary.json is missing"}
                status = "failed"
            if status == "done":
                how = (f"in {duration(outcome['wall_s'])}" if outcome.get("ran", True)
                       and "wall_s" in outcome else "(finished elsewhere)")
                say(f"{row.run_id}: done {how}")
            elif status == "paused":
                paused.append(row)
                say(f"{row.run_id}: paused at its max_wall_time_s; run again to resume")
            else:
                failed.append((row, outcome))
                say(f"{row.run_id}: FAILED: {describe_failure(row, outcome)}", err=True)
        if finished_now or time.monotonic() - last_line >= args.progress_s:
            try:
                processing = {k for keys in client.processing().values() for k in keys}
            except Exception:
                processing = None
            say(progress.line([r for r, _ in pending.values()], threads, link, len(failed),
                              processing))
            last_line = time.monotonic()
    for row in paused:
        say(f"{row.label}: paused (max_wall_time_s), not finished; run again to resume")
    if failed:
        say(f"{len(failed)} of {len(rows)} rows of {args.table} failed:", err=True)
        for row, outcome in failed:
            print(f"  {describe_failure(row, outcome)}", file=sys.stderr, flush=True)
        return 1
    say(f"all {len(rows)} rows of {args.table} ran (or were done)")
    return 0


def main(argv=None) -> int:
    return run_campaign(parse_cli(sys.argv[1:] if argv is None else argv))


if __name__ == "__main__":
    sys.exit(main())
