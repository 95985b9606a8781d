"""Studies beyond one machine, on a Dask cluster (dask.distributed).

``stepbeam.dask.sweep(scenario, grid, client)`` splits the grid's points in
chunks, runs each chunk on a worker (each in parallel on the worker's
cores, as ``stepbeam.sweep`` runs), and gathers the columns in grid order:
the same numbers, bit for bit, as ``stepbeam.sweep`` on one machine. The
workers need stepbeam installed, the same version as the client.

    from dask.distributed import Client
    client = Client("tcp://scheduler:8786")        # or LocalCluster()
    result = stepbeam.dask.sweep(sc, {"load.speed": speeds, "load.mass": masses}, client)
"""

from __future__ import annotations

import math
from typing import Any, Dict, List, Mapping, Optional

import numpy as np

from . import _native
from ._native import Scenario
from ._results import SweepResult

__all__ = ["sweep"]

#: Chunks per worker when the size is not given: enough to balance the
#: load when points take unequal times, few enough that scheduling costs
#: nothing beside them.
CHUNKS_PER_WORKER = 4


def _run_chunk(
    scenario: Scenario,
    grid: Mapping[str, List[float]],
    model: Optional[str],
    elements_per_segment: Optional[int],
    start: int,
    stop: int,
) -> Dict[str, Any]:
    """One chunk's columns, on a worker."""
    return _native.sweep(scenario, dict(grid), model, elements_per_segment, start, stop)


def sweep(
    scenario: Scenario,
    grid: Mapping[str, Any],
    client: Any,
    chunk_points: Optional[int] = None,
    model: Optional[str] = None,
    elements_per_segment: Optional[int] = None,
) -> SweepResult:
    """``stepbeam.sweep`` on a Dask cluster.

    Args:
        scenario: the scenario the grid varies.
        grid: ``{name: values}`` for one or two parameters, as for
            ``stepbeam.sweep`` (SI units).
        client: a ``dask.distributed.Client``.
        chunk_points: points per task; by default the grid is split in
            ``CHUNKS_PER_WORKER`` chunks per worker.
        model: ``"timoshenko"``, ``"euler"`` or ``"fem"``.
        elements_per_segment: the finite elements' mesh (20 by default).

    Returns:
        The study, the points in grid order, as ``stepbeam.sweep`` gives it.

    Raises:
        ScenarioError: a parameter is unknown or a point's scenario is
            refused (checked here first, then by each worker for its chunk).
        KeyboardInterrupt: Ctrl-C; the tasks are cancelled.
    """
    # Plain lists travel to the workers; the grid is checked here first.
    plain = {
        str(k): [float(v) for v in np.atleast_1d(np.asarray(values, dtype=float))]
        for k, values in grid.items()
    }
    total, names = _native.sweep_plan(scenario, plain, model, elements_per_segment)
    if chunk_points is None:
        workers = max(1, len(client.scheduler_info().get("workers", {})))
        chunk_points = max(1, math.ceil(total / (CHUNKS_PER_WORKER * workers)))
    if chunk_points < 1:
        raise ValueError(f"chunk_points={chunk_points}: must be 1 or more")
    starts = list(range(0, total, chunk_points))
    stops = [min(s + chunk_points, total) for s in starts]
    n = len(starts)
    futures = client.map(
        _run_chunk,
        [scenario] * n,
        [plain] * n,
        [model] * n,
        [elements_per_segment] * n,
        starts,
        stops,
        pure=False,
    )
    try:
        parts = client.gather(futures)
    except KeyboardInterrupt:
        client.cancel(futures)
        raise
    return SweepResult(names, parts)
