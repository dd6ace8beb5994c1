"""Driving the real gwdebug window under Xvfb with xdotool, shared by the window tests.

The window is started with --state-file: every frame it rewrites a JSON report of what it shows
(frame, settings, whether the plan, the planner and the per-frame series are done, the status line)
and where its named widgets are (viewer/state_report.hpp, viewer/ui_probe.hpp). The tests wait for
those states and click widgets by name; nothing here sleeps for a fixed time or knows a pixel of
the layout. Every wait has a deadline only so that a hung window fails instead of blocking CI.
"""

import json
import os
import shutil
import subprocess
import sys
import time

DEADLINE_S = 240  # a hung window, not a slow one: waits end as soon as the state is reached
POLL_S = 0.02


def fail(message):
    print(f"error: {message}")
    sys.exit(1)


def xdotool(*args):
    subprocess.run(["xdotool", *[str(a) for a in args]], check=True, timeout=30)


def fresh_home(out):
    """A HOME of its own under OUT, with no remembered state or layout (a first run): the
    environment to start the window with, and where it keeps its state.json."""
    os.makedirs(out, exist_ok=True)
    shutil.rmtree(os.path.join(out, ".config"), ignore_errors=True)
    return dict(os.environ, HOME=out), os.path.join(out, ".config", "gwdebug", "state.json")


def matches_snapshot(gwdebug, args, shot):
    """Whether the window's picture SHOT equals a headless snapshot of `args` (scene and
    options) up to 1 % of the pixels (the window shows timings a snapshot does not)."""
    check = subprocess.run([gwdebug, *args, "--snapshot", shot + ".expected.png", "--compare", shot,
                            "--threshold", "0.01"], capture_output=True, text=True, timeout=300)
    print(check.stdout + check.stderr, end="")
    return check.returncode == 0


def settled(st):
    """The window is done with what it was asked: the plan shown, no planner request or per-frame
    series under way, the multisampled scene picture up."""
    return (st.get("plan", {}).get("shown") and not st["planner"]["busy"]
            and st["series"]["done"] and st.get("values", {}).get("scene/settled", True)
            and st.get("values", {}).get("sweep") != "running")


class Window:
    """A running gwdebug window and its state file."""

    def __init__(self, command, cwd, env, state_file):
        self.state_file = state_file
        if os.path.exists(state_file):
            os.remove(state_file)
        self.proc = subprocess.Popen([*command, "--state-file", state_file], cwd=cwd, env=env,
                                     stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        self.output = ""
        self.wait(lambda st: st.get("frames_drawn", 0) >= 2, "the window's first frames")

    def state(self):
        try:
            with open(self.state_file) as f:
                return json.load(f)
        except (OSError, ValueError):
            return {}

    def wait(self, condition, what):
        """Polls the state until condition(state) holds; fails naming `what` after DEADLINE_S or
        when the window exits."""
        t0 = time.monotonic()
        while True:
            st = self.state()
            try:
                if st and condition(st):
                    return st
            except (KeyError, TypeError):
                pass
            if self.proc.poll() is not None:
                self.output += self.proc.stdout.read()
                print(self.output, end="")
                fail(f"the window exited ({self.proc.returncode}) while waiting for {what}")
            if time.monotonic() - t0 > DEADLINE_S:
                self.kill()
                fail(f"no {what} within {DEADLINE_S} s; last state: {json.dumps(st)[:2000]}")
            time.sleep(POLL_S)

    def frames(self, n=2):
        """Waits until the window has drawn n more frames (it reads input once per frame)."""
        start = self.state().get("frames_drawn", 0)
        self.wait(lambda st: st["frames_drawn"] >= start + n, f"{n} more frames")

    def settle(self, what="the window to settle"):
        """Waits until the window is settled and has drawn two more frames so: ImGui lays a
        window out from the previous frame's content (a progress bar that just went away still
        leaves a scroll bar for a frame)."""
        while True:
            st = self.wait(settled, what)
            start = st["frames_drawn"]
            st = self.wait(lambda s: s["frames_drawn"] >= start + 2 or not settled(s), what)
            if settled(st):
                return st

    def centre(self, item):
        """The centre of the named widget's rectangle in the last frame."""
        st = self.wait(lambda st: item in st["items"], f"the widget {item!r}")
        x0, y0, x1, y1 = st["items"][item]
        return round((x0 + x1) / 2), round((y0 + y1) / 2)

    def move(self, at):
        xdotool("mousemove", *at)
        self.frames()

    def move_away(self):
        """The mouse to the empty end of the menu bar: hovering it highlights nothing, so no hover
        tooltip stays in a picture."""
        st = self.state()
        menu = st["items"].get("panel/scene", [0, 20, 800, 0])
        xdotool("mousemove", round(menu[2] - 40), 8)
        self.frames()

    def press(self, *keys):
        """Holds the keys for a few frames, as a hand does: ImGui reads the keyboard once per frame
        and misses a press and release that fall between two frames."""
        for k in keys:
            xdotool("keydown", k)
        self.frames()
        for k in reversed(keys):
            xdotool("keyup", k)
        self.frames()

    def click(self, item, shift=False):
        """A left click on the named widget (or at a point), then the mouse away."""
        at = self.centre(item) if isinstance(item, str) else item
        self.move(at)
        if shift:
            xdotool("keydown", "shift")
            self.frames()
        xdotool("mousedown", "1")
        self.frames()
        xdotool("mouseup", "1")
        self.frames()
        if shift:
            xdotool("keyup", "shift")
        self.move_away()

    def type_into(self, item, text):
        """Ctrl+click on a slider (ImGui turns it into a text field), replace its text, Return."""
        self.move(self.centre(item))
        xdotool("keydown", "ctrl")
        self.frames()
        xdotool("mousedown", "1")
        self.frames()
        xdotool("mouseup", "1")
        self.frames()
        xdotool("keyup", "ctrl")
        self.frames()
        self.press("ctrl", "a")
        xdotool("type", text)
        self.frames()
        self.press("Return")
        self.move_away()

    def screenshot(self):
        """F12, then waits for the picture to be saved; returns the status line ("saved NAME")."""
        before = self.state().get("screenshots", 0)
        self.press("F12")
        return self.wait(lambda st: st["screenshots"] > before, "the F12 screenshot")["status"]

    def quit(self):
        """Ctrl+Q; returns what the window printed. Fails when it does not exit 0."""
        start = self.state().get("frames_drawn", 0)
        xdotool("keydown", "ctrl", "keydown", "q")
        t0 = time.monotonic()
        while (self.proc.poll() is None and self.state().get("frames_drawn", 0) < start + 2
               and time.monotonic() - t0 < DEADLINE_S):
            time.sleep(POLL_S)
        # The window may be gone already: releasing the keys is then nobody's business.
        subprocess.run(["xdotool", "keyup", "q", "keyup", "ctrl"], timeout=30)
        try:
            out, _ = self.proc.communicate(timeout=DEADLINE_S)
        except subprocess.TimeoutExpired:
            self.kill()
            fail(f"the window did not quit within {DEADLINE_S} s of Ctrl+Q")
        self.output += out
        print(self.output, end="")
        if self.proc.returncode != 0:
            fail(f"gwdebug exited {self.proc.returncode}")
        return self.output

    def kill(self):
        if self.proc.poll() is None:
            self.proc.kill()
            self.output += self.proc.communicate()[0]
        print(self.output, end="")


def open_window(command, out, env):
    """Starts the window and waits for it to settle on its first frame."""
    w = Window(command, out, env, os.path.join(out, "window-state.json"))
    w.settle("the first frame's plan and per-frame series")
    return w
