"""What the scorer sees of other road users (NAVSIM's PDMObservation): the logged tracks
interpolated to 0.1 s, or PDM-Closed's constant-velocity forecast; and the red on-route lanes."""

import math

import shapely.geometry as sg

from .states import DT, box_coords

STATIC = {"barrier", "traffic_cone", "other"}
STEPS = 50  # 4 s + 1 s for the TTC look-ahead


class Track:
    def __init__(self, agent_id, cls, speed, heading):
        self.id, self.cls, self.first_speed, self.first_heading = agent_id, cls, speed, heading
        self.is_agent = cls not in STATIC


class Observation:
    def __init__(self):
        self.tracks = {}         # id -> Track
        self.maps = []           # list of {id: shapely Polygon}
        self.map_of_step = []
        self.red_lanes = []      # per step: lane indices
        self.collided = set()
        self.ignored_red = set()

    def at(self, t):
        return self.maps[self.map_of_step[t]]


def _box(pose, size):
    coords = box_coords(pose[0], pose[1], pose[2], size[0] / 2, size[1] / 2)
    return sg.Polygon(coords[:4])


def _red(signals, road):
    out = []
    for s in signals or []:
        if s["state"] != "red":
            continue
        i = road.index.get(s["map_id"])
        if i is not None and i in road.on_route:
            out.append(i)
    return out


def log_observation(scene, frame, road):
    period = scene["period"]
    frames = scene["frames"]
    count = int(math.ceil(STEPS * DT / period - 1e-9)) + 1
    keys, signals = [], frames[frame].get("signals", [])
    for j in range(count):
        k = {}
        if frame + j < len(frames):
            for a in frames[frame + j]["agents"]:
                k[a["id"]] = (a["pose"], a["size"], a)
            signals = frames[frame + j].get("signals", [])
        else:
            for a in frames[frame]["agents"]:
                if len(a["future"]) >= j:
                    k[a["id"]] = (a["future"][j - 1], a["size"], a)
        keys.append((k, signals))

    obs = Observation()

    def note(agent_id, entry):
        if agent_id not in obs.tracks:
            pose, _, a = entry
            obs.tracks[agent_id] = Track(agent_id, a["class"], math.hypot(*a["velocity"]), pose[2])

    for t in range(STEPS + 1):
        obs.map_of_step.append(t)
        time = t * DT
        j = min(int(math.floor(time / period + 1e-9)), count - 1)
        frac = time / period - j
        a, sig = keys[j]
        obs.red_lanes.append(_red(sig, road))
        boxes = {}
        if frac < 1e-9:
            for agent_id, e in a.items():
                note(agent_id, e)
                boxes[agent_id] = _box(e[0], e[1])
        elif j + 1 < count:
            b = keys[j + 1][0]
            for agent_id, e in a.items():
                if agent_id not in b:
                    continue
                pa, pb = e[0], b[agent_id][0]
                dh = math.atan2(math.sin(pb[2] - pa[2]), math.cos(pb[2] - pa[2]))
                pose = (pa[0] + frac * (pb[0] - pa[0]), pa[1] + frac * (pb[1] - pa[1]), pa[2] + frac * dh)
                note(agent_id, e)
                boxes[agent_id] = _box(pose, e[1])
        obs.maps.append(boxes)
    return obs


def constant_velocity_observation(scene, frame, road, ego_polygon, ego_centre):
    caps = {"vehicle": 50, "pedestrian": 25, "bicycle": 10, "static": 50}
    groups = {k: [] for k in caps}
    for a in scene["frames"][frame]["agents"]:
        d = math.hypot(a["pose"][0] - ego_centre[0], a["pose"][1] - ego_centre[1])
        if d > 50.0:
            continue
        c = a["class"]
        group = "static" if c in STATIC else "pedestrian" if c == "pedestrian" else \
            "bicycle" if c == "bicycle" else "vehicle"
        groups[group].append((d, a))
    kept = []
    for group in ("vehicle", "pedestrian", "bicycle", "static"):
        kept += [a for _, a in sorted(groups[group], key=lambda x: x[0])[:caps[group]]]

    obs = Observation()
    moving = []
    for a in kept:
        obs.tracks[a["id"]] = Track(a["id"], a["class"], math.hypot(*a["velocity"]), a["pose"][2])
        if a["class"] in STATIC:
            moving.append((a, 0.0, 0.0))
            continue
        speed = math.hypot(*a["velocity"])
        angle = math.atan2(a["velocity"][1], a["velocity"][0])
        heading = a["pose"][2]
        forward = abs(math.atan2(math.sin(heading - angle), math.cos(heading - angle))) < math.pi / 2
        h = heading if forward else heading + math.pi
        moving.append((a, math.cos(h) * speed, math.sin(h) * speed))
    for sample in range(0, STEPS + 1, 2):
        dt = sample * DT
        obs.maps.append({a["id"]: _box((a["pose"][0] + dx * dt, a["pose"][1] + dy * dt, a["pose"][2]), a["size"])
                         for a, dx, dy in moving})
    red = _red(scene["frames"][frame].get("signals", []), road)
    for t in range(STEPS + 2):
        obs.map_of_step.append(min(t // 2, len(obs.maps) - 1))
        obs.red_lanes.append(red)
    for agent_id, poly in obs.maps[0].items():
        if poly.intersects(ego_polygon):
            obs.collided.add(agent_id)
    for lane in red:
        s = road.surfaces[lane]
        if s is not None and ego_polygon.within(s):
            obs.ignored_red.add(lane)
    return obs
