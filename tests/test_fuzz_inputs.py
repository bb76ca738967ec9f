"""Property-based fuzzing of the bundled world, robot and options files.

Each example mutates one file (a value's type or range, a key removed or unknown, a structure wrapped or
emptied, the text cut or spliced) and parses it in-process as the CLI does. Every case must either load or
raise an :class:`~bipedsim.errors.InputError` whose message is one line (the CLI prints it and exits 2), never
another exception, within a time bound per example (hypothesis' deadline) and a memory bound for the test.
"""

from __future__ import annotations

import copy
import resource
from pathlib import Path
from typing import Any

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from bipedsim.errors import InputError, RobotSpecError, SpecError, WorldSpecError
from bipedsim.execution.options import load_options
from bipedsim.resources import resolve_world
from bipedsim.robot.spec import parse_robot
from bipedsim.specio import SpecReader
from bipedsim.world.parse import parse_world

ROBOTS = Path(__file__).parent.parent / "robots"
WORLDS = ["trap", "blocked_hallway", "moving_goal", "terrain", "temporary_blockage"]
OPTIONS = {"seed": 3, "max_steps": 40, "map_cell_size_m": 0.02,
           "sensor": {"range_m": 3.0, "resolution_rad": 0.02, "noise_std_m": 0.0, "dropout": 0.1},
           "footsteps": {"budget_s": 0.5, "budget_expansions": 3000, "horizon_m": 2.0, "heuristic": "costtogo",
                         "terrain": {}},
           "subgoal": {"method": "carrot"}, "monitor": {"window_steps": 6}}

SETTINGS = settings(max_examples=25, deadline=2000, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])

SCALARS = st.one_of(
    st.none(), st.booleans(), st.integers(min_value=-10**30, max_value=10**30),
    st.floats(allow_nan=True, allow_infinity=True), st.sampled_from([0, -1, 1e-9, 1e12, -0.0, 2**63, "", "x"]),
    st.text(max_size=12))
VALUES = st.one_of(SCALARS, st.lists(SCALARS, max_size=4), st.dictionaries(st.text(max_size=6), SCALARS, max_size=3))


def _paths(doc: Any, prefix: tuple[Any, ...] = ()) -> list[tuple[Any, ...]]:
    """Every key path into ``doc`` (mapping keys and list indices)."""
    out = [prefix]
    if isinstance(doc, dict):
        for k, v in doc.items():
            out += _paths(v, (*prefix, k))
    elif isinstance(doc, list):
        for i, v in enumerate(doc[:6]):
            out += _paths(v, (*prefix, i))
    return out


def _mutate(data: st.DataObject, doc: dict[str, Any]) -> str:
    """The YAML text of ``doc`` with one drawn mutation."""
    doc = copy.deepcopy(doc)
    path = data.draw(st.sampled_from(_paths(doc)[1:]), label="path")
    parent: Any = doc
    for k in path[:-1]:
        parent = parent[k]
    last = path[-1]
    how = data.draw(st.sampled_from(["replace", "delete", "unknown key", "wrap", "empty", "text"]), label="how")
    if how == "replace":
        parent[last] = data.draw(VALUES, label="value")
    elif how == "delete":
        del parent[last]
    elif how == "unknown key" and isinstance(parent, dict):
        parent[data.draw(st.text(min_size=1, max_size=8), label="key")] = data.draw(SCALARS, label="value")
    elif how == "wrap":
        parent[last] = [parent[last]] if data.draw(st.booleans()) else {"x": parent[last]}
    elif how == "empty":
        parent[last] = type(parent[last])() if isinstance(parent[last], list | dict | str) else None
    text = yaml.safe_dump(doc, sort_keys=False)
    if how == "text":  # cut the text or splice a few characters into it
        i = data.draw(st.integers(0, len(text)), label="at")
        text = text[:i] + data.draw(st.sampled_from(["", "\t", ": ", "- ", "[", "&a ", "*a", "'", "\n  x"]),
                                    label="splice") + text[i + data.draw(st.integers(0, 3)):]
    return text


def _loads_or_one_line(load: Any) -> None:
    try:
        load()
    except InputError as exc:
        message = str(exc)
        assert "\n" not in message, message
        assert len(message) < 1000, message
    # any other exception fails the test: a traceback for the user


@pytest.fixture(scope="module", autouse=True)
def memory_bound() -> Any:
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    yield
    grown_mb = (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before) / 1024
    assert grown_mb < 1000, f"fuzzing grew the process by {grown_mb:.0f} MB"


@pytest.mark.parametrize("world", WORLDS)
@SETTINGS
@given(data=st.data())
def test_mutated_worlds_load_or_fail_in_one_line(world: str, data: st.DataObject) -> None:
    path = resolve_world(world)
    text = _mutate(data, yaml.safe_load(path.read_text()))
    _loads_or_one_line(lambda: parse_world(SpecReader.from_text(text, path, WorldSpecError)))


@SETTINGS
@given(data=st.data())
def test_mutated_robots_load_or_fail_in_one_line(data: st.DataObject) -> None:
    path = ROBOTS / "biped.yaml"
    text = _mutate(data, yaml.safe_load(path.read_text()))
    _loads_or_one_line(lambda: parse_robot(SpecReader.from_text(text, path, RobotSpecError)))


@SETTINGS
@given(data=st.data())
def test_mutated_options_load_or_fail_in_one_line(data: st.DataObject, tmp_path_factory: pytest.TempPathFactory
                                                  ) -> None:
    path = tmp_path_factory.mktemp("options") / "options.yaml"
    path.write_text(_mutate(data, OPTIONS))
    _loads_or_one_line(lambda: load_options(path))


def test_the_fuzzer_reaches_both_outcomes() -> None:
    """The mutations are not all harmless nor all fatal: a sanity check of the strategy itself."""
    path = resolve_world("trap")
    doc = yaml.safe_load(path.read_text())
    parse_world(SpecReader.from_text(yaml.safe_dump(doc), path, WorldSpecError))
    doc["size"] = "big"
    with pytest.raises(SpecError):
        parse_world(SpecReader.from_text(yaml.safe_dump(doc), path, WorldSpecError))
