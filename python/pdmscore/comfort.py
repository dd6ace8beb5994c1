"""NAVSIM's comfort metrics (pdm_comfort_metrics.py): v1.1's ego_is_comfortable (C), v2's
(history comfort) and the two-frame extended comfort (EC), with scipy's savgol_filter."""

import numpy as np
from scipy.signal import savgol_filter

from . import vehicle
from .states import AX, AY, DT, HEADING, YAW_ACCEL, YAW_RATE

# (min, max), strict (pdm_comfort_metrics.py)
BOUNDS = {
    "lon_accel": (-4.05, 2.40),
    "lat_accel": (-4.89, 4.89),
    "jerk": (-8.37, 8.37),
    "lon_jerk": (-4.13, 4.13),
    "yaw_accel": (-1.93, 1.93),
    "yaw_rate": (-0.95, 0.95),
}
ORDER = ["lon_accel", "lat_accel", "jerk", "lon_jerk", "yaw_accel", "yaw_rate"]
EC_THRESHOLDS = {"acceleration": 0.7, "jerk": 0.5, "yaw_rate": 0.1, "yaw_accel": 0.1}


def _sg(x, window, order, deriv=0):
    w = min(window, x.shape[-1])
    out = savgol_filter(x, window_length=w, polyorder=order, deriv=deriv, delta=DT, axis=-1)
    return np.round(out, 8)


def _unwrap(h):
    adjust = np.zeros_like(h)
    adjust[..., 1:] = np.cumsum(np.round(np.diff(h, axis=-1) / (2 * np.pi)), axis=-1)
    return h - 2 * np.pi * adjust


def _jerk(acceleration, window):
    return _sg(_sg(acceleration, 8, 2), window, 2, deriv=1)


def series(states, version):
    """Each quantity's filtered values over the states (n, 11)."""
    n = len(states)
    ax, ay = states[:, AX], states[:, AY]
    magnitude = np.hypot(ax, ay)
    h = _unwrap(states[:, HEADING])
    if version == 1:
        out = {"lon_accel": _sg(ax, n, 2), "lat_accel": _sg(ay, n, 2),
               "jerk": _jerk(magnitude, n), "lon_jerk": _jerk(ax, n)}
    else:
        d = vehicle.REAR_AXLE_TO_CENTER
        centre_ax = ax + d * states[:, YAW_RATE] ** 2 + d * states[:, YAW_ACCEL]
        out = {"lon_accel": _sg(centre_ax, 8, 2), "lat_accel": _sg(ay, 8, 2),
               "jerk": _jerk(magnitude, 15), "lon_jerk": _jerk(centre_ax, 15)}
    out["yaw_accel"] = _sg(h, 5, 3, deriv=2)
    out["yaw_rate"] = _sg(h, 5, 2, deriv=1)
    return out


def violations(values):
    """[(quantity, index, value)] for each quantity outside its bound, at its worst sample."""
    found = []
    for name in ORDER:
        lo, hi = BOUNDS[name]
        v = values[name]
        outside = ~((v > lo) & (v < hi))
        if outside.any():
            excess = np.maximum(lo - v, v - hi)
            excess[~outside] = -np.inf
            i = int(np.argmax(excess))
            found.append((name, i, float(v[i])))
    return found


def comfortable(states, version):
    return not violations(series(states, version))


def extended_comfortable(current, previous, offset):
    n = min(len(current), len(previous)) - offset
    a, b = current[:n], previous[offset:offset + n]

    def features(s):
        h = _unwrap(s[:, HEADING])
        acc = np.hypot(s[:, AX], s[:, AY])
        return {"acceleration": _sg(acc, 8, 2), "jerk": _jerk(acc, 15),
                "yaw_rate": _sg(h, 5, 2, deriv=1), "yaw_accel": _sg(h, 5, 2, deriv=2)}

    fa, fb = features(a), features(b)
    rms = {k: float(np.sqrt(np.mean((fa[k] - fb[k]) ** 2))) for k in fa}
    return all(rms[k] <= EC_THRESHOLDS[k] for k in rms), rms
