"""Serve a planner to the debugger: `gwdebug SCENE --planner "python my_planner.py"`.

The protocol (docs/planner-protocol.md) is one safetensors message per request and per reply over
the planner's stdin and stdout. serve() does all of it; a planner only writes plan_fn. numpy only;
torch tensors are accepted in replies.

    from gwscene.planner_server import serve

    def plan(request):
        # request.inputs["agent_hist"]: [N, L, 7] in the ego frame, request.settings["K"], ...
        return {"plan_traj": my_model(request.inputs)}   # [M_ego, T, 2], ego frame, metres

    serve(plan, name="my-planner", version="3", settings=["K", "tau"])
"""

import struct
import sys
import time
import traceback

import numpy as np

from .safetensors_io import as_numpy, decode_safetensors, encode_safetensors
from .settings import ACCEPT_NAMES, from_metadata

PROTOCOL_VERSION = "1"
SETTINGS = ACCEPT_NAMES  # what a planner may say it honours (gwscene/settings_schema.json)
OUTPUTS = ("plan_traj", "plan_prob", "neighbours", "ecig_attn", "alpha", "motion_traj",
           "motion_prob", "w_steps")
CLASS_NAMES = ("car", "truck", "bus", "trailer", "construction_vehicle", "bicycle", "motorcycle",
               "pedestrian", "barrier", "traffic_cone", "other")
STATIC_CLASSES = ("barrier", "traffic_cone", "other")


class PlanRequest:
    """One frame to plan. inputs: agent_hist [N, L, 7] (x, y, cos, sin, vx, vy, valid per history
    step, current ego frame), agent_class [N] (index into CLASS_NAMES), agent_size [N, 2],
    agent_score [N] (detection score, 1 without one), ego_hist [L, 7], map_pts [P, points, 2],
    map_type [P]. features: the scene's recorded encoder tensors for the frame, if it has them.
    settings: every setting of gwscene/settings_schema.json by name (tau, K, S, solver, strategy,
    graph, excluded as a set of track ids, ignore_static, min_score, ...) and flow_t."""

    def __init__(self, tensors, meta):
        self.id = meta.get("gw.id", "")
        self.scene = meta.get("scene", "")
        self.frame = int(meta.get("frame", "0"))
        self.timestamp = float(meta.get("timestamp", "0"))
        self.command = meta.get("command", "straight")
        ids = meta.get("agent_ids", "")
        self.agent_ids = [int(v) for v in ids.split(",")] if ids else []
        # Every setting of gwscene/settings_schema.json, and the flow time.
        self.settings = from_metadata(meta)
        self.settings["flow_t"] = float(meta.get("flow_t", "1"))
        self.inputs = {k[len("inputs."):]: v for k, v in tensors.items() if k.startswith("inputs.")}
        for name in ("agent_class", "map_type", "map_signal"):
            if name in self.inputs:
                self.inputs[name] = self.inputs[name].astype(np.int64)
        self.features = {k[len("features."):]: v for k, v in tensors.items()
                         if k.startswith("features.")}
        want = meta.get("want", "")
        # The outputs the debugger will use (None: all); a planner may skip computing the others.
        self.wanted = set(want.split(",")) if want else None
        # Open loop (a recorded frame) or closed loop (the simulated ego and agents; inputs.*_hist
        # is the simulated history), the scene period, and in closed loop the step and its time.
        self.closed_loop = meta.get("mode", "open_loop") == "closed_loop"
        self.period = float(meta.get("period", "0.5"))
        self.step_dt = float(meta.get("step_dt", "0"))
        self.sim_time = float(meta.get("sim_time", str(self.timestamp)))
        # The ego's pose in the scene frame (rear axle x, y, heading): the origin of the inputs.
        pose = meta.get("ego_pose", "")
        self.ego_pose = tuple(float(v) for v in pose.split(",")) if pose else None

    def excluded_mask(self):
        """[N] bool: agents the settings leave out (excluded ids, static classes when asked,
        detections scoring below min_score)."""
        excluded = np.array([i in self.settings["excluded"] for i in self.agent_ids], dtype=bool)
        if self.settings["ignore_static"]:
            static = [CLASS_NAMES.index(c) for c in STATIC_CLASSES]
            excluded |= np.isin(self.inputs["agent_class"], static)
        if self.settings["min_score"] > 0 and "agent_score" in self.inputs:
            excluded |= self.inputs["agent_score"] < self.settings["min_score"]
        return excluded


def _read_exact(stream, n):
    chunks, got = [], 0
    while got < n:
        chunk = stream.read(n - got)
        if not chunk:
            return None
        chunks.append(chunk)
        got += len(chunk)
    return b"".join(chunks)


