"""Type stubs for the extension module: the Rust side of stepbeam.

Users call the typed functions of ``stepbeam`` (``stepbeam.run`` and the
others), which wrap these in documented results.
"""

import os
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

__version__: str

class ScenarioError(ValueError):
    """A scenario's value refused: the message names the field, the value
    and where it came from, as the command line prints it."""

class RefusedError(RuntimeError):
    """A computation stepbeam refuses because it cannot be sure of the
    answer; the message says why and what would work."""

class Scenario:
    """A beam, a load and solver settings, checked; values in SI units
    under the scenario file's names (``load.mass`` in kg)."""

    @staticmethod
    def preset(name: str) -> Scenario:
        """A built-in scenario by name (``Scenario.presets()``)."""
    @staticmethod
    def presets() -> List[Tuple[str, str]]:
        """The presets' (name, description) pairs."""
    @staticmethod
    def from_toml(path_or_text: Union[str, "os.PathLike[str]"]) -> Scenario:
        """From a TOML file (a path) or TOML text (a str with a newline or ``=``)."""
    @staticmethod
    def from_dict(value: Mapping[str, Any]) -> Scenario:
        """From a dictionary shaped as the file (what ``to_dict`` gives)."""
    def to_toml(self) -> str:
        """The scenario as TOML, the file's keys in SI units."""
    def to_dict(self) -> Dict[str, Any]:
        """The scenario as a dictionary shaped as the file."""
    def save(self, path: Union[str, "os.PathLike[str]"]) -> None:
        """Writes the scenario as TOML, whole or not at all."""
    def with_segments(self, segments: Sequence[Mapping[str, Any]]) -> Scenario:
        """The same scenario with its segments replaced (each a segment
        table's keys, SI units), left to right."""
    def replace(self, changes: Mapping[str, Union[float, int, str]]) -> Scenario:
        """A new scenario with the named values replaced, checked at once."""
    def __getitem__(self, name: str) -> Union[float, int, str]:
        """A field's value by name: a number in SI units, or a name."""
    def __contains__(self, name: str) -> bool: ...
    def keys(self) -> List[str]:
        """Every field's name, the numbers then the names."""
    @property
    def source(self) -> str:
        """Where the scenario came from."""
    @property
    def sha256(self) -> str:
        """The SHA-256 of the scenario's TOML."""
    @property
    def length_m(self) -> float:
        """The beam's length (m)."""
    @property
    def segments(self) -> int:
        """The number of segments."""
    def __eq__(self, other: object) -> bool: ...
    def __hash__(self) -> int: ...

class RunOutput:
    """One transit's analysis, kept in Rust for what is asked of it."""

    def record(self) -> Dict[str, Any]: ...
    def history(self, load_model: str) -> Dict[str, np.ndarray]: ...
    def envelope_table(self) -> Optional[Dict[str, np.ndarray]]: ...

def modes(
    scenario: Scenario,
    n: Optional[int] = None,
    model: Optional[str] = None,
    stations: Optional[Sequence[float]] = None,
    elements_per_segment: Optional[int] = None,
) -> Dict[str, Any]: ...
def run(
    scenario: Scenario,
    model: Optional[str] = None,
    elements_per_segment: Optional[int] = None,
    envelope: bool = True,
    notes: bool = True,
) -> RunOutput: ...
def shape(
    scenario: Scenario,
    time: Optional[float] = None,
    stations: Optional[Sequence[float]] = None,
    model: Optional[str] = None,
    elements_per_segment: Optional[int] = None,
) -> Dict[str, Any]: ...
def compare(scenario: Scenario, elements_per_segment: Optional[int] = None) -> Dict[str, Any]: ...
def sweep(
    scenario: Scenario,
    grid: Mapping[str, Any],
    model: Optional[str] = None,
    elements_per_segment: Optional[int] = None,
    start: Optional[int] = None,
    stop: Optional[int] = None,
) -> Dict[str, Any]: ...
def sweep_plan(
    scenario: Scenario,
    grid: Mapping[str, Any],
    model: Optional[str] = None,
    elements_per_segment: Optional[int] = None,
) -> Tuple[int, List[str]]: ...
def _bench_run(scenario: Scenario, repeats: int, envelope: bool = False, notes: bool = False) -> float: ...
