"""The footstep tier's one configuration (:class:`FootstepConfig`, the ``footsteps:`` section of the run
options) and the search budget (:class:`SearchBudget`: seconds or expansions, never both)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Literal

from bipedsim import limits
from bipedsim.errors import OptionsError
from bipedsim.planning.footsteps.terrain import TerrainConfig

HeuristicName = Literal["costtogo", "euclidean"]


@dataclass(frozen=True)
class SearchBudget:
    """How long one footstep search may run: a wall-clock budget or an expansion budget, exactly one of them.

    An expansion budget never reads the clock for a cap: the search, and so the plan, does not depend on the
    machine's speed or load (deterministic by construction).

    Attributes:
        seconds: wall-clock budget [s] (terrain preparation included); the config's ``max_expansions`` still
            caps the expansions.
        expansions: expansion budget.
    """

    seconds: float | None = None
    expansions: int | None = None

    def __post_init__(self) -> None:
        if (self.seconds is None) == (self.expansions is None):
            raise OptionsError("a search budget is either seconds or expansions, exactly one of them")
        if self.seconds is not None and not self.seconds > 0:
            raise OptionsError(f"a search budget in seconds must be positive, got {self.seconds}")
        if self.expansions is not None and self.expansions < 1:
            raise OptionsError(f"a search budget in expansions must be at least 1, got {self.expansions}")

    @classmethod
    def of_seconds(cls, seconds: float) -> SearchBudget:
        return cls(seconds=float(seconds))

    @classmethod
    def of_expansions(cls, expansions: int) -> SearchBudget:
        return cls(expansions=int(expansions))

    @property
    def deterministic(self) -> bool:
        """True for an expansion budget."""
        return self.expansions is not None

    def scaled(self, factor: float) -> SearchBudget:
        """The budget times ``factor`` (expansions rounded down, at least 1)."""
        if self.expansions is not None:
            return SearchBudget.of_expansions(max(1, int(self.expansions * factor)))
        assert self.seconds is not None
        return SearchBudget.of_seconds(self.seconds * factor)


@dataclass(frozen=True)
class FootstepConfig:
    """Every setting of the footstep tier, with the defaults of a run.

    Attributes:
        heuristic: ``costtogo`` (the mid tier) or ``euclidean`` (straight line to the subgoal).
        budget_s: wall-clock planning budget per cycle [s]; the best partial plan is used when it runs out.
        budget_expansions: if set, an expansion budget replaces the wall-clock budget (deterministic mode:
            no wall-clock cap at all, see :attr:`budget`).
        window_m: side of the square window around the robot the search may use [m]; None: the whole map.
        horizon_m: the search goal is a point this far ahead along the cost-to-go descent when the subgoal is
            farther [m] (receding horizon: every cycle replans anyway).
        goal_tolerance_m: tolerance of the final goal for the feet midpoint [m].
        heuristic_weight: weight of the heuristic in the A* priority (1 = plain A*, the cost per metre of the
            cheapest straight step). Above 1 the search, seeded with the previous plan, only extends that plan
            from its end (its deepest state always has the lowest priority), so the walk keeps every lateral
            detour of earlier plans and zigzags. Searches that want weights below 1 (optimal full-knowledge
            plans) pass ``heuristic_weight`` to :meth:`FootstepPlanner.plan` per call.
        far_heuristic_weight: the weight when the search aims at a subgoal beyond the horizon (the sensed
            frontier is at the robot's feet, so there is no local goal): only a partial plan can come back,
            and a greedier search reaches farther within the budget.
        anytime_weight: with a value above ``heuristic_weight``, the anytime search (ARA*): a first plan at this
            weight, then improved round by round, the weight lowered by ``anytime_weight_step`` down to
            ``heuristic_weight`` while the budget lasts, reusing the search; the plan's ``epsilon`` is the bound
            reached. None: plain A* at ``heuristic_weight``.
        anytime_weight_step: the weight's decrease per round of the anytime search.
        far_max_expansions: expansion cap of such a far search (it can only end partial; the cap keeps its
            cycle in milliseconds rather than the whole budget).
        local_max_expansions: expansion cap of a search for a receding-horizon (local) goal, times the cycle's
            budget factor: a local goal that the lattice cannot reach from here (on stairs seen only in part,
            the search empties the whole window after 160 k expansions, about 270 ms) ends with the best
            partial plan instead. Complete local plans take a few thousand expansions.
        local_goal_tolerance_m: goal tolerance of a receding-horizon (local) goal and of a subgoal that is not
            the final goal [m].
        min_local_goal_distance_m: a local goal nearer than this to the robot is no goal: the search then aims
            at the subgoal itself with ``far_heuristic_weight`` [m].
        window_snap_m: the window centre is snapped to multiples of this [m] (reuse across cycles); 0: none.
        check_every: expansions between wall-clock checks (seconds budgets only).
        unreachable_penalty: heuristic added for positions the heuristic grid marks unreachable (cost units);
            such states are searched last rather than pruned (the mid tier's body inflation is conservative).
        check_start_feasible: reject a start whose stance foot is not a feasible foothold (START_INVALID).
        max_expansions: expansion cap of a search under a seconds budget.
        terrain: foothold and swing settings (``footsteps.terrain.*``).
    """

    heuristic: HeuristicName = "costtogo"
    budget_s: float = 1.0
    budget_expansions: int | None = None
    window_m: float | None = 6.0
    horizon_m: float = 2.0
    goal_tolerance_m: float = 0.25
    heuristic_weight: float = 1.0
    far_heuristic_weight: float = 1.5
    far_max_expansions: int = 2500
    local_max_expansions: int = 20000
    anytime_weight: float | None = None
    anytime_weight_step: float = 0.5
    local_goal_tolerance_m: float = 0.4
    min_local_goal_distance_m: float = 0.6
    window_snap_m: float = 1.0
    check_every: int = 256
    unreachable_penalty: float = 1000.0
    check_start_feasible: bool = False
    max_expansions: int = 5_000_000
    terrain: TerrainConfig = field(default_factory=TerrainConfig)

    def __post_init__(self) -> None:
        if self.heuristic not in ("costtogo", "euclidean"):
            raise OptionsError(f"footsteps.heuristic must be costtogo or euclidean, got {self.heuristic!r}")
        for name in ("budget_s", "horizon_m", "goal_tolerance_m", "local_goal_tolerance_m"):
            if not _finite(getattr(self, name)) > 0:
                raise OptionsError(f"footsteps.{name} must be positive, got {getattr(self, name)}")
        if self.window_m is not None and not _finite(self.window_m) > 0:
            raise OptionsError(f"footsteps.window_m must be positive or null, got {self.window_m}")
        for name in ("min_local_goal_distance_m", "window_snap_m", "unreachable_penalty"):
            if not _finite(getattr(self, name)) >= 0:
                raise OptionsError(f"footsteps.{name} must be >= 0, got {getattr(self, name)}")
        if self.budget_expansions is not None and self.budget_expansions < 1:
            raise OptionsError(f"footsteps.budget_expansions must be at least 1, got {self.budget_expansions}")
        for name in ("check_every", "max_expansions", "far_max_expansions", "local_max_expansions"):
            if getattr(self, name) < 1:
                raise OptionsError(f"footsteps.{name} must be at least 1, got {getattr(self, name)}")
        for name in ("budget_expansions", "max_expansions"):
            value = getattr(self, name)
            too_many = None if value is None else limits.EXPANSIONS.exceeded(value)
            if too_many is not None:
                raise OptionsError(f"footsteps.{name}: {too_many}")
        for name in ("heuristic_weight", "far_heuristic_weight"):
            if not _finite(getattr(self, name)) >= 1.0:
                raise OptionsError(f"footsteps.{name} must be >= 1, got {getattr(self, name)}")
        if self.anytime_weight is not None and not _finite(self.anytime_weight) >= 1.0:
            raise OptionsError(f"footsteps.anytime_weight must be >= 1 or null, got {self.anytime_weight}")
        if not _finite(self.anytime_weight_step) > 0:
            raise OptionsError(f"footsteps.anytime_weight_step must be positive, got {self.anytime_weight_step}")
        if not isinstance(self.terrain, TerrainConfig):
            raise OptionsError(f"footsteps.terrain must be a terrain section, got {self.terrain!r}")

    @property
    def budget(self) -> SearchBudget:
        """The search budget of a cycle: ``budget_expansions`` when set, else ``budget_s``."""
        if self.budget_expansions is not None:
            return SearchBudget.of_expansions(self.budget_expansions)
        return SearchBudget.of_seconds(self.budget_s)


def check_search_weight(weight: float) -> float:
    """A per-call heuristic weight: any finite weight >= 0 (0 = uniform-cost search, below 1 = optimal plans
    with an admissible heuristic); raises :class:`OptionsError` otherwise."""
    if not _finite(weight) >= 0:
        raise OptionsError(f"heuristic_weight must be a finite number >= 0, got {weight}")
    return float(weight)


def _finite(value: float) -> float:
    """``value``, or NaN when it is not finite (so that every comparison with it fails)."""
    return value if math.isfinite(value) else math.nan