def read_message(stream):
    """(tensors, metadata) of the next message, or None at the end of the stream."""
    prefix = _read_exact(stream, 8)
    if prefix is None:
        return None
    (n,) = struct.unpack("<Q", prefix)
    header = _read_exact(stream, n)
    if header is None:
        return None
    import json
    entries = json.loads(header)
    size = max([e["data_offsets"][1] for k, e in entries.items() if k != "__metadata__"] or [0])
    data = _read_exact(stream, size) if size else b""
    if data is None:
        return None
    return decode_safetensors(prefix + header + data, "request")


def _send(stream, tensors, meta):
    stream.write(encode_safetensors(tensors, meta, where="reply"))
    stream.flush()


class RunStart:
    """The start of a closed-loop run, as reset_fn gets it: scene name, start frame, scene
    period, simulation step (seconds) and whether the agents are reactive."""

    def __init__(self, meta):
        self.scene = meta.get("scene", "")
        self.frame = int(meta.get("frame", "0"))
        self.period = float(meta.get("period", "0.5"))
        self.step_dt = float(meta.get("step_dt", "0.1"))
        self.reactive = meta.get("agents", "nonreactive") == "reactive"


def serve(plan_fn, name, version="", settings=(), outputs=("plan_traj",), history=None,
          map_points=None, horizon=None, stdin=None, stdout=None, reset_fn=None):
    """Answer the debugger's requests with plan_fn(PlanRequest) -> {output name: array} until it
    says goodbye or closes stdin. settings: which of SETTINGS the planner honours (the debugger
    greys out the others); outputs: which of OUTPUTS it returns (plan_traj always). history,
    map_points, horizon: the input history steps, map points per element and plan steps, when they
    differ from the demo model's. While serving, print() goes to stderr, which the debugger shows
    in its messages; stdout belongs to the protocol. reset_fn(RunStart), when given, is called at
    the start of every closed-loop run (a stateful planner forgets the last run there)."""
    for s in settings:
        if s not in SETTINGS:
            raise ValueError(f"serve: settings: unknown '{s}' (known: {', '.join(SETTINGS)})")
    outputs = tuple(dict.fromkeys(("plan_traj",) + tuple(outputs)))
    for o in outputs:
        if o not in OUTPUTS:
            raise ValueError(f"serve: outputs: unknown '{o}' (known: {', '.join(OUTPUTS)})")
    inp = stdin or sys.stdin.buffer
    out = stdout or sys.stdout.buffer
    sys.stdout = sys.stderr
    hello = {"gw.type": "hello", "gw.protocol": PROTOCOL_VERSION, "name": name,
             "version": version, "settings": ",".join(settings), "outputs": ",".join(outputs)}
    for key, value in (("history", history), ("map_points", map_points), ("horizon", horizon)):
        if value is not None:
            hello[key] = str(int(value))
    if reset_fn is not None:
        hello["reset"] = "1"
    while True:
        message = read_message(inp)
        if message is None:
            return
        tensors, meta = message
        kind = meta.get("gw.type")
        if kind == "hello":
            _send(out, {}, hello)
        elif kind == "bye":
            return
        elif kind == "reset" and reset_fn is not None:
            try:
                reset_fn(RunStart(meta))
            except Exception as e:
                traceback.print_exc(file=sys.stderr)
                text = " ".join(f"{type(e).__name__}: {e}".split())
                _send(out, {}, {"gw.type": "error", "gw.id": meta.get("gw.id", ""),
                                "message": text[:500]})
                continue
            _send(out, {}, {"gw.type": "reset", "gw.id": meta.get("gw.id", "")})
        elif kind == "plan":
            t0 = time.perf_counter()
            try:
                reply = plan_fn(PlanRequest(tensors, meta))
                arrays = {k: np.asarray(as_numpy(v), dtype=np.float32) for k, v in reply.items()}
                unknown = [k for k in arrays if k not in outputs]
                if unknown:
                    raise ValueError(f"plan_fn returned {unknown[0]!r}, which serve() was not told "
                                     f"about (outputs={list(outputs)})")
                want = meta.get("want")
                if want:  # the debugger will not use the others: do not copy them through
                    keep = set(want.split(","))
                    arrays = {k: v for k, v in arrays.items() if k in keep}
            except Exception as e:  # the debugger shows it; the planner keeps serving
                traceback.print_exc(file=sys.stderr)
                text = " ".join(f"{type(e).__name__}: {e}".split())
                _send(out, {}, {"gw.type": "error", "gw.id": meta.get("gw.id", ""),
                                "message": text[:500]})
                continue
            ms = (time.perf_counter() - t0) * 1000
            _send(out, arrays, {"gw.type": "plan", "gw.id": meta.get("gw.id", ""),
                                "compute_ms": f"{ms:.4f}"})
        else:
            _send(out, {}, {"gw.type": "error", "gw.id": meta.get("gw.id", ""),
                            "message": f"unknown message type {kind!r}"})
