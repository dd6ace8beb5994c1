"""GraphWorld planning head: encoders, ECIG (neighbour graph + world encoder), WSCP (flow matching,
importance re-weighting, world-to-ego feedback) and the motion and planning heads.

Every tensor the debugger shows is returned in a trace dict; docs/model.md lists them in order.
Batched: B frames, N agent slots (padding marked by agent_valid), P map elements.
"""

import dataclasses
import math

import torch
from torch import nn

from .config import (NUM_CLASSES, NUM_COMMANDS, NUM_MAP_TYPES, NUM_SIGNAL_STATES, POS_SCALE,
                     SIZE_SCALE, STATE_DIM, TRAJ_SCALE, VEL_SCALE, GraphWorldConfig)


class MLP(nn.Module):
    """Linear -> ReLU -> Linear."""

    def __init__(self, d_in, d_hidden, d_out):
        super().__init__()
        self.fc1 = nn.Linear(d_in, d_hidden)
        self.fc2 = nn.Linear(d_hidden, d_out)

    def forward(self, x):
        return self.fc2(torch.relu(self.fc1(x)))


_STATE_SCALE = (1 / POS_SCALE, 1 / POS_SCALE, 1.0, 1.0, 1 / VEL_SCALE, 1 / VEL_SCALE, 1.0)


def scale_state(h):
    """States [..., 7] in metres and m/s -> network input units."""
    return h * torch.tensor(_STATE_SCALE, dtype=h.dtype)


def masked_mean(x, mask, dim):
    """Mean of x over `dim` where mask (broadcastable, bool) is True; 0 where nothing is."""
    w = mask.to(x.dtype)
    return (x * w).sum(dim) / w.sum(dim).clamp(min=1.0)


class Encoders(nn.Module):
    """Scene states -> instance features f, ego feature, queries and the map embedding."""

    def __init__(self, cfg: GraphWorldConfig):
        super().__init__()
        C = cfg.C
        self.agent_encoder = MLP(cfg.L * STATE_DIM + NUM_CLASSES + 2, C, C)
        self.ego_encoder = MLP(cfg.L * STATE_DIM, C, C)
        self.command_embedding = nn.Embedding(NUM_COMMANDS, C)
        self.plan_queries = nn.Parameter(torch.randn(cfg.M_ego, C) * 0.5)
        self.mode_queries = nn.Parameter(torch.randn(cfg.M, C) * 0.5)
        self.map_encoder = MLP(2 + NUM_MAP_TYPES + (NUM_SIGNAL_STATES if cfg.map_signals else 0), C, C)
        self.map_signals = cfg.map_signals

    def encode_agents(self, hist, cls, size, valid):
        """Agent histories [B, N, L, 7] (ego frame) -> instance features f [B, N, C]."""
        B, N, L, _ = hist.shape
        onehot = nn.functional.one_hot(cls, NUM_CLASSES).to(hist.dtype)
        agent_in = torch.cat([scale_state(hist).reshape(B, N, L * STATE_DIM), onehot,
                              size * SIZE_SCALE], -1)
        return self.agent_encoder(agent_in) * valid[..., None]

    def encode_ego(self, ego_hist):
        B, L, _ = ego_hist.shape
        return self.ego_encoder(scale_state(ego_hist).reshape(B, L * STATE_DIM))

    def forward(self, x):
        B, N, L, _ = x["agent_hist"].shape
        f = self.encode_agents(x["agent_hist"], x["agent_class"], x["agent_size"], x["agent_valid"])
        f_ego = self.encode_ego(x["ego_hist"])
        q_ego = f_ego[:, None] + self.plan_queries[None] + self.command_embedding(x["command"])[:, None]
        q_motion = f[:, :, None] + self.mode_queries[None, None]
        mtype = nn.functional.one_hot(x["map_type"], NUM_MAP_TYPES).to(f.dtype)
        P, Pp = x["map_pts"].shape[1:3]
        parts = [x["map_pts"] * (1 / POS_SCALE), mtype[:, :, None].expand(B, P, Pp, NUM_MAP_TYPES)]
        if self.map_signals:  # map_signal: 0 none, 1 + gw::SignalState
            sig = nn.functional.one_hot(x["map_signal"], NUM_SIGNAL_STATES + 1)[..., 1:].to(f.dtype)
            parts.append(sig[:, :, None].expand(B, P, Pp, NUM_SIGNAL_STATES))
        pts = torch.cat(parts, -1)
        elements = self.map_encoder(pts).max(dim=2).values
        map_pooled = masked_mean(elements, x["map_valid"][..., None], 1)
        return {"f_agents": f, "f_ego": f_ego, "q_ego": q_ego, "q_motion": q_motion,
                "map_elements": elements, "map_pooled": map_pooled}


