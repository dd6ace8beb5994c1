"""Writes a parity fixture: seeded weights plus inputs and the reference trace for several settings.

  /usr/bin/python3 -m graphworld.make_fixture --size small --scene S.gwscene.json --frame 10 --out DIR
  /usr/bin/python3 -m graphworld.make_fixture --size full --out DIR      (C=256, N=900, synthetic)
  add --variant no_ecig|no_wscp|neither for the module ablations, --plan-selection for anchor plans
  attending to the motion queries (always on at full size)

DIR gets weights.safetensors and fixture.safetensors. In the fixture, every tensor of case i is
named "case<i>.<trace name>"; the settings of each case are in the metadata as JSON.
"""

import argparse
import json
import os

import numpy as np
import torch

from gwscene.safetensors_io import write_safetensors

from .config import GraphWorldConfig
from .export import load_weights, save_weights
from .features import frame_inputs
from .model import GraphWorldHead

INPUT_NAMES = ("agent_hist", "agent_class", "agent_size", "agent_valid", "ego_hist", "command",
               "map_pts", "map_type", "map_valid", "map_signal")
ENCODED_NAMES = ("f_agents", "f_ego", "q_motion", "q_ego", "map_pooled")
PROBE_TIMES = (0.3, 0.75)


def small_config():
    return GraphWorldConfig(C=16, heads=2, M=3, M_ego=3, T=4, L=3, K=3, tau=12.0, map_points=5)


def full_config():
    return GraphWorldConfig(C=256, heads=8, M=6, M_ego=6, T=12, L=4, K=8, tau=10.0, map_points=10)


def synthetic_encoded(cfg, N, seed):
    """Random recorded-tensor inputs at nuScenes scale: N anchors, most of them far away."""
    g = torch.Generator().manual_seed(seed)
    r = torch.rand(N, generator=g) * 55.0
    r[:24] = torch.rand(24, generator=g) * 14.0
    ang = torch.rand(N, generator=g) * 2 * np.pi
    hist = torch.zeros(1, N, cfg.L, 7)
    for l in range(cfg.L):
        back = (cfg.L - 1 - l) * 0.5
        hist[0, :, l, 0] = r * torch.cos(ang) - 8.0 * back
        hist[0, :, l, 1] = r * torch.sin(ang)
        hist[0, :, l, 2] = 1.0
        hist[0, :, l, 4] = 8.0
        hist[0, :, l, 6] = 1.0
    ego_hist = torch.zeros(1, cfg.L, 7)
    ego_hist[0, :, 0] = torch.tensor([-(cfg.L - 1 - l) * 5.0 for l in range(cfg.L)])
    ego_hist[0, :, 2] = 1.0
    ego_hist[0, :, 4] = 10.0
    ego_hist[0, :, 6] = 1.0
    x = {"agent_hist": hist, "agent_valid": torch.ones(1, N, dtype=torch.bool), "ego_hist": ego_hist}
    enc = {"f_agents": torch.randn(1, N, cfg.C, generator=g),
           "f_ego": torch.randn(1, cfg.C, generator=g),
           "q_motion": torch.randn(1, N, cfg.M, cfg.C, generator=g),
           "q_ego": torch.randn(1, cfg.M_ego, cfg.C, generator=g),
           "map_pooled": torch.randn(1, cfg.C, generator=g)}
    return x, enc


