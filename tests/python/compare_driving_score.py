"""Compares gwdebug's driving score with the independent Python reference (python/pdmscore),
frame by frame, for constant velocity, the logged human and PDM-Closed.

    compare_driving_score.py GWDEBUG SCENE_DIR_OR_FILE... [--max-frames N] [--human-dac MIN]

--max-frames compares the first N frames of each scene (the Python side is slow: about 0.6 s a
frame). --human-dac also requires the logged human to score DAC = 1 on at least that share of the
scored frames (the drivable area covers where people drive).

Tolerances: the pass/fail sub-scores (nc, dac, ddc, tlc, ttc, lk, c, hc, ec) must be equal;
ep, pdms and epdms within 1e-4 (the two sides integrate the same model in float64 but in
different orders). A frame may disagree only on a sub-score whose deciding quantity sits within
1 mm or 1e-6 s of its threshold: none has so far, and the script prints every difference."""

import argparse
import csv
import glob
import math
import os
import subprocess
import sys
import tempfile
import time

from gwscene.scene_reader import read_scene
from pdmscore.frame_score import SUB_SCORES, score_scene

BINARY = ["nc", "dac", "ddc", "tlc", "ttc", "lk", "c", "hc", "ec"]
CONTINUOUS_TOLERANCE = 1e-4
METHODS = {"constant velocity": "constant velocity", "human": "human", "PDM-Closed": "PDM-Closed"}


def scene_files(paths):
    files = []
    for p in paths:
        files += sorted(glob.glob(os.path.join(p, "*.gwscene.json"))) if os.path.isdir(p) else [p]
    return files


def cpp_rows(gwdebug, files, out_dir):
    per_frame = os.path.join(out_dir, "per_frame.csv")
    scene_dir = os.path.join(out_dir, "scenes")
    os.makedirs(scene_dir, exist_ok=True)
    for f in files:
        link = os.path.join(scene_dir, os.path.basename(f))
        if not os.path.exists(link):
            os.symlink(os.path.abspath(f), link)
        tensors = read_scene(f)[0].get("tensors")
        if tensors:
            t = os.path.join(scene_dir, tensors)
            if not os.path.exists(t):
                os.symlink(os.path.join(os.path.dirname(os.path.abspath(f)), tensors), t)
    start = time.perf_counter()
    subprocess.run([gwdebug, "eval", scene_dir, "--score", "navsim", "--baseline", "pdm-closed",
                    "--baseline", "human", "--per-frame", per_frame, "--jobs", "1"],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    seconds = time.perf_counter() - start
    rows = {}
    with open(per_frame) as f:
        for r in csv.DictReader(f):
            if r["method"] in METHODS:
                rows[(r["scene"], int(r["frame"]), r["method"])] = r
    return rows, seconds


def value(text):
    return None if text == "" else float(text)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("gwdebug")
    ap.add_argument("scenes", nargs="+")
    ap.add_argument("--max-frames", type=int)
    ap.add_argument("--human-dac", type=float)
    args = ap.parse_args()
    files = scene_files(args.scenes)
    if not files:
        print("no scenes", file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory() as tmp:
        cpp, cpp_seconds = cpp_rows(args.gwdebug, files, tmp)
    compared, differences, py_seconds, frames = 0, [], 0.0, 0
    for f in files:
        scene, _ = read_scene(f)
        start = time.perf_counter()
        rows = score_scene(scene, max_frames=args.max_frames)
        py_seconds += time.perf_counter() - start
        frames += len(scene["frames"]) if args.max_frames is None else min(args.max_frames,
                                                                           len(scene["frames"]))
        for r in rows:
            key = (scene["name"], r["frame"], METHODS[r["method"]])
            c = cpp.get(key)
            if c is None:
                differences.append(f"{key}: no C++ row")
                continue
            for name in SUB_SCORES + ["pdms", "epdms"]:
                a, b = r[name], value(c[name])
                compared += 1
                if a is None or b is None:
                    same = a is None and b is None
                elif name in BINARY:
                    same = a == b
                else:
                    same = abs(a - b) <= CONTINUOUS_TOLERANCE and not math.isnan(a)
                if not same:
                    differences.append(f"{key[0]} frame {key[1]} {key[2]}: {name} python {a} c++ {b}"
                                       f" ({c['score_reason']})")
        python_keys = {(scene["name"], r["frame"], METHODS[r["method"]]) for r in rows}
        for key, c in cpp.items():
            in_range = args.max_frames is None or key[1] < args.max_frames
            if key[0] == scene["name"] and in_range and key not in python_keys and c["pdms"] != "":
                differences.append(f"{key}: scored by C++ only")
    for d in differences[:50]:
        print(d)
    print(f"{len(files)} scenes, {frames} frames, {compared} sub-scores compared, "
          f"{len(differences)} differ")
    if args.human_dac is not None:
        dac = [value(c["dac"]) for k, c in cpp.items() if k[2] == "human" and c["dac"] != ""]
        share = sum(v == 1.0 for v in dac) / len(dac) if dac else 0.0
        print(f"the logged human scores DAC = 1 on {share:.1%} of {len(dac)} scored frames "
              f"(at least {args.human_dac:.0%} required)")
        if share < args.human_dac:
            differences.append("human DAC")
    print(f"time: C++ eval (every row incl. the model) {cpp_seconds:.2f} s, Python reference "
          f"(3 rows) {py_seconds:.1f} s")
    return 1 if differences else 0


if __name__ == "__main__":
    sys.exit(main())
