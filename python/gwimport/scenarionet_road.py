"""The version-2 road map of a ScenarioNet scenario: lane surfaces, the lane graph, the drivable
area and the ego's route, with what had to be inferred counted for the import report.

- Surfaces: a lane's `polygon` (nuScenes lanes); else its centerline widened by its per-point
  `width` (Waymo, nuPlan: left and right half widths, held to [1, 2.5] m); else by 1.8 m each side
  (nuScenes lane connectors carry only a centerline).
- Graph: `entry_lanes`/`exit_lanes` and `left_neighbor`/`right_neighbor` where the dataset has
  them (Waymo, nuPlan); else successors from endpoints (an end within 1 m of a start, headings
  within 60 degrees) and neighbours from parallel centerlines 2-5 m to the side.
- Intersections: Waymo's `interpolating` lanes, or nuScenes' connectors (lanes without a polygon);
  each group of three or more overlapping intersection lanes adds its convex hull as an
  intersection area (nuScenes' own intersection polygons are not in ScenarioNet's files).
- Drivable area: every lane surface, the intersection hulls, and Waymo's driveways (car parks).
- Route: the lanes the logged ego's centre passes through, in order, from the first kept step.
"""

import math
from collections import Counter

import numpy as np
from shapely.geometry import LineString, MultiPoint, Point, Polygon
from shapely.ops import unary_union
from shapely.strtree import STRtree

LANE_ID_BASE = 1_000_000   # above every map element id the importer writes
DEFAULT_HALF_WIDTH = 1.8   # m
HALF_WIDTH_RANGE = (1.0, 2.5)
SUCCESSOR_GAP = 1.0        # m between an end and a start
SUCCESSOR_ANGLE = math.radians(60)
NEIGHBOUR_OFFSET = (2.0, 5.0)  # m, centerline to centerline
SAME_DIRECTION = math.radians(30)
ROUTE_ANGLE = math.radians(60)
SPEED_BOUND = 1000.0


class _Index:
    """Indices of the geometries near a query (shapely 1.8 and 2 both)."""

    def __init__(self, geoms):
        try:
            self.tree, self.items = STRtree(geoms, items=list(range(len(geoms)))), True
        except TypeError:
            self.tree, self.items = STRtree(geoms), False

    def query(self, geom):
        return self.tree.query_items(geom) if self.items else [int(i) for i in self.tree.query(geom)]


def _points(raw, minimum):
    pts = np.asarray(raw if raw is not None else [], dtype=np.float64)
    if pts.ndim != 2 or pts.shape[1] < 2 or len(pts) < minimum or not np.all(np.isfinite(pts[:, :2])):
        return None
    pts = pts[:, :2]
    keep = np.concatenate([[True], np.hypot(*(pts[1:] - pts[:-1]).T) > 1e-6])
    pts = pts[keep]
    return pts if len(pts) >= minimum else None


def _headings(pts):
    d = np.diff(pts, axis=0)
    h = np.arctan2(d[:, 1], d[:, 0])
    return np.concatenate([h, h[-1:]])


def _angle(a, b):
    return abs((a - b + math.pi) % (2 * math.pi) - math.pi)


def _widened(pts, half_widths):
    """The ring between the centerline offset left and right by per-point half widths."""
    h = _headings(pts)
    # Vertex normals from the mean of the adjacent segments' headings.
    mid = h.copy()
    mid[1:-1] = np.arctan2(np.sin(h[:-2]) + np.sin(h[1:-1]), np.cos(h[:-2]) + np.cos(h[1:-1]))
    nx, ny = -np.sin(mid), np.cos(mid)
    left = pts + np.stack([nx, ny], 1) * half_widths[:, :1]
    right = pts - np.stack([nx, ny], 1) * half_widths[:, 1:2]
    ring = Polygon(np.concatenate([left, right[::-1]]))
    if not ring.is_valid:
        ring = ring.buffer(0)
    if ring.geom_type == "MultiPolygon":
        ring = max(ring.geoms, key=lambda g: g.area)
    return ring


