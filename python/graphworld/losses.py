"""Training objectives of the reference: flow matching, stage-II world-state consistency, and the
winner-takes-all motion and planning losses with mode classification."""

import torch
from torch.nn import functional as F


def flow_matching_loss(model, out, generator=None, detach_target=False, target=None, known=None):
    """L_FM = E_t || v_theta(W(t), t) - (W_tgt - W_cur) ||^2 with W(t) = (1 - t) W_cur + t W_tgt,
    t ~ U(0, 1) per sample, averaged over the selected rows (row_mask) and channels.
    `out` is the trace of GraphWorldHead.forward; W_tgt is its phi_tgt target unless `target`
    (rows [B, N + 1, C], e.g. future_target.future_world_target) is given, and then only rows
    where `known` is True count. With detach_target the target velocity is a constant; otherwise
    phi_tgt learns through it as well.
    Returns (loss, relative: the loss over the mean ||W_tgt - W_cur||^2 of the same rows, no grad)."""
    w_cur, w_tgt, mask = out["w_cur"], out["w_tgt"], out["row_mask"]
    if target is not None:
        w_tgt = target
        mask = mask & known
    if detach_target:
        w_tgt = w_tgt.detach()
    B = w_cur.shape[0]
    t = torch.rand(B, generator=generator, dtype=w_cur.dtype)
    w_t = (1 - t[:, None, None]) * w_cur + t[:, None, None] * w_tgt
    v = model.wscp.field(w_t, t, out["flow_cond"], out["row_mask"])
    err = ((v - (w_tgt - w_cur)) ** 2).mean(-1)
    n = mask.sum().clamp(min=1)
    loss = (err * mask).sum() / n
    with torch.no_grad():
        spread = ((((w_tgt - w_cur) ** 2).mean(-1) * mask).sum() / n).clamp(min=1e-12)
    return loss, loss.detach() / spread


def target_estimate_loss(out, target, known):
    """phi_tgt (the W_tgt the debugger shows) learns to predict the future-content target."""
    mask = out["row_mask"] & known
    err = ((out["w_tgt"] - target) ** 2).mean(-1)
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
    index = best[..., None, None, None].expand(*best.shape, 1, *traj.shape[-2:])
    best_traj = torch.gather(traj, -3, index)[..., 0, :, :]
    l1 = ((best_traj - gt).abs().sum(-1) * v).sum(-1) / v.sum(-1).clamp(min=1)
    has = valid.any(-1)
    ce = F.cross_entropy(logits.reshape(-1, logits.shape[-1]), best.reshape(-1), reduction="none").reshape(best.shape)
    n = has.sum().clamp(min=1)
    return (l1 * has).sum() / n, (ce * has).sum() / n, best


def planning_loss(out, gt_ego, gt_valid, soft_temperature=None):
    """WTA over the M_ego plans plus mode classification; gt_ego [B, T, 2] in the ego frame.
    With soft_temperature (metres) the classification target is softmax(-ADE / temperature) over
    the plans instead of the best plan alone."""
    reg, cls, _ = winner_takes_all(out["plan_traj"], out["plan_logits"], gt_ego, gt_valid)
    if soft_temperature is not None:
        cls = soft_classification(out["plan_traj"], out["plan_logits"], gt_ego, gt_valid,
                                  soft_temperature)
    return reg, cls


def soft_classification(traj, logits, gt, valid, temperature):
    """Cross-entropy towards softmax(-ADE / temperature) (no gradient through the target)."""
    v = valid.to(traj.dtype)
    with torch.no_grad():
        ade = ((traj - gt[..., None, :, :]).norm(dim=-1) * v[..., None, :]).sum(-1) \
            / v.sum(-1, keepdim=True).clamp(min=1)
        target = torch.softmax(-ade / temperature, -1)
    ce = -(target * F.log_softmax(logits, -1)).sum(-1)
    has = valid.any(-1)
    return (ce * has).sum() / has.sum().clamp(min=1)


def motion_loss(out, gt_agents, gt_valid):
    """WTA over each agent's M modes plus mode classification; gt_agents [B, N, T, 2]."""
    reg, cls, _ = winner_takes_all(out["motion_traj"], out["motion_logits"], gt_agents, gt_valid)
    return reg, cls


def interaction_targets(motion_traj, gt_ego, gt_valid, radius):
    """Training only: 1 where an agent's predicted mode comes within `radius` metres of where the
    ego actually goes at the same future step, else 0. motion_traj [B, N, M, T, 2], gt_ego
    [B, T, 2], gt_valid [B, T]. No gradient."""
    with torch.no_grad():
        d = (motion_traj - gt_ego[:, None, None]).norm(dim=-1)  # [B, N, M, T]
        d = torch.where(gt_valid[:, None, None], d, torch.full_like(d, float("inf")))
        return (d.min(-1).values < radius).to(motion_traj.dtype)


def importance_loss(out, gt_ego, gt_valid, agent_valid, radius=4.0):
    """Binary cross-entropy of alpha towards interaction_targets on the selected agents: alpha
    learns which agent modes come close to the ego's own future, agent by agent."""
    target = interaction_targets(out["motion_traj"], gt_ego, gt_valid, radius)
    N = agent_valid.shape[1]
    mask = (out["row_mask"][:, :N] & agent_valid)[..., None].expand_as(target)
    bce = F.binary_cross_entropy(out["alpha"].clamp(1e-6, 1 - 1e-6), target, reduction="none")
    return (bce * mask).sum() / mask.sum().clamp(min=1)
