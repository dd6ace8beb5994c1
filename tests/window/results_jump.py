"""The failure finder over an evaluation's per-frame results, in the real window under Xvfb.

  xvfb-run -a -s "-screen 0 1600x900x24" /usr/bin/python3 results_jump.py GWDEBUG MODEL SCENES RESULTS OUT_DIR

Opens highway_merge with RESULTS (eval --per-frame over the built-in scenes, a tau x K grid) in the
failure finder, whose first row is urban_stop_and_go frame 20 of row 'tau=6 K=1'. Clicks that row,
saves a screenshot (F12) and quits. Checks that the window then shows urban_stop_and_go at frame 20
with the row's settings (K = 1, tau = 6): a headless snapshot of exactly that. Widgets are found
by name in the window's --state-file.
"""

import os
import sys

from xdriver import fail, fresh_home, matches_snapshot, open_window


def main():
    gwdebug, model, scenes, results, out = (os.path.abspath(a) for a in sys.argv[1:6])
    env, _ = fresh_home(out)
    start = os.path.join(scenes, "highway_merge.gwscene.json")
    target = os.path.join(scenes, "urban_stop_and_go.gwscene.json")
    w = open_window([gwdebug, start, "--model", model, "--size", "1600x900", "--results", results],
                    out, env)
    w.click("results/row/0")
    w.wait(lambda st: st["scene"] == "urban_stop_and_go" and st["frame"] == 20,
           "urban_stop_and_go frame 20 opened")
    w.wait(lambda st: st["settings"]["K"] == 1 and st["settings"]["tau"] == 6, "K = 1, tau = 6")
    w.settle("the row's plan and per-frame series")
    w.screenshot()
    w.quit()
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
