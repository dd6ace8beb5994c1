"""Text from a file never reaches the terminal raw: a scene named with terminal escapes (a title
change, a screen clear, a C1 CSI) is printed by `gwdebug info` with them escaped, on stdout and in
errors on stderr.

  /usr/bin/python3 check_terminal_escapes.py GWDEBUG OUT_DIR
"""

import os
import subprocess
import sys

import gwscene

HOSTILE = "x\x1b]0;pwned\x07\x1b[2J\u009b31m"


def main():
    gwdebug, out = sys.argv[1:3]
    os.makedirs(out, exist_ok=True)
    path = os.path.join(out, "escapes.gwscene.json")
    w = gwscene.SceneWriter(HOSTILE, period=0.5, future_steps=2, description=HOSTILE)
    for k in range(2):
        w.add_frame(timestamp=0.5 * k, ego_pose=(5.0 * k, 0, 0), ego_velocity=(10, 0),
                    ego_future=[], agents=[], command="straight")
    w.write(path)
    failures = []
    for args in (["info", path], ["eval", path, "--quiet", "--no-baseline", "--planner", "/nonexistent"]):
        r = subprocess.run([gwdebug, *args], capture_output=True)
        said = r.stdout + r.stderr
        if b"\x1b" in said or b"\x07" in said or "\u009b".encode() in said:
            failures.append(f"{args[0]}: raw control characters in {said[:300]!r}")
        elif args[0] == "info" and b"x\\x1b]0;pwned\\x07\\x1b[2J\\u009b31m" not in said:
            failures.append(f"info: the name is not shown escaped: {said[:300]!r}")
        else:
            print(f"ok: {args[0]} escapes the scene's name")
    if failures:
        sys.exit("error: " + "; ".join(failures))


if __name__ == "__main__":
    main()
