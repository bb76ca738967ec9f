"""The floor-plan graph of the route tier and the names reserved for routes over it.

A route runs from the pseudo-vertex ``start`` to ``goal``; the corner waypoints of a start or goal link along
the floor are named ``start.1``, ``start.2``, ... and ``goal.1``, ... Graph vertices may use none of these names.
"""

from __future__ import annotations

import math

import networkx as nx
import numpy as np

from bipedsim.errors import OptionsError
from bipedsim.planning.route.graph_auto import AutoGraphConfig, graph_from_world
from bipedsim.world import GraphSpec, World

#: Names of the pseudo-vertices a route starts and ends at. Graph vertices may not use them.
START = "start"
GOAL = "goal"
PSEUDO_VERTICES = (START, GOAL)


def link_owner(name: str) -> str | None:
    """``start``/``goal`` for a pseudo-vertex or one of its link waypoints (``start.2``), else None."""
    head, _, tail = name.partition(".")
    if head in PSEUDO_VERTICES and (not tail or tail.isdigit()):
        return head
    return None


def edge_key(u: str, v: str) -> tuple[str, str]:
    """The order-independent key of an undirected edge."""
    return (u, v) if u <= v else (v, u)


class RouteGraph:
    """The floor-plan graph: a networkx graph whose vertices carry ``xy`` and edges ``length_m``.

    Args:
        graph: vertices named by strings with attribute ``xy`` ((x, y) [m]); edges with ``length_m``.
        generated: True when the graph was generated from the walls (``graph: auto``).

    Raises:
        OptionsError: a vertex uses a name reserved for routes (:func:`link_owner`).
    """

    def __init__(self, graph: nx.Graph, generated: bool = False) -> None:
        for name in graph.nodes:
            if link_owner(str(name)) is not None:
                raise OptionsError(f"a graph vertex may not be named {name!r} (reserved for routes)")
        self.graph = graph
        self.generated = generated

    @classmethod
    def from_spec(cls, spec: GraphSpec, generated: bool = False) -> RouteGraph:
        """An explicit graph from the world file, with Euclidean edge lengths."""
        g = nx.Graph()
        for name, xy in spec.vertices.items():
            g.add_node(name, xy=(float(xy[0]), float(xy[1])))
        for u, v in spec.edges:
            g.add_edge(u, v, length_m=math.dist(spec.vertices[u], spec.vertices[v]))
        return cls(g, generated)

    @classmethod
    def from_world(cls, world: World, auto_config: AutoGraphConfig | None = None) -> RouteGraph:
        """The world's graph; generated from its walls when the world says ``graph: auto``."""
        if world.graph.auto:
            auto = graph_from_world(world, auto_config or AutoGraphConfig())
            return cls.from_spec(auto.to_spec(), generated=True)
        return cls.from_spec(world.graph)

    @property
    def names(self) -> tuple[str, ...]:
        """Vertex names in insertion order."""
        return tuple(self.graph.nodes)

    def position(self, name: str) -> tuple[float, float]:
        """(x, y) of a vertex [m]."""
        xy: tuple[float, float] = self.graph.nodes[name]["xy"]
        return xy

    def positions_xy(self) -> np.ndarray:
        """(n, 2) float64 vertex positions [m], in the order of :attr:`names`."""
        if self.graph.number_of_nodes() == 0:
            return np.zeros((0, 2))
        return np.array([self.graph.nodes[n]["xy"] for n in self.graph.nodes], dtype=float)

    def edges(self) -> list[tuple[str, str]]:
        """The edges as vertex name pairs, in networkx order."""
        return [(str(u), str(v)) for u, v in self.graph.edges]

    def has_edge(self, u: str, v: str) -> bool:
        return bool(self.graph.has_edge(u, v))
