"""ScenarioNet scenario descriptions (.pkl: nuScenes, Waymo, nuPlan, Argoverse 2, ... as unified by
ScenarioNet) -> gwscene files.

  /usr/bin/python3 -m gwimport.scenarionet FILE_OR_DIR... -o OUT_DIR [--period 0.5] [--future-steps 12]

Tracks are resampled to the scene period (2 Hz by default, as nuScenes keyframes) by taking every
n-th source step; the ego is metadata['sdc_id']; the scene covers the longest stretch, from the
ego's first valid step, in which the ego stays valid. Everything not carried over is counted in the
printed summary.
"""

import argparse
import json
import math
import os
import pathlib
import re
import sys
import warnings
from collections import Counter

import numpy as np

from gwscene.scene_writer import SceneWriter

from . import scenarionet_road
from .safe_pickle import RefusedPickle, load

TYPE_CLASSES = {"VEHICLE": "car", "PEDESTRIAN": "pedestrian", "CYCLIST": "bicycle",
                "TRAFFIC_BARRIER": "barrier", "TRAFFIC_CONE": "traffic_cone", "OTHER": "other"}
# nuScenes categories (track metadata 'type') are finer than ScenarioNet's types.
CATEGORY_PREFIXES = (("vehicle.car", "car"), ("vehicle.truck", "truck"), ("vehicle.bus", "bus"),
                     ("vehicle.trailer", "trailer"), ("vehicle.construction", "construction_vehicle"),
                     ("vehicle.bicycle", "bicycle"), ("vehicle.motorcycle", "motorcycle"),
                     ("vehicle.emergency", "car"), ("human.pedestrian", "pedestrian"),
                     ("movable_object.barrier", "barrier"),
                     ("movable_object.trafficcone", "traffic_cone"))
COORDINATE_BOUND = 1e7  # m, as gw::kMaxSceneCoordinate
SPEED_BOUND = 1000.0    # m/s, as gw::kMaxSceneSpeed
MAX_SCENE_NAME_BYTES = 200  # as gw::kMaxSceneNameBytes
MAP_PIECE_METRES = 30.0   # long polylines are split so that every element is local
MAP_CROP_METRES = 100.0   # map features farther than this from every ego position are left out
# rad: declared once for both sides (the C++ one is gw::kTurnCommandThreshold)
COMMAND_THRESHOLD = next(c["value"] for c in json.loads(
    (pathlib.Path(__file__).resolve().parents[1] / "graphworld" / "model_schema.json").read_text())
    ["constants"] if c["name"] == "TURN_COMMAND_THRESHOLD")


class ImportError_(ValueError):
    pass


def _printable(text, limit=280):
    """Text from the input made safe for a terminal: control characters (C0, DEL, C1) escaped,
    length capped so that an error stays one readable line."""
    out = "".join(c if c >= " " and not "\x7f" <= c <= "\x9f" else f"\\x{ord(c):02x}"
                  for c in text[:limit])
    return out + (f"... ({len(text) - limit} more characters)" if len(text) > limit else "")


def fail(path, field, what):
    raise ImportError_(f"{path}: {field}: {what}")


def wrap(a):
    return (a + math.pi) % (2 * math.pi) - math.pi


def command_for(yaw_now, future):
    if not future:
        return "straight"
    d = wrap(future[-1][2] - yaw_now)
    return "left" if d > COMMAND_THRESHOLD else "right" if d < -COMMAND_THRESHOLD else "straight"


def _array(path, field, value, shape_tail, length):
    a = np.asarray(value)
    if a.dtype == object or a.ndim < 1 or a.shape[0] != length:
        fail(path, field, f"expected {length} rows, found shape {a.shape}")
    if shape_tail is not None and a.shape[1:] not in shape_tail:
        fail(path, field, f"expected shape ({length}, {' or '.join(str(s) for s in shape_tail)}), "
                          f"found {a.shape}")
    return a


