"""NAVSIM's PDMSimulator: BatchLQRTracker (batch_lqr.py, batch_lqr_utils.py) driving
BatchKinematicBicycleModel (batch_kinematic_bicycle.py), vectorised over proposals."""

import numpy as np

from . import vehicle
from .states import AX, AY, DT, HEADING, SIZE, STEER, STEER_RATE, VX, VY, X, Y, YAW_ACCEL, YAW_RATE, wrap

Q_LON, R_LON = 10.0, 1.0
Q_LAT = np.diag([1.0, 10.0, 0.0])
R_LAT = 1.0
HORIZON = 10
JERK_PENALTY, CURVATURE_RATE_PENALTY, INITIAL_CURVATURE_PENALTY = 1e-4, 1e-2, 1e-10
STOP_GAIN, STOP_VELOCITY = 0.5, 0.2
MAX_STEER = np.pi / 3
ACCEL_TAU, STEER_TAU = 0.2, 0.05


def _integrate(initial, derivatives):
    return initial[:, None] + np.pad(np.cumsum(derivatives * DT, axis=-1), [(0, 0), (1, 0)])


def _difference_matrix(rows):
    # As NAVSIM builds it: the -I assignment overwrites all +1 entries but the last row's.
    m = np.zeros((rows, rows + 1))
    m[:, 1:] = np.eye(rows)
    m[:, :-1] = -np.eye(rows)
    return m


def _profiles(poses):
    """Velocity and curvature profiles (batch, M) from poses (batch, M + 1, 3)."""
    d = np.diff(poses, axis=1)
    xy, dh = d[..., :2], wrap(d[..., 2])
    batch, m = dh.shape
    headings = poses[:, :-1, 2]
    y = xy.reshape(batch, -1)
    col = np.zeros_like(y)
    col[:, 0::2], col[:, 1::2] = np.cos(headings), np.sin(headings)
    a = np.repeat(col[..., None] * DT ** 2, m, axis=2)
    a[..., 0] = col * DT
    a[:, np.repeat(np.triu(np.ones((m, m), bool), k=1), 2, axis=0)] = 0.0
    band = _difference_matrix(m - 2)
    r = np.hstack([np.zeros((len(band), 1)), band])
    at = a.transpose(0, 2, 1)
    sol = np.linalg.pinv(at @ a + JERK_PENALTY * (r.T @ r)[None]) @ at
    x = np.einsum("bij,bj->bi", sol, y)
    velocity = _integrate(x[:, 0], x[:, 1:])

    c = np.repeat(np.tri(m)[None], batch, axis=0)
    c[:, :, 0] = velocity * DT
    c[:, 1:, 1:] *= (velocity * DT ** 2)[:, 1:, None]
    q = CURVATURE_RATE_PENALTY * np.eye(m)
    q[0, 0] = INITIAL_CURVATURE_PENALTY
    ct = c.transpose(0, 2, 1)
    k = np.einsum("bij,bj->bi", np.linalg.pinv(ct @ c + q[None]) @ ct, dh)
    return velocity, _integrate(k[:, 0], k[:, 1:])


