"""Trains the GraphWorld head end to end on a generated corpus and exports safetensors weights.

  /usr/bin/python3 -m graphworld.train --corpus DIR --out W.safetensors [--variant full|no_ecig|no_wscp]

Stage I: motion prediction and planning (winner-takes-all over modes plus mode classification) and
flow matching. Stage II adds the temporal world-state consistency ||W_t - StopGrad(W_t+1)||^2 with
weight lambda, on pairs of consecutive frames. Seeded: the same corpus and seed give the same weights
(up to the thread scheduling of torch's CPU kernels).

The plan-selection recipe (on unless --no-plan-selection): anchor plan modes (k-means of the
training futures minus constant velocity), a soft classification target softmax(-ADE / T) and plan
queries that attend to the alpha-weighted motion queries. Flow matching targets the encoded ground
truth --target-seconds ahead (future_target.py) unless that is 0.
"""

import argparse
import dataclasses
import json
import math
import os
import sys
import time

import numpy as np
import torch

from .config import GraphWorldConfig
from .anchors import plan_anchors
from .dataset import INPUT_KEYS, cached_dataset, default_cache_dir, row_match, scene_files
from .export import save_weights
from .future_target import future_world_target
from .losses import (flow_matching_loss, importance_loss, motion_loss, planning_loss,
                     target_estimate_loss, world_consistency_loss)
from .model import GraphWorldHead
from .validation import validate

VARIANTS = {"full": {}, "no_ecig": {"ecig": False}, "no_wscp": {"wscp": False},
            "neither": {"ecig": False, "wscp": False}}


def parse_args(argv):
    p = argparse.ArgumentParser(prog="graphworld.train", description=__doc__.splitlines()[0])
    p.add_argument("--corpus", required=True, help="folder of NAME.gwscene.json files")
    p.add_argument("--out", required=True, help="weights file to write (.safetensors)")
    p.add_argument("--variant", choices=sorted(VARIANTS), default="full")
    p.add_argument("--seed", type=int, default=7)
    p.add_argument("--epochs1", type=int, default=8, help="stage I epochs")
    p.add_argument("--epochs2", type=int, default=1, help="stage II epochs")
    p.add_argument("--batch", type=int, default=64)
    p.add_argument("--lr", type=float, default=2e-3)
    p.add_argument("--lambda-world", type=float, default=0.1, dest="lam")
    p.add_argument("--max-agents", type=int, default=32, help="nearest agents kept per sample")
    p.add_argument("--val-fraction", type=float, default=0.05)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--corpus-info", default="", help="how the corpus was made, for the metadata")
    p.add_argument("--no-plan-selection", action="store_false", dest="plan_selection",
                   help="the first demo model's recipe: free plan modes, hard WTA classification")
    p.add_argument("--tau", type=float, default=30.0,
                   help="neighbour radius during training, metres; the weights' default")
    p.add_argument("--K", type=int, default=8, help="neighbours kept during training; the default")
    p.add_argument("--no-map-signals", action="store_false", dest="map_signals",
                   help="leave traffic-light states out of the map encoding")
    p.add_argument("--plan-cls-weight", type=float, default=2.0,
                   help="weight of the plan classification loss")
    p.add_argument("--no-importance-target", action="store_false", dest="importance",
                   help="leave alpha without its auxiliary target (agent modes near the ego's "
                        "future)")
    p.add_argument("--soft-temperature", type=float, default=0.5,
                   help="metres: plan classification target softmax(-ADE / T)")
    p.add_argument("--target-seconds", type=float, default=2.0,
                   help="flow-matching target: the encoded ground truth this far ahead (0: phi_tgt)")
    p.add_argument("--featurise-only", action="store_true",
                   help="write the featurised corpus to the cache and stop")
    p.add_argument("--cache", default=None,
                   help="folder for the featurised corpus (default $XDG_CACHE_HOME or "
                        "~/.cache, then gwdebug/features)")
    return p.parse_args(argv)


def batch_inputs(data, idx):
    """Inputs and targets of samples idx, padding trimmed to the batch's largest agent/map count."""
    A = max(1, int(data["agent_valid"][idx].sum(1).max()))
    P = max(1, int(data["map_valid"][idx].sum(1).max()))
    x = {}
    for name in INPUT_KEYS + ("agent_id", "gt_agents", "gt_agents_valid", "gt_ego", "gt_ego_valid"):
        v = data[name][idx]
        if name.startswith("agent") or name.startswith("gt_agents"):
            v = v[:, :A]
        elif name.startswith("map"):
            v = v[:, :P]
        x[name] = torch.from_numpy(np.ascontiguousarray(v))
    return x


