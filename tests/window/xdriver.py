"""Driving the real gwdebug window under Xvfb with xdotool, shared by the window tests."""

import os
import shutil
import subprocess
import sys
import time

KEY_DELAY = 0.25
KEY_HOLD = 0.2
NEUTRAL = (800, 8)  # the empty end of the menu bar: hovering it highlights nothing


def xdotool(*args):
    subprocess.run(["xdotool", *[str(a) for a in args]], check=True, timeout=30)


def press(*keys):
    """Holds the keys for a few frames, as a hand does: ImGui 1.86 reads the keyboard once per frame
    and misses a press and release that fall between two frames (xdotool's `key` does that)."""
    for k in keys:
        xdotool("keydown", k)
        time.sleep(0.05)
    time.sleep(KEY_HOLD)
    for k in reversed(keys):
        xdotool("keyup", k)
        time.sleep(0.05)
    time.sleep(KEY_DELAY)


def type_into_slider(at, text):
    """Ctrl+click on a slider (ImGui turns it into a text field; Ctrl held across frames around
    the click, see press), replace its text and press Return."""
    xdotool("mousemove", *at)
    time.sleep(KEY_DELAY)
    xdotool("keydown", "ctrl")
    time.sleep(KEY_DELAY)
    xdotool("click", "1")
    time.sleep(KEY_DELAY)
    xdotool("keyup", "ctrl")
    time.sleep(KEY_DELAY)
    press("ctrl", "a")
    xdotool("type", text)
    time.sleep(KEY_DELAY)
    press("Return")


def click(at, settle=1.0, shift=False):
    """A left click at `at` (Shift held when `shift`), then the mouse back to NEUTRAL (so that
    no hover tooltip stays in the picture) and `settle` seconds for the window to react."""
    xdotool("mousemove", *at)
    time.sleep(0.3)
    if shift:
        xdotool("keydown", "shift")
        time.sleep(KEY_DELAY)
    xdotool("click", "1")
    if shift:
        xdotool("keyup", "shift")
    time.sleep(0.3)
    xdotool("mousemove", *NEUTRAL)
    time.sleep(settle)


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
                            "--threshold", "0.01"], capture_output=True, text=True, timeout=120)
    print(check.stdout + check.stderr, end="")
    return check.returncode == 0


def fail(message):
    print(f"error: {message}")
    sys.exit(1)


def drive(command, cwd, env, actions, settle=3.0):
    """Starts the window (`command`), waits for it and `settle` seconds, runs actions(), quits
    with Ctrl+Q and returns what it printed; fails when it does not appear, quit or exit 0."""
    proc = subprocess.Popen(command, cwd=cwd, env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)
    try:
        found = subprocess.run(["xdotool", "search", "--sync", "--onlyvisible", "--name", "gwdebug"],
                               capture_output=True, text=True, timeout=60)
        if found.returncode != 0:
            fail("no gwdebug window appeared within 60 s")
        time.sleep(settle)
        actions()
        press("ctrl", "q")
        output, _ = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        proc.kill()
        print(proc.communicate()[0], end="")
        fail("the window did not quit within 60 s of Ctrl+Q")
    finally:
        if proc.poll() is None:
            proc.kill()
    print(output, end="")
    if proc.returncode != 0:
        fail(f"gwdebug exited {proc.returncode}")
    return output