def read_track(path, tid, t, length):
    if not isinstance(t, dict) or "state" not in t or "type" not in t:
        fail(path, f"tracks[{tid!r}]", "expected a dict with type and state")
    st = t["state"]
    f = f"tracks[{tid!r}].state"
    if not isinstance(st, dict):
        fail(path, f, "expected a dict")
    for key in ("position", "heading", "velocity", "valid", "length", "width"):
        if key not in st:
            fail(path, f"{f}.{key}", "missing")
    pos = _array(path, f"{f}.position", st["position"], ((2,), (3,)), length).astype(np.float64)
    track = {
        "type": str(t["type"]),
        "category": str((t.get("metadata") or {}).get("type", "")),
        "position": pos[:, :2],
        "heading": _array(path, f"{f}.heading", st["heading"], ((), (1,)), length).reshape(length).astype(np.float64),
        "velocity": _array(path, f"{f}.velocity", st["velocity"], ((2,), (3,)), length)[:, :2].astype(np.float64),
        "valid": _array(path, f"{f}.valid", st["valid"], ((), (1,)), length).reshape(length).astype(bool),
        "length": _array(path, f"{f}.length", st["length"], ((), (1,)), length).reshape(length).astype(np.float64),
        "width": _array(path, f"{f}.width", st["width"], ((), (1,)), length).reshape(length).astype(np.float64),
        "height": (_array(path, f"{f}.height", st["height"], ((), (1,)), length).reshape(length).astype(np.float64)
                   if "height" in st else np.full(length, 1.5)),
    }
    # Where the track is valid its state must be usable: finite, and within the scene format's
    # coordinate and speed bounds (docs/scene-format.md), else the scene would be refused later.
    steps = np.nonzero(track["valid"])[0]
    for key, bound in (("position", COORDINATE_BOUND), ("heading", 100.0), ("velocity", SPEED_BOUND)):
        rows = track[key][steps].reshape(len(steps), -1)
        bad = np.nonzero((~np.isfinite(rows) | (np.abs(rows) > bound)).any(axis=1))[0]
        if len(bad):
            fail(path, f"{f}.{key}", f"step {int(steps[bad[0]])} is {rows[bad[0]].tolist()}, "
                                     f"expected finite values within +-{bound:g}")
    return track


def class_for(track):
    for prefix, cls in CATEGORY_PREFIXES:
        if track["category"].startswith(prefix):
            return cls
    return TYPE_CLASSES.get(track["type"])


def map_type_for(kind):
    if kind.startswith("LANE_"):
        return "lane_centerline"
    if kind.startswith("ROAD_LINE_"):
        return "lane_divider"
    if kind.startswith("ROAD_EDGE_"):
        return "road_boundary"
    if kind == "CROSSWALK":
        return "crosswalk"
    return None


STOP_LINE_HALF_WIDTH = 1.75  # m: the stop line made for a light spans one lane


def signal_state_for(raw):
    """A ScenarioNet light state (Waymo's "LANE_STATE_STOP", nuPlan's "TRAFFIC_LIGHT_RED", ...) as
    a scene signal state; None where the step has none."""
    if raw is None:
        return None
    s = str(raw).upper()
    if s in ("", "NONE"):
        return None
    if "STOP" in s or "RED" in s:
        return "red"
    if "CAUTION" in s or "YELLOW" in s:
        return "yellow"
    if "GO" in s or "GREEN" in s:
        return "green"
    return "unknown"


def _lane_heading_at(lane, point):
    """Heading of a lane polyline at its point nearest `point` (None without a usable lane)."""
    pts = np.asarray(lane if lane is not None else [], dtype=np.float64)
    if pts.ndim != 2 or len(pts) < 2 or pts.shape[1] < 2 or not np.all(np.isfinite(pts[:, :2])):
        return None
    pts = pts[:, :2]
    j = int(np.argmin(np.hypot(pts[:, 0] - point[0], pts[:, 1] - point[1])))
    a, b = (pts[j - 1], pts[j]) if j > 0 else (pts[0], pts[1])
    if np.hypot(*(b - a)) < 1e-6:
        return None
    return math.atan2(b[1] - a[1], b[0] - a[0])


