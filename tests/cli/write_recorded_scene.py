"""Writes a scene whose frames carry a recorded plan, as a user's recorder would: recorded.plan
[2, T, 2] in the scene frame (mode 1, the more confident, follows the ground truth 0.5 m to its
left; mode 0 stands still) and recorded.plan_confidence [2]. For `gwdebug eval --recorded` (tests/cmake/eval.cmake).

    write_recorded_scene.py OUT_DIR
"""

import os
import sys

import numpy as np

import gwscene


def main(out_dir):
    os.makedirs(out_dir, exist_ok=True)
    steps, period, speed = 6, 0.5, 8.0
    w = gwscene.SceneWriter("recorded_cv", period=period, future_steps=steps,
                            description="recorded constant-velocity plans")
    w.add_map_element("lane_centerline", [[-50, 0], [200, 0]])
    for k in range(8):
        x0 = speed * period * k
        future = [(x0 + speed * period * j, 0.0, 0.0) for j in range(1, steps + 1)]
        plan = np.array([[[x0, 0.0]] * steps, [[p[0], p[1] + 0.5] for p in future]], np.float32)
        w.add_frame(timestamp=period * k, ego_pose=(x0, 0.0, 0.0), ego_velocity=(speed, 0.0),
                    ego_future=future, agents=[],
                    tensors={"recorded.plan": plan,
                             "recorded.plan_confidence": np.array([0.2, 0.8], np.float32)})
    w.write(os.path.join(out_dir, "recorded_cv.gwscene.json"))


if __name__ == "__main__":
    main(sys.argv[1])
