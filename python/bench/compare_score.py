"""NAVSIM's driving score of one frame in C++ (gwdebug bench --score) and in the Python reference
(python/pdmscore, numpy + shapely), on the same frames, in the same run.

  PYTHONPATH=python /usr/bin/python3 python/bench/compare_score.py [--gwdebug build/app/gwdebug]
      [--frames 8] SCENE.gwscene.json...

One frame's work, both sides: the log's observation, PDM-Closed (3 paths x 5 IDM policies,
simulated and scored), the human scored for the filter, then one plan (constant velocity) tracked
and scored. Prints per scene the median over frames of each side's per-frame time and the ratio,
then the median ratio. C++: median of 5 runs per frame after one warm-up; Python: one run per
frame (it takes about half a second).
"""

import argparse
import json
import statistics
import subprocess
import sys
import time

from gwscene.scene_reader import read_scene
from pdmscore.frame_score import FrameScorer, constant_velocity_points
from pdmscore.road_map import RoadMap


def scored_frames(scene, limit):
    frames = [k for k, f in enumerate(scene["frames"])
              if len(f["ego"]["future"]) * scene["period"] + 1e-9 >= 4.0]
    step = max(1, len(frames) // limit) if limit else 1
    return frames[::step][:limit] if limit else frames


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--gwdebug", default="build/app/gwdebug")
    ap.add_argument("--frames", type=int, default=8, help="frames per scene, spread over it")
    ap.add_argument("scenes", nargs="+")
    a = ap.parse_args()
    ratios = []
    for path in a.scenes:
        scene, _ = read_scene(path)
        frames = scored_frames(scene, a.frames)
        if not frames:
            print(f"{path}: no frame with 4 s of logged future", file=sys.stderr)
            continue
        cpp = []
        for k in frames:
            out = subprocess.run([a.gwdebug, "bench", "--score", path, "--frame", str(k), "--repeat", "5",
                                  "--warmup", "1", "--json"], check=True, capture_output=True, text=True)
            cpp.append(json.loads(out.stdout)["score_ms_median"])
        road = RoadMap(scene)
        py = []
        for k in frames:
            start = time.perf_counter()
            scorer = FrameScorer(scene, k, road)
            scorer.score_points(constant_velocity_points(scene, k))
            py.append((time.perf_counter() - start) * 1e3)
        c, p = statistics.median(cpp), statistics.median(py)
        ratios.append(p / c)
        agents = statistics.mean(len(scene["frames"][k]["agents"]) for k in frames)
        print(f"scene={scene['name']} frames={len(frames)} agents={agents:.0f} cpp_ms={c:.3f} "
              f"python_ms={p:.1f} ratio={p / c:.0f}")
    if ratios:
        print(f"median ratio {statistics.median(ratios):.0f}x (Python / C++)")
    return 0 if ratios else 1


if __name__ == "__main__":
    sys.exit(main())
