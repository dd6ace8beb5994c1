"""A new user's first minute, in the real window under Xvfb, driven by xdotool.

  xvfb-run -a -s "-screen 0 1600x900x24" /usr/bin/python3 click_through.py GWDEBUG MODEL SCENE OUT_DIR

Opens SCENE at frame 20 in a 1600x900 window, steps three frames with the right arrow key,
inspects agent #53 by clicking it in the scene view, types K = 5 into the K slider
(ctrl+click), waits for the window to settle, saves a screenshot with F12 and quits with
Ctrl+Q. Then checks, each failure a line naming what went wrong:
- the window exited 0 and printed the screenshot's name;
- the parameters it remembers (HOME/.config/gwdebug/state.json) have K = 5;
- the screenshot matches a headless snapshot of frame 23, agent #53 inspected, K = 5, up to the
  few pixels the window shows and a snapshot does not (timings).
Widgets are found by name in the window's --state-file (tests/window/xdriver.py).
"""

import json
import os
import sys

from xdriver import fail, fresh_home, matches_snapshot, open_window

STEP_FRAMES = 3


def main():
    gwdebug, model, scene, out = (os.path.abspath(a) for a in sys.argv[1:5])
    env, state = fresh_home(out)
    w = open_window([gwdebug, scene, "--model", model, "--frame", "20", "--size", "1600x900"], out,
                    env)
    w.move_away()
    for _ in range(STEP_FRAMES):
        w.press("Right")
    w.wait(lambda st: st["frame"] == 20 + STEP_FRAMES, f"frame {20 + STEP_FRAMES}")
    w.settle()
    w.click("scene/agent/53")
    w.wait(lambda st: st["selected_agent"] == 53, "#53 inspected")
    w.type_into("parameters/K", "5")
    w.wait(lambda st: st["settings"]["K"] == 5, "K = 5")
    w.settle("the K = 5 plan and series")
    status = w.screenshot()
    output = w.quit()
    shot = os.path.join(out, "gwdebug-urban_stop_and_go-frame023.png")
    if f"saved {os.path.basename(shot)}" not in output or not os.path.exists(shot):
        fail(f"F12 did not save {shot} (at frame 23 after three right-arrow steps): {status}")
    try:
        with open(state) as f:
            k = json.load(f)["parameters"]["K"]
    except (OSError, KeyError, ValueError) as e:
        fail(f"{state}: no remembered parameters.K ({e})")
    if k != 5:
        fail(f"{state}: parameters.K is {k}, typed 5")
    if not matches_snapshot(gwdebug, [scene, "--model", model, "--frame", "23", "--select", "53",
                                      "--k", "5", "--size", "1600x900"], shot):
        fail("the window after the clicks does not show what a snapshot of frame 23, #53, K = 5 shows")
    print("click-through: frame 23, #53 inspected, K = 5; window matches the snapshot")


if __name__ == "__main__":
    main()
