"""Build a scene frame by frame (e.g. inside a PyTorch evaluation loop) and write it."""

import json
import math
import os

import numpy as np

from .safetensors_io import as_numpy, atomic_output, write_safetensors

FORMAT_VERSION = 2  # 2 adds drivable_area, lanes and route; a scene without them is written as 1
OLDEST_FORMAT_VERSION = 1
AREA_KINDS = ("road", "intersection", "car_park")
CLASSES = ("car", "truck", "bus", "trailer", "construction_vehicle", "bicycle", "motorcycle",
           "pedestrian", "barrier", "traffic_cone", "other")
COMMANDS = ("left", "straight", "right")
MAP_TYPES = ("lane_centerline", "lane_divider", "road_boundary", "crosswalk", "stop_line")
SIGNAL_STATES = ("red", "yellow", "green", "unknown")
FRAME_TENSORS = ("instance_features", "motion_queries", "planning_queries", "ego_feature",
                 "map_embedding", "recorded.plan", "recorded.plan_confidence",
                 "recorded.attention", "recorded.alpha", "recorded.neighbours",
                 "recorded.attention_heads", "recorded.world_state", "recorded.motions",
                 "recorded.motion_confidence")


def _floats(values, n, what):
    values = [float(v) for v in as_numpy(values).reshape(-1)]
    if len(values) != n:
        raise ValueError(f"{what}: expected {n} numbers, got {len(values)}")
    for v in values:
        if not math.isfinite(v):
            raise ValueError(f"{what}: expected finite numbers, got {v}")
    return values


def _poses(values, what):
    array = as_numpy(values).reshape(-1, 3) if len(as_numpy(values)) else np.zeros((0, 3))
    return [_floats(p, 3, f"{what}[{i}]") for i, p in enumerate(array)]


