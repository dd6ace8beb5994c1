"""Record your planner's outputs into a scene while it runs over the scene's frames, so the
debugger shows them without a model (the plan source "recorded"; docs/own-planner.md):

    rec = SceneRecorder("scenes/builtin/highway_cut_in.gwscene.json")
    for k in range(rec.frame_count):
        out = my_planner(rec.frame(k))
        rec.log_frame(k, plan=out.plans, plan_confidence=out.scores, attention=out.attn)
    rec.write("out/highway_cut_in.gwscene.json")

Trajectories (plan, motions) are given in the frame's ego coordinates (x forward, y left, metres),
as planners produce them, and stored in the scene frame as the format wants; coords="scene" takes
them as they are. Every array may be numpy or torch. Shapes are checked here, and again by the
debugger when it loads the scene.
"""

import copy
import math
import os

import numpy as np

from .safetensors_io import as_numpy
from .scene_reader import read_scene
from .scene_writer import write_scene_document


def _ego_to_scene(points, pose):
    x, y, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    p = np.asarray(points, dtype=np.float64)
    out = np.empty_like(p)
    out[..., 0] = x + c * p[..., 0] - s * p[..., 1]
    out[..., 1] = y + s * p[..., 0] + c * p[..., 1]
    return out.astype(np.float32)


class SceneRecorder:
    """A copy of a scene that collects recorded.* tensors per frame; write() saves the scene with
    them (the source scene is never changed)."""

    def __init__(self, scene_path):
        self.source = scene_path
        self.scene, self.tensors = read_scene(scene_path)
        self.scene = copy.deepcopy(self.scene)

    @property
    def frame_count(self):
        return len(self.scene["frames"])

    def frame(self, k):
        """The scene's frame k as a dict (ego, agents, command, ...), for feeding a planner."""
        return self.scene["frames"][k]

    def _put(self, k, name, value, shape):
        a = np.asarray(as_numpy(value), dtype=np.float32)
        if a.ndim != len(shape) or any(w is not None and w != n for w, n in zip(shape, a.shape)):
            want = "[" + ", ".join("*" if w is None else str(w) for w in shape) + "]"
            raise ValueError(f"{self.source}: frame {k}: {name}: expected shape {want}, "
                             f"found {list(a.shape)}")
        if not np.all(np.isfinite(a)):
            raise ValueError(f"{self.source}: frame {k}: {name}: contains NaN or infinity")
        self.tensors[f"frames.{k}.recorded.{name}"] = a

    def log_frame(self, k, plan, plan_confidence=None, attention=None, alpha=None,
                  neighbours=None, attention_heads=None, world_state=None, motions=None,
                  motion_confidence=None, coords="ego"):
        """Record frame k. plan [M_ego, T, 2]; plan_confidence [M_ego]; attention [M_ego, N] (mean
        over heads, 0 for agents that were not neighbours); alpha [N, M]; neighbours [K] (agent
        rows, -1 padding); attention_heads [H, M_ego, K]; world_state [S + 1, N + 1, C];
        motions [N, M, T, 2]; motion_confidence [N, M]. N is the frame's agent count, in its
        agents' order."""
        if not 0 <= k < self.frame_count:
            raise ValueError(f"{self.source}: frame {k}: the scene has {self.frame_count} frames")
        if coords not in ("ego", "scene"):
            raise ValueError(f"coords must be 'ego' or 'scene', not {coords!r}")
        pose = self.scene["frames"][k]["ego"]["pose"]
        N = len(self.scene["frames"][k]["agents"])
        plan = np.asarray(as_numpy(plan), dtype=np.float32)
        if coords == "ego" and plan.ndim == 3:
            plan = _ego_to_scene(plan, pose)
        self._put(k, "plan", plan, (None, None, 2))
        M_ego = plan.shape[0]
        if plan_confidence is not None:
            self._put(k, "plan_confidence", plan_confidence, (M_ego,))
        if attention is not None:
            self._put(k, "attention", attention, (M_ego, N))
        if alpha is not None:
            self._put(k, "alpha", alpha, (N, None))
        if neighbours is not None:
            self._put(k, "neighbours", neighbours, (None,))
        if attention_heads is not None:
            K = None if neighbours is None else np.asarray(as_numpy(neighbours)).shape[0]
            self._put(k, "attention_heads", attention_heads, (None, M_ego, K))
        if world_state is not None:
            self._put(k, "world_state", world_state, (None, N + 1, None))
        if motions is not None:
            m = np.asarray(as_numpy(motions), dtype=np.float32)
            if coords == "ego" and m.ndim == 4:
                m = _ego_to_scene(m, pose)
            self._put(k, "motions", m, (N, None, None, 2))
        if motion_confidence is not None:
            self._put(k, "motion_confidence", motion_confidence, (N, None))

    def write(self, json_path):
        """Writes NAME.gwscene.json and NAME.gwscene.safetensors (atomically, each), creating
        the folder."""
        if os.path.abspath(json_path) == os.path.abspath(self.source):
            raise ValueError(f"{json_path}: would overwrite the scene being recorded from; "
                             "write the recording under another name")
        os.makedirs(os.path.dirname(os.path.abspath(json_path)), exist_ok=True)
        write_scene_document(json_path, self.scene, self.tensors)
