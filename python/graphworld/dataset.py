"""Training samples from scenes: model inputs plus ground-truth futures, every frame of a scene
padded to fixed shapes so that frames stack into batches.

Everything is in the frame's current ego frame, as features.frame_inputs gives it. Agents beyond the
`max_agents` nearest (at the current frame) are dropped from training samples only; the debugger
always sees every agent.
"""

import math
import os
from concurrent.futures import ProcessPoolExecutor

import numpy as np

from gwscene.scene_reader import read_scene

from .config import STATE_DIM
from .features import MAX_MAP_ELEMENTS, frame_inputs

INPUT_KEYS = ("agent_hist", "agent_class", "agent_size", "agent_valid", "ego_hist", "command",
              "map_pts", "map_type", "map_valid", "map_signal")


def _local(ego_pose, x, y):
    ex, ey, eyaw = ego_pose
    c, s = math.cos(eyaw), math.sin(eyaw)
    return c * (x - ex) + s * (y - ey), -s * (x - ex) + c * (y - ey)


def frame_sample(scene, k, cfg, max_agents):
    """One frame as fixed-shape arrays (no batch dimension), or None when its ego future is empty."""
    frame = scene["frames"][k]
    ego_future = frame["ego"].get("future", [])
    if not ego_future:
        return None
    x = {name: v[0] for name, v in frame_inputs(scene, k, cfg).items()}
    agents = frame["agents"]
    N = len(agents)
    dist = np.hypot(x["agent_hist"][:, -1, 0], x["agent_hist"][:, -1, 1]) if N else np.zeros(0)
    keep = np.argsort(dist, kind="stable")[:max_agents]
    T, A, P = cfg.T, max_agents, MAX_MAP_ELEMENTS
    out = {
        "agent_hist": np.zeros((A, cfg.L, STATE_DIM), np.float32),
        "agent_class": np.zeros(A, np.int64),
        "agent_size": np.zeros((A, 2), np.float32),
        "agent_valid": np.zeros(A, bool),
        "agent_id": np.full(A, -1, np.int64),
        "ego_hist": x["ego_hist"],
        "command": x["command"],
        "map_pts": np.zeros((P, cfg.map_points, 2), np.float32),
        "map_type": np.zeros(P, np.int64),
        "map_valid": np.zeros(P, bool),
        "map_signal": np.zeros(P, np.int64),
        "gt_agents": np.zeros((A, T, 2), np.float32),
        "gt_agents_valid": np.zeros((A, T), bool),
        "gt_ego": np.zeros((T, 2), np.float32),
        "gt_ego_valid": np.zeros(T, bool),
    }
    n = len(keep)
    for name in ("agent_hist", "agent_class", "agent_size", "agent_valid"):
        out[name][:n] = x[name][keep]
    ego_pose = frame["ego"]["pose"]
    for j, i in enumerate(keep):
        out["agent_id"][j] = agents[i]["id"]
        for t, (fx, fy, _) in enumerate(agents[i].get("future", [])[:T]):
            out["gt_agents"][j, t] = _local(ego_pose, fx, fy)
            out["gt_agents_valid"][j, t] = True
    for t, (fx, fy, _) in enumerate(ego_future[:T]):
        out["gt_ego"][t] = _local(ego_pose, fx, fy)
        out["gt_ego_valid"][t] = True
    p = x["map_pts"].shape[0]
    out["map_pts"][:p] = x["map_pts"]
    out["map_type"][:p] = x["map_type"]
    out["map_valid"][:p] = True
    out["map_signal"][:p] = x["map_signal"]
    return out


def scene_samples(path, cfg, max_agents):
    """Every usable frame of one scene file: (list of samples, list of frame indices)."""
    scene, _ = read_scene(path)
    samples, frames = [], []
    for k in range(len(scene["frames"])):
        s = frame_sample(scene, k, cfg, max_agents)
        if s is not None:
            samples.append(s)
            frames.append(k)
    return samples, frames


def _scene_job(args):
    path, cfg, max_agents = args
    return scene_samples(path, cfg, max_agents)


def build_dataset(paths, cfg, max_agents, jobs=2):
    """Stacks the samples of many scenes. Returns (arrays {name: [F, ...]}, next_index [F]) where
    next_index[f] is the sample of the scene's following frame, or -1."""
    stacks = {}
    next_index = []
    with ProcessPoolExecutor(max_workers=jobs) as pool:
        for samples, frames in pool.map(_scene_job, [(p, cfg, max_agents) for p in paths],
                                        chunksize=4):
            base = len(next_index)
            for j, k in enumerate(frames):
                nxt = base + j + 1 if j + 1 < len(frames) and frames[j + 1] == k + 1 else -1
                next_index.append(nxt)
            for s in samples:
                for name, v in s.items():
                    stacks.setdefault(name, []).append(v)
    arrays = {name: np.stack(v) for name, v in stacks.items()}
    return arrays, np.asarray(next_index, np.int64)


def row_match(ids_now, ids_next):
    """For stage II: each row of W_t (agents, then the ego) -> its row in W_{t+1}, or -1.
    ids_* [B, A] agent ids (-1 for padding)."""
    B, A = ids_now.shape
    match = np.full((B, A + 1), -1, np.int64)
    for b in range(B):
        where = {int(i): j for j, i in enumerate(ids_next[b]) if i >= 0}
        for j, i in enumerate(ids_now[b]):
            if i >= 0 and int(i) in where:
                match[b, j] = where[int(i)]
        match[b, A] = A
    return match


def scene_files(folder):
    return sorted(os.path.join(folder, f) for f in os.listdir(folder) if f.endswith(".gwscene.json"))


def _cache_key(paths, cfg, max_agents):
    """Names, sizes and modification times of the scenes, the shapes that matter and the code
    that featurises: any change makes a new cache entry."""
    import hashlib

    h = hashlib.sha256()
    here = os.path.dirname(os.path.abspath(__file__))
    for code in ("dataset.py", "features.py"):
        with open(os.path.join(here, code), "rb") as f:
            h.update(f.read())
    h.update(repr((cfg.L, cfg.T, cfg.map_points, max_agents)).encode())
    for p in paths:
        st = os.stat(p)
        h.update(f"{os.path.basename(p)} {st.st_size} {st.st_mtime_ns}\n".encode())
    return h.hexdigest()[:20]


def default_cache_dir():
    """Where featurised corpora are kept: $XDG_CACHE_HOME (or ~/.cache), then gwdebug/features."""
    return os.path.join(os.environ.get("XDG_CACHE_HOME") or os.path.expanduser("~/.cache"),
                        "gwdebug", "features")


def cached_dataset(paths, cfg, max_agents, cache_dir, jobs=2):
    """build_dataset, featurised once: the arrays are kept in cache_dir/KEY.npz and read back while
    the scenes, the shapes and the featuriser are unchanged."""
    path = os.path.join(cache_dir, _cache_key(paths, cfg, max_agents) + ".npz")
    if os.path.exists(path):
        with np.load(path) as z:
            arrays = {k[2:]: z[k] for k in z.files if k.startswith("a_")}
            return arrays, z["next_index"]
    arrays, next_index = build_dataset(paths, cfg, max_agents, jobs)
    os.makedirs(cache_dir, exist_ok=True)
    tmp = f"{path}.{os.getpid()}.part.npz"  # two trainings may featurise the same corpus at once
    np.savez(tmp, next_index=next_index, **{"a_" + k: v for k, v in arrays.items()})
    os.replace(tmp, path)
    return arrays, next_index
