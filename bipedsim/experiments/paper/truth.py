"""Ground truth for the experiments: the exact height map of a building and full-knowledge plans on it, timed.

The yardstick of every length ratio is :meth:`FullKnowledge.yardstick`, the plan of an admissible search. Only a
complete one is an optimum (:func:`optimum_m`); a search that hit its cap gives no optimum, and every ratio to it
is "no data". Complete yardsticks are kept in a cache folder (``<work>/yardsticks``), keyed by the world (its
geometry, start and goal, not its name or file) and every setting of the search, so a later reproduction
reuses them.
"""

from __future__ import annotations

import dataclasses
import hashlib
import logging
import pickle
import time
from pathlib import Path
from typing import Any

from bipedsim.atomic import atomic_path
from bipedsim.planning.full_knowledge import (
    ADMISSIBLE,
    FullKnowledgePlan,
    full_knowledge_config,
    plan_with_full_knowledge,
)
from bipedsim.robot.spec import load_robot
from bipedsim.sensing.geometry_truth import DEFAULT_CELL_SIZE_M, geometric_heightmap
from bipedsim.sensing.heightmap import HeightMap
from bipedsim.world import World, load_world

log = logging.getLogger(__name__)

#: Expansion cap of a full-knowledge search: full reproduction and quick version. A cap in expansions, not
#: seconds, so whether a search completes does not depend on the machine or its load (the admissible search
#: of Fig. 7's office walk takes 3.7 million, about 40 s of processor time; those of Fig. 8's sparse corner more
#: than 5 million).
MAX_EXPANSIONS = 25_000_000
QUICK_MAX_EXPANSIONS = 1_000_000
#: Wall-clock cap of a full-knowledge search [s], a safety net far beyond what the expansion cap takes.
BUDGET_S = 3600.0
#: Bumped whenever a change to the planners makes cached yardsticks stale.
CACHE_VERSION = 2


def optimum_m(fk: FullKnowledgePlan) -> float | None:
    """The optimal path length [m] of a yardstick: its length when the search was admissible and complete,
    else None (a capped search's plan is no optimum)."""
    return fk.plan.path_length_m if fk.admissible and fk.plan.reached_goal else None


def optimum_text(fk: FullKnowledgePlan, digits: int = 2) -> str:
    """A table cell for a yardstick's length: the length, or ``no optimum: capped after N expansions``."""
    if optimum_m(fk) is not None:
        return f"{fk.plan.path_length_m:.{digits}f}"
    if not fk.admissible:
        return f"no optimum: weight {fk.heuristic_weight:.3g} is not admissible"
    return f"no optimum: {fk.plan.status.value}, capped after {fk.plan.expansions} expansions ({fk.total_s:.0f} s)"


def yardstick_label(fk: FullKnowledgePlan) -> str:
    """A figure legend for a yardstick's path: ``optimal (full knowledge)``, or what it is when no optimum."""
    if optimum_m(fk) is not None:
        return "optimal (full knowledge)"
    return f"admissible search, {fk.plan.status.value}: no optimum"


def yardstick_record(fk: FullKnowledgePlan) -> dict[str, Any]:
    """A yardstick's JSON record (``measures.json``): whether it is an optimum, its length and cost to make."""
    return {"admissible": fk.admissible, "complete": fk.plan.reached_goal, "status": fk.plan.status.value,
            "weight": fk.heuristic_weight, "length_m": fk.plan.path_length_m, "optimum_m": optimum_m(fk),
            "expansions": fk.plan.expansions, "time_s": fk.total_s}


