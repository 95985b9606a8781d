"""Scenarios: presets, TOML, dictionaries, the registry's names, and the
refusals, with the command line's messages."""

from __future__ import annotations

import math
import pickle
import random

import pytest

import stepbeam
from conftest import run_cli


def test_presets_read_and_are_listed(paper):
    names = [name for name, _ in stepbeam.Scenario.presets()]
    assert "paper" in names and "fryba" in names
    for name in names:
        sc = stepbeam.Scenario.preset(name)
        assert sc.source == f"preset {name}"
    assert paper.segments == 5
    assert paper.length_m == pytest.approx(4.0, abs=1e-12)


def test_values_read_by_their_registry_names(paper):
    # The paper's Table 1 beam, as its file holds it (SI units).
    assert paper["load.mass"] == 10.0
    assert paper["mass"] == 10.0  # a study's short name
    assert paper["segment.3.outer_diameter"] == 0.3
    assert paper["segment.5.inner_diameter"] == 0.1
    assert paper["material.youngs_modulus"] == 2.1e11
    assert paper["solver.modes"] == 8 and isinstance(paper["solver.modes"], int)
    assert paper["supports.left"] == "clamped"
    assert paper["load.model"] == "inertial"
    assert "segment.5.length" in paper and "segment.6.length" not in paper
    assert "load.mass" in paper.keys() and "supports.right" in paper.keys()
    for key in paper.keys():
        paper[key]  # every key listed reads


def test_unknown_and_missing_fields_are_key_errors(paper):
    with pytest.raises(KeyError, match="segment 9 does not exist: the beam has 5 segments"):
        paper["segment.9.length"]
    with pytest.raises(KeyError, match="is not a field of the scenario"):
        paper["load.colour"]
    with pytest.raises(KeyError):
        paper.replace({"load.colour": 3})


def test_replace_returns_a_new_checked_scenario(paper):
    sc = paper.replace({"load.mass": 50, "load.speed": 120, "segment.3.outer_diameter": 0.31})
    assert (sc["load.mass"], sc["load.speed"], sc["segment.3.outer_diameter"]) == (50.0, 120.0, 0.31)
    assert paper["load.mass"] == 10.0  # the original is unchanged
    assert sc != paper and sc.sha256 != paper.sha256
    assert paper.replace({"load.mass": 10}) == paper
    pinned = paper.replace({"supports.right": "Pinned"})
    assert pinned["supports.right"] == "pinned"
    # A [material] value goes to every segment that does not override it.
    soft = paper.replace({"material.youngs_modulus": 1e11})
    assert soft["segment.2.youngs_modulus"] == 1e11


def test_a_bad_value_raises_the_command_lines_message(paper, cli):
    with pytest.raises(stepbeam.ScenarioError) as e:
        paper.replace({"load.mass": -5})
    assert isinstance(e.value, ValueError)
    printed = run_cli(cli, "run", "--mass", "-5")
    assert printed.returncode == 2
    # The same message but for the place: the flag there, the call here.
    cli_message = printed.stderr.strip().removeprefix("error: ")
    assert cli_message == "--mass: load.mass = -5: must not be negative"
    assert str(e.value) == "Scenario.replace: load.mass = -5: must not be negative"
    with pytest.raises(stepbeam.ScenarioError, match=r"supports.left = \"glued\": must be one of clamped, pinned, free, sliding"):
        paper.replace({"supports.left": "glued"})
    with pytest.raises(TypeError, match="expected a number"):
        paper.replace({"load.mass": "heavy"})
    with pytest.raises(TypeError, match="bool"):
        paper.replace({"load.mass": True})


def test_a_bad_file_raises_the_command_lines_message(tmp_path, cli):
    path = tmp_path / "bad.toml"
    text = stepbeam.Scenario.preset("paper").to_toml().replace("mass = 10.0", "mass = -1.0")
    path.write_text(text)
    with pytest.raises(stepbeam.ScenarioError) as e:
        stepbeam.Scenario.from_toml(path)
    printed = run_cli(cli, "run", str(path))
    assert printed.returncode == 2
    assert str(e.value) == printed.stderr.strip().removeprefix("error: ")
    assert str(path) in str(e.value) and "load.mass = -1: must not be negative" in str(e.value)
    with pytest.raises(stepbeam.ScenarioError, match="cannot read the scenario"):
        stepbeam.Scenario.from_toml(tmp_path / "missing.toml")
    with pytest.raises(stepbeam.ScenarioError, match="there is no preset"):
        stepbeam.Scenario.preset("papr")


def test_toml_dict_and_pickle_round_trip_bit_for_bit():
    for name, _ in stepbeam.Scenario.presets():
        sc = stepbeam.Scenario.preset(name)
        assert stepbeam.Scenario.from_toml(sc.to_toml()) == sc, name
        assert stepbeam.Scenario.from_dict(sc.to_dict()) == sc, name
        back = pickle.loads(pickle.dumps(sc))
        assert back == sc and back.sha256 == sc.sha256, name


def test_save_writes_a_file_that_reads_back(tmp_path, paper):
    path = tmp_path / "s.toml"
    paper.save(path)
    assert stepbeam.Scenario.from_toml(path) == paper


def test_a_beam_built_segment_by_segment(paper):
    sc = paper.with_segments(
        [
            stepbeam.segment(length=2.0, outer_diameter=0.3, inner_diameter=0.1),
            stepbeam.segment(length=2.0, outer_diameter=0.2, inner_diameter=0.1),
        ]
    )
    assert sc.segments == 2 and sc["segment.2.outer_diameter"] == 0.2
    rect = paper.with_segments(
        [stepbeam.segment(length=1.0, section="rectangle", width=0.06, height=0.12, wall=0.0)]
    )
    assert rect["segment.1.height"] == 0.12
    # A dictionary's problems are placed by field: no line of text the user never wrote.
    with pytest.raises(stepbeam.ScenarioError) as e:
        paper.with_segments([stepbeam.segment(length=-1.0, outer_diameter=0.3)])
    assert str(e.value).startswith("Scenario.with_segments: segment.1.length = -1"), str(e.value)
    with pytest.raises(stepbeam.ScenarioError, match="no None"):
        stepbeam.Scenario.from_dict({"load": {"mass": None}})


def test_no_input_panics(paper):
    """Any value on any field: a scenario, or one of the documented
    refusals, never a panic (pyo3 would raise PanicException, a
    BaseException)."""
    rng = random.Random(7)
    nasty = [math.nan, math.inf, -math.inf, -1.0, 0.0, 1e-300, 1e300, 0.5, 3.0, 1e9, -0.0]
    keys = [k for k in paper.keys() if not k.startswith(("supports.", "load.model", "load.kinematics", "solver.theory"))]
    accepted = 0
    for _ in range(400):
        changes = {k: rng.choice(nasty) for k in rng.sample(keys, rng.randint(1, 3))}
        try:
            sc = paper.replace(changes)
        except stepbeam.ScenarioError:
            continue
        accepted += 1
        try:
            stepbeam.modes(sc, n=4)
        except stepbeam.RefusedError:
            pass
    assert accepted > 0
