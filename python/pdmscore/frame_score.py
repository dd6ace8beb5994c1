"""Per-frame PDMS and EPDMS of a scene's baselines (constant velocity, the logged human,
PDM-Closed), as NAVSIM's pdm_score.py and the scene aggregator compute them."""

import math

import numpy as np

from . import comfort, pdm_closed, vehicle
from .observation import log_observation
from .road_map import RoadMap
from .scorer import measure, normalised_progress
from .simulation import simulate
from .states import AX, AY, DT, HEADING, POSES, SIZE, STEER, VX, VY, X, Y, YAW_ACCEL, YAW_RATE, wrap

SUB_SCORES = ["nc", "dac", "ddc", "tlc", "ep", "ttc", "lk", "c", "hc", "ec"]


def logged_state(scene, k):
    """The frame's ego as an initial state: the pose is the rear axle."""
    frames, p = scene["frames"], scene["period"]
    e = frames[k]["ego"]
    x, y, h = e["pose"]
    c, s = math.cos(h), math.sin(h)
    st = np.zeros(SIZE)
    st[X], st[Y], st[HEADING] = x, y, h
    vx, vy = e["velocity"]
    ax, ay = e["acceleration"]
    st[VX], st[VY] = c * vx + s * vy, -s * vx + c * vy
    st[AX], st[AY] = c * ax + s * ay, -s * ax + c * ay
    before, after = k > 0, k + 1 < len(frames)
    hb = frames[k - 1]["ego"]["pose"][2] if before else h
    ha = frames[k + 1]["ego"]["pose"][2] if after else h
    back, ahead = wrap(h - hb) / p, wrap(ha - h) / p
    st[YAW_RATE] = (back + ahead) / 2 if before and after else back if before else ahead if after else 0.0
    st[YAW_ACCEL] = (ahead - back) / p if before and after else 0.0
    if st[VX] > 0.5:
        st[STEER] = np.clip(math.atan(st[YAW_RATE] * vehicle.WHEEL_BASE / st[VX]), -math.pi / 3, math.pi / 3)
    return st


def history(scene, k):
    if k == 0:
        return np.zeros((0, SIZE))
    p = scene["period"]
    earliest = -min(1.5, k * p)
    count = int(math.ceil(-earliest / DT - 1e-9))
    rows = []
    for i in range(count - 1):
        back = -(earliest + i * DT) / p
        j = int(math.floor(back + 1e-9))
        f = back - j
        later = logged_state(scene, k - j)
        if f < 1e-9 or j + 1 > k:
            rows.append(later)
            continue
        earlier = logged_state(scene, k - j - 1)
        w = 1.0 - f
        row = earlier + w * (later - earlier)
        row[HEADING] = wrap(earlier[HEADING] + w * wrap(later[HEADING] - earlier[HEADING]))
        rows.append(row)
    return np.array(rows)


def plan_poses(points):
    out, q = [], [(0.0, 0.0)] + [tuple(p) for p in points]
    standing = math.hypot(*points[-1]) < 0.5
    yaw = 0.0
    for k in range(len(points)):
        a = q[k]
        b = q[k + 2] if k + 1 < len(points) else q[k + 1]
        dx, dy = b[0] - a[0], b[1] - a[1]
        if not standing and math.hypot(dx, dy) > 0.01:
            yaw = math.atan2(dy, dx)
        out.append((points[k][0], points[k][1], yaw))
    return out


def human_poses(scene, k):
    ox, oy, oh = scene["frames"][k]["ego"]["pose"]
    c, s = math.cos(oh), math.sin(oh)
    return [(c * (x - ox) + s * (y - oy), -s * (x - ox) + c * (y - oy), wrap(h - oh))
            for x, y, h in scene["frames"][k]["ego"]["future"]]


def constant_velocity_points(scene, k):
    e = scene["frames"][k]["ego"]
    h = e["pose"][2]
    c, s = math.cos(h), math.sin(h)
    vx, vy = c * e["velocity"][0] + s * e["velocity"][1], -s * e["velocity"][0] + c * e["velocity"][1]
    return [(vx * j * scene["period"], vy * j * scene["period"]) for j in range(1, scene["future_steps"] + 1)]


def reference(initial, poses, period):
    c, s = math.cos(initial[HEADING]), math.sin(initial[HEADING])
    knots = [(initial[X], initial[Y], initial[HEADING])]
    for x, y, h in poses:
        knots.append((initial[X] + c * x - s * y, initial[Y] + s * x + c * y, wrap(initial[HEADING] + h)))
    out = np.zeros((POSES + 1, SIZE))
    out[0] = initial
    last = (len(knots) - 1) * period
    for i in range(1, POSES + 1):
        t = min(i * DT, last)
        k = min(int(math.floor(t / period + 1e-9)), len(knots) - 1)
        f = t / period - k if k + 1 < len(knots) else 0.0
        a, b = knots[k], knots[min(k + 1, len(knots) - 1)]
        out[i, X] = a[0] + f * (b[0] - a[0])
        out[i, Y] = a[1] + f * (b[1] - a[1])
        out[i, HEADING] = wrap(a[2] + f * wrap(b[2] - a[2]))
    return out


