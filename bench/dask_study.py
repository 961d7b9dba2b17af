#!/usr/bin/env python3
"""A seatdyn study on a local Dask cluster: the speed-up of 2 worker processes over 1, and
the per-case overhead of the Dask path (docs/performance.md, issue 25). Usage, from the
repository root, after `pip install ./python` and `pip install "dask[distributed]" pandas`:

    python3 bench/dask_study.py [--model case3-21] [--cases 100000] > /tmp/dask.md

The study is `seatdyn.study.run(client, cases, model, fn="power", excitation="acceleration:1",
weighted=True)` on a table of seat designs × occupants (the designs within case3-21's
declared bounds, the occupants' masses scaled 0.8–1.25). It is timed in this process
(`client=None`: the same chunks, no Dask), then on a `LocalCluster` of 1 and of 2 worker
processes (one thread each, over loopback), cluster start-up excluded (each cluster first
runs a small warm-up study). Every result is checked bit for bit against the in-process one.
Prints a Markdown table with the load average at the start and the end (the machine is
shared): on 2 cores, 2 workers can reach 2x only if nothing else runs.
"""

import argparse
import logging
import os
import time

import numpy as np
import pandas as pd
from dask.distributed import Client, LocalCluster

import seatdyn
import seatdyn.study


def load():
    return open("/proc/loadavg").read().split()[0]


def table(model, n, seed=1):
    rng = np.random.default_rng(seed)
    bounds = {"K_sv1": (100, 10000), "C_sv1": (100, 5000), "K_cv1": (1000, 30000),
              "C_cv1": (100, 5000)}
    defaults = seatdyn.load(model).params_default
    cols = {k: rng.uniform(lo, hi, n) for k, (lo, hi) in bounds.items() if k in defaults}
    scale = rng.uniform(0.8, 1.25, n)
    for k in ("m1", "m2", "m3", "m4", "m5"):
        if k in defaults:
            cols[k] = defaults[k] * scale
    return pd.DataFrame(cols)


def cpu(client):
    """CPU seconds used so far by this process and by each worker process."""
    here = time.process_time()
    if client is None:
        return here, []
    return here, sorted(client.run(time.process_time).values())


def timed(client, cases, model, chunk_size):
    """Wall time, CPU seconds of this process and of each worker, and the results."""
    c0 = cpu(client)
    t = time.perf_counter()
    out = seatdyn.study.run(client, cases, model=model, fn="power", excitation="acceleration:1",
                            weighted=True, chunk_size=chunk_size, quiet=True)
    wall = time.perf_counter() - t
    c1 = cpu(client)
    workers = [b - a for a, b in zip(c0[1], c1[1])]
    return wall, c1[0] - c0[0], workers, out["total_w"].to_numpy()


def cluster(workers):
    return LocalCluster(n_workers=workers, processes=True, threads_per_worker=1,
                        host="127.0.0.1", dashboard_address=None, silence_logs=logging.ERROR)


def best(runs):
    """The run of least wall time."""
    return min(runs, key=lambda r: r[0])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--model", default="case3-21")
    ap.add_argument("--cases", type=int, default=100_000)
    ap.add_argument("--chunk-size", type=int, default=None,
                    help="cases per task (default: the study's, a few chunks per worker)")
    ap.add_argument("--tasks", type=int, default=1000,
                    help="one-case tasks timed for the per-task overhead")
    ap.add_argument("--rounds", type=int, default=1,
                    help="rounds of the three runs, interleaved; the best wall of each is shown")
    a = ap.parse_args()
    cases = table(a.model, a.cases)
    load0 = load()
    with cluster(1) as k1, Client(k1) as one, cluster(2) as k2, Client(k2) as two:
        for c in (one, two):
            timed(c, cases[:200], a.model, None)  # warm-up: imports, the model's rebuild
        runs = {None: [], 1: [], 2: []}
        for _ in range(a.rounds):
            for key, client in ((None, None), (1, one), (2, two)):
                runs[key].append(timed(client, cases, a.model, a.chunk_size))
        # Dask's cost per task: one-case tasks of the cheapest model, on 1 worker and here.
        tiny = table("coermann1-hard", a.tasks)
        t_task = min(timed(one, tiny, "coermann1-hard", 1)[0] for _ in range(a.rounds))
        t_task_here = min(timed(None, tiny, "coermann1-hard", 1)[0] for _ in range(a.rounds))
    ref = runs[None][0][3].tobytes()
    assert all(r[3].tobytes() == ref for rs in runs.values() for r in rs), "results differ"
    (t_here, c_here, _, _), (t1, c1, w1, _), (t2, c2, w2, _) = (best(runs[k]) for k in runs)
    n = len(cases)
    us = 1e6 / n
    print(f"`{a.model}`, {n} cases (weighted absorbed power, acceleration 1 m/s², thesis grid); "
          f"load average {load0} at the start, {load()} at the end; "
          f"{os.cpu_count()} cores; best wall of {a.rounds} interleaved round(s)\n")
    print("| run | wall | wall per case | CPU: this process | CPU: each worker |")
    print("|---|---|---|---|---|")
    for name, t, c, w in (("one process, no Dask (`client=None`)", t_here, c_here, []),
                          ("LocalCluster, 1 worker process", t1, c1, w1),
                          ("LocalCluster, 2 worker processes", t2, c2, w2)):
        ws = ", ".join(f"{x:.2f} s" for x in w) or "–"
        print(f"| {name} | {t:.2f} s | {t * us:.1f} µs | {c:.2f} s | {ws} |")
    # CPU per case on the Dask path (workers and client) less the in-process CPU: the
    # work Dask adds, whatever else the machine runs. The bound is the speed-up two free
    # cores would give this split: all the 1-worker CPU over the busier of the 2 workers.
    over = (sum(w1) + c1 - c_here) * us
    print(f"\nspeed-up of 2 workers over 1 (wall): {t1 / t2:.2f}x (goal 1.7x); "
          f"with two free cores this split allows {sum(w1) / max(w2):.2f}x "
          f"(1-worker CPU over the busier 2-run worker's); Dask's CPU per case "
          f"(workers and client, less one process): {over:.1f} µs; "
          f"results bit-identical: yes")
    size = seatdyn.study._chunk_size(n, a.chunk_size, 1)
    per_task = (t_task - t_task_here) / a.tasks
    print(f"\nDask's cost per task ({a.tasks} one-case tasks of coermann1-hard, 1 worker, "
          f"less the same chunks here): {per_task * 1e3:.2f} ms; per case at this study's "
          f"{size}-case chunks on 1 worker: {per_task / size * 1e6:.2f} µs")


if __name__ == "__main__":
    main()