def select_neighbours(pos, valid, excluded, cfg):
    """Ego-centric neighbour selection with PadOrTrim to K.

    Candidates are valid, not excluded agents, within tau when cfg.strategy == "radius".
    They are taken nearest first (ties by index). When there is none, the nearest valid
    agent regardless of distance is the fallback; with no agent at all, slot 0 is the ego
    itself (index -1). Returns indices [B, K] (-1 for padding/ego), key mask [B, K] and
    distances [B, K]."""
    B, N, _ = pos.shape
    K = cfg.K
    dist = pos.norm(dim=-1)
    usable = valid & ~excluded
    cand = usable & (dist < cfg.tau) if cfg.strategy == "radius" else usable
    inf = torch.full_like(dist, math.inf)
    pad = torch.full((B, max(K - N, 0)), math.inf, dtype=dist.dtype)
    d_cand = torch.cat([torch.where(cand, dist, inf), pad], 1)
    d_fallback = torch.cat([torch.where(usable, dist, inf), pad], 1)
    order_cand = torch.sort(d_cand, dim=1, stable=True).indices[:, :K]
    order_fb = torch.sort(d_fallback, dim=1, stable=True).indices[:, :1]
    idx = torch.full((B, K), -1, dtype=torch.long)
    mask = torch.zeros((B, K), dtype=torch.bool)
    sel_dist = torch.zeros((B, K), dtype=dist.dtype)
    for b in range(B):
        n_cand = int(cand[b].sum())
        if n_cand > 0:
            k = min(n_cand, K)
            idx[b, :k] = order_cand[b, :k]
            mask[b, :k] = True
        elif int(usable[b].sum()) > 0:
            idx[b, 0] = order_fb[b, 0]
            mask[b, 0] = True
        else:
            mask[b, 0] = True  # the ego attends to itself
        real = idx[b] >= 0
        sel_dist[b, real] = dist[b, idx[b, real]]
    return idx, mask, sel_dist


def gather_rows(x, idx):
    """x [B, N, ...] at idx [B, K] (-1 gives zeros) -> [B, K, ...]."""
    B, K = idx.shape
    safe = idx.clamp(min=0)
    out = x[torch.arange(B)[:, None], safe]
    shape = (B, K) + (1,) * (x.dim() - 2)
    return out * (idx >= 0).reshape(shape).to(x.dtype)