def _add_signals(path, w, sc, ego_xy, dropped, lane_ids=None):
    """Each traffic light of `dynamic_map_states` as a stop line across its lane at its stop
    point. Returns [(map id, per-source-step states)]."""
    states = sc.get("dynamic_map_states")
    if not isinstance(states, dict):
        return []
    features = sc["map_features"]
    out = []
    for lid, light in states.items():
        if not isinstance(light, dict):
            dropped["traffic lights that are not records"] += 1
            continue
        stop = np.asarray(light.get("stop_point") if light.get("stop_point") is not None else [],
                          dtype=np.float64).reshape(-1)
        lane = features.get(str(light.get("lane"))) if isinstance(features, dict) else None
        lane_pts = lane.get("polyline") if isinstance(lane, dict) else None
        if len(stop) < 2 or not np.all(np.isfinite(stop[:2])) or np.abs(stop[:2]).max() > COORDINATE_BOUND:
            dropped["traffic lights without a stop point"] += 1
            continue
        heading = _lane_heading_at(lane_pts, stop[:2])
        if heading is None:
            dropped["traffic lights whose lane is not in the map"] += 1
            continue
        d = np.min(np.hypot(ego_xy[:, 0] - stop[0], ego_xy[:, 1] - stop[1]))
        if d > MAP_CROP_METRES:
            dropped[f"traffic lights farther than {MAP_CROP_METRES:.0f} m from the ego"] += 1
            continue
        raw = light.get("state")
        raw = raw.get("object_state") if isinstance(raw, dict) else raw
        if raw is None or isinstance(raw, (str, bytes)) or not hasattr(raw, "__len__"):
            dropped["traffic lights without per-step states"] += 1
            continue
        nx, ny = -math.sin(heading), math.cos(heading)  # left of the lane
        h = STOP_LINE_HALF_WIDTH
        map_id = w.add_map_element("stop_line", [[stop[0] + h * nx, stop[1] + h * ny],
                                                 [stop[0] - h * nx, stop[1] - h * ny]])
        states_of_light = [signal_state_for(v) for v in raw]
        out.append((map_id, states_of_light))
        # The light's lane too, when the road map has it: the driving score's red lanes.
        lane_id = (lane_ids or {}).get(str(light.get("lane")))
        if lane_id is not None:
            out.append((lane_id, states_of_light))
    return out


def split_polyline(pts, piece):
    """Pieces of at most `piece` metres along the line; neighbouring pieces share an end point."""
    seg = np.hypot(*(pts[1:] - pts[:-1]).T)
    out, start, run = [], 0, 0.0
    for i, d in enumerate(seg):
        run += d
        if run >= piece and i + 1 - start >= 1:
            out.append(pts[start:i + 2])
            start, run = i + 1, 0.0
    if start < len(pts) - 1:
        out.append(pts[start:])
    return out


def sampling(path, scenario, length, period):
    meta = scenario.get("metadata") or {}
    ts = meta.get("ts")
    if ts is not None:
        ts = np.asarray(ts, dtype=np.float64).reshape(-1)
        if len(ts) != length or not np.all(np.isfinite(ts)) or np.any(np.diff(ts) <= 0):
            fail(path, "metadata.ts", f"expected {length} increasing timestamps")
        dt = float(np.median(np.diff(ts))) if length > 1 else period
    elif meta.get("sample_rate"):
        dt = 1.0 / float(meta["sample_rate"]) if float(meta["sample_rate"]) > 1 else float(meta["sample_rate"])
        ts = np.arange(length) * dt
    else:
        fail(path, "metadata.ts", "missing (and no sample_rate)")
    stride = period / dt
    if abs(stride - round(stride)) > 0.02 or round(stride) < 1:
        fail(path, "metadata.ts", f"source step {dt:.4f} s does not divide the period {period} s")
    return ts, dt, int(round(stride))


