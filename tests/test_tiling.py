"""The long building (a world repeated along x) and the bench that times it."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import pytest

from bipedsim.errors import OptionsError
from bipedsim.planning.route import Route, RoutePlanner
from bipedsim.world import load_world
from bipedsim.world.tiling import repeat_along_x


def test_office_twice_as_long_joins_into_one_building_with_a_route_twice_as_long() -> None:
    office = load_world("office")
    long = repeat_along_x(office, 2)
    assert long.name == "office_x2" and long.size_xy == (80.0, 24.0)
    assert len(long.graph.vertices) == 2 * len(office.graph.vertices)
    assert ("hall_e", "hall_w_2") in long.graph.edges
    # the shared boundary wall is gone, the outer walls at x = 0 and x = 80 remain
    on_40 = [w for w in long.walls if w.start_xy[0] == w.end_xy[0] == 40.0]
    assert not on_40
    assert any(w.start_xy[0] == w.end_xy[0] == 80.0 for w in long.walls)
    assert long.goal.position_xy == (office.goal.position_xy[0] + 40.0, office.goal.position_xy[1])
    short = RoutePlanner(office).plan(office.start.position_xy, office.goal.position_xy)
    twice = RoutePlanner(long).plan(long.start.position_xy, long.goal.position_xy)
    assert isinstance(short, Route) and isinstance(twice, Route)
    assert twice.length_m == pytest.approx(short.length_m + 40.0, abs=0.5)
    assert math.dist(twice.waypoints_xy[-1], long.goal.position_xy) < 1e-9


def test_repeat_rejects_bad_input() -> None:
    with pytest.raises(OptionsError):
        repeat_along_x(load_world("office"), 0)


def test_bench_times_the_long_building_too() -> None:
    proc = subprocess.run([sys.executable, "-m", "bipedsim", "bench", "trap", "--budget-expansions", "2000",
                           "--max-steps", "3", "--json"], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    runs = out["runs"]
    assert [r["world"] for r in runs] == ["trap", "trap_x2"]
    assert len(out["date_utc"]) == 16 and len(out["load_average"]) == 2  # what docs/benchmarks.md states
    for r in runs:
        assert r["steps"] <= 3 and r["cycle_ms"] > 0 and r["cpu_s"] > 0
    assert runs[1]["route_length_m"] > runs[0]["route_length_m"]
