"""Training objectives of the reference: flow matching, stage-II world-state consistency, and the
winner-takes-all motion and planning losses with mode classification."""

import torch
from torch.nn import functional as F


def flow_matching_loss(model, out, generator=None, detach_target=False):
    """L_FM = E_t || v_theta(W(t), t) - (W_tgt - W_cur) ||^2 with W(t) = (1 - t) W_cur + t W_tgt,
    t ~ U(0, 1) per sample, averaged over the selected rows (row_mask) and channels.
    `out` is the trace of GraphWorldHead.forward. With detach_target the target velocity is a
    constant; otherwise phi_tgt learns through it as well."""
    w_cur, w_tgt, mask = out["w_cur"], out["w_tgt"], out["row_mask"]
    if detach_target:
        w_tgt = w_tgt.detach()
    B = w_cur.shape[0]
    t = torch.rand(B, generator=generator, dtype=w_cur.dtype)
    w_t = (1 - t[:, None, None]) * w_cur + t[:, None, None] * w_tgt
    v = model.wscp.field(w_t, t, out["flow_cond"], mask)
    err = ((v - (w_tgt - w_cur)) ** 2).mean(-1)
    return (err * mask).sum() / mask.sum().clamp(min=1)


def world_consistency_loss(w_now, w_next, match):
    """Stage II: || W_t - StopGrad(W_{t+1}) ||^2 over rows present in both frames.
    w_now [B, N+1, C] and w_next [B, N'+1, C] are refined world states (last solver step);
    match [B, N+1] gives each row's row in the next frame or -1 (the ego row maps to the ego row)."""
    target = w_next.detach()
    ok = match >= 0
    rows = torch.gather(target, 1, match.clamp(min=0)[..., None].expand(-1, -1, target.shape[-1]))
    err = ((w_now - rows) ** 2).mean(-1)
    return (err * ok).sum() / ok.sum().clamp(min=1)


def winner_takes_all(traj, logits, gt, valid):
    """traj [..., K, T, 2], logits [..., K], gt [..., T, 2], valid [..., T] (bool).
    Returns (regression: mean L1 of the best mode over valid steps, classification: cross-entropy
    towards the best mode, best mode index), averaged over the leading dimensions that have at
    least one valid step."""
    v = valid.to(traj.dtype)
    dist = ((traj - gt[..., None, :, :]).norm(dim=-1) * v[..., None, :]).sum(-1)  # [..., K]
    best = dist.argmin(-1)
    best_traj = torch.gather(traj, -3, best[..., None, None, None].expand(*best.shape, 1, *traj.shape[-2:]))[..., 0, :, :]
    l1 = ((best_traj - gt).abs().sum(-1) * v).sum(-1) / v.sum(-1).clamp(min=1)
    has = valid.any(-1)
    ce = F.cross_entropy(logits.reshape(-1, logits.shape[-1]), best.reshape(-1), reduction="none").reshape(best.shape)
    n = has.sum().clamp(min=1)
    return (l1 * has).sum() / n, (ce * has).sum() / n, best


def planning_loss(out, gt_ego, gt_valid):
    """WTA over the M_ego plans plus mode classification; gt_ego [B, T, 2] in the ego frame."""
    reg, cls, _ = winner_takes_all(out["plan_traj"], out["plan_logits"], gt_ego, gt_valid)
    return reg, cls


def motion_loss(out, gt_agents, gt_valid):
    """WTA over each agent's M modes plus mode classification; gt_agents [B, N, T, 2]."""
    reg, cls, _ = winner_takes_all(out["motion_traj"], out["motion_logits"], gt_agents, gt_valid)
    return reg, cls