def _commands(reference, velocity_profile, curvature_profile, index, current):
    batch = len(current)
    ref = reference[:, index]
    ex, ey, rh = current[:, X] - ref[:, X], current[:, Y] - ref[:, Y], ref[:, HEADING]
    lateral = np.stack([-ex * np.sin(rh) + ey * np.cos(rh), wrap(current[:, HEADING] - rh),
                        current[:, STEER]], axis=-1)
    v0 = current[:, VX]
    n = velocity_profile.shape[1]
    ref_idx = min(index + HORIZON, n - 1)
    v_ref = velocity_profile[:, ref_idx]
    kappa = np.zeros((batch, HORIZON))
    length = ref_idx - index
    kappa[:, :length] = curvature_profile[:, index:ref_idx]
    if length < HORIZON:
        kappa[:, length:] = curvature_profile[:, ref_idx, None]

    accel = np.zeros(batch)
    steer_rate = np.zeros(batch)
    stop = (v_ref <= STOP_VELOCITY) & (v0 <= STOP_VELOCITY)
    accel[stop] = -STOP_GAIN * (v0[stop] - v_ref[stop])
    go = ~stop
    b_lon = HORIZON * DT
    accel[go] = -1.0 / (b_lon * Q_LON * b_lon + R_LON) * b_lon * Q_LON * (v0[go] - v_ref[go])

    speeds = v0[go, None] + accel[go, None] * DT * np.arange(HORIZON)[None]
    g_batch = speeds.shape[0]
    a_mat = np.tile(np.eye(3), (g_batch, 1, 1))
    b_vec = np.zeros((g_batch, 3))
    g_vec = np.zeros((g_batch, 3))
    for t in range(HORIZON):
        step = np.tile(np.eye(3), (g_batch, 1, 1))
        step[:, 0, 1] = speeds[:, t] * DT
        step[:, 1, 2] = speeds[:, t] * DT / vehicle.WHEEL_BASE
        a_mat = step @ a_mat
        b_vec = np.einsum("bij,bj->bi", step, b_vec) + np.array([0.0, 0.0, DT])
        g_vec = np.einsum("bij,bj->bi", step, g_vec)
        g_vec[:, 1] += -speeds[:, t] * kappa[go, t] * DT
    err = np.einsum("bij,bj->bi", a_mat, lateral[go]) + g_vec
    err[:, 1:] = wrap(err[:, 1:])
    btq = b_vec @ Q_LAT
    steer_rate[go] = -np.einsum("bi,bi->b", btq, err) / (np.einsum("bi,bi->b", btq, b_vec) + R_LAT)
    return accel, steer_rate


def _propagate(s, accel_cmd, steer_rate_cmd):
    out = s.copy()
    ideal_steer = DT * steer_rate_cmd + s[:, STEER]
    accel = DT / (DT + ACCEL_TAU) * (accel_cmd - s[:, AX]) + s[:, AX]
    steer = DT / (DT + STEER_TAU) * (ideal_steer - s[:, STEER]) + s[:, STEER]
    rate = (steer - s[:, STEER]) / DT
    out[:, X] = s[:, X] + s[:, VX] * np.cos(s[:, HEADING]) * DT
    out[:, Y] = s[:, Y] + s[:, VX] * np.sin(s[:, HEADING]) * DT
    h = s[:, HEADING] + s[:, VX] * np.tan(s[:, STEER]) / vehicle.WHEEL_BASE * DT
    out[:, HEADING] = (h + np.pi) % (2 * np.pi) - np.pi  # nuPlan's principal_value
    out[:, VX] = s[:, VX] + accel * DT
    out[:, VY] = 0.0
    out[:, STEER] = np.clip(s[:, STEER] + rate * DT, -MAX_STEER, MAX_STEER)
    out[:, YAW_RATE] = out[:, VX] * np.tan(out[:, STEER]) / vehicle.WHEEL_BASE
    out[:, AX], out[:, AY] = accel, 0.0
    out[:, YAW_ACCEL] = (out[:, YAW_RATE] - s[:, YAW_RATE]) / DT
    out[:, STEER_RATE] = rate
    return out


def simulate(references, initial):
    """references: (batch, T + 1, >= 3) poses every 0.1 s; initial: (11,). Returns (batch, T + 1, 11)."""
    references = np.asarray(references, dtype=np.float64)
    batch, n = references.shape[:2]
    velocity, curvature = _profiles(references[..., :3])
    out = np.zeros((batch, n, SIZE))
    out[:, 0] = initial
    for t in range(1, n):
        accel, rate = _commands(references, velocity, curvature, t - 1, out[:, t - 1])
        out[:, t] = _propagate(out[:, t - 1], accel, rate)
    return out
