"""Explaining a collision in the real window, under Xvfb, driven by xdotool.

  xvfb-run -a -s "-screen 0 1600x900x24" /usr/bin/python3 collision_undo.py GWDEBUG MODEL SCENE OUT_DIR

Opens SCENE (urban_stop_and_go) at frame 31, where the small model's plan hits car #56. Clicks the
first row of the Collisions panel (the partner becomes the inspected agent), clicks "Exclude and
replan" in the Inspector, saves a screenshot (F12), undoes the exclusion with Ctrl+Z, saves
another and quits. Checks, each failure a line naming what went wrong, that the first picture
matches a headless snapshot with #56 inspected and excluded, and the second one with #56 inspected
and nothing excluded. Widgets are found by name in the window's --state-file.
"""

import os
import sys

from xdriver import fail, fresh_home, matches_snapshot, open_window


def screenshot(w, out, name):
    w.screenshot()
    saved = os.path.join(out, "gwdebug-urban_stop_and_go-frame031.png")
    if not os.path.exists(saved):
        fail(f"F12 did not save {saved}")
    os.replace(saved, os.path.join(out, name))


def main():
    gwdebug, model, scene, out = (os.path.abspath(a) for a in sys.argv[1:5])
    env, _ = fresh_home(out)
    view = [scene, "--model", model, "--frame", "31", "--size", "1600x900", "--select", "56"]
    w = open_window([gwdebug, scene, "--model", model, "--frame", "31", "--size", "1600x900"], out,
                    env)
    w.click("collisions/row/0")
    w.wait(lambda st: st["selected_agent"] == 56, "#56, the first collision's partner, inspected")
    w.click("inspector/exclude")
    w.wait(lambda st: 56 in st["settings"]["excluded"], "#56 excluded")
    w.settle("the plan without #56")
    screenshot(w, out, "excluded.png")
    w.press("ctrl", "z")
    w.wait(lambda st: st["settings"]["excluded"] == [], "Ctrl+Z to include #56 again")
    w.settle("the plan with #56 again")
    screenshot(w, out, "undone.png")
    w.quit()
    if not matches_snapshot(gwdebug, [*view, "--exclude", "56"], os.path.join(out, "excluded.png")):
        fail("after clicking the collision row and Exclude, the window does not show #56 "
             "inspected and excluded")
    if not matches_snapshot(gwdebug, view, os.path.join(out, "undone.png")):
        fail("after Ctrl+Z the window does not show #56 inspected with nothing excluded")
    print("collision row -> #56 inspected -> excluded -> Ctrl+Z -> included again")


if __name__ == "__main__":
    main()
