"""Tuning in the real window under Xvfb: the Sweep panel's tau x K heatmap, a click on a cell.

  xvfb-run -a -s "-screen 0 1600x900x24" /usr/bin/python3 sweep_click.py GWDEBUG MODEL SCENE OUT_DIR

Opens SCENE (urban_stop_and_go) at frame 20 with the Sweep panel running a 6 x 6 tau x K sweep,
waits for it, clicks the cell tau = 6, K = 1, saves a screenshot (F12) and quits. Checks that the
window then shows those settings: a headless snapshot with --radius 6 --k 1 and the same sweep (its
outline on that cell). Widgets are found by name in the window's --state-file. Then, with the
folder where sweeps are kept made a file, a second window's sweep cannot be kept: its status line
must say so first.
"""

import os
import sys

from xdriver import fail, fresh_home, matches_snapshot, open_window

SWEEP = ["--panels", "scene,timeline,parameters,sweep", "--sweep",
         "tau=4,6,8,10,12,16 K=1,2,3,4,8,16"]


def main():
    gwdebug, model, scene, out = (os.path.abspath(a) for a in sys.argv[1:5])
    env, state = fresh_home(out)
    view = [scene, "--model", model, "--frame", "20", "--size", "1600x900", *SWEEP]
    w = open_window([gwdebug, *view], out, env)
    w.wait(lambda st: st["values"].get("sweep") == "done", "the sweep's result")
    w.click("sweep/cell/6/1")
    w.wait(lambda st: st["settings"]["K"] == 1 and st["settings"]["tau"] == 6, "tau = 6, K = 1")
    w.settle("the tau = 6, K = 1 plan and series")
    w.screenshot()
    w.quit()
    saved = os.path.join(out, "gwdebug-urban_stop_and_go-frame020.png")
    if not os.path.exists(saved):
        fail(f"F12 did not save {saved}")
    if not matches_snapshot(gwdebug, [*view, "--radius", "6", "--k", "1"], saved):
        fail("after clicking the sweep's cell tau = 6, K = 1 the window does not show those "
             "settings")
    print("sweep cell tau=6 K=1 clicked -> the settings are tau 6 m, K 1")

    # Where sweeps are kept is a file now: keeping one fails, and the status line says so first.
    env, state = fresh_home(out)
    os.makedirs(os.path.dirname(state), exist_ok=True)
    with open(os.path.join(os.path.dirname(state), "sweeps"), "w") as f:
        f.write("not a folder\n")
    w = open_window([gwdebug, scene, "--model", model, "--frame", "20", "--panels", "sweep",
                     "--sweep", "tau=4,6 K=1,2"], out, env)
    w.wait(lambda st: st["values"].get("sweep") == "done" and
           st["status"].startswith("error: the sweep is not kept"),
           "the status line saying the sweep could not be kept")
    w.quit()
    print("a sweep that cannot be kept says so on the status line")


if __name__ == "__main__":
    main()
