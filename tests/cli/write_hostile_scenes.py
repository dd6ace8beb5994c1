"""Writes valid but absurd scenes for the hardening tests (small files, made at test time):
  huge_divider.gwscene.json  a lane divider 20,000 km long (the coordinate bound at both ends)
  far_map.gwscene.json       a map point past the coordinate bound (must be refused)
  crowd.gwscene.json         10,000 agents in each of 3 frames (must snapshot in seconds)
  long.gwscene.json          2,000 frames of 40 agents (the per-frame series must not block a
                             snapshot of one frame)
"""

import os
import sys

import gwscene


def scene(name, map_points):
    w = gwscene.SceneWriter(name, period=0.5, future_steps=2, description="hostile input")
    w.add_map_element("lane_divider", map_points)
    w.add_map_element("lane_centerline", [[-1e7, 1.75], [1e7, 1.75]])
    for k in range(3):
        w.add_frame(timestamp=0.5 * k, ego_pose=(5.0 * k, 0, 0), ego_velocity=(10, 0),
                    ego_future=[], agents=[], command="straight")
    return w


def crowded(name, frames, agents_per_frame, agent_futures=True):
    """A grid of cars around the ego, moving with it, in every frame."""
    w = gwscene.SceneWriter(name, period=0.5, future_steps=6, description="hostile input")
    w.add_map_element("lane_centerline", [[-200, 0], [5000, 0]])
    side = int(agents_per_frame ** 0.5) + 1
    for k in range(frames):
        x0 = 2.0 * k
        agents = [{"id": i + 1, "class": "car", "size": (4.0, 1.8, 1.5),
                   "pose": (x0 + 6.0 * (i % side - side / 2), 4.0 * (i // side - side / 2), 0.0),
                   "velocity": (4.0, 0.0),
                   "future": [(x0 + 6.0 * (i % side - side / 2) + 2.0 * j,
                               4.0 * (i // side - side / 2), 0.0) for j in range(1, 7)]
                   if agent_futures else []}
                  for i in range(agents_per_frame)]
        w.add_frame(timestamp=0.5 * k, ego_pose=(x0, 1.0, 0), ego_velocity=(4, 0),
                    ego_future=[(x0 + 2.0 * j, 1.0, 0) for j in range(1, 7)], agents=agents)
    return w


def main(out_dir, small_only=False):
    os.makedirs(out_dir, exist_ok=True)
    scene("huge_divider", [[-1e7, 3.5], [1e7, 3.5]]).write(os.path.join(out_dir, "huge_divider.gwscene.json"))
    scene("far_map", [[0, 3.5], [0, 2.0 ** 62]]).write(os.path.join(out_dir, "far_map.gwscene.json"))
    if small_only:  # --small: the sanitizer tree's tests use only these two
        return
    crowded("crowd", 3, 10000).write(os.path.join(out_dir, "crowd.gwscene.json"))
    crowded("long", 2000, 40, agent_futures=False).write(os.path.join(out_dir, "long.gwscene.json"))


if __name__ == "__main__":
    main(sys.argv[1], "--small" in sys.argv[2:])