class FullKnowledge:
    """Ground-truth height maps (one per building geometry, computed once) and full-knowledge plans on them.

    The yardstick of every length ratio is :meth:`yardstick`: the optimal plan of an admissible search (the
    footstep A* at the planner's admissible weight over the cost-to-go grid without body inflation, which never
    overestimates; full knowledge; a generous budget).

    Args:
        quick: cap every plan at :data:`QUICK_MAX_EXPANSIONS` instead of :data:`MAX_EXPANSIONS`.
        cache: folder of the yardstick cache (module notes); None: no cache.
    """

    def __init__(self, quick: bool, cache: Path | None = None) -> None:
        self.quick = quick
        self.cache = cache
        self.robot = load_robot("biped")
        self.max_expansions = QUICK_MAX_EXPANSIONS if quick else MAX_EXPANSIONS
        self.budget_s = BUDGET_S
        self._maps: dict[str, HeightMap] = {}
        self._yardsticks: dict[tuple[str, str], FullKnowledgePlan] = {}
        #: Geometry -> seconds its ground-truth map took.
        self.map_s: dict[str, float] = {}
        #: Processor time of the ground-truth maps and of the full-knowledge searches made so far [s].
        self.map_cpu_s = 0.0
        self.plan_cpu_s = 0.0
        #: Yardsticks searched and reused from the cache in this reproduction.
        self.searched = 0
        self.reused = 0

    def heightmap(self, world: World, geometry: str) -> HeightMap:
        """The ground-truth map of ``world``, shared by every world of the same ``geometry`` label."""
        if geometry not in self._maps:
            t0, c0 = time.perf_counter(), time.process_time()
            self._maps[geometry] = geometric_heightmap(world)
            self.map_s[geometry] = time.perf_counter() - t0
            self.map_cpu_s += time.process_time() - c0
        return self._maps[geometry]

    def plan(self, world: World, geometry: str, weight: float | str = 1.0,
             body_radius_m: float | None = None) -> FullKnowledgePlan:
        """Plan from the world's start to its goal knowing the whole map (see ``plan_with_full_knowledge``)."""
        hm = self.heightmap(world, geometry)
        t0 = time.process_time()
        fk = plan_with_full_knowledge(world, hm, self.robot, heuristic_weight=weight, body_radius_m=body_radius_m,
                                      budget_s=self.budget_s, max_expansions=self.max_expansions)
        self.plan_cpu_s += time.process_time() - t0
        log.info("  full knowledge %s (weight %.3g): %s, %d steps, %.2f m, %d expansions, %.2f s", world.name,
                 fk.heuristic_weight, fk.plan.status.value, fk.plan.steps, fk.plan.path_length_m, fk.plan.expansions,
                 fk.total_s)
        return fk

    def cache_key(self, world: World) -> str:
        """The yardstick cache key of ``world``: a hash of its geometry, start and goal and the search settings."""
        bare = dataclasses.replace(world, name="", description="", source=None)
        settings = (CACHE_VERSION, repr(bare), repr(self.robot), repr(full_knowledge_config()), ADMISSIBLE, 0.0,
                    self.max_expansions, self.budget_s, DEFAULT_CELL_SIZE_M)
        return hashlib.sha256(repr(settings).encode()).hexdigest()[:24]

    def adopt(self, world: World, geometry: str, fk: FullKnowledgePlan) -> None:
        """Take ``fk`` as the yardstick of ``world`` (one searched in another process, see
        :func:`search_yardsticks`)."""
        self._yardsticks[(world.name, geometry)] = fk

    def yardstick(self, world: World, geometry: str) -> FullKnowledgePlan:
        """The optimal plan from the world's (nominal) start to its goal: the admissible search (class notes),
        planned once per world and geometry, or read from the cache."""
        key = (world.name, geometry)
        if key in self._yardsticks:
            return self._yardsticks[key]
        path = self.cache / f"{self.cache_key(world)}.pickle" if self.cache is not None else None
        fk: FullKnowledgePlan | None = None
        if path is not None and path.exists():
            try:
                fk = pickle.loads(path.read_bytes())
            except (OSError, pickle.UnpicklingError, EOFError, AttributeError, TypeError) as exc:
                log.warning("ignoring the unreadable yardstick cache %s: %s", path, exc)
            if fk is not None:
                self.reused += 1
                log.info("  optimal plan of %s reused from %s: %d expansions, %.2f s when searched", world.name, path,
                         fk.plan.expansions, fk.total_s)
        if fk is None:
            fk = self.plan(world, geometry, ADMISSIBLE, 0.0)
            self.searched += 1
            if optimum_m(fk) is None:
                log.warning("the admissible search of %s ended %s after %d expansions: no optimum, its ratios read "
                            "'no data'", world.name, fk.plan.status.value, fk.plan.expansions)
            elif path is not None:
                with atomic_path(path) as tmp:
                    tmp.write_bytes(pickle.dumps(fk))
        self._yardsticks[key] = fk
        return fk


def search_yardsticks(quick: bool, cache: Path, worlds: list[tuple[str, str]]
                      ) -> tuple[list[FullKnowledgePlan], int]:
    """The yardsticks of ``worlds`` (world file and geometry label each), searched or read from the cache folder
    ``cache``: a whole reproduction's, in a process of their own while the executed runs go on.

    Returns:
        The plans, in the order of ``worlds``, and how many were searched (not read from the cache).
    """
    truth = FullKnowledge(quick, cache)
    plans = [truth.yardstick(load_world(path), geometry) for path, geometry in worlds]
    return plans, truth.searched