class ECIG(nn.Module):
    def __init__(self, cfg: GraphWorldConfig):
        super().__init__()
        C = cfg.C
        self.nbr_self_attn = nn.MultiheadAttention(C, cfg.heads, batch_first=True)
        self.nbr_self_norm = nn.LayerNorm(C)
        self.cross_attn = nn.MultiheadAttention(C, cfg.heads, batch_first=True)
        self.cross_norm = nn.LayerNorm(C)
        self.hist_ego = nn.Linear(STATE_DIM, C)
        self.hist_nbr = nn.Linear(STATE_DIM, C)
        self.gru = nn.GRUCell(3 * C, C)
        self.int_attn = nn.MultiheadAttention(C, cfg.heads, batch_first=True)
        self.int_norm = nn.LayerNorm(C)
        self.rel_mlp = MLP(C + 2, C, C)
        self.phi_a = MLP(2 * C, C, C)
        self.phi_e = MLP(C, C, C)

    def forward(self, x, enc, cfg, excluded):
        f, f_ego, q_ego = enc["f_agents"], enc["f_ego"], enc["q_ego"]
        B, N, C = f.shape
        pos = x["agent_hist"][:, :, -1, 0:2]
        if not cfg.ecig:
            cfg = dataclasses.replace(cfg, strategy="nearest", K=max(N, 1))
        idx, mask, dist = select_neighbours(pos, x["agent_valid"], excluded, cfg)
        is_agent = idx >= 0
        f_nbr = gather_rows(f, idx)
        f_nbr = torch.where((~is_agent & mask)[..., None], f_ego[:, None].expand_as(f_nbr), f_nbr)
        if cfg.graph == "full":
            upd, _ = self.nbr_self_attn(f_nbr, f_nbr, f_nbr, key_padding_mask=~mask, need_weights=False)
            f_nbr = self.nbr_self_norm(f_nbr + upd)
        att, ecig_attn = self.cross_attn(q_ego, f_nbr, f_nbr, key_padding_mask=~mask,
                                         need_weights=True, average_attn_weights=False)
        q_tilde = self.cross_norm(q_ego + att)

        nbr_hist = gather_rows(x["agent_hist"], idx)  # [B, K, L, 7]
        s = torch.zeros(B, C, dtype=f.dtype)
        for l in range(cfg.L):
            e = torch.relu(self.hist_ego(scale_state(x["ego_hist"][:, l])))
            n = torch.relu(self.hist_nbr(scale_state(nbr_hist[:, :, l])))
            ok = (mask & is_agent & (nbr_hist[:, :, l, 6] > 0.5))[..., None]
            s = self.gru(torch.cat([e, masked_mean(n, ok, 1), enc["map_pooled"]], -1), s)

        kv = torch.cat([q_tilde, f_nbr], 1)
        kv_mask = torch.cat([torch.ones(B, cfg.M_ego, dtype=torch.bool), mask], 1)
        K = idx.shape[1]
        c_att, int_attn = self.int_attn(s[:, None], kv, kv, key_padding_mask=~kv_mask,
                                        need_weights=True, average_attn_weights=False)
        c_int = self.int_norm(s + c_att[:, 0])

        rel = self.rel_mlp(torch.cat([f_nbr, gather_rows(pos, idx) * (1 / POS_SCALE)], -1))
        w_nbr = f_nbr + self.phi_a(torch.cat([c_int[:, None].expand(B, K, C), rel], -1))
        w_agents = torch.zeros(B, N, C, dtype=f.dtype)
        row_mask = torch.zeros(B, N + 1, dtype=torch.bool)
        real = mask & is_agent
        rows_b = torch.arange(B)[:, None].expand(B, K)[real]
        w_agents[rows_b, idx[real]] = w_nbr[real]
        row_mask[rows_b, idx[real]] = True
        row_mask[:, N] = True
        w_ego = f_ego + self.phi_e(c_int)
        w_cur = torch.cat([w_agents, w_ego[:, None]], 1)
        return {"nbr_idx": idx, "nbr_mask": mask, "nbr_dist": dist, "f_nbr": f_nbr,
                "q_ego_tilde": q_tilde, "ecig_attn": ecig_attn, "gru_state": s,
                "c_int": c_int, "int_attn": int_attn, "w_cur": w_cur, "row_mask": row_mask}