def losses_for(model, out, x, gen, soft_temperature=None, target_steps=0, importance=False):
    """The training losses by name; `fm_rel` (the flow loss over ||W_tgt - W_cur||^2) is reported,
    not optimised."""
    cfg = model.cfg
    plan_reg, plan_cls = planning_loss(out, x["gt_ego"], x["gt_ego_valid"], soft_temperature)
    motion_valid = x["gt_agents_valid"] & x["agent_valid"][..., None]
    mot_reg, mot_cls = motion_loss(out, x["gt_agents"], motion_valid)
    parts = {"plan": plan_reg, "plan_cls": plan_cls, "motion": mot_reg, "motion_cls": mot_cls}
    if cfg.wscp and importance:
        parts["alpha"] = importance_loss(out, x["gt_ego"], x["gt_ego_valid"], x["agent_valid"])
    if cfg.wscp:
        if target_steps > 0:
            target, known = future_world_target(model, x, target_steps)
            parts["fm"], parts["fm_rel"] = flow_matching_loss(model, out, generator=gen,
                                                              target=target, known=known)
            parts["tgt"] = target_estimate_loss(out, target, known)
        else:
            parts["fm"], parts["fm_rel"] = flow_matching_loss(model, out, generator=gen)
    return parts


LOSS_WEIGHTS = {"plan": 1.0, "plan_cls": 1.0, "motion": 0.5, "motion_cls": 0.25, "fm": 1.0,
                "tgt": 0.5, "alpha": 0.5}


def total(parts, lam, plan_cls_weight=None):
    weights = dict(LOSS_WEIGHTS, world=lam)
    if plan_cls_weight is not None:
        weights["plan_cls"] = plan_cls_weight
    return sum(weights[k] * v for k, v in parts.items() if k in weights)


def world_pair_loss(out, ids_now, ids_next, B):
    """Consistency between the refined W of frame t (rows :B) and frame t+1 (rows B:)."""
    w = out["w_steps"][:, -1]
    rm = out["row_mask"]
    match = torch.from_numpy(row_match(ids_now.numpy(), ids_next.numpy()))
    ok_now = rm[:B]
    ok_next = torch.gather(rm[B:], 1, match.clamp(min=0))
    match = torch.where(ok_now & ok_next & (match >= 0), match, torch.full_like(match, -1))
    return world_consistency_loss(w[:B], w[B:], match)


def fmt_time(s):
    s = int(round(s))
    return f"{s // 60}:{s % 60:02d}"


