"""The Python package's overhead over the Rust it wraps, measured in one
run (docs/performance.md, "From Python"):

1. `stepbeam.run` on the paper's beam against the same Rust analysis and
   record, timed in Rust in the same process (`_native._bench_run`);
2. a 10⁵-point `stepbeam.sweep` against `stepbeam sweep --no-plots` on the
   same grid.

    python crates/stepbeam-py/benches/overhead.py [path/to/stepbeam]

Each figure is the best of several rounds (the machine is shared: the
best is the least disturbed), each side measured alternately.
"""

from __future__ import annotations

import pathlib
import subprocess
import sys
import tempfile
import time

import numpy as np

import stepbeam

ROOT = pathlib.Path(__file__).resolve().parents[3]


def best_of(rounds, f):
    return min(f() for _ in range(rounds))


def per_call(f, calls):
    start = time.perf_counter()
    for _ in range(calls):
        f()
    return (time.perf_counter() - start) / calls


def main() -> None:
    cli = sys.argv[1] if len(sys.argv) > 1 else str(ROOT / "target" / "release" / "stepbeam")
    sc = stepbeam.Scenario.preset("paper")
    calls = 2000
    py = rust = float("inf")
    for _ in range(7):
        # A call and a read of its result, as an optimisation loop makes them.
        py = min(
            py,
            per_call(
                lambda: stepbeam.run(sc, envelope=False, notes=False).launch_angle_disturbance_mrad,
                calls,
            ),
        )
        rust = min(rust, stepbeam._native._bench_run(sc, calls, False, False))
    print(f"run, paper's beam, no envelope or notes: Python {py * 1e6:.1f} µs, Rust {rust * 1e6:.1f} µs, overhead {(py - rust) * 1e6:.1f} µs")
    py_full = rust_full = float("inf")
    for _ in range(3):
        py_full = min(py_full, per_call(lambda: stepbeam.run(sc).history.time_s, 200))
        rust_full = min(rust_full, stepbeam._native._bench_run(sc, 200, True, True))
    print(f"run, with the envelope and notes: Python {py_full * 1e6:.1f} µs, Rust {rust_full * 1e6:.1f} µs, overhead {(py_full - rust_full) * 1e6:.1f} µs")

    # The command line's grid 100:1099.99:0.01 has the same 10⁵ points.
    speeds = np.linspace(100, 1099.99, 100_000)
    with tempfile.TemporaryDirectory() as folder:
        out = pathlib.Path(folder) / "study"
        py_sweep = cli_sweep = float("inf")
        for _ in range(3):
            start = time.perf_counter()
            result = stepbeam.sweep(sc, {"load.speed": speeds})
            py_sweep = min(py_sweep, time.perf_counter() - start)
            start = time.perf_counter()
            subprocess.run(
                [cli, "sweep", "--vary", "speed=100:1099.99:0.01", "--no-plots", "--output", str(out)],
                check=True,
                capture_output=True,
            )
            cli_sweep = min(cli_sweep, time.perf_counter() - start)
        assert len(result) == len(speeds)
    print(f"sweep, 10⁵ points: Python {py_sweep:.2f} s, command line {cli_sweep:.2f} s, ratio {py_sweep / cli_sweep:.3f}")


if __name__ == "__main__":
    main()