def _weighted(mult, pairs):
    total = sum(w for v, w in pairs if v is not None)
    if total <= 0:
        return None
    prod = 1.0
    for m in mult:
        prod *= m if m is not None else 1.0
    return prod * sum(v * w for v, w in pairs if v is not None) / total


class FrameScorer:
    def __init__(self, scene, k, road):
        self.scene, self.k, self.road = scene, k, road
        self.initial = logged_state(scene, k)
        self.obs = log_observation(scene, k, road)
        self.pdm = pdm_closed.run(scene, k, road, self.initial)
        self.centerline = self.pdm["centerline"] if self.pdm else None
        self.history = history(scene, k)
        human = self.score_reference(reference(self.initial, human_poses(scene, k), scene["period"]), None, 0,
                                     filter_with=None)
        self.human_alone = dict(human["raw"])
        if self.human_alone["ep"] is not None:
            self.human_alone["ep"] = normalised_progress([human["metrics"]], True, 5.0)[0]

    def score_points(self, points, previous=None, interval=0.0):
        return self.score_reference(reference(self.initial, plan_poses(points), self.scene["period"]),
                                    previous, interval, filter_with=self.human_alone)

    def score_poses(self, poses, previous=None, interval=0.0):
        return self.score_reference(reference(self.initial, poses, self.scene["period"]),
                                    previous, interval, filter_with=self.human_alone)

    def score_pdm_closed(self, previous=None, interval=0.0):
        ref = self.pdm["proposals"][self.pdm["chosen_v2"]] if self.pdm else reference(self.initial, [], 1.0)
        return self.score_reference(ref, previous, interval, filter_with=self.human_alone)

    def score_reference(self, ref, previous, interval, filter_with):
        simulated = simulate(ref[None], self.initial)[0]
        trajectories = []
        if self.pdm:
            trajectories.append(self.pdm["simulated"][self.pdm["chosen_v1"]])
            if self.pdm["chosen_v2"] != self.pdm["chosen_v1"]:
                trajectories.append(self.pdm["simulated"][self.pdm["chosen_v2"]])
        trajectories.append(simulated)
        metrics = measure(np.array(trajectories), self.road, self.obs, self.centerline, self.history)
        m = metrics[-1]
        ep_v1 = ep_v2 = None
        if self.pdm:
            ep_v1 = normalised_progress([metrics[0], m], False, 5.0)[1]
            ep_v2 = normalised_progress([metrics[1 if len(metrics) == 3 else 0], m], True, 5.0)[1]
        ec = None
        if previous is not None and 0 < interval < 0.55:
            ok, _ = comfort.extended_comfortable(simulated, previous, int(round(interval / DT)))
            ec = 1.0 if ok else 0.0
        raw = {"nc": m.nc, "dac": m.dac, "ddc": m.ddc, "tlc": m.tlc, "ep": ep_v2, "ttc": m.ttc, "lk": m.lk,
               "c": m.c, "hc": m.hc, "ec": ec}
        value = dict(raw)
        filtered = []
        if filter_with is not None:
            for key in ["nc", "dac", "ddc", "tlc", "ep", "ttc", "lk", "hc"]:
                if filter_with[key] == 0 and value[key] is not None:
                    value[key] = 1.0
                    filtered.append(key)
        pdms = _weighted([raw["nc"], raw["dac"]], [(ep_v1, 5), (m.ttc_v1, 5), (raw["c"], 2)])
        epdms = _weighted([value["nc"], value["dac"], value["ddc"], value["tlc"]],
                          [(value["ep"], 5), (value["ttc"], 5), (value["lk"], 2), (value["hc"], 2), (value["ec"], 2)])
        return {"raw": raw, "value": value, "filtered": filtered, "pdms": pdms, "epdms": epdms,
                "simulated": simulated, "metrics": m, "ep_v1": ep_v1, "ttc_v1": m.ttc_v1}


def score_scene(scene, methods=("constant velocity", "human", "PDM-Closed"), max_frames=None):
    """Rows {method, frame, nc, ..., ec, pdms, epdms, filtered} for every frame (the first
    max_frames when given)."""
    road = RoadMap(scene)
    rows, previous = [], {}
    frames = scene["frames"]
    for k in range(len(frames) if max_frames is None else min(max_frames, len(frames))):
        # NAVSIM scores 4 s: a frame whose logged future is shorter is not scored.
        if len(frames[k]["ego"]["future"]) * scene["period"] + 1e-9 < 4.0:
            continue
        scorer = FrameScorer(scene, k, road)
        interval = frames[k]["timestamp"] - frames[k - 1]["timestamp"] if k > 0 else 0.0
        for method in methods:
            prev = previous.get(method) if k > 0 else None
            if method == "constant velocity":
                r = scorer.score_points(constant_velocity_points(scene, k), prev, interval)
            elif method == "human":
                r = scorer.score_poses(human_poses(scene, k), prev, interval)
            else:
                r = scorer.score_pdm_closed(prev, interval)
            previous[method] = r["simulated"]
            row = {"method": method, "frame": k, "pdms": r["pdms"], "epdms": r["epdms"],
                   "filtered": ";".join(r["filtered"])}
            row.update(r["value"])
            rows.append(row)
    return rows
