"""The planners that the invariant suite (``tests/test_invariants.py``) runs on.

Every case of :data:`PLANNERS` gets every property of the suite: to test a new planner, add one
line to :data:`PLANNERS` (an id, a function that builds the planner, and ``fast=True`` if it
belongs in the default suite). Cases with ``fast=False`` run only under ``-m slow``, so that
the default suite stays fast: it covers one representative of each kind of planner.

A case is a planner on any track: the wedge's planners (configurations of circles and angles)
or a planner on a :class:`~wedgejax.tracks.GraphTrack` (edges and positions); the suite draws
its pairs and measures distances on the case's track (``invariant_tracks``). The planner is
built on first use, so that collecting the suite builds no kernel tables.
"""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Callable, Container, Mapping

import pytest

import wedgejax as wj
from wedgejax import tracks


@dataclasses.dataclass(frozen=True)
class Case:
    """One planner of the suite.

    Attributes:
        id: the test id (unique).
        build: makes the planner (called once, on first use of :attr:`planner`).
        fast: run in the default suite (otherwise only under ``-m slow``).
        node_domains: the domains are U', V', W' (0, 1 or 2 of P_i, P_f node points) and the
            declared jump set is "a robot at the junction v", so a robot at v does jump.
        lipschitz: C of the suite's continuity bound ``sup_t d(path, perturbed) <= C·δ``
            (the junction planner's retraction divides by the robots' normalized distances
            to v, so its paths are steeper than the wedge's).
    """

    id: str
    build: Callable[[], wj.AbstractPlanner] = dataclasses.field(compare=False, repr=False)
    fast: bool = False
    node_domains: bool = True
    lipschitz: float = 50.0

    @functools.cached_property
    def planner(self) -> wj.AbstractPlanner:
        """The planner, built once."""
        return self.build()


def network(n: int, route: str, fast: bool = False) -> Case:
    """The paper's two-robot planner on ``n`` circles with the named route policy."""
    return Case(f"network-{route}-n{n}", lambda: wj.NetworkPlanner(wj.Wedge(n), route), fast,
                node_domains=n >= 2)


def graph(n: int, k: int, fast: bool = False) -> Case:
    """The graph planner of ``k`` robots on ``n`` circles."""
    return Case(f"graph-k{k}-n{n}", lambda: wj.GraphPlanner(wj.Wedge(n), k), fast,
                node_domains=n >= 2)


def junction(name: str, track: Callable[[], tracks.GraphTrack], k: int, tc: int = 3,
             fast: bool = False) -> Case:
    """The junction planner of ``k`` robots on a one-junction track; ``tc`` its TC (3: the
    domains U', V', W', with J a robot at v)."""
    from wedgejax.planners import JunctionPlanner

    return Case(f"junction-{name}-k{k}", lambda: JunctionPlanner(track(), k), fast,
                node_domains=tc == 3, lipschitz=200.0)


def smoothed(name: str, track: Callable[[], tracks.GraphTrack], k: int, tc: int = 3,
             fast: bool = False) -> Case:
    """The smoothed planner of ``k`` robots on a track that is one junction once its vertices
    of degree 2 are merged away; ``tc`` as for :func:`junction`."""
    from wedgejax.planners import SmoothedPlanner

    return Case(f"smoothed-{name}-k{k}", lambda: SmoothedPlanner(track(), k), fast,
                node_domains=tc == 3, lipschitz=200.0)


def _figure_eight_with_prong() -> tracks.GraphTrack:
    """T(2, 1) with edges of different lengths and the prong running leaf → v."""
    return tracks.from_edges([("v", "v"), ("v", "v"), ("l", "v")], (1.0, 0.7, 1.3),
                             name="T(2,1)")


PLANNERS: tuple[Case, ...] = (
    network(1, "zigzag"),
    network(2, "zigzag"),
    network(3, "zigzag", fast=True),
    network(4, "zigzag"),
    network(1, "shortest"),
    network(2, "shortest"),
    network(3, "shortest"),
    network(4, "shortest"),
    graph(1, 1),
    graph(2, 1),
    graph(3, 1),
    graph(1, 2),
    graph(2, 2),
    graph(3, 2),
    graph(1, 3),
    graph(2, 3),
    graph(3, 3, fast=True),
    graph(1, 4),
    graph(2, 4),
    graph(3, 4),
    junction("star3", lambda: tracks.star(3), 1, tc=1),
    junction("star3", lambda: tracks.star(3), 2, tc=2),
    junction("star3", lambda: tracks.star(3), 3),
    junction("lollipop", lambda: tracks.junction(1, 1), 1, tc=2),
    junction("lollipop", lambda: tracks.junction(1, 1), 2, fast=True),
    junction("lollipop", lambda: tracks.junction(1, 1), 3),
    junction("T21", lambda: tracks.junction(2, 1), 2),
    junction("T21", lambda: tracks.junction(2, 1), 3),
    junction("T21-lengths", _figure_eight_with_prong, 2),
    junction("T12", lambda: tracks.junction(1, 2), 2),
    junction("T20", lambda: tracks.junction(2, 0), 2),
    junction("star4", lambda: tracks.star(4), 2),
    smoothed("lollipop3", lambda: tracks.lollipop(), 1, tc=2),
    smoothed("lollipop3", lambda: tracks.lollipop(), 2),
    smoothed("lollipop3", lambda: tracks.lollipop(), 3),
)
"""Every planner of the suite; ``fast=True`` marks the default (fast) subset."""

_ids = [case.id for case in PLANNERS]
if len(set(_ids)) != len(_ids):
    raise AssertionError(f"planner ids must be unique: {_ids}")


def params(where: Callable[[Case], bool] = lambda case: True,
           xfail: Mapping[str, str] | None = None, fast: Container[str] | None = None) -> list:
    """The cases as ``pytest.param(case, id=...)``, the slow ones marked ``slow``.

    Args:
        where: keep only the cases it accepts (it must not build the planner).
        fast: the ids of the cases that run in the default suite (default: those marked
            ``fast=True``).
        xfail: case id → reason, for properties a planner is known to break (a strict
            ``xfail``: the test fails once the planner is fixed, so the mark is removed then).
    """
    xfail = dict(xfail or {})
    unknown = set(xfail) - set(_ids)
    if unknown:
        raise ValueError(f"xfail names unknown cases: {sorted(unknown)}")
    out = []
    for case in PLANNERS:
        if not where(case):
            continue
        marks = [] if (case.id in fast if fast is not None else case.fast) else [pytest.mark.slow]
        if case.id in xfail:
            marks.append(pytest.mark.xfail(strict=True, reason=xfail[case.id]))
        out.append(pytest.param(case, id=case.id, marks=marks))
    return out
