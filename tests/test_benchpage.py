"""scripts/benchpage.py: the generated benchmarks page keeps one section per benchmark, with machine, date, load."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "scripts"))
import benchpage  # noqa: E402


def test_sections_are_replaced_one_at_a_time(tmp_path: Path) -> None:
    page = tmp_path / "benchmarks.md"
    benchpage.write_section("b-second", "Second", "python b.py", "| a |\n|---|\n| 1 |", 1.5, page)
    benchpage.write_section("a-first", "First", "python a.py --x", "first body", 0.5, page, load_after=0.75)
    benchpage.write_section("b-second", "Second", "python b.py", "| a |\n|---|\n| 2 |", 2.0, page)
    text = page.read_text()
    assert text.startswith(benchpage.HEADER)
    sections = benchpage.read_sections(page)
    assert list(sections) == ["a-first", "b-second"]  # sorted by key, each once
    assert "| 2 |" in sections["b-second"] and "| 1 |" not in text
    assert "`python a.py --x`" in sections["a-first"]
    assert "load average 0.5 at the start, 0.75 at the end" in sections["a-first"]
    assert "CPUs; Python " in sections["a-first"] and " UTC;" in sections["a-first"]


def test_bad_key_is_refused(tmp_path: Path) -> None:
    with pytest.raises(ValueError):
        benchpage.write_section("no spaces", "T", "c", "b", None, tmp_path / "p.md")


def test_bench_json_becomes_a_table(tmp_path: Path) -> None:
    row = {"world": "terrain", "reached_goal": True, "steps": 71, "route_length_m": 15.2, "path_length_m": 15.03,
           "sense_ms": 20.0, "costtogo_ms": 5.0, "footstep_ms": 4.5, "footstep_p95_ms": 30.0, "cycle_ms": 40.0,
           "wall_s": 9.0, "real_time_factor": 7.9, "cpu_real_time_factor": 8.5}
    data = {"platform": "x", "cpus": 2, "load_average": [1.25, 1.5], "runs": [row]}
    src = tmp_path / "b.json"
    src.write_text(json.dumps(data))
    page = tmp_path / "p.md"
    assert benchpage.main(["bench", str(src), "--page", str(page), "--command", "bipedsim bench terrain"]) == 0
    body = benchpage.read_sections(page)["bipedsim-bench"]
    assert "| terrain | yes | 71 | 15.2 | 15.0 |" in body
    assert "load average 1.25 at the start, 1.5 at the end" in body
    src.write_text("{}")
    assert benchpage.main(["bench", str(src), "--page", str(page)]) == 2  # not bench output: one line, exit 2


def test_run_writes_the_command_output(tmp_path: Path) -> None:
    script = tmp_path / "bench_hello.py"
    script.write_text('"""Says hello."""\nprint("hello 42 ms")\n')
    page = tmp_path / "p.md"
    assert benchpage.main(["run", "--page", str(page), "--", sys.executable, str(script)]) == 0
    body = benchpage.read_sections(page)["bench_hello"]
    assert "Says hello." in body and "```\nhello 42 ms\n```" in body
    failing = tmp_path / "bench_fail.py"
    failing.write_text("raise SystemExit(3)\n")
    assert benchpage.main(["run", "--page", str(page), "--", sys.executable, str(failing)]) == 3
    assert "bench_fail" not in benchpage.read_sections(page)  # a failed benchmark leaves the page as it was
