"""Drags the border between the scene view and the right-hand panels in the real window and
checks that the layout follows and is remembered across a restart.

  xvfb-run -a -s "-screen 0 1600x900x24" /usr/bin/python3 splitter_drag.py GWDEBUG MODEL SCENE OUT_DIR

At 1600x900 the scene view's right edge is at x = 960 (viewer/layout.cpp); the drag takes it to
x = 800, so state.json must say layout.scene = 0.5, and the next start must keep it there.
"""

import json
import os
import sys
import time

from xdriver import KEY_DELAY, NEUTRAL, drive, fail, fresh_home, press, xdotool

BORDER = (959, 250)
TO_X = 800


def remembered_scene_split(state):
    try:
        with open(state) as f:
            return json.load(f)["layout"]["scene"]
    except (OSError, KeyError, ValueError) as e:
        fail(f"{state}: no remembered layout.scene ({e})")


def main():
    gwdebug, model, scene, out = (os.path.abspath(a) for a in sys.argv[1:5])
    env, state = fresh_home(out)

    def drag():
        xdotool("mousemove", *BORDER)
        time.sleep(KEY_DELAY)
        xdotool("mousedown", "1")
        time.sleep(KEY_DELAY)
        for x in range(BORDER[0] - 20, TO_X - 1, -20):
            xdotool("mousemove", x, BORDER[1])
            time.sleep(0.05)
        xdotool("mousemove", TO_X, BORDER[1])
        time.sleep(KEY_DELAY)
        xdotool("mouseup", "1")
        xdotool("mousemove", *NEUTRAL)
        time.sleep(1.0)
        press("F12")
        time.sleep(1.0)

    command = [gwdebug, scene, "--model", model, "--frame", "20", "--size", "1600x900"]
    drive(command, out, env, drag)
    split = remembered_scene_split(state)
    if abs(split * 1600 - TO_X) > 4:
        fail(f"{state}: layout.scene is {split} ({split * 1600:.0f} px), dragged to {TO_X} px")

    def idle():
        xdotool("mousemove", *NEUTRAL)
        time.sleep(1.0)

    drive(command, out, env, idle)
    again = remembered_scene_split(state)
    if abs(again - split) > 1e-6:
        fail(f"the restarted window did not keep the dragged layout: {again} after {split}")
    print(f"splitter: the scene view's edge dragged to {split * 1600:.0f} px and kept on restart")


if __name__ == "__main__":
    main()
