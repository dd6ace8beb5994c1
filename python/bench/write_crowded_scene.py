"""A scene of one frame with N agents around the ego (a grid of cars), for the external planner's
overhead at a given agent count: `bench --planner` on it. Usage: write_crowded_scene.py OUT N"""

import math
import sys

from gwscene import SceneWriter


def main():
    out, n = sys.argv[1], int(sys.argv[2])
    w = SceneWriter(f"crowded_{n}", description=f"{n} cars on a grid around the ego")
    w.add_map_element("lane_centerline", [[-100 + 10 * k, 0] for k in range(21)])
    ego_future = [[5.0 * (k + 1), 0.0, 0.0] for k in range(12)]
    agents = []
    side = math.ceil(math.sqrt(n))
    for i in range(n):
        x, y = 8.0 * (i % side - side / 2), 6.0 * (i // side - side / 2) + 3.0
        agents.append({"id": i + 1, "class": "car", "size": [4.5, 1.9, 1.6], "pose": [x, y, 0.0],
                       "velocity": [8.0, 0.0],
                       "future": [[x + 4.0 * (k + 1), y, 0.0] for k in range(12)]})
    w.add_frame(0.0, [0.0, 0.0, 0.0], [10.0, 0.0], ego_future, agents)
    w.write(out)


if __name__ == "__main__":
    main()
