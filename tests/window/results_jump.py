"""The failure finder over an evaluation's per-frame results, in the real window under Xvfb.

  xvfb-run -a -s "-screen 0 1600x900x24" /usr/bin/python3 results_jump.py GWDEBUG MODEL SCENES RESULTS OUT_DIR

Opens highway_merge with RESULTS (eval --per-frame over the built-in scenes, a tau x K grid) in the
failure finder, whose first row is urban_stop_and_go frame 20 of row 'tau=6 K=1'. Clicks that row,
saves a screenshot (F12) and quits. Checks that the window then shows urban_stop_and_go at frame 20
with the row's settings (K = 1, tau = 6): a headless snapshot of exactly that. Coordinates are the
layout's at 1600x900.
"""

import os
import sys
import time

from xdriver import click, drive, fail, fresh_home, matches_snapshot, press

FIRST_RESULT_ROW = (1330, 784)  # "urban_stop_and_go 20 100 car #53" in the failure finder


def main():
    gwdebug, model, scenes, results, out = (os.path.abspath(a) for a in sys.argv[1:6])
    env, _ = fresh_home(out)
    start = os.path.join(scenes, "highway_merge.gwscene.json")
    target = os.path.join(scenes, "urban_stop_and_go.gwscene.json")

    def actions():
        click(FIRST_RESULT_ROW, settle=4.0)  # the scene opens, replans, its series runs
        press("F12")
        time.sleep(1.0)

    drive([gwdebug, start, "--model", model, "--size", "1600x900", "--results", results], out, env,
          actions)
    saved = os.path.join(out, "gwdebug-urban_stop_and_go-frame020.png")
    if not os.path.exists(saved):
        fail(f"F12 did not save {saved}: the click did not open urban_stop_and_go at frame 20")
    view = [target, "--model", model, "--frame", "20", "--k", "1", "--radius", "6", "--size",
            "1600x900", "--results", results]
    if not matches_snapshot(gwdebug, view, saved):
        fail("after clicking the first result the window does not show urban_stop_and_go frame 20 "
             "with K = 1 and tau = 6")
    print("first result row -> urban_stop_and_go frame 20 with the row's settings (K=1, tau=6)")


if __name__ == "__main__":
    main()