class WSCP(nn.Module):
    def __init__(self, cfg: GraphWorldConfig):
        super().__init__()
        C = cfg.C
        self.phi_tgt = MLP(3 * C, C, C)
        half = C // 2
        self.register_buffer("time_freqs", torch.exp(torch.linspace(0.0, math.log(1000.0), half)))
        self.time_proj = nn.Linear(2 * half, C)
        self.cond_proj = nn.Linear(3 * C, C)
        self.velocity = MLP(2 * C, C, C)
        self.phi_c = nn.Linear(C, C)
        self.motion_norm = nn.LayerNorm(C)
        self.f_imp = MLP(2 * C, C, 1)

    def target(self, enc, g, row_mask):
        """W_tgt = phi_tgt([mean_m Q_motion, mean_m Q~_ego, M]) per agent; the ego row uses
        mean_m Q~_ego in place of the motion part. Rows of unselected agents are zero."""
        B, N, C = enc["f_agents"].shape
        qe_bar = g["q_ego_tilde"].mean(1)
        qm_bar = enc["q_motion"].mean(2)
        shared = torch.cat([qe_bar, enc["map_pooled"]], -1)
        rows = torch.cat([torch.cat([qm_bar, shared[:, None].expand(B, N, 2 * C)], -1),
                          torch.cat([qe_bar, shared], -1)[:, None]], 1)
        return self.phi_tgt(rows) * row_mask[..., None]

    def condition(self, enc, g):
        qe_bar = g["q_ego_tilde"].mean(1)
        fn_bar = masked_mean(g["f_nbr"], g["nbr_mask"][..., None], 1)
        return self.cond_proj(torch.cat([qe_bar, fn_bar, enc["map_pooled"]], -1))

    def time_embedding(self, t, B):
        """t: a float (one flow time for the batch) or a tensor [B] (one per sample, training)."""
        t = torch.full((B,), float(t)) if not torch.is_tensor(t) else t.reshape(B)
        ang = t[:, None] * self.time_freqs[None]
        return self.time_proj(torch.cat([torch.sin(ang), torch.cos(ang)], -1))

    def field(self, w, t, cond, row_mask):
        """v_theta(W(t), t, mean Q~_ego, mean F_nbr, M), zero on unselected rows."""
        B, R, C = w.shape
        g = (self.time_embedding(t, B) + cond)[:, None].expand(B, R, C)
        return self.velocity(torch.cat([w, g], -1)) * row_mask[..., None]

    def integrate(self, w_cur, cond, row_mask, steps, solver, enabled=True):
        ws, vs = [w_cur], []
        w, dt = w_cur, 1.0 / steps
        for k in range(steps):
            t = k * dt
            if not enabled:  # the no-WSCP ablation: W stays W_cur
                ws.append(w)
                vs.append(torch.zeros_like(w))
                continue
            v1 = self.field(w, t, cond, row_mask)
            if solver == "heun":
                v2 = self.field(w + dt * v1, t + dt, cond, row_mask)
                v = 0.5 * (v1 + v2)
            elif solver == "euler":
                v = v1
            else:
                raise ValueError(f"solver must be euler or heun, not {solver!r}")
            w = w + dt * v
            ws.append(w)
            vs.append(v)
        return torch.stack(ws, 1), torch.stack(vs, 1)


class Heads(nn.Module):
    def __init__(self, cfg: GraphWorldConfig):
        super().__init__()
        self.motion = MLP(cfg.C, cfg.C, 1 + 2 * cfg.T)
        self.plan = MLP(cfg.C, cfg.C, 1 + 2 * cfg.T)
        if cfg.plan_attends_motion:
            self.plan_motion_attn = nn.MultiheadAttention(cfg.C, cfg.heads, batch_first=True)
            self.plan_motion_norm = nn.LayerNorm(cfg.C)
        if cfg.plan_score_head:
            self.plan_score = MLP(cfg.C, cfg.C, 1)
        if cfg.plan_anchors:
            # Set by training (k-means of the ego futures minus constant velocity), then fixed.
            self.register_buffer("plan_anchors", torch.zeros(cfg.M_ego, cfg.T, 2))

    def plan_queries(self, q_plan, q_hat, w_ego, row_mask):
        """Q_plan <- LN(Q_plan + CrossAttn(Q_plan, [alpha * Q'_motion of selected agents; w_ego])).
        q_hat [B, N, M, C]; row_mask [B, N + 1]. The ego key keeps the key set non-empty."""
        B, N, M, C = q_hat.shape
        keys = torch.cat([q_hat.reshape(B, N * M, C), w_ego[:, None]], 1)
        valid = torch.cat([row_mask[:, :N, None].expand(B, N, M).reshape(B, N * M),
                           torch.ones(B, 1, dtype=torch.bool)], 1)
        att, weights = self.plan_motion_attn(q_plan, keys, keys, key_padding_mask=~valid,
                                             need_weights=True, average_attn_weights=False)
        return self.plan_motion_norm(q_plan + att), weights


def interpolate_world(w_steps, t):
    """W(t), piecewise linear through the solver states at t_k = k / S."""
    S = w_steps.shape[1] - 1
    t = min(max(float(t), 0.0), 1.0)
    k = min(int(t * S), S - 1)
    u = t * S - k
    return (1 - u) * w_steps[:, k] + u * w_steps[:, k + 1]


