"""A planner that replays the logged ego, written with the SDK alone (docs/closed-loop.md):

    gwdebug simulate SCENE --planner "/usr/bin/python3 -m gwscene.replay_planner SCENE"

At every request it plans the log's poses at the coming scene periods, from wherever the ego is
now (the request's ego_pose), so that in closed loop with the log's agents it drives the log
again. It keeps state per run (the log's time at the start) and forgets it in reset_fn."""

import math
import sys

import numpy as np

from .planner_server import serve
from .scene_reader import read_scene


class LogReplay:
    def __init__(self, scene_path):
        scene, _ = read_scene(scene_path)
        self.period = float(scene["period"])
        self.horizon = int(scene["future_steps"])
        frames = scene["frames"]
        self.t0 = float(frames[0]["timestamp"])
        self.poses = np.array([f["ego"]["pose"] for f in frames], dtype=np.float64)
        self.runs = 0

    def reset(self, start):
        self.runs += 1

    def pose_at(self, t):
        """The logged ego at t seconds since the first frame; past the end carried on."""
        f = t / self.period
        k = min(max(int(math.floor(f + 1e-9)), 0), len(self.poses) - 2)
        u = f - k
        a, b = self.poses[k], self.poses[k + 1]
        dyaw = math.atan2(math.sin(b[2] - a[2]), math.cos(b[2] - a[2]))
        return a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1]), a[2] + u * dyaw

    def plan(self, request):
        if request.ego_pose is None:
            raise ValueError("the request has no ego_pose (an older gwdebug)")
        if request.closed_loop and self.runs == 0:
            raise ValueError("a closed-loop request before any reset")
        x, y, yaw = request.ego_pose
        now = request.sim_time if request.closed_loop else request.timestamp - self.t0
        c, s = math.cos(yaw), math.sin(yaw)
        plan = []
        for k in range(1, self.horizon + 1):
            px, py, _ = self.pose_at(now + k * self.period)
            dx, dy = px - x, py - y
            plan.append((c * dx + s * dy, -s * dx + c * dy))
        return {"plan_traj": np.array([plan], dtype=np.float32)}


def main(argv):
    if len(argv) != 1:
        print("usage: python3 -m gwscene.replay_planner SCENE.gwscene.json", file=sys.stderr)
        return 2
    replay = LogReplay(argv[0])
    serve(replay.plan, "log replay", horizon=replay.horizon, reset_fn=replay.reset)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
