"""No leak: 10⁴ calls leave the resident memory flat."""

from __future__ import annotations

import pathlib

import pytest

import stepbeam


def resident_bytes() -> int:
    pages = pathlib.Path("/proc/self/statm").read_text().split()[1]
    import os

    return int(pages) * os.sysconf("SC_PAGE_SIZE")


@pytest.mark.skipif(not pathlib.Path("/proc/self/statm").exists(), reason="reads /proc (Linux)")
def test_ten_thousand_calls_keep_memory_flat(paper):
    sc = paper.replace({"solver.time_step": 1e-3})  # short transits: many calls
    def calls(n):
        for i in range(n):
            r = stepbeam.run(sc.replace({"load.mass": 10 + i % 7}), envelope=False, notes=False)
            assert r.exit.time_s > 0
            sc["segment.3.outer_diameter"]
            try:
                sc.replace({"load.mass": -1})
            except stepbeam.ScenarioError:
                pass
    calls(1000)  # warm: the allocator's pools, numpy's caches
    before = resident_bytes()
    calls(10_000)
    grown = resident_bytes() - before
    # A leak of one history (≈ 10 kB) a call would be 100 MB.
    assert grown < 8 << 20, f"resident memory grew by {grown / 2**20:.1f} MiB over 10⁴ calls"