class GraphWorldHead(nn.Module):
    def __init__(self, cfg: GraphWorldConfig):
        super().__init__()
        self.cfg = cfg
        self.encoders = Encoders(cfg)
        self.ecig = ECIG(cfg)
        self.wscp = WSCP(cfg)
        self.heads = Heads(cfg)

    def decode(self, w, enc, g, x):
        """Everything after the flow: W -> Q'_motion, alpha, motion modes, ego plans."""
        cfg = self.cfg
        B, N, C = enc["f_agents"].shape
        pos = x["agent_hist"][:, :, -1, 0:2]
        motion_base = pos[:, :, None, None]
        plan_base = torch.zeros(B, 1, 1, 2, dtype=pos.dtype)
        if cfg.velocity_prior:
            times = cfg.step_seconds * torch.arange(1, cfg.T + 1, dtype=pos.dtype)
            vel = x["agent_hist"][:, :, -1, 4:6]
            motion_base = motion_base + vel[:, :, None, None] * times[:, None]
            plan_base = x["ego_hist"][:, -1, 4:6][:, None, None] * times[:, None]
        w_agents, w_ego = w[:, :N], w[:, N]
        q_prime = self.wscp.motion_norm(enc["q_motion"] + self.wscp.phi_c(w_agents)[:, :, None])
        imp_in = torch.cat([q_prime + w_agents[:, :, None],
                            enc["f_ego"][:, None, None].expand(B, N, cfg.M, C)], -1)
        alpha = torch.sigmoid(self.wscp.f_imp(imp_in))[..., 0]
        if not cfg.wscp:
            alpha = torch.ones_like(alpha)
        q_hat = alpha[..., None] * q_prime
        m_out = self.heads.motion(q_hat)
        motion_logits = m_out[..., 0]
        motion_traj = TRAJ_SCALE * m_out[..., 1:].reshape(B, N, cfg.M, cfg.T, 2) + motion_base
        q_plan = g["q_ego_tilde"] + w_ego[:, None]
        extra = {}
        if cfg.plan_attends_motion:
            q_plan, extra["plan_motion_attn"] = self.heads.plan_queries(q_plan, q_hat, w_ego,
                                                                        g["row_mask"])
        if cfg.plan_anchors:
            plan_base = plan_base + self.heads.plan_anchors[None]
        p_out = self.heads.plan(q_plan)
        plan_logits = self.heads.plan_score(q_plan)[..., 0] if cfg.plan_score_head else p_out[..., 0]
        plan_prob = torch.softmax(plan_logits, -1)
        return {"q_motion_prime": q_prime, "alpha": alpha, "motion_logits": motion_logits,
                "motion_prob": torch.softmax(motion_logits, -1), "motion_traj": motion_traj,
                "q_plan": q_plan, "plan_logits": plan_logits, "plan_prob": plan_prob,
                "plan_traj": TRAJ_SCALE * p_out[..., 1:].reshape(B, cfg.M_ego, cfg.T, 2) + plan_base,
                "chosen_mode": plan_prob.argmax(-1), **extra}

    def forward(self, x, excluded=None, enc=None):
        """x: dict of input arrays (see features.py); enc: recorded encoder outputs, if any."""
        cfg = self.cfg
        if excluded is None:
            excluded = torch.zeros_like(x["agent_valid"])
        if enc is None:
            enc = self.encoders(x)
        g = self.ecig(x, enc, cfg, excluded)
        w_tgt = self.wscp.target(enc, g, g["row_mask"])
        cond = self.wscp.condition(enc, g)
        w_steps, v_steps = self.wscp.integrate(g["w_cur"], cond, g["row_mask"], cfg.S, cfg.solver,
                                               enabled=cfg.wscp)
        out = dict(enc)
        out.update(g)
        out.update({"w_tgt": w_tgt, "flow_cond": cond, "w_steps": w_steps, "v_steps": v_steps})
        out.update(self.decode(w_steps[:, -1], enc, g, x))
        return out

    def probe(self, trace, x, t):
        """The world state W(t) and the plan decoded from it, for a flow-time slider."""
        w = interpolate_world(trace["w_steps"], t)
        enc = {k: trace[k] for k in ("f_agents", "f_ego", "q_motion", "q_ego", "map_pooled")}
        out = self.decode(w, enc, trace, x)
        out["w_t"] = w
        return out