def _load_scenario(path):
    """The pickled scenario dict, with its required keys."""
    try:
        sc = load(path)
    except RefusedPickle as e:
        raise ImportError_(str(e)) from None
    if not isinstance(sc, dict):
        fail(path, "top level", f"expected a dict, found {type(sc).__name__}")
    for key in ("tracks", "metadata", "map_features", "length"):
        if key not in sc:
            fail(path, key, "missing")
    return sc


def _kept_steps(path, sdc, ego, length, stride):
    """Source indices of the scene's frames: every stride-th step while the ego stays valid."""
    valid_idx = np.nonzero(ego["valid"])[0]
    if len(valid_idx) == 0:
        fail(path, f"tracks[{sdc!r}].state.valid", "the ego is never valid")
    idx = []
    i = int(valid_idx[0])
    while i < length and ego["valid"][i]:
        idx.append(i)
        i += stride
    return np.asarray(idx)


def _track_ids_and_classes(tracks, idx, dropped):
    """Track ids: the source's own when they are all integers (Waymo), else 1, 2, ... in order;
    and the scene class of every track kept."""
    keys = list(tracks)
    numeric = all(re.fullmatch(r"\d{1,15}", k) for k in keys)
    ids = {k: (int(k) if numeric else j + 1) for j, k in enumerate(keys)}
    classes = {}
    for k, t in tracks.items():
        cls = class_for(t)
        if cls is None:
            dropped[f"tracks of type {t['type']}"] += 1
        elif not t["valid"][idx].any():
            dropped["tracks not valid at any kept step"] += 1
        else:
            classes[k] = cls
    return ids, classes


def _pose(t, i):
    return (float(t["position"][i, 0]), float(t["position"][i, 1]), float(t["heading"][i]))


def _future(t, idx, k, future_steps):
    out = []
    for j in range(k + 1, min(k + 1 + future_steps, len(idx))):
        if not t["valid"][idx[j]]:
            break
        out.append(_pose(t, idx[j]))
    return out


MAX_AGENT_SIZE_M = 100  # the scene rules' bound on a box's length and width


def _agent_size(t, i):
    """The step's box, else the median of the track's plausible ones, else None (dropped)."""
    l, w, h = t["length"][i], t["width"][i], t["height"][i]
    if not (np.isfinite(l) and np.isfinite(w) and 0 < l <= MAX_AGENT_SIZE_M
            and 0 < w <= MAX_AGENT_SIZE_M):
        ok = (t["valid"] & np.isfinite(t["length"]) & np.isfinite(t["width"]) & (t["length"] > 0)
              & (t["width"] > 0) & (t["length"] <= MAX_AGENT_SIZE_M)
              & (t["width"] <= MAX_AGENT_SIZE_M))
        if not ok.any():
            return None
        l, w = float(np.median(t["length"][ok])), float(np.median(t["width"][ok]))
    h = h if np.isfinite(h) and h > 0 else 1.5
    return (float(l), float(w), float(h))


def _ego_size(path, sdc, ego):
    """(length, width, height) and whether length and width came swapped. A size the scene rules
    refuse (length and width in (0, 100] m) is the file's error, never replaced by a default."""
    ego_l = float(np.median(ego["length"][ego["valid"]]))
    ego_w = float(np.median(ego["width"][ego["valid"]]))
    ego_h = float(np.median(ego["height"][ego["valid"]]))
    for what, v in (("length", ego_l), ("width", ego_w)):
        if not (math.isfinite(v) and 0 < v <= 100):
            fail(path, f"tracks.{sdc}.{what}",
                 f"the ego's median {what} over its valid steps is {v:g} m: expected (0, 100] m")
    swapped = ego_w > ego_l  # nuScenes pickles can carry the ego's length and width swapped
    if swapped:
        ego_l, ego_w = ego_w, ego_l
    if not (ego_h > 0 and math.isfinite(ego_h)):
        ego_h = 1.56
    return (ego_l, ego_w, ego_h), swapped


