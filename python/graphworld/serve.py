"""The PyTorch reference as an external planner: `python -m graphworld.serve --weights W`.

The worked example of gwscene.planner_server.serve(): the same weights give the C++ head's trace
(tests/planner/test_reference_planner.cpp checks it to 1e-5).
"""

import argparse
import sys

import numpy as np
import torch

from gwscene.planner_server import serve

from .export import load_weights


def make_plan_fn(model):
    def plan(request):
        s = request.settings
        for key in ("K", "tau", "S", "solver", "strategy", "graph"):  # as make_fixture does
            setattr(model.cfg, key, s[key])
        i = request.inputs
        N = i["agent_hist"].shape[0]
        x = {"agent_hist": torch.from_numpy(i["agent_hist"])[None],
             "agent_class": torch.from_numpy(i["agent_class"])[None],
             "agent_size": torch.from_numpy(i["agent_size"])[None],
             "agent_valid": torch.ones(1, N, dtype=torch.bool),
             "ego_hist": torch.from_numpy(i["ego_hist"])[None],
             "command": torch.tensor([{"left": 0, "straight": 1, "right": 2}[request.command]]),
             "map_pts": torch.from_numpy(i["map_pts"])[None],
             "map_type": torch.from_numpy(i["map_type"])[None],
             "map_valid": torch.ones(1, i["map_type"].shape[0], dtype=torch.bool),
             "map_signal": torch.from_numpy(i.get("map_signal", np.zeros_like(i["map_type"])))[None]}
        enc = None
        f = request.features
        if "instance_features" in f:
            m = f.get("map_embedding")
            C = f["instance_features"].shape[-1]
            pooled = torch.from_numpy(m).mean(0) if m is not None and m.shape[0] else torch.zeros(C)
            enc = {"f_agents": torch.from_numpy(f["instance_features"])[None],
                   "f_ego": torch.from_numpy(f["ego_feature"])[None],
                   "q_motion": torch.from_numpy(f["motion_queries"])[None],
                   "q_ego": torch.from_numpy(f["planning_queries"])[None],
                   "map_pooled": pooled[None]}
        excluded = torch.from_numpy(request.excluded_mask())[None]
        with torch.no_grad():
            out = model(x, excluded=excluded, enc=enc)
            t = float(s.get("flow_t", 1.0))
            if t < 1.0:
                # The flow-time slider: the plan and modes decoded from W(t), as the C++ probe
                # does; the trace (neighbours, attention, W at the solver steps) stays the run's.
                probed = model.probe(out, x, t)
                out = dict(out)
                out.update({k: probed[k] for k in ("plan_traj", "plan_prob", "alpha",
                                                   "motion_traj", "motion_prob")})
        return {"plan_traj": out["plan_traj"][0], "plan_prob": out["plan_prob"][0],
                "neighbours": out["nbr_idx"][0].float(), "ecig_attn": out["ecig_attn"][0],
                "alpha": out["alpha"][0], "motion_traj": out["motion_traj"][0],
                "motion_prob": out["motion_prob"][0], "w_steps": out["w_steps"][0]}

    return plan


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m graphworld.serve", description=__doc__)
    ap.add_argument("--weights", required=True, help="a graphworld-head safetensors file")
    ap.add_argument("--threads", type=int, default=1, help="torch threads (default 1)")
    args = ap.parse_args(argv)
    torch.set_num_threads(args.threads)
    try:
        model, _ = load_weights(args.weights)
    except (OSError, ValueError, KeyError, RuntimeError) as e:
        print(f"{args.weights}: {e}", file=sys.stderr)
        return 1
    cfg = model.cfg
    serve(make_plan_fn(model), name="graphworld-reference", version="torch " + torch.__version__,
          settings=["tau", "K", "S", "solver", "strategy", "graph", "exclusions", "flow_t"],
          outputs=["plan_prob", "neighbours", "ecig_attn", "alpha", "motion_traj", "motion_prob",
                   "w_steps"],
          history=cfg.L, map_points=cfg.map_points, horizon=cfg.T)
    return 0


if __name__ == "__main__":
    sys.exit(main())
