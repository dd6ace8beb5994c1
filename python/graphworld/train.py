"""Trains the GraphWorld head end to end on a generated corpus and exports safetensors weights.

  /usr/bin/python3 -m graphworld.train --corpus DIR --out W.safetensors [--variant full|no_ecig|no_wscp]

Stage I: motion prediction and planning (winner-takes-all over modes plus mode classification) and
flow matching. Stage II adds the temporal world-state consistency ||W_t - StopGrad(W_t+1)||^2 with
weight lambda, on pairs of consecutive frames. Seeded: the same corpus and seed give the same weights
(up to the thread scheduling of torch's CPU kernels).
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
from .dataset import INPUT_KEYS, build_dataset, row_match, scene_files
from .export import save_weights
from .losses import flow_matching_loss, motion_loss, planning_loss, world_consistency_loss
from .model import GraphWorldHead

VARIANTS = {"full": {}, "no_ecig": {"ecig": False}, "no_wscp": {"wscp": False}}


def parse_args(argv):
    p = argparse.ArgumentParser(prog="graphworld.train", description=__doc__.splitlines()[0])
    p.add_argument("--corpus", required=True, help="folder of NAME.gwscene.json files")
    p.add_argument("--out", required=True, help="weights file to write (.safetensors)")
    p.add_argument("--variant", choices=sorted(VARIANTS), default="full")
    p.add_argument("--seed", type=int, default=7)
    p.add_argument("--epochs1", type=int, default=6, help="stage I epochs")
    p.add_argument("--epochs2", type=int, default=1, help="stage II epochs")
    p.add_argument("--batch", type=int, default=64)
    p.add_argument("--lr", type=float, default=2e-3)
    p.add_argument("--lambda-world", type=float, default=0.1, dest="lam")
    p.add_argument("--max-agents", type=int, default=32, help="nearest agents kept per sample")
    p.add_argument("--val-fraction", type=float, default=0.05)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--corpus-info", default="", help="how the corpus was made, for the metadata")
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


def losses_for(model, out, x, gen):
    cfg = model.cfg
    plan_reg, plan_cls = planning_loss(out, x["gt_ego"], x["gt_ego_valid"])
    motion_valid = x["gt_agents_valid"] & x["agent_valid"][..., None]
    mot_reg, mot_cls = motion_loss(out, x["gt_agents"], motion_valid)
    parts = {"plan": plan_reg, "plan_cls": plan_cls, "motion": mot_reg, "motion_cls": mot_cls}
    if cfg.wscp:
        parts["fm"] = flow_matching_loss(model, out, generator=gen)
    return parts


def total(parts, lam):
    weights = {"plan": 1.0, "plan_cls": 0.5, "motion": 0.5, "motion_cls": 0.25, "fm": 1.0,
               "world": lam}
    return sum(weights[k] * v for k, v in parts.items())


def world_pair_loss(out, ids_now, ids_next, B):
    """Consistency between the refined W of frame t (rows :B) and frame t+1 (rows B:)."""
    w = out["w_steps"][:, -1]
    rm = out["row_mask"]
    match = torch.from_numpy(row_match(ids_now.numpy(), ids_next.numpy()))
    ok_now = rm[:B]
    ok_next = torch.gather(rm[B:], 1, match.clamp(min=0))
    match = torch.where(ok_now & ok_next & (match >= 0), match, torch.full_like(match, -1))
    return world_consistency_loss(w[:B], w[B:], match)


@torch.no_grad()
def validate(model, data, idx, batch):
    errs = {1: [], 3: [], ("cv", 1): [], ("cv", 3): []}
    loss = []
    for i in range(0, len(idx), batch):
        x = batch_inputs(data, idx[i:i + batch])
        out = model(x)
        loss.append(float(planning_loss(out, x["gt_ego"], x["gt_ego_valid"])[0]))
        best = out["chosen_mode"]
        plan = out["plan_traj"][torch.arange(len(best)), best]
        for sec in (1, 3):
            t = round(sec / model.cfg.step_seconds) - 1
            ok = x["gt_ego_valid"][:, t]
            errs[sec].extend((plan[ok, t] - x["gt_ego"][ok, t]).norm(dim=-1).tolist())
            cv = x["ego_hist"][ok, -1, 4:6] * (t + 1) * model.cfg.step_seconds
            errs[("cv", sec)].extend((cv - x["gt_ego"][ok, t]).norm(dim=-1).tolist())
    return float(np.mean(loss)), {s: float(np.mean(v)) if v else math.nan for s, v in errs.items()}


def fmt_time(s):
    s = int(round(s))
    return f"{s // 60}:{s % 60:02d}"


def main(argv=None):
    a = parse_args(sys.argv[1:] if argv is None else argv)
    torch.manual_seed(a.seed)
    torch.set_num_threads(a.threads)
    rng = np.random.default_rng(a.seed)
    gen = torch.Generator().manual_seed(a.seed + 1)
    cfg = dataclasses.replace(GraphWorldConfig(velocity_prior=True), **VARIANTS[a.variant])
    paths = scene_files(a.corpus)
    if not paths:
        sys.exit(f"error: {a.corpus}: no .gwscene.json files")
    t_start = time.time()
    print(f"reading {len(paths)} scenes from {a.corpus} ...", flush=True)
    order = rng.permutation(len(paths))
    n_val = max(1, int(round(a.val_fraction * len(paths))))
    val_paths = [paths[i] for i in sorted(order[:n_val])]
    train_paths = [paths[i] for i in sorted(order[n_val:])]
    data, nxt = build_dataset(train_paths, cfg, a.max_agents)
    vdata, _ = build_dataset(val_paths, cfg, a.max_agents)
    print(f"  {len(nxt)} training frames ({int((nxt >= 0).sum())} consecutive pairs), "
          f"{len(vdata['command'])} validation frames, {fmt_time(time.time() - t_start)}", flush=True)

    model = GraphWorldHead(cfg)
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
                    parts = losses_for(model, out, x, gen)
                else:
                    both = np.concatenate([idx, nxt[idx]])
                    x = batch_inputs(data, both)
                    out = model(x)
                    B = len(idx)
                    parts = losses_for(model, out, x, gen)
                    parts["world"] = world_pair_loss(out, x["agent_id"][:B], x["agent_id"][B:], B)
                loss = total(parts, a.lam)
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
            vloss, verr = validate(model, vdata, val_idx, 128)
            model.train()
            mean = {k: v / max(1, n_steps) for k, v in sums.items()}
            history.append({"stage": stage, "epoch": epoch + 1, **mean, "val_plan_l1": vloss,
                            "val_l2_1s": verr[1], "val_l2_3s": verr[3]})
            parts_txt = " ".join(f"{k} {v:.3f}" for k, v in mean.items() if k != "total")
            print(f"\rstage {stage} epoch {epoch + 1}/{epochs}: loss {mean['total']:.3f} ({parts_txt}) "
                  f"| val plan L1 {vloss:.3f}, L2@1s {verr[1]:.2f} m, L2@3s {verr[3]:.2f} m "
                  f"(constant velocity {verr[('cv', 1)]:.2f}, {verr[('cv', 3)]:.2f}) "
                  f"| {fmt_time(time.time() - t_start)}", flush=True)
    model.eval()
    meta = {"training_seed": a.seed, "variant": a.variant, "corpus": a.corpus_info or a.corpus,
            "corpus_scenes": len(paths), "training_frames": F, "epochs_stage1": a.epochs1,
            "epochs_stage2": a.epochs2, "batch": a.batch, "lr": a.lr, "lambda_world": a.lam,
            "max_agents": a.max_agents, "training_seconds": round(time.time() - t_start),
            "history": json.dumps(history), "torch": torch.__version__}
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    tmp = a.out + ".part"
    save_weights(model, tmp, meta)
    os.replace(tmp, a.out)
    print(f"wrote {a.out} ({os.path.getsize(a.out) / 1e6:.2f} MB) in {fmt_time(time.time() - t_start)}")


if __name__ == "__main__":
    main()
