"""NAVSIM's PDM-Closed (abstract_pdm_closed_planner.py, pdm_generator.py, batch_idm_policy.py):
IDM proposals along the centerline and 1 m either side, tracked and scored on a constant-velocity
forecast; v1.1's and v2's own scorers choose."""

import math

import numpy as np
import shapely.geometry as sg

from . import vehicle
from .observation import constant_velocity_observation
from .scorer import measure, multiplicative, normalised_progress
from .simulation import simulate
from .states import DT, POSES, SIZE, X, Y, HEADING, VX, box_coords

FRACTIONS = [0.2, 0.4, 0.6, 0.8, 1.0]
FALLBACK = 15.0
MIN_GAP, HEADWAY, ACCEL, DECEL, EXPONENT = 1.0, 1.5, 1.5, 3.0, 10
OFFSETS = [-1.0, 1.0]
TRAJECTORY_POSES = 80


def _ego_polygon(x, y, h):
    cx = x + vehicle.REAR_AXLE_TO_CENTER * math.cos(h)
    cy = y + vehicle.REAR_AXLE_TO_CENTER * math.sin(h)
    return sg.Polygon(box_coords(cx, cy, h, vehicle.HALF_LENGTH, vehicle.HALF_WIDTH)[:4])


def _unroll(path, ego, targets, obs, road):
    n = len(targets)
    progress = np.zeros((n, POSES + 1))
    speed = np.zeros((n, POSES + 1))
    lead = np.zeros((n, POSES + 1, 3))  # progress, velocity, rear length
    poses = np.zeros((n, POSES + 1, 3))
    start = path.project(ego[X], ego[Y])
    progress[:, 0], speed[:, 0] = start, ego[VX]
    poses[:, 0] = path.at(start)
    corridor = sg.LineString(path.between(start, start + max(abs(t) for t in targets) * TRAJECTORY_POSES * DT)) \
        .buffer(vehicle.WIDTH / 2, cap_style=3)
    for t in range(1, POSES + 1):
        if t % 2:
            lead[:, t] = lead[:, t - 1]
        else:
            found = []
            for tid, box in obs.at(t).items():
                if tid not in obs.collided and box.intersects(corridor):
                    found.append((False, tid, box, path.project(box.centroid.x, box.centroid.y)))
            for lane in obs.red_lanes[t]:
                s = road.surfaces[lane]
                if lane in obs.ignored_red or s is None or not s.intersects(corridor):
                    continue
                found.append((True, lane, s, path.project(s.centroid.x, s.centroid.y)))
            reused = np.zeros(3)
            for p in range(n):
                ego_progress = progress[p, t - 1]
                ahead = [f for f in found if f[3] > ego_progress]
                if ahead:
                    ego_poly = _ego_polygon(*poses[p, t - 1])
                    dists = [ego_poly.distance(f[2]) for f in ahead]
                    k = int(np.argmin(dists))
                    reused[0] = ego_progress + dists[k]
                    if not ahead[k][0]:
                        tr = obs.tracks[ahead[k][1]]
                        if tr.is_agent:
                            rel = math.atan2(math.sin(tr.first_heading - poses[p, t - 1, 2]),
                                             math.cos(tr.first_heading - poses[p, t - 1, 2]))
                            reused[1] = tr.first_speed * math.cos(rel)
                        else:
                            reused[1] = 0.0
                else:
                    reused[0] = path.length
                    reused[2] = vehicle.LENGTH / 2
                lead[p, t] = reused
        for p in range(n):
            v = speed[p, t - 1]
            xl, vl, lr = lead[p, t]
            s_star = MIN_GAP + v * HEADWAY + v * (v - vl) / (2 * math.sqrt(ACCEL * DECEL))
            s_alpha = max(xl - progress[p, t - 1] - lr, MIN_GAP)
            a = ACCEL * (1 - (v / targets[p]) ** EXPONENT - (s_star / s_alpha) ** 2)
            a = min(max(a, -DECEL), ACCEL)
            progress[p, t] = progress[p, t - 1] + DT * v
            speed[p, t] = v + DT * a
            poses[p, t] = path.at(progress[p, t])
    return poses


def run(scene, frame, road, ego):
    """Returns None without a route, else a dict: centerline, proposals (15, 41, 11),
    simulated, chosen_v1, chosen_v2."""
    cx = ego[X] + vehicle.REAR_AXLE_TO_CENTER * math.cos(ego[HEADING])
    cy = ego[Y] + vehicle.REAR_AXLE_TO_CENTER * math.sin(ego[HEADING])
    footprint = box_coords(cx, cy, ego[HEADING], vehicle.HALF_LENGTH, vehicle.HALF_WIDTH)[:4]
    start = road.starting_lane((ego[X], ego[Y], ego[HEADING]), (cx, cy), footprint)
    if start is None:
        return None
    centerline = road.centerline(start)
    if centerline is None or centerline.line is None:
        return None
    limit = road.lanes[start].get("speed_limit")
    targets = [f * (limit if limit is not None else FALLBACK) for f in FRACTIONS]
    obs = constant_velocity_observation(scene, frame, road, sg.Polygon(footprint), (cx, cy))
    refs = []
    for path in [centerline] + [centerline.offset(o) for o in OFFSETS]:
        for poses in _unroll(path, ego, targets, obs, road):
            r = np.zeros((POSES + 1, SIZE))
            r[:, :3] = poses
            refs.append(r)
    refs = np.array(refs)
    simulated = simulate(refs, ego)
    metrics = measure(simulated, road, obs, centerline, [], check_history=False)
    ep1 = normalised_progress(metrics, False, 0.1)
    ep2 = normalised_progress(metrics, True, 5.0)
    s1 = [multiplicative(m, False) * (5 * e + 5 * m.ttc_v1 + 2 * m.c) / 12 for m, e in zip(metrics, ep1)]
    s2 = [multiplicative(m, True) * (5 * e + 5 * m.ttc + 2 * (m.lk if m.lk is not None else 1.0) + 2 * m.hc) / 14
          for m, e in zip(metrics, ep2)]
    return {"centerline": centerline, "proposals": refs, "simulated": simulated,
            "chosen_v1": int(np.argmax(s1)), "chosen_v2": int(np.argmax(s2)), "scores_v1": s1, "scores_v2": s2}
