"""How a Dask study scales (docs/python.md, "Beyond one machine"): points
per second of `stepbeam.sweep` on this machine's cores, then of
`stepbeam.dask.sweep` on a LocalCluster of 1 and 2 single-threaded workers.

    python crates/stepbeam-py/benches/dask_scaling.py
"""

from __future__ import annotations

import os
import time

import numpy as np
from dask.distributed import Client, LocalCluster

import stepbeam
import stepbeam.dask


def main() -> None:
    sc = stepbeam.Scenario.preset("paper")
    grid = {"load.speed": np.linspace(50, 800, 10_000), "load.mass": [10, 20, 50, 100]}
    start = time.perf_counter()
    local = stepbeam.sweep(sc, grid)
    seconds = time.perf_counter() - start
    print(f"stepbeam.sweep: {len(local) / seconds:.0f} points/s on {os.cpu_count()} cores")
    for workers in (1, 2):
        with LocalCluster(
            n_workers=workers,
            threads_per_worker=1,
            processes=True,
            dashboard_address=None,
            env={"RAYON_NUM_THREADS": "1"},
        ) as cluster, Client(cluster) as client:
            stepbeam.dask.sweep(sc, {"load.speed": [100.0]}, client)  # the workers warm
            start = time.perf_counter()
            spread = stepbeam.dask.sweep(sc, grid, client)
            seconds = time.perf_counter() - start
            rate = len(spread) / seconds
            print(f"Dask, {workers} worker(s) x 1 thread: {rate:.0f} points/s, {rate / workers:.0f} per worker")


if __name__ == "__main__":
    main()