def cases(cfg, n_agents, nearest):
    """Settings exercised by the fixture: defaults, then every knob the debugger has, and the
    edge cases of neighbour selection (trimmed, padded, empty radius, nearest excluded, every
    agent excluded so the ego attends to itself)."""
    base = {"K": cfg.K, "tau": cfg.tau, "S": cfg.S, "solver": cfg.solver,
            "strategy": cfg.strategy, "graph": cfg.graph, "exclude": []}
    variants = [{}, {"S": 1}, {"S": 3, "solver": "heun"}, {"strategy": "nearest"},
                {"graph": "full"}, {"tau": 3.0}, {"K": 2 * cfg.K, "tau": 7.0},
                {"tau": 0.5, "strategy": "radius"}, {"graph": "full", "solver": "heun", "K": 2 * cfg.K}]
    if n_agents > 0:
        variants.append({"exclude": [nearest]})
        variants.append({"exclude": list(range(n_agents))})
    return [dict(base, **v) for v in variants]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--size", choices=("small", "full"), required=True)
    ap.add_argument("--scene")
    ap.add_argument("--frame", type=int, default=10)
    ap.add_argument("--out", required=True)
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--agents", type=int, default=900)
    ap.add_argument("--variant", choices=("full", "no_ecig", "no_wscp", "neither"), default="full",
                    help="module ablation of the weights (see config.py)")
    ap.add_argument("--weights", help="small size: take these trained weights instead of seeded ones")
    ap.add_argument("--velocity-prior", action="store_true",
                    help="trajectories as offsets from constant velocity (config.velocity_prior)")
    ap.add_argument("--map-signals", action="store_true",
                    help="traffic-light state in the map encoding (config.map_signals)")
    ap.add_argument("--plan-selection", action="store_true",
                    help="anchor plans, plan queries attending to the motion queries and a plan "
                         "score head (config.plan_anchors, plan_attends_motion, plan_score_head); "
                         "seeded anchors")
    args = ap.parse_args()
    torch.manual_seed(args.seed)
    torch.set_num_threads(1)
    if args.weights:  # trained weights (e.g. the demo model) instead of seeded ones
        model, _ = load_weights(args.weights)
        cfg = model.cfg
    else:
        cfg = small_config() if args.size == "small" else full_config()
        cfg.ecig = args.variant not in ("no_ecig", "neither")
        cfg.wscp = args.variant not in ("no_wscp", "neither")
        cfg.velocity_prior = args.velocity_prior
        cfg.plan_anchors = cfg.plan_attends_motion = args.plan_selection or args.size == "full"
        cfg.plan_score_head = cfg.plan_anchors
        cfg.map_signals = args.map_signals
        model = GraphWorldHead(cfg).eval()
        if cfg.plan_anchors:  # stand-ins for k-means anchors, metres
            with torch.no_grad():
                model.heads.plan_anchors.copy_(torch.randn(cfg.M_ego, cfg.T, 2) * 3.0)
    os.makedirs(args.out, exist_ok=True)
    save_weights(model, os.path.join(args.out, "weights.safetensors"), {"seed": args.seed})

    tensors = {}
    if args.size == "small":
        with open(args.scene) as f:
            scene = json.load(f)
        x = {k: torch.from_numpy(v) for k, v in frame_inputs(scene, args.frame, cfg).items()}
        enc = None
        for name in INPUT_NAMES:
            tensors["input." + name] = x[name].float()
        n_agents = x["agent_valid"].shape[1]
    else:
        x, enc = synthetic_encoded(cfg, args.agents, args.seed)
        for name in ("agent_hist", "agent_valid", "ego_hist"):
            tensors["input." + name] = x[name].float()
        for name in ENCODED_NAMES:
            tensors["input." + name] = enc[name]
        n_agents = args.agents

    nearest = int(x["agent_hist"][0, :, -1, 0:2].norm(dim=-1).argmin()) if n_agents else 0
    settings = cases(cfg, n_agents, nearest)
    with torch.no_grad():
        for i, s in enumerate(settings):
            for key in ("K", "tau", "S", "solver", "strategy", "graph"):
                setattr(model.cfg, key, s[key])
            excluded = torch.zeros(1, n_agents, dtype=torch.bool)
            excluded[0, s["exclude"]] = True
            out = model(x, excluded=excluded, enc=enc)
            for name, value in out.items():
                tensors[f"case{i}.{name}"] = value.float()
            for j, t in enumerate(PROBE_TIMES):
                probe = model.probe(out, x, t)
                for name in ("w_t", "alpha", "plan_traj", "plan_prob", "motion_traj"):
                    tensors[f"case{i}.probe{j}.{name}"] = probe[name].float()
    meta = {"config": cfg.to_json(), "cases": json.dumps(settings),
            "probe_times": json.dumps(PROBE_TIMES), "seed": str(args.seed),
            "scene": os.path.basename(args.scene or ""), "frame": str(args.frame)}
    write_safetensors(os.path.join(args.out, "fixture.safetensors"),
                      {k: v.contiguous() for k, v in tensors.items()}, metadata=meta)
    print(f"wrote {len(tensors)} tensors for {len(settings)} cases to {args.out}")


if __name__ == "__main__":
    main()
