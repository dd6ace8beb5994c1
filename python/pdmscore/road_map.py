"""The scene's version-2 map for the score, with shapely (NAVSIM's PDMDrivableMap and route
dictionaries): drivable-area polygons, lane surfaces, the on-route lanes (the route's lanes and
their same-direction neighbours) and PDM-Closed's starting lane and centerline."""

import numpy as np
import shapely.geometry as sg
from shapely.strtree import STRtree

from .path import Path


def _polygon(ring):
    p = sg.Polygon([tuple(q) for q in ring])
    return p if p.is_valid else p.buffer(0)


def _lane_surface(lane):
    if len(lane.get("polygon", [])) >= 3:
        return lane["polygon"]
    left, right = lane.get("left_boundary", []), lane.get("right_boundary", [])
    if len(left) >= 2 and len(right) >= 2:
        return list(left) + list(reversed(right))
    return None


def _heading_points(points):
    pts = [np.asarray(points[0], float)]
    for p in points[1:]:
        if np.hypot(*(np.asarray(p, float) - pts[-1])) >= 1e-3:
            pts.append(np.asarray(p, float))
    pts = np.array(pts)
    n = len(pts)
    headings = np.zeros(n)
    for i in range(n):
        a, b = (i, i + 1) if i + 1 < n else (max(i - 1, 0), i)
        headings[i] = np.arctan2(pts[b, 1] - pts[a, 1], pts[b, 0] - pts[a, 0])
    return np.column_stack([pts, headings])


class RoadMap:
    def __init__(self, scene):
        self.areas = [(_polygon(a["polygon"]), a["kind"]) for a in scene.get("drivable_area", [])]
        self.area_tree = STRtree([p for p, _ in self.areas]) if self.areas else None
        self.lanes = scene.get("lanes", [])
        self.index = {lane["id"]: i for i, lane in enumerate(self.lanes)}
        self.surfaces = []
        for lane in self.lanes:
            ring = _lane_surface(lane)
            self.surfaces.append(_polygon(ring) if ring is not None else None)
        self.centerlines = [_heading_points(lane["centerline"]) for lane in self.lanes]
        self.rank = {}
        self.in_route = set()
        frontier = []
        for r, lane_id in enumerate(scene.get("route", [])):
            i = self.index.get(lane_id)
            if i is None or i in self.rank:
                continue
            self.rank[i] = r
            self.in_route.add(i)
            frontier.append(i)
        self.has_route = bool(frontier)
        while frontier:
            i = frontier.pop(0)
            for side in ("left_neighbour", "right_neighbour"):
                n = self.lanes[i].get(side)
                if not n or not n["same_direction"]:
                    continue
                j = self.index.get(n["id"])
                if j is not None and j not in self.rank:
                    self.rank[j] = self.rank[i]
                    frontier.append(j)
        self.on_route = set(self.rank)

    @property
    def has_area(self):
        return bool(self.areas)

    @property
    def has_surfaces(self):
        return any(s is not None for s in self.surfaces)

    def in_area(self, x, y):
        pt = sg.Point(x, y)
        return any(p.contains(pt) for p, _ in self.areas)

    def in_intersection(self, x, y):
        pt = sg.Point(x, y)
        return any(k == "intersection" and p.contains(pt) for p, k in self.areas)

    def lanes_containing(self, x, y):
        pt = sg.Point(x, y)
        return [i for i, s in enumerate(self.surfaces) if s is not None and s.contains(pt)]

    def in_route_lane(self, x, y):
        pt = sg.Point(x, y)
        return any(self.surfaces[i] is not None and self.surfaces[i].contains(pt) for i in self.on_route)

    def distance_outside(self, x, y):
        if self.in_area(x, y):
            return 0.0
        pt = sg.Point(x, y)
        return min(p.distance(pt) for p, _ in self.areas)

    def starting_lane(self, rear_axle, centre, footprint):
        """AbstractPDMPlanner._get_starting_lane over the on-route lanes."""
        x, y, heading = rear_axle
        axle = sg.Point(x, y)
        best, best_error = None, np.inf
        for i in sorted(self.on_route):
            s = self.surfaces[i]
            if s is None or not s.intersects(axle):
                continue
            cl = self.centerlines[i]
            k = int(np.argmin(np.hypot(cl[:, 0] - x, cl[:, 1] - y)))
            error = abs(np.arctan2(np.sin(cl[k, 2] - heading), np.cos(cl[k, 2] - heading)))
            if error < best_error:
                best, best_error = i, error
        if best is not None:
            return best
        c = sg.Point(*centre)
        box = sg.Polygon(footprint)
        closest = np.inf
        for i in sorted(self.on_route):
            s = self.surfaces[i]
            if s is None:
                continue
            if s.contains(c):
                return i
            d = s.distance(box)
            if d < closest:
                best, closest = i, d
        if best is not None:
            return best
        for i in sorted(self.on_route):
            d = sg.LineString(self.centerlines[i][:, :2]).distance(c) if len(self.centerlines[i]) > 1 else np.inf
            if d < closest:
                best, closest = i, d
        return best

    def centerline(self, start):
        """The lanes' centerlines from `start` on, following on-route successors (the route's own
        lanes first), at most 30 lanes."""
        rows, seen, lane = [], set(), start
        for _ in range(30):
            if lane is None or lane in seen:
                break
            seen.add(lane)
            rows.extend(self.centerlines[lane])
            nxt = None
            for sid in self.lanes[lane].get("successors", []):
                j = self.index.get(sid)
                if j is None or j not in self.rank:
                    continue
                if nxt is None or self.rank[j] > self.rank[nxt] or (
                        self.rank[j] == self.rank[nxt] and j in self.in_route and nxt not in self.in_route):
                    nxt = j
            lane = nxt
        return Path(np.array(rows)) if rows else None
