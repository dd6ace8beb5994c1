"""NAVSIM's state array layout (pdm_enums.StateIndex) and box coordinates."""

import numpy as np

from . import vehicle

X, Y, HEADING, VX, VY, AX, AY, STEER, STEER_RATE, YAW_RATE, YAW_ACCEL = range(11)
SIZE = 11

DT = 0.1
POSES = 40


def wrap(a):
    return np.arctan2(np.sin(a), np.cos(a))


def box_coords(centre_x, centre_y, heading, half_length, half_width):
    """Corners (front left, rear left, rear right, front right) and centre: (..., 5, 2)."""
    c, s = np.cos(heading), np.sin(heading)
    out = []
    for lon, lat in ((half_length, half_width), (-half_length, half_width),
                     (-half_length, -half_width), (half_length, -half_width), (0.0, 0.0)):
        out.append(np.stack([centre_x + lon * c - lat * s, centre_y + lon * s + lat * c], axis=-1))
    return np.stack(out, axis=-2)


def ego_coords(states):
    """state_array_to_coords_array: (..., 5, 2) from rear-axle states (..., 11)."""
    h = states[..., HEADING]
    cx = states[..., X] + vehicle.REAR_AXLE_TO_CENTER * np.cos(h)
    cy = states[..., Y] + vehicle.REAR_AXLE_TO_CENTER * np.sin(h)
    return box_coords(cx, cy, h, vehicle.HALF_LENGTH, vehicle.HALF_WIDTH)
