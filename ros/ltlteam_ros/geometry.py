"""The workspace's geometry for driving: region points and polygons, which
region a pose lies in, and a point of the border two regions share."""

from __future__ import annotations

import math
from typing import Dict, List, Optional, Sequence, Tuple

Point = Tuple[float, float]


def inside(p: Point, poly: Sequence[Sequence[float]]) -> bool:
    """Whether ``p`` lies in the polygon (even-odd rule; the border counts
    as inside)."""
    x, y = p
    n = len(poly)
    hit = False
    for i in range(n):
        (x1, y1), (x2, y2) = poly[i], poly[(i + 1) % n]
        if _on_segment(p, (x1, y1), (x2, y2)):
            return True
        if (y1 > y) != (y2 > y):
            cross = x1 + (y - y1) * (x2 - x1) / (y2 - y1)
            if cross > x:
                hit = not hit
    return hit


def _on_segment(p: Point, a: Point, b: Point, eps: float = 1e-9) -> bool:
    (px, py), (ax, ay), (bx, by) = p, a, b
    cross = (bx - ax) * (py - ay) - (by - ay) * (px - ax)
    if abs(cross) > eps * max(1.0, math.hypot(bx - ax, by - ay)):
        return False
    return min(ax, bx) - eps <= px <= max(ax, bx) + eps and min(ay, by) - eps <= py <= max(ay, by) + eps


def _distance_to_segment(p: Point, a: Point, b: Point) -> float:
    (px, py), (ax, ay), (bx, by) = p, a, b
    dx, dy = bx - ax, by - ay
    length = dx * dx + dy * dy
    t = 0.0 if length == 0 else max(0.0, min(1.0, ((px - ax) * dx + (py - ay) * dy) / length))
    return math.hypot(px - (ax + t * dx), py - (ay + t * dy))


def _distance_to_boundary(p: Point, poly: Sequence[Sequence[float]]) -> float:
    n = len(poly)
    return min(_distance_to_segment(p, tuple(poly[i]), tuple(poly[(i + 1) % n])) for i in range(n))


class Workspace:
    """Regions by name: their points, polygons and the borders between
    neighbours, from :meth:`ltlteam.Mission.geometry`."""

    def __init__(self, geometry: dict) -> None:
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
            for name in list(hint) + list(self.polygons):
                poly = self.polygons.get(name)
                if poly and inside(p, poly):
                    return name
            return None
        return min(self.points, key=lambda n: math.dist(p, self.points[n]))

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
