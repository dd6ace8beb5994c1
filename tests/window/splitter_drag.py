"""Drags the border between the scene view and the right-hand panels in the real window and
checks that the layout follows and is remembered across a restart.

  xvfb-run -a -s "-screen 0 1600x900x24" /usr/bin/python3 splitter_drag.py GWDEBUG MODEL SCENE OUT_DIR

The border is the Scene panel's right edge, read from the window's --state-file; the drag takes it
to x = 800, so state.json must say layout.scene = 0.5, and the next start must keep it there.
"""

import json
import os
import sys

from xdriver import fail, fresh_home, open_window, xdotool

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
    command = [gwdebug, scene, "--model", model, "--frame", "20", "--size", "1600x900"]
    w = open_window(command, out, env)
    x0, y0, x1, y1 = w.state()["items"]["panel/scene"]
    border = (round(x1) - 1, round((y0 + y1) / 2))
    w.move(border)
    xdotool("mousedown", "1")
    w.frames()
    for x in range(border[0] - 20, TO_X - 1, -20):
        w.move((x, border[1]))
    w.move((TO_X, border[1]))
    xdotool("mouseup", "1")
    w.frames()
    w.wait(lambda st: abs(st["items"]["panel/scene"][2] - TO_X) <= 4, "the scene view's new edge")
    w.move_away()
    w.quit()
    split = remembered_scene_split(state)
    if abs(split * 1600 - TO_X) > 4:
        fail(f"{state}: layout.scene is {split} ({split * 1600:.0f} px), dragged to {TO_X} px")
    again = open_window(command, out, env)
    edge = again.state()["items"]["panel/scene"][2]
    again.quit()
    if abs(edge - TO_X) > 4:
        fail(f"the restarted window's scene view ends at {edge:.0f} px, dragged to {TO_X}")
    if abs(remembered_scene_split(state) - split) > 1e-6:
        fail("the restarted window did not keep the dragged layout")
    print(f"splitter: the scene view's edge dragged to {split * 1600:.0f} px and kept on restart")


if __name__ == "__main__":
    main()
