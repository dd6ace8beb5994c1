"""Training only: a world-state target with future content.

W_tgt for flow matching is the encoders applied to the ground truth of the frame Δ ahead: each
agent's (and the ego's) last L states ending at t + Δ, rebuilt from its future positions in the
current ego frame (velocity by finite differences, heading from the velocity once it moves), under
stop-gradient. Inference is unchanged: v_theta carries W_cur toward such a state, and phi_tgt (what
the debugger shows as W_tgt) is trained to predict it.
"""

import torch


def future_histories(current, future, future_valid, steps, L, dt):
    """current [..., 7] (state now), future [..., T, 2] positions, future_valid [..., T] (bool)
    -> histories [..., L, 7] ending `steps` ahead, and whether the last of them is known [...]."""
    lead = current.shape[:-1]
    pos = torch.cat([current[..., None, 0:2], future], -2)            # index 0 is now
    ok = torch.cat([torch.ones(*lead, 1, dtype=torch.bool), future_valid], -1)
    out = torch.zeros(*lead, L, 7, dtype=current.dtype)
    for l in range(L):
        k = steps - (L - 1 - l)
        if k < 0:
            continue
        prev = max(k - 1, 0)
        if k == 0:
            vel = current[..., 4:6]
        else:
            vel = (pos[..., k, :] - pos[..., prev, :]) / dt
        speed = vel.norm(dim=-1, keepdim=True)
        moving = speed > 0.5
        heading = torch.where(moving, vel / speed.clamp(min=1e-6), current[..., 2:4])
        known = ok[..., k] & ok[..., prev]
        state = torch.cat([pos[..., k, :], heading, vel, torch.ones(*lead, 1, dtype=current.dtype)], -1)
        out[..., l, :] = state * known[..., None].to(current.dtype)
    return out, ok[..., steps]


@torch.no_grad()
def future_world_target(model, x, steps):
    """Stop-gradient target rows [B, N + 1, C] (agents, then the ego) and where it is known
    [B, N + 1]: f of the ground truth `steps` ahead."""
    cfg = model.cfg
    enc = model.encoders
    hist, known = future_histories(x["agent_hist"][:, :, -1], x["gt_agents"], x["gt_agents_valid"],
                                   steps, cfg.L, cfg.step_seconds)
    f = enc.encode_agents(hist, x["agent_class"], x["agent_size"], x["agent_valid"])
    ego_hist, ego_known = future_histories(x["ego_hist"][:, -1], x["gt_ego"], x["gt_ego_valid"],
                                           steps, cfg.L, cfg.step_seconds)
    f_ego = enc.encode_ego(ego_hist)
    target = torch.cat([f, f_ego[:, None]], 1)
    return target, torch.cat([known & x["agent_valid"], ego_known[:, None]], 1)
