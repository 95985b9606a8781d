"""Shared fixtures: the paper's scenario, the command line's binary, and
where the repository is."""

from __future__ import annotations

import os
import pathlib
import subprocess

import pytest

import stepbeam

ROOT = pathlib.Path(__file__).resolve().parents[3]


@pytest.fixture(scope="session")
def paper() -> stepbeam.Scenario:
    return stepbeam.Scenario.preset("paper")


@pytest.fixture(scope="session")
def cli() -> str:
    """The `stepbeam` binary the Rust tests built (scripts/test.sh names
    it); the comparisons with the command line need it, so its absence
    fails them."""
    path = os.environ.get("STEPBEAM_BIN") or str(ROOT / "target" / "release" / "stepbeam")
    assert pathlib.Path(path).is_file(), (
        f"no stepbeam binary at {path}: build it (cargo build --release) or set STEPBEAM_BIN"
    )
    return path


def run_cli(cli: str, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run([cli, *args], capture_output=True, text=True, timeout=300)