def main(argv=None):
    a = parse_args(sys.argv[1:] if argv is None else argv)
    torch.manual_seed(a.seed)
    torch.set_num_threads(a.threads)
    rng = np.random.default_rng(a.seed)
    gen = torch.Generator().manual_seed(a.seed + 1)
    recipe = ({"plan_anchors": True, "plan_attends_motion": True, "plan_score_head": True}
              if a.plan_selection else {})
    cfg = dataclasses.replace(GraphWorldConfig(velocity_prior=True, map_signals=a.map_signals,
                                               tau=a.tau, K=a.K),
                              **recipe, **VARIANTS[a.variant])
    soft_t = a.soft_temperature if a.plan_selection else None
    if not a.plan_selection:  # the first demo model's recipe
        a.importance, a.plan_cls_weight = False, 0.5
    target_steps = int(round(a.target_seconds / cfg.step_seconds))
    if target_steps > cfg.T:
        sys.exit(f"error: --target-seconds {a.target_seconds}: beyond the {cfg.T}-step horizon")
    paths = scene_files(a.corpus)
    if not paths:
        sys.exit(f"error: {a.corpus}: no .gwscene.json files")
    t_start = time.time()
    print(f"reading {len(paths)} scenes from {a.corpus} ...", flush=True)
    order = rng.permutation(len(paths))
    n_val = max(1, int(round(a.val_fraction * len(paths))))
    val_paths = [paths[i] for i in sorted(order[:n_val])]
    train_paths = [paths[i] for i in sorted(order[n_val:])]
    cache = a.cache or default_cache_dir()
    data, nxt = cached_dataset(train_paths, cfg, a.max_agents, cache)
    vdata, _ = cached_dataset(val_paths, cfg, a.max_agents, cache)
    if a.featurise_only:
        print(f"featurised {len(paths)} scenes into {cache}")
        return
    print(f"  {len(nxt)} training frames ({int((nxt >= 0).sum())} consecutive pairs), "
          f"{len(vdata['command'])} validation frames, {fmt_time(time.time() - t_start)}", flush=True)

    model = GraphWorldHead(cfg)
    if cfg.plan_anchors:
        with torch.no_grad():
            model.heads.plan_anchors.copy_(torch.from_numpy(plan_anchors(data, cfg, a.seed)))
    model.train()
    opt = torch.optim.AdamW(model.parameters(), lr=a.lr, weight_decay=1e-4)
    F = len(nxt)
    pairs = np.nonzero(nxt >= 0)[0]
    steps1 = a.epochs1 * (F // a.batch)
    steps2 = a.epochs2 * (len(pairs) // a.batch)
    # Stage II forwards two frames per sample, so its steps count twice in the time estimate.
    work_total, work_done = steps1 + 2 * steps2, 0
    sched = torch.optim.lr_scheduler.OneCycleLR(opt, max_lr=a.lr, total_steps=steps1 + steps2,
                                                pct_start=0.05)
    val_idx = np.arange(len(vdata["command"]))
    t_train = time.time()
    history = []
    for stage, epochs in ((1, a.epochs1), (2, a.epochs2)):
        for epoch in range(epochs):
            pool = rng.permutation(F) if stage == 1 else rng.permutation(pairs)
            n_steps = len(pool) // a.batch
            sums = {}
            for s in range(n_steps):
                idx = pool[s * a.batch:(s + 1) * a.batch]
                if stage == 1:
                    x = batch_inputs(data, idx)
                    out = model(x)
                    parts = losses_for(model, out, x, gen, soft_t, target_steps, a.importance)
                else:
                    both = np.concatenate([idx, nxt[idx]])
                    x = batch_inputs(data, both)
                    out = model(x)
                    B = len(idx)
                    parts = losses_for(model, out, x, gen, soft_t, target_steps, a.importance)
                    parts["world"] = world_pair_loss(out, x["agent_id"][:B], x["agent_id"][B:], B)
                loss = total(parts, a.lam, a.plan_cls_weight)
                opt.zero_grad()
                loss.backward()
                torch.nn.utils.clip_grad_norm_(model.parameters(), 1.0)
                opt.step()
                sched.step()
                for k, v in parts.items():
                    sums[k] = sums.get(k, 0.0) + float(v)
                sums["total"] = sums.get("total", 0.0) + float(loss)
                work_done += 1 if stage == 1 else 2
                if (s + 1) % max(1, n_steps // 10) == 0:
                    el = time.time() - t_train
                    left = el / work_done * (work_total - work_done)
                    print(f"\r  stage {stage} epoch {epoch + 1}/{epochs} step {s + 1}/{n_steps} "
                          f"loss {sums['total'] / (s + 1):.3f}  elapsed {fmt_time(el)} "
                          f"left ~{fmt_time(left)}   ", end="", flush=True)
            model.eval()
            val = validate(model, vdata, val_idx, lambda d, i: batch_inputs(d, i), 128)
            model.train()
            mean = {k: v / max(1, n_steps) for k, v in sums.items()}
            history.append({"stage": stage, "epoch": epoch + 1, **mean,
                            **{"val_" + k: v for k, v in val.items()}})
            parts_txt = " ".join(f"{k} {v:.3f}" for k, v in mean.items() if k != "total")
            print(f"\rstage {stage} epoch {epoch + 1}/{epochs}: loss {mean['total']:.3f} ({parts_txt})"
                  f"\n  val: L2@1s {val['l2_1s']:.2f} m, L2@3s {val['l2_3s']:.2f} m, "
                  f"L2@6s chosen {val['l2_6s']:.2f} m, best of M {val['best_l2_6s']:.2f} m "
                  f"(constant velocity {val['cv_l2_1s']:.2f}, {val['cv_l2_3s']:.2f}, "
                  f"{val['cv_l2_6s']:.2f}); confidence entropy {val['plan_entropy']:.2f}; "
                  f"alpha variance explained by mode {val['alpha_mode_r2']:.2f} "
                  f"| {fmt_time(time.time() - t_start)}", flush=True)
    model.eval()
    last = history[-1]
    summary = (f"GraphWorld demo model ({a.variant}, seed {a.seed}): {len(paths)} generated scenes, "
               f"{a.epochs1}+{a.epochs2} epochs; on its validation scenes L2@6s "
               f"{last.get('val_l2_6s', math.nan):.2f} m (best of its {cfg.M_ego} plans "
               f"{last.get('val_best_l2_6s', math.nan):.2f} m, constant velocity "
               f"{last.get('val_cv_l2_6s', math.nan):.2f} m). Generated scenes only: read "
               f"docs/model-card.md before trusting it on real data.")
    meta = {"training_seed": a.seed, "variant": a.variant, "corpus": a.corpus_info or a.corpus,
            "corpus_scenes": len(paths), "training_frames": F, "epochs_stage1": a.epochs1,
            "epochs_stage2": a.epochs2, "batch": a.batch, "lr": a.lr, "lambda_world": a.lam,
            "max_agents": a.max_agents, "training_seconds": round(time.time() - t_start),
            "plan_selection": a.plan_selection, "soft_temperature": soft_t,
            "plan_cls_weight": a.plan_cls_weight, "importance_target": a.importance,
            "tau": cfg.tau, "K": cfg.K,
            "target_seconds": a.target_seconds if cfg.wscp else None,
            "history": json.dumps(history), "torch": torch.__version__, "summary": summary}
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    tmp = a.out + ".part"
    save_weights(model, tmp, meta)
    os.replace(tmp, a.out)
    print(f"wrote {a.out} ({os.path.getsize(a.out) / 1e6:.2f} MB) in {fmt_time(time.time() - t_start)}")


if __name__ == "__main__":
    main()