def _add_map(path, w, sc, ego_xy, dropped):
    """Map: converted types, split into local pieces, cropped to the ego's surroundings."""
    mtypes = Counter()
    features = sc["map_features"]
    if not isinstance(features, dict):
        fail(path, "map_features", f"expected a dict of features by id, found {type(features).__name__}")
    for fid, feat in features.items():
        kind = str(feat.get("type", "")) if isinstance(feat, dict) else ""
        mtype = map_type_for(kind)
        if mtype is None:
            if kind != "DRIVEWAY":  # a car park of the drivable area (scenarionet_road)
                dropped[f"map features of type {kind or '?'}"] += 1
            continue
        raw = feat.get("polygon") if mtype == "crosswalk" else feat.get("polyline")
        if raw is None:
            raw = feat.get("polyline") if mtype == "crosswalk" else feat.get("polygon")
        pts = np.asarray(raw if raw is not None else [], dtype=np.float64)
        if pts.ndim != 2 or pts.shape[1] < 2 or not np.all(np.isfinite(pts)):
            dropped[f"map features without usable points ({kind})"] += 1
            continue
        pts = pts[:, :2]
        if np.abs(pts).max(initial=0) > COORDINATE_BOUND:
            dropped[f"map features with points beyond +-{COORDINATE_BOUND:g} m"] += 1
            continue
        keep = np.concatenate([[True], np.hypot(*(pts[1:] - pts[:-1]).T) > 1e-6])
        pts = pts[keep]
        if mtype == "crosswalk" and len(pts) > 3 and np.allclose(pts[0], pts[-1]):
            pts = pts[:-1]
        if len(pts) < (3 if mtype == "crosswalk" else 2):
            dropped[f"map features without usable points ({kind})"] += 1
            continue
        d = np.min(np.hypot(pts[:, None, 0] - ego_xy[None, :, 0], pts[:, None, 1] - ego_xy[None, :, 1]))
        if d > MAP_CROP_METRES:
            dropped[f"map features farther than {MAP_CROP_METRES:.0f} m from the ego"] += 1
            continue
        pieces = [pts] if mtype == "crosswalk" else split_polyline(pts, MAP_PIECE_METRES)
        for piece in pieces:
            w.add_map_element(mtype, piece)
            mtypes[mtype] += 1
    return mtypes


def _add_road(w, sc, ego, idx, dropped):
    """Lanes, drivable area and route (scenarionet_road); the report lines."""
    steps = np.arange(int(idx[0]), len(ego["valid"]))
    steps = steps[ego["valid"][steps]]
    lanes, areas, route, report = scenarionet_road.build(
        sc["map_features"], ego["position"][steps], ego["heading"][steps], MAP_CROP_METRES, dropped)
    for lane in lanes:
        w.add_lane(lane.id, lane.pts, polygon=scenarionet_road.ring(lane.surface),
                   successors=lane.successors, predecessors=lane.predecessors,
                   left_neighbour=lane.left, right_neighbour=lane.right,
                   intersection=lane.intersection, speed_limit=lane.speed_limit)
    for kind, polygon in areas:
        w.add_drivable_area(kind, scenarionet_road.ring(polygon))
    w.set_route(route)
    if lanes:
        w.provenance["lane_ids"] = {str(lane.id): lane.fid for lane in lanes}
    return report, {lane.fid: lane.id for lane in lanes}


