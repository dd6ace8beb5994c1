"""What a trained head does on held-out frames: plan errors against constant velocity and the
best of its modes, how sure its confidences are, and whether alpha is more than a per-mode constant.
Used per epoch by train.py and on whole corpora by model_stats.py."""

import math

import numpy as np
import torch


SHRUNK_SPREAD = 0.15


class PlanStats:
    """Accumulates per-frame statistics over batches; summary() gives the means."""

    def __init__(self, cfg):
        self.cfg = cfg
        self.errs = {}
        self.entropy = []
        self.alpha, self.alpha_mode = [], []
        self.fallback = []
        self.per_mode_6s = []

    def _add(self, key, values):
        self.errs.setdefault(key, []).extend(values)

    def add(self, out, x):
        cfg = self.cfg
        B = len(out["chosen_mode"])
        rows = torch.arange(B)
        plan = out["plan_traj"][rows, out["chosen_mode"]]
        # L2@h as gwdebug eval reports it: the mean over the steps up to h of the distance to the
        # ground truth, on frames whose future covers h. Best of M: the plan with the lowest.
        times = cfg.step_seconds * torch.arange(1, cfg.T + 1, dtype=plan.dtype)
        cv_all = x["ego_hist"][:, -1, 4:6][:, None] * times[None, :, None]
        for sec in (1, 3, 6):
            n = round(sec / cfg.step_seconds)
            if n > cfg.T:
                continue
            ok = x["gt_ego_valid"][:, :n].all(1)
            gt = x["gt_ego"][ok, :n]
            self._add(f"l2_{sec}s", (plan[ok, :n] - gt).norm(dim=-1).mean(-1).tolist())
            per_mode = (out["plan_traj"][ok, :, :n] - gt[:, None]).norm(dim=-1).mean(-1)
            self._add(f"best_l2_{sec}s", per_mode.min(-1).values.tolist())
            self._add(f"cv_l2_{sec}s", (cv_all[ok, :n] - gt).norm(dim=-1).mean(-1).tolist())
            if sec == 6:
                self._add_selection(out["plan_traj"][ok, :, :n], out["chosen_mode"][ok], gt,
                                    per_mode)
        p = out["plan_prob"].clamp(min=1e-12)
        if cfg.M_ego > 1:
            self.entropy.extend((-(p * p.log()).sum(-1) / math.log(cfg.M_ego)).tolist())
        N = x["agent_valid"].shape[1]
        sel = out["row_mask"][:, :N] & x["agent_valid"]
        a = out["alpha"][sel]  # [R, M]
        self.alpha.append(a.reshape(-1).numpy())
        self.alpha_mode.append(np.tile(np.arange(cfg.M), len(a)))
        nbr = out["nbr_mask"] & (out["nbr_idx"] >= 0)
        within = (out["nbr_dist"] < cfg.tau) & nbr
        has_agents = x["agent_valid"].any(1)
        self.fallback.extend(((within.sum(1) == 0) & has_agents)[has_agents].tolist())

    def _add_selection(self, plans, chosen, gt, per_mode):
        """How good the choice among the plans is, and how much of chosen / best-of-M is the plans'
        spread: best of M again after the other plans are pulled to 15 % of their distance from the
        chosen one (the chosen plan, and so its L2, stays the same)."""
        rows = torch.arange(len(chosen))
        self._add("picks_best_6s", (per_mode.argmin(-1) == chosen).float().tolist())
        self.per_mode_6s.append(per_mode)
        kept = plans[rows, chosen][:, None]
        shrunk = kept + SHRUNK_SPREAD * (plans - kept)
        shrunk_err = (shrunk - gt[:, None]).norm(dim=-1).mean(-1)
        self._add("best_l2_6s_shrunk", shrunk_err.min(-1).values.tolist())

    def summary(self):
        out = {k: float(np.mean(v)) if v else math.nan for k, v in self.errs.items()}
        # Always taking the same plan index: the best index over the whole set.
        out["fixed_mode_l2_6s"] = (float(torch.cat(self.per_mode_6s).mean(0).min())
                                   if self.per_mode_6s else math.nan)
        out["plan_entropy"] = float(np.mean(self.entropy)) if self.entropy else math.nan
        out["alpha_mode_r2"] = alpha_variance_explained_by_mode(
            np.concatenate(self.alpha) if self.alpha else np.zeros(0),
            np.concatenate(self.alpha_mode) if self.alpha_mode else np.zeros(0, int))
        out["fallback_rate"] = float(np.mean(self.fallback)) if self.fallback else math.nan
        return out


def alpha_variance_explained_by_mode(alpha, mode):
    """R^2 of alpha against its mode index: between-mode variance over total variance (nan when
    alpha does not vary)."""
    if alpha.size == 0:
        return math.nan
    total = float(((alpha - alpha.mean()) ** 2).sum())
    if total <= 1e-18:
        return math.nan
    between = sum(float((mode == m).sum()) * (float(alpha[mode == m].mean()) - float(alpha.mean())) ** 2
                  for m in np.unique(mode))
    return between / total


@torch.no_grad()
def validate(model, data, idx, make_batch, batch):
    """Statistics of `model` on samples idx of a dataset (make_batch(data, idx) -> inputs)."""
    stats = PlanStats(model.cfg)
    for i in range(0, len(idx), batch):
        x = make_batch(data, idx[i:i + batch])
        stats.add(model(x), x)
    return stats.summary()