def _surface(feat, pts):
    """(shapely polygon, how it was made)."""
    poly = _points(feat.get("polygon"), 3)
    if poly is not None:
        if np.allclose(poly[0], poly[-1]) and len(poly) > 3:
            poly = poly[:-1]
        p = Polygon(poly)
        if not p.is_valid:
            p = p.buffer(0)
        if p.geom_type == "MultiPolygon":
            p = max(p.geoms, key=lambda g: g.area)
        if p.area > 0.1:
            return p, "polygon"
    width = np.asarray(feat.get("width") if feat.get("width") is not None else [], dtype=np.float64)
    if width.ndim == 2 and width.shape[1] == 2 and len(width) == len(np.asarray(feat["polyline"])) \
            and np.all(np.isfinite(width)) and len(pts) == len(width):
        p = _widened(pts, np.clip(width, *HALF_WIDTH_RANGE))
        if p.is_valid and p.area > 0.1:
            return p, "width"
    return LineString(pts).buffer(DEFAULT_HALF_WIDTH, cap_style=2), "default width"


def _ids(values, known):
    out = []
    for v in values if isinstance(values, (list, tuple)) else []:
        fid = str(v.get("feature_id") if isinstance(v, dict) else v)
        if fid in known and known[fid] not in out:
            out.append(known[fid])
    return out


def _speed_limit(feat):
    for key, scale in (("speed_limit_kmh", 1 / 3.6), ("speed_limit_mph", 0.44704)):
        v = feat.get(key)
        if isinstance(v, (int, float)) and math.isfinite(v) and 0 < v * scale <= SPEED_BOUND:
            return float(v) * scale
    return None


class Lane:
    def __init__(self, index, fid, feat, pts, crop):
        self.id = LANE_ID_BASE + index
        self.fid, self.feat, self.pts = fid, feat, pts
        self.surface, self.made = _surface(feat, pts)
        self.surface = self.surface.intersection(crop) if not crop.contains(self.surface) else self.surface
        self.heading = _headings(pts)
        self.successors, self.predecessors = [], []
        self.left = self.right = None
        self.intersection = False
        self.speed_limit = _speed_limit(feat)


def _infer_successors(lanes):
    starts = np.array([l.pts[0] for l in lanes])
    for a in lanes:
        gap = np.hypot(*(starts - a.pts[-1]).T)
        for j in np.nonzero(gap <= SUCCESSOR_GAP)[0]:
            b = lanes[j]
            if b is not a and _angle(a.heading[-1], b.heading[0]) <= SUCCESSOR_ANGLE:
                a.successors.append(b.id)
                b.predecessors.append(a.id)


def _infer_neighbours(lanes, tree, lines):
    for a in lanes:
        if a.left is not None and a.right is not None:
            continue
        m = len(a.pts) // 2
        p, h = a.pts[m], a.heading[m]
        best = {}
        for j in tree.query(Point(p).buffer(NEIGHBOUR_OFFSET[1])):
            b = lanes[int(j)]
            if b is a:
                continue
            q = lines[int(j)].interpolate(lines[int(j)].project(Point(p)))
            dx, dy = q.x - p[0], q.y - p[1]
            dist = math.hypot(dx, dy)
            if not NEIGHBOUR_OFFSET[0] <= dist <= NEIGHBOUR_OFFSET[1]:
                continue
            k = min(int(np.argmin(np.hypot(*(b.pts - [q.x, q.y]).T))), len(b.pts) - 1)
            delta = _angle(h, b.heading[k])
            if SAME_DIRECTION < delta < math.pi - SAME_DIRECTION:
                continue
            lateral = -math.sin(h) * dx + math.cos(h) * dy  # > 0: to the left
            along = math.cos(h) * dx + math.sin(h) * dy
            if abs(along) > 1.0:
                continue
            side = "left" if lateral > 0 else "right"
            if side not in best or dist < best[side][0]:
                best[side] = (dist, b.id, delta <= SAME_DIRECTION)
        for side, (_, bid, same) in best.items():
            if getattr(a, side) is None:
                setattr(a, side, (bid, same))


