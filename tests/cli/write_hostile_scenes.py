"""Writes valid but absurd scenes for the hardening tests (small files, made at test time):
  huge_divider.gwscene.json  a lane divider 20,000 km long (the coordinate bound at both ends)
  far_map.gwscene.json       a map point past the coordinate bound (must be refused)
"""

import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "python"))
import gwscene  # noqa: E402


def scene(name, map_points):
    w = gwscene.SceneWriter(name, period=0.5, future_steps=2, description="hostile input")
    w.add_map_element("lane_divider", map_points)
    w.add_map_element("lane_centerline", [[-1e7, 1.75], [1e7, 1.75]])
    for k in range(3):
        w.add_frame(timestamp=0.5 * k, ego_pose=(5.0 * k, 0, 0), ego_velocity=(10, 0),
                    ego_future=[], agents=[], command="straight")
    return w


def main(out_dir):
    os.makedirs(out_dir, exist_ok=True)
    scene("huge_divider", [[-1e7, 3.5], [1e7, 3.5]]).write(os.path.join(out_dir, "huge_divider.gwscene.json"))
    scene("far_map", [[0, 3.5], [0, 2.0 ** 62]]).write(os.path.join(out_dir, "far_map.gwscene.json"))


if __name__ == "__main__":
    main(sys.argv[1])