def _add_frames(w, ego, tracks, classes, ids, idx, ts, period, future_steps, dropped, signals):
    for k in range(len(idx)):
        i = int(idx[k])
        lights = [(m, states[i]) for m, states in signals if i < len(states) and states[i]]
        agents = []
        for key, cls in classes.items():
            t = tracks[key]
            if not t["valid"][i]:
                continue
            sz = _agent_size(t, i)
            if sz is None:
                dropped["agent states without a plausible size"] += 1
                continue
            agents.append({"id": ids[key], "class": cls, "size": sz, "pose": _pose(t, i),
                           "velocity": tuple(float(v) for v in t["velocity"][i]),
                           "future": _future(t, idx, k, future_steps)})
        ego_future = _future(ego, idx, k, future_steps)
        vel = ego["velocity"][i]
        prev = ego["velocity"][int(idx[k - 1])] if k > 0 else vel
        acc = (vel - prev) / period if k > 0 else np.zeros(2)
        w.add_frame(timestamp=float(ts[i] - ts[idx[0]]), ego_pose=_pose(ego, i),
                    ego_velocity=tuple(float(v) for v in vel), ego_future=ego_future, agents=agents,
                    command=command_for(float(ego["heading"][i]), ego_future),
                    ego_acceleration=tuple(float(a) for a in acc), signals=lights)


def convert(path, period=0.5, future_steps=12):
    """Returns (SceneWriter, summary lines, sampled source indices)."""
    sc = _load_scenario(path)
    length = int(sc["length"])
    meta = sc["metadata"]
    sdc = str(meta.get("sdc_id", ""))
    tracks_in = sc["tracks"]
    if not isinstance(tracks_in, dict):
        fail(path, "tracks", "expected a dict")
    if sdc not in {str(k) for k in tracks_in}:
        fail(path, "metadata.sdc_id", f"{sdc!r} is not a track")
    tracks = {str(k): read_track(path, str(k), v, length) for k, v in tracks_in.items()}
    ts, dt, stride = sampling(path, sc, length, period)
    ego = tracks.pop(sdc)
    idx = _kept_steps(path, sdc, ego, length, stride)
    dropped = Counter()
    ids, classes = _track_ids_and_classes(tracks, idx, dropped)
    ego_size, swapped = _ego_size(path, sdc, ego)

    dataset = str(meta.get("dataset", "scenarionet"))
    scenario_id = str(meta.get("scenario_id", sc.get("id", os.path.basename(path))))
    name = re.sub(r"[^A-Za-z0-9_-]+", "_", f"{dataset}_{scenario_id}").strip("_")
    provenance = {"importer": "gwimport.scenarionet", "source_file": os.path.basename(path),
                  "dataset": dataset, "scenario_id": scenario_id, "source_steps": length,
                  "source_step_seconds": dt, "stride": stride,
                  "first_source_step": int(idx[0]), "ego_track": sdc,
                  "ego_length_width_swapped": swapped,
                  "track_ids": {str(ids[k]): k for k in classes}}
    w = SceneWriter(name, period=period, future_steps=future_steps, ego_size=ego_size,
                    description=f"Imported from ScenarioNet ({dataset}, scenario {scenario_id})",
                    source="ScenarioNet import", provenance=provenance)
    mtypes = _add_map(path, w, sc, ego["position"][idx], dropped)
    road_report, lane_ids = _add_road(w, sc, ego, idx, dropped)
    signals = _add_signals(path, w, sc, ego["position"][idx], dropped, lane_ids)
    _add_frames(w, ego, tracks, classes, ids, idx, ts, period, future_steps, dropped, signals)

    per_class = Counter(classes.values())
    summary = [
        f"{os.path.basename(path)} -> {name}: {len(idx)} frames at {period} s (every {stride} of "
        f"{length} source steps at {dt:.2f} s, from step {int(idx[0])}), ego track {sdc}"
        + (" (length and width swapped back)" if swapped else ""),
        f"  {len(classes)} tracks: " + ", ".join(f"{c} {n}" for c, n in sorted(per_class.items())),
        f"  {sum(mtypes.values())} map elements: " + ", ".join(f"{t} {n}" for t, n in sorted(mtypes.items())),
        f"  {sum(1 for m, _ in signals if m < scenarionet_road.LANE_ID_BASE)} traffic lights "
        "(stop lines at their stop points; their lanes name them too)",
    ] + road_report
    if dropped:
        summary.append("  dropped: " + "; ".join(f"{n} {what}" for what, n in sorted(dropped.items())))
    else:
        summary.append("  dropped: nothing")
    return w, summary, idx


