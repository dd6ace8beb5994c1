"""A snapshot's memory is bounded by what it draws, not by the map: a scene with 500,000 map
points (100 road boundaries of 5,000 points, half of them far out of view) against the same lines
with only their end points. The map geometry used to take about 0.85 kB per point (0.4 GB here);
now the dense scene may use at most 200 MB more than the sparse one (reading its JSON takes 70).

  /usr/bin/python3 check_map_memory.py GWDEBUG OUT_DIR
"""

import os
import subprocess
import sys

import gwscene

POINTS, LINES, LIMIT_MB = 5000, 100, 200


def scene(path, dense):
    w = gwscene.SceneWriter("map_memory", period=0.5, future_steps=2, description="map memory")
    for i in range(LINES):
        y = (i - LINES // 4) * 0.8 if i < LINES // 2 else 500.0 + 50 * i  # half near, half far
        xs = [-500 + 1000 * k / (POINTS - 1) for k in range(POINTS)] if dense else [-500, 500]
        # A gentle arc, as map lines are: 2 m of bow over the kilometre.
        w.add_map_element("road_boundary", [[x, y + 2 * (1 - (x / 500) ** 2)] for x in xs])
    for k in range(3):
        w.add_frame(timestamp=0.5 * k, ego_pose=(5.0 * k, 0, 0), ego_velocity=(10, 0),
                    ego_future=[], agents=[], command="straight")
    w.write(path)


def peak_rss_mb(command):
    p = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    out = p.stdout.read()
    _, status, usage = os.wait4(p.pid, 0)
    p.returncode = os.waitstatus_to_exitcode(status)
    if p.returncode != 0:
        sys.exit(f"error: {' '.join(command)} exited {p.returncode}: {out}")
    return usage.ru_maxrss / 1024


def main():
    gwdebug, out = sys.argv[1:3]
    os.makedirs(out, exist_ok=True)
    rss = {}
    for kind in ("sparse", "dense"):
        path = os.path.join(out, f"{kind}.gwscene.json")
        scene(path, kind == "dense")
        rss[kind] = peak_rss_mb([gwdebug, path, "--no-model", "--snapshot",
                                 os.path.join(out, f"{kind}.png")])
        print(f"{kind}: peak RSS {rss[kind]:.0f} MB")
    extra = rss["dense"] - rss["sparse"]
    print(f"{LINES * POINTS} map points cost {extra:.0f} MB more than {2 * LINES}")
    if extra > LIMIT_MB:
        sys.exit(f"error: the dense map costs {extra:.0f} MB more, over the {LIMIT_MB} MB bound")


if __name__ == "__main__":
    main()
