"""NAVSIM's PDMPath: a polyline with headings, interpolated by arc length."""

import numpy as np
import shapely.geometry as sg


class Path:
    def __init__(self, poses):
        poses = np.asarray(poses, dtype=np.float64)
        keep = [0]
        for i in range(1, len(poses)):
            if np.hypot(*(poses[i, :2] - poses[keep[-1], :2])) >= 1e-3:
                keep.append(i)
        self.poses = poses[keep].copy()
        self.poses[:, 2] = np.unwrap(self.poses[:, 2])
        steps = np.hypot(*np.diff(self.poses[:, :2], axis=0).T) if len(self.poses) > 1 else np.zeros(0)
        self.progress = np.concatenate([[0.0], np.cumsum(steps)])
        self.line = sg.LineString(self.poses[:, :2]) if len(self.poses) > 1 else None

    @property
    def length(self):
        return float(self.progress[-1])

    def project(self, x, y):
        return float(self.line.project(sg.Point(x, y)))

    def distance(self, x, y):
        return float(self.line.distance(sg.Point(x, y)))

    def at(self, s):
        s = np.clip(s, 1e-5, self.length)
        x = np.interp(s, self.progress, self.poses[:, 0])
        y = np.interp(s, self.progress, self.poses[:, 1])
        h = np.interp(s, self.progress, self.poses[:, 2])
        return x, y, np.arctan2(np.sin(h), np.cos(h))

    def between(self, s0, s1):
        s0, s1 = np.clip(s0, 0, self.length), np.clip(s1, 0, self.length)
        mask = (self.progress >= s0) & (self.progress <= s1)
        pts = self.poses[mask, :2]
        if len(pts) > 1:
            return pts
        a, b = self.at(s0), self.at(s1)
        return np.array([[a[0], a[1]], [b[0], b[1]]])

    def offset(self, lateral):
        theta = self.poses[:, 2] + np.pi / 2
        moved = self.poses.copy()
        moved[:, 0] += np.cos(theta) * lateral
        moved[:, 1] += np.sin(theta) * lateral
        return Path(moved)
