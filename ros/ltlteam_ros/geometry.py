"""The workspace's geometry for driving: region points and polygons, which
region a pose lies in (the ``ltlteam`` package's ``Mission.contains`` and
``Mission.region_at``), and a point of the border two regions share."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Dict, List, Optional, Sequence, Tuple

if TYPE_CHECKING:
    import ltlteam

Point = Tuple[float, float]


def distance_to_segment(p: Point, a: Point, b: Point) -> float:
    (px, py), (ax, ay), (bx, by) = p, a, b
    dx, dy = bx - ax, by - ay
    length = dx * dx + dy * dy
    t = 0.0 if length == 0 else max(0.0, min(1.0, ((px - ax) * dx + (py - ay) * dy) / length))
    return math.hypot(px - (ax + t * dx), py - (ay + t * dy))


def _distance_to_boundary(p: Point, poly: Sequence[Sequence[float]]) -> float:
    n = len(poly)
    return min(distance_to_segment(p, tuple(poly[i]), tuple(poly[(i + 1) % n])) for i in range(n))


class Workspace:
    """Regions by name: their points, polygons and the borders between
    neighbours, from :meth:`ltlteam.Mission.geometry`; which region holds a
    pose, from the mission itself."""

    def __init__(self, mission: "ltlteam.Mission") -> None:
        self.mission = mission
        geometry = mission.geometry()
        self.points: Dict[str, Point] = {}
        self.polygons: Dict[str, List[List[float]]] = {}
        for r in geometry["regions"]:
            if r["point"] is not None:
                self.points[r["name"]] = (float(r["point"][0]), float(r["point"][1]))
            if r["polygon"]:
                self.polygons[r["name"]] = [[float(x), float(y)] for x, y in r["polygon"]]
        names = list(self.points)
        gaps = [
            math.dist(self.points[a], self.points[b])
            for i, a in enumerate(names)
            for b in names[i + 1 :]
        ]
        self.spacing = min(gaps) if gaps else 1.0
        self._borders: Dict[Tuple[str, str], Point] = {}

    def point(self, region: str) -> Point:
        if region not in self.points:
            raise ValueError(f"the region '{region}' has no position: give it 'at' or 'polygon' in the mission")
        return self.points[region]

    def has_polygons(self) -> bool:
        return bool(self.polygons)

    def region_of(self, p: Point, hint: Sequence[str] = ()) -> Optional[str]:
        """The region whose polygon holds ``p`` (the ``hint`` regions
        first), or, without polygons, the region of the nearest point."""
        if self.polygons:
            hint = [h for h in hint if h in self.polygons]
            return self.mission.region_at(p[0], p[1], hint=hint)
        return min(self.points, key=lambda n: math.dist(p, self.points[n]))

    def contains(self, region: str, p: Point) -> bool:
        """Whether ``p`` lies in the region's polygon (its border counts as
        inside); ``False`` for a region without one."""
        return region in self.polygons and self.mission.contains(region, p[0], p[1])

    def outside_by(self, region: str, p: Point) -> float:
        """How far ``p`` lies outside the region's polygon (0 inside or on
        its border)."""
        if self.contains(region, p):
            return 0.0
        return _distance_to_boundary(p, self.polygons[region])

    def border(self, a: str, b: str) -> Optional[Point]:
        """A point of the border regions ``a`` and ``b`` share: the middle of
        the stretch of ``a``'s outline that lies on ``b``'s, or ``None``
        without polygons."""
        key = (a, b) if a < b else (b, a)
        if key in self._borders:
            return self._borders[key]
        pa, pb = self.polygons.get(a), self.polygons.get(b)
        if not pa or not pb:
            return None
        scale = max(self.spacing, 1e-9)
        eps = 1e-6 * scale + 1e-9
        shared: List[Point] = []
        n = len(pa)
        for i in range(n):
            p, q = tuple(pa[i]), tuple(pa[(i + 1) % n])
            for k in range(9):
                t = k / 8
                s = (p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]))
                if _distance_to_boundary(s, pb) <= eps:
                    shared.append(s)
        if not shared:
            found = None
        else:
            # The middle of the shared stretch: the shared point nearest the
            # mean of the shared points.
            mx = sum(x for x, _ in shared) / len(shared)
            my = sum(y for _, y in shared) / len(shared)
            found = min(shared, key=lambda s: math.dist(s, (mx, my)))
        self._borders[key] = found
        return found
