"""Closed loop in the real window under Xvfb.

  xvfb-run -a -s "-screen 0 1600x900x24" /usr/bin/python3 closed_loop_click.py GWDEBUG MODEL SCENES OUT_DIR

Opens highway_merge at frame 0 with the Closed loop panel, the log's ego driving (--drive human).
Ticks "reactive", clicks "Simulate from frame 0" and waits for the run (computed in the background:
the window keeps drawing meanwhile). Clicks the at-fault collision among the infractions and checks
that the window then shows the run scene at that infraction's frame (22): the headless snapshot
of the same run at that frame. Widgets are found by name in the window's --state-file.
"""

import os
import sys

from xdriver import fail, fresh_home, matches_snapshot, open_window


def main():
    gwdebug, model, scenes, out = (os.path.abspath(a) for a in sys.argv[1:5])
    env, _ = fresh_home(out)
    scene = os.path.join(scenes, "highway_merge.gwscene.json")
    panels = "timeline,scene,closed_loop"
    w = open_window([gwdebug, scene, "--model", model, "--frame", "0", "--drive", "human",
                     "--panels", panels, "--size", "1600x900"], out, env)
    w.click("closed_loop/reactive")
    w.frames()
    w.click("closed_loop/simulate")
    st = w.wait(lambda st: st.get("values", {}).get("closed_loop/state") == "done",
                "the closed-loop run to finish")
    collision = [name for name in st["items"] if name.startswith("closed_loop/infraction/")]
    if not collision:
        fail("the run lists no infractions")
    w.click("closed_loop/infraction/infractions/2")
    w.wait(lambda st: st["scene"] == "highway_merge_closed_loop" and st["frame"] == 22,
           "the run opened at frame 22, its at-fault collision")
    w.settle("the run's frame")
    w.screenshot()
    w.quit()
    saved = os.path.join(out, "gwdebug-highway_merge_closed_loop-frame022.png")
    if not os.path.exists(saved):
        fail(f"F12 did not save {saved}")
    view = [scene, "--model", model, "--frame", "0", "--drive", "human", "--closed-loop",
            "reactive", "--panels", panels, "--size", "1600x900"]
    # The snapshot opens the run at its first infraction; the window is at the third one.
    view += ["--run-frame", "22"]
    if not matches_snapshot(gwdebug, view, saved):
        fail("after clicking the collision the window does not show the run at frame 22")
    print("simulated in the background; the collision's row opened the run at frame 22")


if __name__ == "__main__":
    main()
