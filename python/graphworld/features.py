"""Scene frame -> model inputs, all in the current ego frame. Mirrors core/src/model_inputs.cpp."""

import math

import numpy as np

from .config import STATE_DIM

CLASS_INDEX = {c: i for i, c in enumerate(
    ("car", "truck", "bus", "trailer", "construction_vehicle", "bicycle", "motorcycle",
     "pedestrian", "barrier", "traffic_cone", "other"))}
MAP_TYPE_INDEX = {t: i for i, t in enumerate(
    ("lane_centerline", "lane_divider", "road_boundary", "crosswalk", "stop_line"))}
COMMAND_INDEX = {"left": 0, "straight": 1, "right": 2}
SIGNAL_INDEX = {"red": 1, "yellow": 2, "green": 3, "unknown": 4}  # 0: no signal
MAP_RANGE = 60.0       # metres: map elements with a point this close to the ego are kept
MAX_MAP_ELEMENTS = 64  # nearest first


def _to_ego(ego_pose, x, y, yaw, vx, vy):
    ex, ey, eyaw = ego_pose
    c, s = math.cos(eyaw), math.sin(eyaw)
    dx, dy = x - ex, y - ey
    rel_yaw = yaw - eyaw
    return [c * dx + s * dy, -s * dx + c * dy, math.cos(rel_yaw), math.sin(rel_yaw),
            c * vx + s * vy, -s * vx + c * vy, 1.0]


def resample_polyline(points, n):
    """n points equally spaced by arc length along a polyline (closed for crosswalks)."""
    pts = np.asarray(points, dtype=np.float64)
    seg = np.hypot(*(pts[1:] - pts[:-1]).T)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    total = cum[-1]
    out = np.empty((n, 2))
    for i in range(n):
        target = total * i / (n - 1) if n > 1 else 0.0
        j = min(int(np.searchsorted(cum, target, side="right")) - 1, len(seg) - 1)
        j = max(j, 0)
        u = (target - cum[j]) / seg[j] if seg[j] > 0 else 0.0
        out[i] = pts[j] + u * (pts[j + 1] - pts[j])
    return out


def frame_inputs(scene, k, cfg):
    """Model inputs for frame k of a scene dict (as read from NAME.gwscene.json), batch of one."""
    frames = scene["frames"]
    frame = frames[k]
    ego_pose = frame["ego"]["pose"]
    L = cfg.L
    agents = frame["agents"]
    N = len(agents)
    hist = np.zeros((N, L, STATE_DIM), dtype=np.float64)
    ego_hist = np.zeros((L, STATE_DIM), dtype=np.float64)
    for l in range(L):
        kk = k - (L - 1 - l)
        if kk < 0:
            continue
        past = frames[kk]
        e = past["ego"]
        ego_hist[l] = _to_ego(ego_pose, *e["pose"], *e["velocity"])
        by_id = {a["id"]: a for a in past["agents"]}
        for i, a in enumerate(agents):
            p = by_id.get(a["id"])
            if p is not None:
                hist[i, l] = _to_ego(ego_pose, *p["pose"], *p["velocity"])
    cls = np.array([CLASS_INDEX[a["class"]] for a in agents], dtype=np.int64)
    size = np.array([[a["size"][0], a["size"][1]] for a in agents], dtype=np.float64).reshape(N, 2)

    ex, ey, eyaw = ego_pose
    c, s = math.cos(eyaw), math.sin(eyaw)
    signal_of = {s["map_id"]: SIGNAL_INDEX[s["state"]] for s in frame.get("signals", [])}
    kept = []
    for m in scene["map"]:
        pts = np.asarray(m["points"], dtype=np.float64)
        if m["type"] == "crosswalk":
            pts = np.vstack([pts, pts[:1]])
        local = np.stack([c * (pts[:, 0] - ex) + s * (pts[:, 1] - ey),
                          -s * (pts[:, 0] - ex) + c * (pts[:, 1] - ey)], 1)
        d = float(np.min(np.hypot(local[:, 0], local[:, 1])))
        if d <= MAP_RANGE:
            kept.append((d, m["id"], MAP_TYPE_INDEX[m["type"]], local))
    kept.sort(key=lambda e: (e[0], e[1]))
    kept = kept[:MAX_MAP_ELEMENTS]
    P = len(kept)
    map_pts = np.zeros((P, cfg.map_points, 2))
    for j, (_, _, _, local) in enumerate(kept):
        map_pts[j] = resample_polyline(local, cfg.map_points)
    return {
        "agent_hist": hist[None].astype(np.float32),
        "agent_class": cls[None],
        "agent_size": size[None].astype(np.float32),
        "agent_valid": np.ones((1, N), dtype=bool),
        "ego_hist": ego_hist[None].astype(np.float32),
        "command": np.array([COMMAND_INDEX[frame["command"]]], dtype=np.int64),
        "map_pts": map_pts[None].astype(np.float32),
        "map_type": np.array([[e[2] for e in kept]], dtype=np.int64).reshape(1, P),
        "map_valid": np.ones((1, P), dtype=bool),
        "map_signal": np.array([[signal_of.get(e[1], 0) for e in kept]], dtype=np.int64).reshape(1, P),
    }


def recorded_encoded(tensors, k):
    """Encoder outputs from a frame's recorded tensors ({name: array} as gwscene.read_scene gives),
    batch of one, or None when the frame has no instance_features. Mirrors
    core/src/model/recorded_features.cpp: map_embedding's mean is M (zero without it)."""
    import torch

    prefix = f"frames.{k}."
    t = {name[len(prefix):]: torch.from_numpy(np.ascontiguousarray(v))
         for name, v in tensors.items() if name.startswith(prefix)}
    if "instance_features" not in t:
        return None
    C = t["instance_features"].shape[-1]
    m = t.get("map_embedding")
    pooled = m.mean(0) if m is not None and m.shape[0] > 0 else torch.zeros(C)
    return {"f_agents": t["instance_features"][None], "f_ego": t["ego_feature"][None],
            "q_motion": t["motion_queries"][None], "q_ego": t["planning_queries"][None],
            "map_pooled": pooled[None]}
