"""One replan in C++ (gwdebug bench) and in the PyTorch reference on the same inputs, same run.

  PYTHONPATH=python /usr/bin/python3 python/bench/compare_torch.py [--gwdebug build/app/gwdebug] [--repeat 50]

Prints one line per case:
  case=<name> cpp_ms=<median> torch_ms=<median> ratio=<torch/cpp> gflops=<achieved> peak=<measured>
Both time the head only (neighbour selection -> plans, all S steps), which is what the debugger
reruns when a setting changes; the encoders run once per frame and are outside the timing.
Case typical: N=64 agents, one thread, features and queries from the model's encoders (as for
every generated or imported scene); typical_recorded: the same with recorded tensors (arbitrary
motion queries, as a SparseDrive export carries); nuscenes: N=900 anchors with recorded tensors,
both cores for both implementations.
"""

import argparse
import json
import os
import statistics
import subprocess
import tempfile
import time

import numpy as np
import torch

import gwscene
from graphworld.export import save_weights
from graphworld.features import frame_inputs, recorded_encoded
from graphworld.make_fixture import full_config
from graphworld.model import GraphWorldHead


def synthetic_scene(path, cfg, n_agents, seed, recorded=True):
    """L frames of agents at constant velocity around the ego; recorded features on the last
    unless `recorded` is false."""
    rng = np.random.default_rng(seed)
    r = rng.uniform(0, 55, n_agents)
    r[: min(24, n_agents)] = rng.uniform(2, 14, min(24, n_agents))
    ang = rng.uniform(0, 2 * np.pi, n_agents)
    x0, y0 = r * np.cos(ang), r * np.sin(ang)
    vx = rng.uniform(-2, 12, n_agents)
    w = gwscene.SceneWriter(os.path.basename(path).split(".")[0], future_steps=cfg.T)
    w.add_map_element("lane_centerline", [[-60, 0], [60, 0]])
    last = cfg.L - 1
    for k in range(cfg.L):
        dt = (k - last) * 0.5
        agents = [{"id": i, "class": "car", "size": (4.5, 1.9, 1.6),
                   "pose": (float(x0[i] + 10 * dt + vx[i] * dt), float(y0[i]), 0.0),
                   "velocity": (float(vx[i]), 0.0), "future": []} for i in range(n_agents)]
        tensors = None
        if k == last and recorded:
            tensors = {"instance_features": rng.standard_normal((n_agents, cfg.C), dtype=np.float32),
                       "ego_feature": rng.standard_normal(cfg.C, dtype=np.float32),
                       "motion_queries": rng.standard_normal((n_agents, cfg.M, cfg.C), dtype=np.float32),
                       "planning_queries": rng.standard_normal((cfg.M_ego, cfg.C), dtype=np.float32),
                       "map_embedding": rng.standard_normal((16, cfg.C), dtype=np.float32)}
        w.add_frame(0.5 * k, (10 * dt, 0, 0), (10, 0), [(10 * dt + 5 * j, 0, 0) for j in range(1, 3)],
                    agents, tensors=tensors)
    w.write(path)
    return last


def torch_median_ms(model, scene_path, frame, threads, repeat, warmup):
    torch.set_num_threads(threads)
    scene, tensors = gwscene.read_scene(scene_path)
    x = {k: torch.from_numpy(v) for k, v in frame_inputs(scene, frame, model.cfg).items()}
    times = []
    with torch.no_grad():
        enc = recorded_encoded(tensors, frame)
        if enc is None:
            enc = model.encoders(x)
        for i in range(warmup + repeat):
            t0 = time.perf_counter()
            model(x, enc=enc)
            if i >= warmup:
                times.append((time.perf_counter() - t0) * 1e3)
    return statistics.median(times)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--gwdebug", default="build/app/gwdebug")
    ap.add_argument("--repeat", type=int, default=50)
    ap.add_argument("--warmup", type=int, default=5)
    args = ap.parse_args()
    torch.manual_seed(3)
    cfg = full_config()
    model = GraphWorldHead(cfg).eval()
    with tempfile.TemporaryDirectory() as tmp:
        weights = os.path.join(tmp, "weights.safetensors")
        save_weights(model, weights)
        for name, n_agents, threads, recorded in (("typical", 64, 1, False),
                                                  ("typical_recorded", 64, 1, True),
                                                  ("nuscenes", 900, 2, True)):
            scene = os.path.join(tmp, f"{name}.gwscene.json")
            frame = synthetic_scene(scene, cfg, n_agents, seed=n_agents, recorded=recorded)
            out = subprocess.run([args.gwdebug, "bench", "--model", weights, scene, "--frame", str(frame),
                                  "--threads", str(threads), "--repeat", str(args.repeat),
                                  "--warmup", str(args.warmup), "--json"],
                                 check=True, capture_output=True, text=True).stdout
            cpp = json.loads(out)
            torch_ms = torch_median_ms(model, scene, frame, threads, args.repeat, args.warmup)
            print(f"case={name} cpp_ms={cpp['median_ms']:.3f} torch_ms={torch_ms:.3f} "
                  f"ratio={torch_ms / cpp['median_ms']:.2f} gflops={cpp['gflops']:.1f} "
                  f"peak={cpp['peak_gflops']:.1f}", flush=True)


if __name__ == "__main__":
    main()
