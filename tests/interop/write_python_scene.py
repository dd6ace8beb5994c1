"""Writes a scene with tensors in all three dtypes through python/gwscene, reads it back, and
leaves it for the C++ test (test_python_scene.cpp) that checks the same values."""

import os
import sys

import numpy as np

import gwscene


def main(out_dir):
    os.makedirs(out_dir, exist_ok=True)
    w = gwscene.SceneWriter("from_python", period=0.5, future_steps=4, description="interop")
    w.add_map_element("lane_centerline", [[0, 0], [30, 0]])
    w.add_map_element("crosswalk", [[10, -2], [12, -2], [12, 2], [10, 2]])
    for k, dtype in enumerate(("F32", "F16", "BF16")):
        agents = [
            {"id": 3, "class": "car", "size": (4.5, 1.9, 1.6), "pose": (10 + k, 3.5, 0.0),
             "velocity": (2.0, 0.0), "future": [(11 + k, 3.5, 0.0)]},
            {"id": 4, "class": "pedestrian", "size": (0.6, 0.6, 1.7), "pose": (11, -2 + k, 1.57),
             "velocity": (0.0, 1.2), "score": 0.9, "future": []},
        ]
        feats = np.arange(2 * 8, dtype=np.float32).reshape(2, 8) / 4 + k
        tensors = {
            "instance_features": feats,
            "motion_queries": np.full((2, 6, 8), 0.5 + k, dtype=np.float32),
            "planning_queries": np.linspace(-1, 1, 6 * 8, dtype=np.float32).reshape(6, 8),
            "recorded.plan": np.zeros((6, 4, 2), dtype=np.float32),
            "recorded.alpha": np.full((2, 6), 0.25, dtype=np.float32),
        }
        w.add_frame(timestamp=0.5 * k, ego_pose=(2.0 * k, 0, 0), ego_velocity=(4, 0),
                    ego_future=[(2.0 * k + 2, 0, 0), (2.0 * k + 4, 0, 0)], agents=agents,
                    command="straight", tensors=tensors, dtype=dtype)
    path = os.path.join(out_dir, "from_python.gwscene.json")
    w.write(path)

    scene, tensors = gwscene.read_scene(path)
    assert len(scene["frames"]) == 3, scene["frames"]
    assert tensors["frames.1.instance_features"].shape == (2, 8)
    assert np.array_equal(tensors["frames.0.instance_features"], np.arange(16, dtype=np.float32).reshape(2, 8) / 4)
    # bf16 keeps 8 significant bits: 2.75 + i/4 for i < 16 is exact up to 6.5
    assert np.array_equal(tensors["frames.2.instance_features"], np.arange(16, dtype=np.float32).reshape(2, 8) / 4 + 2)
    bad = False
    try:
        w.add_frame(1.5, (0, 0, 0), (0, 0), [], [], command="up")
    except ValueError:
        bad = True
    assert bad, "an unknown command must be rejected"
    print("python writer ok:", path)


if __name__ == "__main__":
    main(sys.argv[1])
