"""Studies: the same columns and numbers as `stepbeam sweep`'s CSV, bit
for bit; Ctrl-C; and the same on a Dask cluster."""

from __future__ import annotations

import csv
import os
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

import stepbeam
from conftest import run_cli

GRID = {"load.speed": np.linspace(50, 800, 16), "load.mass": [10, 50]}


def read_csv(path):
    """Every cell as the CSV holds it: numbers parsed exactly (the shortest
    text that reads back as the float), empty as NaN."""
    with open(path, newline="") as f:
        rows = list(csv.reader(line for line in f if not line.startswith("#")))
    header, rows = rows[0], rows[1:]
    return header, {name: [row[i] for row in rows] for i, name in enumerate(header)}


def bits(values):
    return np.asarray(values, dtype=float).view(np.uint64).tolist()


def assert_same_as_csv(result, path):
    header, cells = read_csv(path)
    assert header == result.names
    for name in result.names:
        if name in ("status", "reason"):
            assert list(result[name]) == cells[name], name
        else:
            parsed = [float(c) if c else float("nan") for c in cells[name]]
            assert bits(result[name]) == bits(parsed), name


def test_a_sweep_is_the_command_lines_csv_bit_for_bit(paper, cli, tmp_path):
    result = stepbeam.sweep(paper, GRID)
    assert len(result) == 32 and result.names[:2] == ["speed_m_per_s", "mass_kg"]
    out = tmp_path / "study"
    printed = run_cli(cli, "sweep", "--vary", "speed=50:800:50", "--vary", "mass=10,50", "--no-plots", "--output", str(out))
    assert printed.returncode == 0, printed.stderr
    assert_same_as_csv(result, out / "sweep.csv")
    # The grid's order: the first parameter outer.
    assert list(result["speed_m_per_s"][:3]) == [50.0, 50.0, 100.0]
    assert list(result["mass_kg"][:3]) == [10.0, 50.0, 10.0]


def test_a_sweep_with_probes_and_failures_is_the_csv(cli, tmp_path):
    # A girder held at both ends has observation points; and a segment
    # sweep changes the beam point by point.
    sc = stepbeam.Scenario.preset("stepped-girder")
    grid = {"segment.1.length": [5.0, 6.0], "load.speed": [20.0, 40.0, 60.0]}
    result = stepbeam.sweep(sc, grid)
    out = tmp_path / "study"
    printed = run_cli(cli, "sweep", "--preset", "stepped-girder", "--vary", "segment.1.length=5,6", "--vary", "speed=20,40,60", "--no-plots", "--output", str(out))
    assert printed.returncode == 0, printed.stderr
    assert_same_as_csv(result, out / "sweep.csv")
    assert any(n.startswith("probe1_") for n in result.names)


def test_a_bad_grid_is_refused_with_the_study_message(paper):
    with pytest.raises(stepbeam.ScenarioError, match="unknown parameter \"load.colour\""):
        stepbeam.sweep(paper, {"load.colour": [1, 2]})
    with pytest.raises(stepbeam.ScenarioError, match="segment 9 does not exist"):
        stepbeam.sweep(paper, {"segment.9.length": [1, 2]})
    with pytest.raises(stepbeam.ScenarioError, match="load.mass = -1"):
        stepbeam.sweep(paper, {"load.mass": [1, -1]})
    with pytest.raises(stepbeam.ScenarioError, match="one or two|1 or 2|axes"):
        stepbeam.sweep(paper, {"load.mass": [1], "load.speed": [1], "load.start": [0]})
    with pytest.raises(stepbeam.ScenarioError, match="not a number"):
        stepbeam.sweep(paper, {"load.mass": [1, float("nan")]})
    with pytest.raises(TypeError, match="expected numbers"):
        stepbeam.sweep(paper, {"load.mass": ["a", "b"]})


def test_a_range_of_the_grid_is_its_part_of_the_whole(paper):
    whole = stepbeam._native.sweep(paper, GRID)
    part = stepbeam._native.sweep(paper, GRID, None, None, 5, 17)
    for name in whole:
        assert list(part[name]) == list(whole[name])[5:17] if name in ("status", "reason") else bits(part[name]) == bits(whole[name][5:17])
    with pytest.raises(ValueError, match="0 ≤ start ≤ stop ≤ 32"):
        stepbeam._native.sweep(paper, GRID, None, None, 10, 40)


def test_ctrl_c_interrupts_a_sweep_within_a_second():
    child = textwrap.dedent(
        """
        import sys, time, numpy as np, stepbeam
        sc = stepbeam.Scenario.preset("paper")
        print("started", flush=True)
        try:
            stepbeam.sweep(sc, {"load.speed": np.linspace(50, 800, 100000)})
        except KeyboardInterrupt:
            print("interrupted", time.monotonic(), flush=True)
            sys.exit(0)
        print("finished", flush=True)
        sys.exit(1)
        """
    )
    p = subprocess.Popen([sys.executable, "-c", child], stdout=subprocess.PIPE, text=True)
    assert p.stdout.readline().strip() == "started"
    time.sleep(0.5)
    sent = time.monotonic()
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=30)
    assert p.returncode == 0, out
    word, at = out.split()
    assert word == "interrupted"
    assert float(at) - sent < 1.0


def test_dask_gives_the_local_numbers_bit_for_bit(paper):
    distributed = pytest.importorskip("distributed")
    import stepbeam.dask

    local = stepbeam.sweep(paper, GRID)
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster, distributed.Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        spread = stepbeam.dask.sweep(paper, GRID, client, chunk_points=5)
        default_chunks = stepbeam.dask.sweep(paper, GRID, client)
    for result in (spread, default_chunks):
        assert result.names == local.names and len(result) == len(local)
        for name in local.names:
            if name in ("status", "reason"):
                assert list(result[name]) == list(local[name])
            else:
                assert bits(result[name]) == bits(local[name]), name
