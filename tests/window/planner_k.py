"""The user's planner live in the real window, under Xvfb, driven by xdotool.

  xvfb-run -a -s "-screen 0 1600x900x24" /usr/bin/python3 planner_k.py GWDEBUG PYTHON WEIGHTS SCENE OUT_DIR

Opens SCENE at frame 31 with no C++ model and the PyTorch reference served as an external planner
(python -m graphworld.serve --weights WEIGHTS), waits for its plan, types K = 1 into the K slider
(ctrl+click), waits for the planner's new plan and the per-frame series (a second planner
process), saves a screenshot with F12 and quits with Ctrl+Q. Then checks that the window exited 0
and that its picture matches a headless snapshot of the same planner with K = 1
(golden_planner_reference_k_1_differs_from_planner_reference shows that K = 1 and K = 8 are
different pictures). Widgets are found by name in the window's --state-file.
"""

import os
import sys

from xdriver import fail, fresh_home, matches_snapshot, open_window


def main():
    gwdebug, python, weights, scene, out = sys.argv[1:6]
    out = os.path.abspath(out)
    root = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
    serve = f"PYTHONPATH={root}/python {python} -m graphworld.serve --weights {weights}"
    env, _ = fresh_home(out)
    args = [scene, "--no-model", "--planner", serve, "--frame", "31", "--size", "1600x900"]
    w = open_window([gwdebug, *args], out, env)
    serial = w.state()["plan"]["serial"]
    w.type_into("parameters/K", "1")
    w.wait(lambda st: st["settings"]["K"] == 1, "K = 1")
    w.wait(lambda st: st["plan"]["serial"] != serial, "the planner's K = 1 plan")
    w.settle("the planner's answer and its per-frame series for K = 1")
    w.screenshot()
    w.quit()
    shot = os.path.join(out, "gwdebug-urban_stop_and_go-frame031.png")
    if not os.path.exists(shot):
        fail(f"F12 did not save {shot}")
    if not matches_snapshot(gwdebug, [*args, "--k", "1"], shot):
        fail("after typing K = 1 the window does not show the planner's K = 1 plan")
    print("planner in the window: K = 1 typed, the planner's new plan shown")


if __name__ == "__main__":
    main()
