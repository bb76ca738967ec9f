"""The execution monitor's escalation ladder and the run options object."""

from __future__ import annotations

from pathlib import Path

import pytest

from bipedsim.errors import OptionsError, SpecError
from bipedsim.execution.monitor import Escalation, ProgressMonitor
from bipedsim.execution.options import MonitorOptions, RunOptions, load_options


def test_progress_keeps_level_zero() -> None:
    m = ProgressMonitor(MonitorOptions(window_steps=3, min_progress_m=0.3))
    out = [m.record(10.0 - 0.2 * i) for i in range(20)]
    assert set(out) == {Escalation.NONE}
    assert m.level == 0


def test_no_progress_escalates_longer_search_then_block() -> None:
    m = ProgressMonitor(MonitorOptions(window_steps=3, min_progress_m=0.3, longer_search_factor=5.0))
    out = [m.record(10.0) for _ in range(9)]
    assert out[:3] == [Escalation.NONE] * 3
    assert out[3] == Escalation.LONGER_SEARCH
    assert Escalation.BLOCK_EDGE in out[4:]
    first_block = out.index(Escalation.BLOCK_EDGE)
    assert first_block == 6  # a full window at the longer search before blocking
    assert m.level == 0


def test_progress_after_longer_search_resets_ladder() -> None:
    m = ProgressMonitor(MonitorOptions(window_steps=2, min_progress_m=0.3))
    assert [m.record(5.0) for _ in range(3)][-1] == Escalation.LONGER_SEARCH
    assert m.budget_factor == MonitorOptions().longer_search_factor
    out = [m.record(5.0 - 0.5 * i) for i in range(1, 6)]
    assert Escalation.BLOCK_EDGE not in out and m.level == 0


def test_options_overrides_and_round_trip() -> None:
    o = RunOptions().with_overrides({"sensor.range_m": 2, "subgoal.method": "carrot", "seed": 3})
    assert o.sensor.range_m == 2.0 and o.subgoal.method == "carrot" and o.seed == 3
    assert RunOptions().with_overrides(o.to_dict()) == o
    with pytest.raises(OptionsError, match="unknown option"):
        RunOptions().with_overrides({"sensor.nope": 1})
    with pytest.raises(OptionsError):
        RunOptions().with_overrides({"footsteps.heuristic": "magic"})


def test_options_file_errors_name_key_and_line(tmp_path: Path) -> None:
    f = tmp_path / "o.yaml"
    f.write_text("seed: 1\nsensor:\n  range_m: -2\n")
    with pytest.raises(SpecError, match="sensor") as info:
        load_options(f)
    assert info.value.line is not None
    f.write_text("seed: 1\nsensr: {}\n")
    with pytest.raises(SpecError, match="sensr") as info:
        load_options(f)
    assert info.value.line == 2
    f.write_text("footsteps:\n  budget_s: fast\n")
    with pytest.raises(SpecError, match="budget_s"):
        load_options(f)
    f.write_text("seed: 4\nsubgoal: {method: carrot}\n")
    o = load_options(f)
    assert o.seed == 4 and o.subgoal.method == "carrot"


@pytest.mark.parametrize(("text", "key", "line"), [
    ("seed: 1\nsensor:\n  range_m: 4.0\n  noise_std_m: -1\n", "sensor.noise_std_m", 4),
    ("route:\n  expiry_s: 5\n\n  k_link: 0\n", "route.k_link", 4),
    ("seed: 1\nsubgoal:\n  method: carrot\n  lookahead_m: 0\n", "subgoal.lookahead_m", 4),
    ("monitor:\n  window_steps: 6\nroute:\n  block_stretch_m: 2\n  block_width_m: -1\n", "route.block_width_m", 5),
])
def test_options_file_value_errors_name_the_keys_own_line(tmp_path: Path, text: str, key: str, line: int) -> None:
    """A value a section's own validation refuses is reported at its key's line, not at the section's."""
    f = tmp_path / "o.yaml"
    f.write_text(text)
    with pytest.raises(SpecError) as info:
        load_options(f)
    assert info.value.line == line, str(info.value)
    assert f"{f}:{line}: {key}:" in str(info.value)
