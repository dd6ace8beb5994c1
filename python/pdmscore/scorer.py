"""NAVSIM's PDMScorer (pdm_scorer.py, v1.1 and v2) on shapely geometry: per-proposal metrics
before the progress normalisation, and the normalisation."""

import math

import numpy as np
import shapely.geometry as sg

from . import comfort
from .states import DT, HEADING, POSES, VX, VY, X, Y, ego_coords

STOPPED_EGO_COLLISION, STOPPED_TRACK, STOPPED_EGO_TTC = 5e-2, 5e-3, 5e-3
LOOK_AHEAD = [0, 3, 6, 9]
TTC_V2_LAST = POSES - 9


def _angle(state, point):
    dx, dy = point[0] - state[X], point[1] - state[Y]
    n = math.hypot(dx, dy)
    if n == 0:
        return float("nan")
    dot = (math.cos(state[HEADING]) * dx + math.sin(state[HEADING]) * dy) / n
    return math.acos(max(-1.0, min(1.0, dot)))


def _ahead(state, point):
    return _angle(state, point) < math.radians(30)


def _behind(state, point):
    return _angle(state, point) > math.radians(150)


class Metrics:
    pass


def measure(proposals, road, obs, centerline, history, check_history=True):
    """proposals: (P, 41, 11) simulated states. Returns a list of Metrics."""
    coords = ego_coords(proposals)  # (P, 41, 5, 2)
    out = []
    area, surfaces, route = road.has_area, road.has_surfaces, road.has_surfaces and road.has_route
    for p, states in enumerate(proposals):
        m = Metrics()
        c = coords[p]
        n = len(states)
        polys = [sg.Polygon(c[t, :4]) for t in range(n)]
        off = np.zeros(n, bool)
        onc = np.zeros(n, bool)
        multi = np.zeros(n, bool)
        for t in range(n):
            if area:
                off[t] = not all(road.in_area(*c[t, k]) for k in range(4))
            if surfaces:
                counts = {}
                for k in range(4):
                    for i in road.lanes_containing(*c[t, k]):
                        counts[i] = counts.get(i, 0) + 1
                multi[t] = len(counts) > 1 and not any(v == 4 for v in counts.values())
            if route:
                onc[t] = not road.in_route_lane(*c[t, 4])
        m.off, m.onc, m.multi = off, onc, multi

        # no at-fault collision
        m.nc, m.collision = 1.0, None
        collided = set(obs.collided)
        for t in range(POSES + 1):
            for tid, box in obs.at(t).items():
                if tid in collided or not box.intersects(polys[t]):
                    continue
                tr = obs.tracks[tid]
                s = states[t]
                centroid = (box.centroid.x, box.centroid.y)
                if math.hypot(s[VX], s[VY]) <= STOPPED_EGO_COLLISION:
                    kind = "stopped ego"
                elif not tr.is_agent or tr.first_speed <= STOPPED_TRACK:
                    kind = "stopped track"
                elif _behind(s, centroid):
                    kind = "rear"
                elif sg.LineString([c[t, 0], c[t, 3]]).intersects(box):
                    kind = "front"
                else:
                    kind = "lateral"
                at_fault = kind in ("front", "stopped track") or ((multi[t] or off[t]) and kind == "lateral")
                if not at_fault:
                    collided.add(tid)
                    continue
                score = 0.0 if tr.is_agent else 0.5
                if score < m.nc:
                    m.nc, m.collision = score, (t, tid, kind)

        m.dac = None if not area else (0.0 if off.any() else 1.0)

        m.ddc = m.tlc = None
        if route:
            progress = np.zeros(n)
            progress[1:] = np.hypot(*np.diff(c[:, 4], axis=0).T)
            progress[~onc] = 0.0
            window = [progress[max(0, t - 10):t + 1].sum() for t in range(n)]
            worst = max(window)
            m.ddc = 1.0 if worst < 2.0 else 0.5 if worst < 6.0 else 0.0
            m.tlc = 1.0
            for t in range(POSES + 1):
                if any(road.surfaces[lane] is not None and road.surfaces[lane].intersects(polys[t])
                       for lane in obs.red_lanes[t]):
                    m.tlc = 0.0
                    break

        m.progress = m.lk = None
        if centerline is not None:
            start = centerline.project(*c[0, 4])
            end = centerline.project(*c[-1, 4])
            m.progress = max(0.0, end - start)
            m.lk, run = 1.0, 0
            for t in range(n):
                if road.in_intersection(*c[t, 4]):
                    continue
                run = run + 1 if centerline.distance(*c[t, 4]) > 0.5 else 0
                if run >= 20:
                    m.lk = 0.0
                    break

        # time to collision (v1.1 looks from every step, v2 up to step 31)
        m.ttc = m.ttc_v1 = 1.0
        m.ttc_step = None
        collided = set(obs.collided)
        for t in range(POSES + 1):
            s = states[t]
            speed = math.hypot(s[VX], s[VY])
            d = np.array([math.cos(s[HEADING]) * speed, math.sin(s[HEADING]) * speed])
            flagged = multi[t] or off[t] or road.in_intersection(s[X], s[Y])
            for look in LOOK_AHEAD:
                if t + look >= len(obs.map_of_step):
                    break
                moved = sg.Polygon(c[t, :4] + d * look * DT)
                for tid, box in obs.at(t + look).items():
                    if tid in collided or speed < STOPPED_EGO_TTC or not box.intersects(moved):
                        continue
                    cen = (box.centroid.x, box.centroid.y)
                    if _ahead(s, cen) or (flagged and not _behind(s, cen)):
                        m.ttc_step = t
                        break
                    collided.add(tid)
                if m.ttc_step is not None:
                    break
            if m.ttc_step is not None:
                break
        if m.ttc_step is not None:
            m.ttc_v1 = 0.0
            m.ttc = 0.0 if m.ttc_step <= TTC_V2_LAST else 1.0

        m.c = 1.0 if comfort.comfortable(states, 1) else 0.0
        m.hc = 1.0
        if check_history:
            padded = np.concatenate([history, states]) if len(history) else states
            m.hc = 1.0 if comfort.comfortable(padded, 2) else 0.0
        out.append(m)
    return out


def multiplicative(m, v2):
    prod = m.nc * (m.dac if m.dac is not None else 1.0)
    if v2:
        prod *= (m.ddc if m.ddc is not None else 1.0) * (m.tlc if m.tlc is not None else 1.0)
    return prod


def normalised_progress(metrics, v2, threshold):
    if any(m.progress is None for m in metrics):
        return [None] * len(metrics)
    raw = [m.progress * multiplicative(m, v2) for m in metrics]
    best = max(raw)
    if best > threshold:
        return [r / best for r in raw]
    return [0.0 if multiplicative(m, v2) == 0 else 1.0 for m in metrics]
