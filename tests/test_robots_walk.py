"""Both bundled robots walk the terrain and a blocked hallway, every step checked on the ground truth.

The G1 uses the numerical leg IK and the biped the closed form; every executed foothold must be feasible on
the true map, every swing must clear the true terrain, and after every step each foot link must lie within
1 cm and 2 degrees of its foothold. The four runs are deterministic and run two at a time.
"""

from __future__ import annotations

import math
from typing import Any

import pytest
from world_runs import run_jobs

ROBOTS = ("g1", "biped")
WORLDS = ("terrain", "blocked_hallway")


@pytest.fixture(scope="module")
def runs() -> dict[str, dict[str, Any]]:
    jobs = {f"{robot}/{world}": (world, {"robot": robot}) for robot in ROBOTS for world in WORLDS}
    return run_jobs(jobs, workers=2)


@pytest.mark.parametrize("robot", ROBOTS)
@pytest.mark.parametrize("world", WORLDS)
def test_robot_walks_to_the_goal_on_valid_footholds(runs: dict[str, dict[str, Any]], robot: str, world: str) -> None:
    run = runs[f"{robot}/{world}"]
    report = run["report"]
    assert report["reached_goal"], report.get("failure")
    assert report["steps"] > 10
    assert run["violations"] == []
    distance_m, yaw_rad = run["max_foot_error"]
    assert distance_m <= 0.01 and yaw_rad <= math.radians(2.0)
