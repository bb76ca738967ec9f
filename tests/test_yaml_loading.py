"""The fast YAML path builds exactly what PyYAML's safe loader builds, and still names lines in errors."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
import yaml

from bipedsim.errors import WorldSpecError
from bipedsim.specio import SpecReader, load_yaml

ROOT = Path(__file__).resolve().parents[1]

TRICKY = """\
plain: [yes, no, on, off, true, False, ~, null, '', "", 1e5, 1.0e5, 0777, 0x1f, 1_000, 12:30, .inf, -.Inf, .nan]
quoted: ['yes', "1.5", '~', "a: b"]
nested: {a: [1, [2, [3, {b: c}]]], 'k.with.dots': 1, 3: three, 1.5: x, null: n, true: t}
block: |
  two
  lines
folded: >
  one
  line
dupe: 1
dupe: 2
"""


def same(a: object, b: object) -> bool:
    """Equality that treats NaN as equal to NaN and also compares types (1 vs 1.0 vs True)."""
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    if type(a) is not type(b):
        return False
    if isinstance(a, dict):
        return list(a) == list(b) and all(same(a[k], b[k]) for k in a)  # type: ignore[index]
    if isinstance(a, list):
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b, strict=True))  # type: ignore[arg-type]
    return a == b


@pytest.mark.parametrize("text", [
    TRICKY,
    "when: 2001-12-14\n",  # a timestamp: left to the safe loader
    "base: {x: 1}\nchild: {<<: {x: 2}, y: 3}\n",  # a merge key without an anchor
    "tagged: !!str 12\nfloat: !!float 3\n",
    "a: &x [1, 2]\nb: *x\n",
    "- 1\n- 2\n",
    "",
])
def test_the_data_are_the_safe_loaders(text: str) -> None:
    _, data = load_yaml(text, "t.yaml", WorldSpecError)
    assert same(data, yaml.load(text, Loader=yaml.SafeLoader))


def test_bundled_files_load_as_with_the_safe_loader() -> None:
    files = sorted((ROOT / "worlds").glob("*.yaml")) + sorted((ROOT / "robots").glob("*.yaml"))
    assert len(files) >= 10
    for f in files:
        text = f.read_text()
        assert same(load_yaml(text, f, WorldSpecError)[1], yaml.load(text, Loader=yaml.SafeLoader)), f


def test_lines_are_found_when_an_error_needs_them(tmp_path: Path) -> None:
    text = "name: w\nobstacles:\n" + "".join(f"- {{shape: box, center: [{i}, 0]}}\n" for i in range(50))
    text += "sensor:\n  range.m: 3\n  list:\n    - 1\n    - {deep: [0, 1, 2]}\n"
    r = SpecReader.from_text(text, tmp_path / "w.yaml", WorldSpecError)
    assert r.line_of("obstacles[7].center[1]") == 10
    assert r.line_of("obstacles[7]") == 10
    assert r.line_of("sensor.range.m") == 54  # a key with dots is matched whole
    assert r.line_of("sensor.list[1].deep[2]") == 57
    assert r.line_of("sensor.missing") == 53  # the nearest parent that exists
    assert r.line_of("obstacles[999]") == 2
    with pytest.raises(WorldSpecError, match=r"w\.yaml:10: obstacles\[7\]\.center"):
        r.fail("obstacles[7].center", "bad")


def test_a_collection_as_key_is_the_safe_loaders_error() -> None:
    with pytest.raises(WorldSpecError, match="t.yaml:1: not valid YAML .found unhashable key"):
        load_yaml("? [a, b]\n: complex key\n", "t.yaml", WorldSpecError)


def test_several_documents_are_refused_as_before() -> None:
    with pytest.raises(WorldSpecError, match="not valid YAML"):
        load_yaml("a: 1\n---\nb: 2\n", "t.yaml", WorldSpecError)


def test_deep_nesting_is_refused_without_recursion() -> None:
    with pytest.raises(WorldSpecError, match="nested deeper than 100 levels"):
        load_yaml("[" * 150 + "]" * 150, "t.yaml", WorldSpecError)
    assert load_yaml("[" * 90 + "]" * 90, "t.yaml", WorldSpecError)[1] is not None