def input_files(inputs):
    files = []
    for p in inputs:
        if os.path.isdir(p):
            found = sorted(os.path.join(p, f) for f in os.listdir(p) if f.endswith(".pkl"))
            if not found:
                raise ImportError_(f"{p}: no .pkl files in this folder")
            files += found
        elif os.path.exists(p):
            files.append(p)
        else:
            raise ImportError_(f"{p}: no such file or folder")
    return files


def main(argv=None):
    ap = argparse.ArgumentParser(prog="gwimport.scenarionet", description=__doc__.splitlines()[0])
    ap.add_argument("inputs", nargs="+", help="ScenarioNet .pkl files or folders of them")
    ap.add_argument("-o", "--out", required=True, help="output folder")
    ap.add_argument("--period", type=float, default=0.5, help="scene period, seconds")
    ap.add_argument("--future-steps", type=int, default=12)
    ap.add_argument("--force", action="store_true", help="replace scenes already in the folder")
    ap.add_argument("--staging", help="write the scenes here instead; gwdebug import checks them "
                    "by the scene rules and then moves them into --out")
    a = ap.parse_args(argv)
    # Values are checked for finiteness and range where they are read; numpy's own warnings
    # (NaN in a cast, a comparison with an array) would only add lines before the one-line error.
    np.seterr(all="ignore")
    warnings.simplefilter("ignore")
    try:
        if not (0 < a.period <= 10):
            raise ImportError_(f"--period: expected a number in (0, 10], found {a.period}")
        if not (1 <= a.future_steps <= 200):
            raise ImportError_(f"--future-steps: expected an integer in [1, 200], found {a.future_steps}")
        files = input_files(a.inputs)
        os.makedirs(a.out, exist_ok=True)
        written = {}
        current = None
        for f in files:
            current = f
            w, summary, _ = convert(f, a.period, a.future_steps)
            if not w.name:
                raise ImportError_(f"{f}: metadata.scenario_id: gives an empty scene name")
            if len(w.name.encode()) > MAX_SCENE_NAME_BYTES:
                raise ImportError_(f"{f}: metadata.scenario_id: gives a scene name of "
                                   f"{len(w.name.encode())} bytes, more than the "
                                   f"{MAX_SCENE_NAME_BYTES} a scene name may have")
            out = os.path.join(a.out, w.name + ".gwscene.json")
            if out in written:
                raise ImportError_(f"{f}: scene name {w.name!r} is also the name of {written[out]}'s "
                                   "scene in this run; import them into separate folders")
            if os.path.lexists(out) and not a.force:
                raise ImportError_(f"{out}: already exists (pass --force to replace it)")
            written[out] = f
            w.write(os.path.join(a.staging, os.path.basename(out)) if a.staging else out)
            print("\n".join(_printable(line) for line in summary))
            if not a.staging:
                print(f"  wrote {out}")
    except (ImportError_, OSError) as e:
        print(f"error: {_printable(str(e))}", file=sys.stderr)
        return 1
    except (ValueError, TypeError, KeyError, IndexError, AttributeError, OverflowError,
            RecursionError, MemoryError, UnicodeError) as e:
        # A pickle the field checks above did not foresee: one line naming the file, not a
        # traceback.
        what = "not enough memory" if isinstance(e, MemoryError) else \
            "nested too deeply" if isinstance(e, RecursionError) else f"{type(e).__name__}: {e}"
        print(f"error: {_printable(str(current))}: not a scenario this importer can read "
              f"({_printable(what)})", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
