"""No planner process outlives gwdebug, and a crash is reported as a crash.

  /usr/bin/python3 check_planner_processes.py GWDEBUG SCENE FAKE_PLANNER

The planner command starts a background child (a `sleep` with a marker argument) that holds the
planner's stdout, as a shell wrapper or a data loader would. Checks:
  * after a clean exit of eval, no process of the planner's group is left;
  * a planner that crashes while that child keeps its stdout open is reported as "exited with
    status 139", not as a timeout;
  * SIGTERM and SIGINT to gwdebug while the planner hangs end the planner and its child too.
Waits for states (a process present or gone), never for a fixed time.
"""

import os
import signal
import subprocess
import sys
import time

DEADLINE_S = 120
failures = []


def check(what, ok, detail=""):
    print(("ok: " if ok else "FAILED: ") + what)
    if not ok:
        failures.append(f"{what}: {detail}")


def alive_with(marker):
    """Pids of live (not zombie) processes whose command line holds `marker`."""
    found = []
    for pid in os.listdir("/proc"):
        if not pid.isdigit() or int(pid) == os.getpid():
            continue
        try:
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                cmd = f.read().replace(b"\0", b" ").decode(errors="replace")
            with open(f"/proc/{pid}/stat") as f:
                state = f.read().rsplit(")", 1)[1].split()[0]
        except OSError:
            continue
        if marker in cmd and state != "Z" and "check_planner_processes" not in cmd:
            found.append(int(pid))
    return found


def wait_until(condition):
    t0 = time.monotonic()
    while not condition():
        if time.monotonic() - t0 > DEADLINE_S:
            return False
        time.sleep(0.05)
    return True


def main():
    gwdebug, scene, fake = sys.argv[1:4]
    py = sys.executable

    def planner(marker, mode):
        return f"sleep {marker} & exec {py} {fake} --mode {mode} --delay-ms 0.{marker}"

    # A clean run: the background child is ended with the planner.
    r = subprocess.run([gwdebug, "eval", scene, "--quiet", "--no-baseline",
                        "--planner", planner(987651, "ok")], capture_output=True, text=True)
    check("eval with the planner finishes", r.returncode == 0, r.stderr)
    check("nothing of the planner's group is left after a clean exit",
          wait_until(lambda: not alive_with("987651")), str(alive_with("987651")))

    # A crash while the background child holds stdout: a crash, not a timeout.
    t0 = time.monotonic()
    r = subprocess.run([gwdebug, "eval", scene, "--quiet", "--no-baseline", "--planner-timeout",
                        "300", "--planner", planner(987652, "crash")], capture_output=True,
                       text=True)
    check("a crash with a child holding stdout says how the planner ended",
          r.returncode == 1 and "exited with status 139" in r.stderr and
          "no reply within" not in r.stderr, r.stderr)
    check("... long before the timeout", time.monotonic() - t0 < 200, f"{time.monotonic() - t0} s")
    check("... and leaves nothing behind", wait_until(lambda: not alive_with("987652")),
          str(alive_with("987652")))

    # A signal to gwdebug while the planner is busy: the planner's group goes with it.
    for sig, marker in ((signal.SIGTERM, 987653), (signal.SIGINT, 987654)):
        p = subprocess.Popen([gwdebug, "eval", scene, "--quiet", "--no-baseline",
                              "--planner-timeout", "600", "--planner", planner(marker, "hang")],
                             stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        started = wait_until(lambda: len(alive_with(str(marker))) >= 2 or p.poll() is not None)
        check(f"the hanging planner started ({sig.name})", started and p.poll() is None,
              p.stderr.read() if p.poll() is not None else "")
        p.send_signal(sig)
        try:
            p.wait(timeout=DEADLINE_S)
        except subprocess.TimeoutExpired:
            p.kill()
            check(f"gwdebug ends on {sig.name}", False, "still running")
            continue
        check(f"gwdebug ends on {sig.name}", p.returncode == -sig, f"exit {p.returncode}")
        check(f"{sig.name}: the planner and its child are ended",
              wait_until(lambda: not alive_with(str(marker))), str(alive_with(str(marker))))
    if failures:
        sys.exit("error: " + "; ".join(failures))


if __name__ == "__main__":
    main()
