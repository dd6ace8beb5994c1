"""eval --resume survives SIGKILL: a run killed halfway leaves only whole units in its folder;
run again, it evaluates only the rest and its per-frame file equals an uninterrupted run's
(replan times aside); a third run finds every unit finished.

  /usr/bin/python3 check_resume.py GWDEBUG OUT_DIR PLANNER_COMMAND SCENE... [-- EVAL_OPTIONS...]
"""

import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time

from csv_lines import without_replan_times


def unit_files(folder):
    units = os.path.join(folder, "units")
    return sorted(f for f in os.listdir(units) if f.endswith(".csv")) if os.path.isdir(units) else []


def main():
    gwdebug, out, planner, rest = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
    scenes, options = (rest[:rest.index("--")], rest[rest.index("--") + 1:]) if "--" in rest \
        else (rest, [])
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    folder = os.path.join(out, "run")
    args = [gwdebug, "eval", *scenes, "--quiet", "--planner", planner, *options]
    subprocess.run(args + ["--per-frame", os.path.join(out, "whole.csv")], check=True,
                   stdout=subprocess.DEVNULL)

    run = subprocess.Popen(args + ["--resume", folder], stdout=subprocess.DEVNULL,
                           stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 60
    # Kill once a unit of the last row (the slow planner's) is written: halfway through it.
    while time.monotonic() < deadline and run.poll() is None:
        if os.path.exists(os.path.join(folder, "run.json")):
            with open(os.path.join(folder, "run.json")) as f:
                plan = json.load(f)
            last_row = f"row{len(plan['rows']):04d}-"
            if any(f.startswith(last_row) for f in unit_files(folder)):
                break
        time.sleep(0.005)
    if run.poll() is not None:
        sys.exit("error: the run finished before it could be killed; give the planner a delay")
    run.send_signal(signal.SIGKILL)
    run.wait()
    done = unit_files(folder)
    frames = {}
    for f in done:
        with open(os.path.join(folder, "units", f)) as fh:
            lines = fh.read().splitlines()
        scene = lines[1].split(",")[0] if len(lines) > 1 else None
        frames.setdefault(scene, set()).add(len(lines) - 1)
    for scene, counts in frames.items():
        if len(counts) != 1:
            sys.exit(f"error: units of scene {scene} hold different numbers of frames: {counts}")
    total = len(plan["rows"]) * len(plan["scenes"])
    if not 0 < len(done) < total:
        sys.exit(f"error: killed with {len(done)} of {total} units written; expected part of them")

    again = subprocess.run(args + ["--resume", folder, "--per-frame",
                                   os.path.join(out, "resumed.csv")],
                           capture_output=True, text=True)
    if again.returncode != 0:
        sys.exit(f"error: the resumed run exited {again.returncode}: {again.stderr.strip()}")
    said = re.search(r"(\d+) of (\d+) units were finished in .*, (\d+) evaluated now",
                     again.stderr)
    if not said or int(said.group(1)) != len(done) or int(said.group(2)) != total:
        sys.exit(f"error: the resumed run should skip the {len(done)} finished units of "
                 f"{total}; it said: {again.stderr.strip()}")
    if without_replan_times(os.path.join(out, "resumed.csv")) != without_replan_times(
            os.path.join(out, "whole.csv")):
        sys.exit("error: the resumed run's per-frame file differs from the uninterrupted run's")

    third = subprocess.run(args + ["--resume", folder], capture_output=True, text=True)
    if f"{total} of {total} units were finished" not in third.stderr:
        sys.exit(f"error: a third run should find all units finished: {third.stderr.strip()}")
    print(f"killed with {len(done)} of {total} units written (each whole); the resumed run "
          f"evaluated {said.group(3)} and equals the uninterrupted run")


if __name__ == "__main__":
    main()
