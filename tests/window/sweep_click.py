"""Tuning in the real window under Xvfb: the Sweep panel's tau x K heatmap, a click on a cell.

  xvfb-run -a -s "-screen 0 1600x900x24" /usr/bin/python3 sweep_click.py GWDEBUG MODEL SCENE OUT_DIR

Opens SCENE (urban_stop_and_go) at frame 20 with the Sweep panel running a 6 x 6 tau x K sweep,
clicks the cell tau = 6, K = 1, saves a screenshot (F12) and quits. Checks that the window then
shows those settings: a headless snapshot with --radius 6 --k 1 and the same sweep (its outline on
that cell). Coordinates are the layout's at 1600x900.
"""

import os
import sys
import time

from xdriver import click, drive, fail, fresh_home, matches_snapshot, press

CELL_TAU_6_K_1 = (1436, 271)
SWEEP = ["--panels", "scene,timeline,parameters,sweep", "--sweep",
         "tau=4,6,8,10,12,16 K=1,2,3,4,8,16"]


def main():
    gwdebug, model, scene, out = (os.path.abspath(a) for a in sys.argv[1:5])
    env, _ = fresh_home(out)
    view = [scene, "--model", model, "--frame", "20", "--size", "1600x900", *SWEEP]

    def actions():
        time.sleep(2.0)  # the sweep runs (about 0.2 s)
        click(CELL_TAU_6_K_1, settle=3.0)  # replan, the series
        press("F12")
        time.sleep(1.0)

    drive([gwdebug, *view], out, env, actions)
    saved = os.path.join(out, "gwdebug-urban_stop_and_go-frame020.png")
    if not os.path.exists(saved):
        fail(f"F12 did not save {saved}")
    if not matches_snapshot(gwdebug, [*view, "--radius", "6", "--k", "1"], saved):
        fail("after clicking the sweep's cell tau = 6, K = 1 the window does not show those "
             "settings")
    print("sweep cell tau=6 K=1 clicked -> the settings are tau 6 m, K 1")


if __name__ == "__main__":
    main()
