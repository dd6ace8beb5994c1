"""Anchor plan modes: k-means of the training frames' ego futures minus constant velocity.

Each plan mode m decodes an offset from anchor m, so mode m keeps one meaning (keep speed, brake,
turn left, ...) and its confidence is a statement about that manoeuvre.
"""

import numpy as np


def ego_residuals(data, cfg):
    """[F', T, 2] ego futures minus the constant-velocity extrapolation, frames with a full future."""
    full = data["gt_ego_valid"].all(1)
    times = cfg.step_seconds * np.arange(1, cfg.T + 1, dtype=np.float32)
    vel = data["ego_hist"][:, -1, 4:6]
    cv = vel[:, None, :] * times[None, :, None]
    return (data["gt_ego"] - cv)[full]


def kmeans(points, k, seed, iterations=50):
    """Lloyd's k-means with k-means++ seeding; points [P, D]. Clusters sorted by the norm of
    their centre (mode 0 is the one nearest constant velocity), so the order is reproducible."""
    rng = np.random.default_rng(seed)
    P = len(points)
    if P < k:
        raise ValueError(f"k-means: {P} frames with a full future, fewer than the {k} anchors")
    centres = [points[rng.integers(P)]]
    for _ in range(1, k):
        d = np.min([((points - c) ** 2).sum(1) for c in centres], 0)
        centres.append(points[rng.choice(P, p=d / d.sum())] if d.sum() > 0 else points[rng.integers(P)])
    centres = np.stack(centres)
    for _ in range(iterations):
        label = ((points[:, None] - centres[None]) ** 2).sum(-1).argmin(1)
        moved = np.stack([points[label == j].mean(0) if (label == j).any() else centres[j]
                          for j in range(k)])
        if np.allclose(moved, centres):
            break
        centres = moved
    return centres[np.argsort(np.linalg.norm(centres, axis=1), kind="stable")]


def plan_anchors(data, cfg, seed):
    """[M_ego, T, 2] anchors (metres, ego frame, relative to constant velocity)."""
    r = ego_residuals(data, cfg)
    return kmeans(r.reshape(len(r), -1).astype(np.float64), cfg.M_ego, seed).reshape(
        cfg.M_ego, cfg.T, 2).astype(np.float32)