class SceneWriter:
    """Collects frames; `write("dir/NAME.gwscene.json")` writes the JSON and the tensor part."""

    def __init__(self, name, period=0.5, future_steps=12, ego_size=(4.084, 1.85, 1.56),
                 description="", source="python", provenance=None):
        self.name = name
        self.period = float(period)
        self.future_steps = int(future_steps)
        self.ego_size = _floats(ego_size, 3, "ego_size")
        self.description = description
        self.source = source
        self.provenance = provenance
        self.map = []
        self.drivable_area = []
        self.lanes = []
        self.route = []
        self.frames = []
        self.tensors = {}
        self.tensor_dtypes = {}

    def add_map_element(self, type, points, id=None):
        if type not in MAP_TYPES:
            raise ValueError(f"map element type must be one of {MAP_TYPES}, not {type!r}")
        pts = as_numpy(points).reshape(-1, 2)
        self.map.append({"id": int(len(self.map) if id is None else id), "type": type,
                         "points": [_floats(p, 2, "map point") for p in pts]})
        return self.map[-1]["id"]

    def add_drivable_area(self, kind, polygon, id=None):
        """A polygon where the ego may drive: kind "road", "intersection" or "car_park"."""
        if kind not in AREA_KINDS:
            raise ValueError(f"drivable area kind must be one of {AREA_KINDS}, not {kind!r}")
        pts = as_numpy(polygon).reshape(-1, 2)
        self.drivable_area.append({"id": int(len(self.drivable_area) if id is None else id), "kind": kind,
                                   "polygon": [_floats(p, 2, "area point") for p in pts]})
        return self.drivable_area[-1]["id"]

    def add_lane(self, id, centerline, left_boundary=None, right_boundary=None, polygon=None,
                 successors=(), predecessors=(), left_neighbour=None, right_neighbour=None,
                 intersection=False, speed_limit=None):
        """One lane of the lane graph; neighbours are (lane id, same_direction) pairs."""
        def points(values, what):
            return [_floats(p, 2, what) for p in as_numpy(values).reshape(-1, 2)]

        def neighbour(n):
            return None if n is None else {"id": int(n[0]), "same_direction": bool(n[1])}

        lane = {"id": int(id), "centerline": points(centerline, "lane centerline")}
        for key, value in (("left_boundary", left_boundary), ("right_boundary", right_boundary),
                           ("polygon", polygon)):
            if value is not None and len(value):
                lane[key] = points(value, f"lane {key}")
        lane.update({"successors": [int(x) for x in successors],
                     "predecessors": [int(x) for x in predecessors],
                     "left_neighbour": neighbour(left_neighbour),
                     "right_neighbour": neighbour(right_neighbour),
                     "intersection": bool(intersection),
                     "speed_limit": None if speed_limit is None else float(speed_limit)})
        self.lanes.append(lane)
        return lane["id"]

    def set_route(self, lane_ids):
        self.route = [int(x) for x in lane_ids]

    def add_frame(self, timestamp, ego_pose, ego_velocity, ego_future, agents, command="straight",
                  ego_acceleration=(0.0, 0.0), tensors=None, dtype="F32", signals=None):
        """Append a frame. `agents` is a list of dicts with keys id, class, size (l, w, h),
        pose (x, y, yaw), velocity (vx, vy), future (k×3 poses) and optionally score.
        `tensors` maps per-frame tensor names (FRAME_TENSORS) to arrays; row i of an N-row
        tensor belongs to agents[i]. dtype is "F32", "F16" or "BF16" for this frame's tensors.
        `signals` lists (map element or lane id, state) pairs: the traffic lights seen in this
        frame."""
        if command not in COMMANDS:
            raise ValueError(f"command must be one of {COMMANDS}, not {command!r}")
        index = len(self.frames)
        frame_agents = []
        for i, a in enumerate(agents):
            cls = a["class"]
            if cls not in CLASSES:
                raise ValueError(f"agents[{i}].class must be one of {CLASSES}, not {cls!r}")
            entry = {"id": int(a["id"]), "class": cls,
                     "size": _floats(a["size"], 3, f"agents[{i}].size"),
                     "pose": _floats(a["pose"], 3, f"agents[{i}].pose"),
                     "velocity": _floats(a["velocity"], 2, f"agents[{i}].velocity")}
            if a.get("score") is not None:
                entry["score"] = float(a["score"])
            entry["future"] = _poses(a.get("future", []), f"agents[{i}].future")
            frame_agents.append(entry)
        self.frames.append({
            "timestamp": float(timestamp),
            "command": command,
            "ego": {"pose": _floats(ego_pose, 3, "ego_pose"),
                    "velocity": _floats(ego_velocity, 2, "ego_velocity"),
                    "acceleration": _floats(ego_acceleration, 2, "ego_acceleration"),
                    "future": _poses(ego_future, "ego_future")},
            "agents": frame_agents,
        })
        if signals:
            for map_id, state in signals:
                if state not in SIGNAL_STATES:
                    raise ValueError(f"signal state must be one of {SIGNAL_STATES}, not {state!r}")
            self.frames[-1]["signals"] = [{"map_id": int(m), "state": s} for m, s in signals]
        for name, value in (tensors or {}).items():
            if name not in FRAME_TENSORS:
                raise ValueError(f"unknown per-frame tensor {name!r}; expected one of {FRAME_TENSORS}")
            full = f"frames.{index}.{name}"
            self.tensors[full] = as_numpy(value)
            self.tensor_dtypes[full] = dtype

    def write(self, json_path):
        v2 = bool(self.drivable_area or self.lanes or self.route)
        doc = {"format": "gwscene", "version": FORMAT_VERSION if v2 else OLDEST_FORMAT_VERSION,
               "name": self.name, "description": self.description, "source": self.source}
        if self.provenance is not None:
            doc["provenance"] = self.provenance
        doc.update({"period": self.period, "future_steps": self.future_steps,
                    "ego_size": self.ego_size, "map": self.map})
        if v2:
            doc.update({"drivable_area": self.drivable_area, "lanes": self.lanes, "route": self.route})
        doc["frames"] = self.frames
        write_scene_document(json_path, doc, self.tensors, self.tensor_dtypes)


def write_scene_document(json_path, doc, tensors, dtypes=None):
    """Writes a scene document (a dict as in NAME.gwscene.json) and its tensors: the tensor part
    beside it as NAME.gwscene.safetensors, or none when there are no tensors."""
    if not json_path.endswith(".gwscene.json"):
        raise ValueError(f"{json_path}: scene files are named NAME.gwscene.json")
    doc = dict(doc)
    doc["tensors"] = None
    if tensors:
        tensor_path = json_path[: -len(".json")] + ".safetensors"
        write_safetensors(tensor_path, tensors, dtypes=dtypes)
        doc["tensors"] = os.path.basename(tensor_path)
    with atomic_output(json_path, "w") as f:
        json.dump(doc, f, separators=(",", ":"), allow_nan=False)
        f.write("\n")
