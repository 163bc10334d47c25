"""CPU the Dask campaign engine itself uses while rows run: an embedded LocalCluster of two
single-threaded worker processes (as ``yade_scripts.campaign`` starts it), each running a task
that sleeps (a row waiting on its YADE child), the client polling every second as the campaign's
progress loop does; CPU time of the worker processes and of this process (client and scheduler)
over the task, as fractions of one core, with Dask's statistical profiler on and off.

    /usr/bin/python3 bench/bench_dask_idle.py [--seconds 60]
"""
from __future__ import annotations

import argparse
import os
import time


def cpu_seconds(pid: int) -> float:
    fields = open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")  # utime + stime


def nap(seconds: float) -> int:
    time.sleep(seconds)
    return 0


def measure(profile: bool, seconds: float) -> dict:
    import dask
    from distributed import Client, LocalCluster
    with dask.config.set({"distributed.worker.profile.enabled": profile}):
        with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                          dashboard_address=":0") as cluster, Client(cluster) as client:
            pids = list(client.run(os.getpid).values()) + [os.getpid()]
            futures = [client.submit(nap, seconds, pure=False) for _ in range(2)]
            before, start = [cpu_seconds(p) for p in pids], time.time()
            while not all(f.done() for f in futures):
                time.sleep(1.0)
                client.scheduler_info()
            elapsed = time.time() - start
            used = [(cpu_seconds(p) - b) / elapsed for p, b in zip(pids, before)]
    return {"profiler": profile, "workers": used[:2], "client_and_scheduler": used[2],
            "total": sum(used)}


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seconds", type=float, default=60.0)
    args = p.parse_args(argv)
    for profile in (True, False):
        r = measure(profile, args.seconds)
        print(f"profiler {'on ' if profile else 'off'}: workers {r['workers'][0]:.3f}, "
              f"{r['workers'][1]:.3f}; client and scheduler {r['client_and_scheduler']:.3f}; "
              f"total {r['total']:.3f} of one core", flush=True)


if __name__ == "__main__":
    main()