def _intersection_hulls(lanes):
    inside = [l for l in lanes if l.intersection]
    if not inside:
        return []
    tree = _Index([l.surface for l in inside])
    parent = list(range(len(inside)))

    def root(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for i, l in enumerate(inside):
        for j in tree.query(l.surface):
            j = int(j)
            if j != i and inside[j].surface.intersects(l.surface):
                parent[root(i)] = root(j)
    groups = {}
    for i in range(len(inside)):
        groups.setdefault(root(i), []).append(inside[i])
    hulls = []
    for g in groups.values():
        if len(g) < 3:
            continue
        hull = MultiPoint(np.concatenate([l.pts for l in g])).convex_hull
        if hull.geom_type == "Polygon" and hull.area > 1.0:
            hulls.append(unary_union([hull] + [l.surface for l in g]).convex_hull)
    return hulls


def _route(lanes, ego_xy, ego_heading):
    """The lanes whose surface the ego's centre is in, in order; at each step the lane of before
    while it still holds the ego, else a successor, else the one heading most like the ego."""
    tree = _Index([l.surface for l in lanes])
    by_id = {l.id: l for l in lanes}
    route = []
    for (x, y), h in zip(ego_xy, ego_heading):
        pt = Point(x, y)
        cands = []
        for j in tree.query(pt):
            lane = lanes[int(j)]
            if not lane.surface.contains(pt):
                continue
            k = int(np.argmin(np.hypot(lane.pts[:, 0] - x, lane.pts[:, 1] - y)))
            delta = _angle(h, lane.heading[k])
            if delta <= ROUTE_ANGLE:
                cands.append((delta, lane.id))
        if not cands:
            continue
        ids = [c[1] for c in cands]
        if route and route[-1] in ids:
            continue
        if route:
            following = [i for i in ids if i in by_id[route[-1]].successors]
            chosen = following[0] if following else min(cands)[1]
        else:
            chosen = min(cands)[1]
        if len(route) >= 2 and route[-2] == chosen:
            route.pop()  # back into the lane of before: a wobble at a boundary, not a new lane
            continue
        route.append(chosen)
    return route


def build(features, ego_xy, ego_heading, crop_metres, dropped):
    """Returns (lanes, areas [(kind, shapely polygon)], route, report lines)."""
    ego_points = MultiPoint([tuple(p) for p in ego_xy])
    crop = ego_points.buffer(crop_metres + 50.0)
    lanes, known = [], {}
    for fid, feat in features.items():
        kind = str(feat.get("type", "")) if isinstance(feat, dict) else ""
        if not kind.startswith("LANE_"):
            continue
        pts = _points(feat.get("polyline"), 2)
        if pts is None:
            continue
        if np.min(np.hypot(pts[:, None, 0] - ego_xy[None, :, 0],
                           pts[:, None, 1] - ego_xy[None, :, 1])) > crop_metres:
            continue
        lane = Lane(len(lanes), str(fid), feat, pts, crop)
        if lane.surface.is_empty or lane.surface.geom_type != "Polygon":
            dropped["lanes without a usable surface"] += 1
            continue
        known[str(fid)] = lane.id
        lanes.append(lane)
    report = []
    if not lanes:
        return [], [], [], ["  road: no lanes (the driving score will say n/a where it needs them)"]

    has_graph = any("exit_lanes" in l.feat or "entry_lanes" in l.feat for l in lanes)
    if has_graph:
        for l in lanes:
            l.successors = _ids(l.feat.get("exit_lanes"), known)
            l.predecessors = _ids(l.feat.get("entry_lanes"), known)
            left = _ids(l.feat.get("left_neighbor"), known)
            right = _ids(l.feat.get("right_neighbor"), known)
            l.left = (left[0], True) if left else None
            l.right = (right[0], True) if right else None
    else:
        _infer_successors(lanes)
    lines = [LineString(l.pts) for l in lanes]
    inferred_before = sum(l.left is None or l.right is None for l in lanes)
    _infer_neighbours(lanes, _Index(lines), lines)

    made = Counter(l.made for l in lanes)
    interpolating = any("interpolating" in l.feat for l in lanes)
    for l in lanes:
        l.intersection = bool(l.feat.get("interpolating")) if interpolating else l.made != "polygon"
    hulls = _intersection_hulls(lanes)

    areas = [("road", l.surface) for l in lanes] + [("intersection", h) for h in hulls]
    for fid, feat in features.items():
        if isinstance(feat, dict) and str(feat.get("type")) == "DRIVEWAY":
            pts = _points(feat.get("polygon"), 3)
            if pts is not None and Polygon(pts).is_valid and MultiPoint(pts).distance(ego_points) < crop_metres:
                areas.append(("car_park", Polygon(pts)))
    route = _route(lanes, ego_xy, ego_heading)

    report.append(f"  road: {len(lanes)} lanes (surfaces: "
                  + ", ".join(f"{n} from {how}" for how, n in sorted(made.items())) + "), "
                  f"{len(hulls)} intersection areas inferred, {len(areas)} drivable areas, "
                  f"route of {len(route)} lanes from the logged ego")
    report.append("  lane graph: " + ("successors and neighbours from the file" if has_graph else
                                      "successors inferred from lane endpoints (the file has none)")
                  + f"; neighbours inferred beside {inferred_before} lanes that had none on a side")
    return lanes, areas, route, report


def ring(polygon):
    """A shapely polygon's outer ring without the repeated last point."""
    return np.asarray(polygon.exterior.coords)[:-1, :2]
