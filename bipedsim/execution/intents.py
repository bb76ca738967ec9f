"""Intents: what a stage or a world event asks the executive's loop to do to the run.

Stages and the dynamic world never change the run themselves; they return intents, and the loop applies them
in order (:meth:`bipedsim.execution.executive.Executive.apply`), stopping once the run has ended.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any


@dataclass(frozen=True)
class Escalate:
    """Record an escalation (``kind`` and its data) in the report's ``escalations``."""

    kind: str
    data: Mapping[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class ChangeGoal:
    """Walk to a new goal from now on [m]."""

    goal_xy: tuple[float, float]


@dataclass(frozen=True)
class BlockEdge:
    """Block the route edge ``u``-``v`` where the robot stands at ``at_xy`` [m] (recorded as an escalation)."""

    u: str
    v: str
    at_xy: tuple[float, float]
    reason: str = "no progress"


@dataclass(frozen=True)
class Replan:
    """Plan a new route from where the robot stands (no route at all ends the run with ``no_route``).

    Ignored before the first route, which the run's start plans. ``why`` goes into the replan escalation.
    """

    why: str | None = None


@dataclass(frozen=True)
class LookAround:
    """Look around in the next cycle, when the sensor options ask for it after escalations."""


@dataclass(frozen=True)
class RestartProgressWindow:
    """Measure progress afresh from the next step, keeping the escalation level."""


@dataclass(frozen=True)
class GoalReached:
    """The robot stands at the goal: the run ends with success."""


@dataclass(frozen=True)
class Fail:
    """The run ends without reaching the goal, for ``reason``."""

    reason: str


Intent = Escalate | ChangeGoal | BlockEdge | Replan | LookAround | RestartProgressWindow | GoalReached | Fail
