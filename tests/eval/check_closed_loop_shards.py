"""eval --closed-loop split and resumed as open loop is: N shards with --resume folders, merged,
give the whole run's CSV and steps byte for byte; a shard run again resumes every unit; a
damaged unit is kept aside and evaluated again; a missing shard fails the merge (one line, exit 2);
an open-loop folder refuses a closed-loop run.

  /usr/bin/python3 check_closed_loop_shards.py GWDEBUG OUT_DIR N SCENE... -- EVAL_OPTIONS...
"""

import glob
import os
import shutil
import subprocess
import sys

failures = []


def check(what, ok, detail=""):
    print(("ok: " if ok else "FAILED: ") + what)
    if not ok:
        failures.append(f"{what}: {detail}")


def run(gwdebug, *args):
    return subprocess.run([gwdebug, *args], capture_output=True, text=True)


def read(path):
    with open(path) as f:
        return f.read()


def main():
    gwdebug, out, n = sys.argv[1], sys.argv[2], int(sys.argv[3])
    rest = sys.argv[4:]
    split = rest.index("--")
    scenes, options = rest[:split], rest[split + 1:] + ["--quiet"]
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    p = lambda name: os.path.join(out, name)  # noqa: E731
    r = run(gwdebug, "eval", *scenes, *options, "--csv", p("whole.csv"), "--per-frame",
            p("whole_steps.csv"))
    check("the whole run", r.returncode == 0, r.stderr)
    for i in range(1, n + 1):
        r = run(gwdebug, "eval", *scenes, *options, "--shard", f"{i}/{n}", "--resume",
                p(f"shard{i}"))
        check(f"shard {i}/{n}", r.returncode == 0, r.stderr)
    dirs = [p(f"shard{i}") for i in range(1, n + 1)]
    r = run(gwdebug, "eval", "merge", *dirs, "--csv", p("merged.csv"), "--per-frame",
            p("merged_steps.csv"))
    check("the merge", r.returncode == 0, r.stderr)
    check("merged CSV = the whole run's", read(p("merged.csv")) == read(p("whole.csv")))
    check("merged steps = the whole run's", read(p("merged_steps.csv")) == read(p("whole_steps.csv")))

    r = run(gwdebug, "eval", *scenes, *options, "--shard", f"1/{n}", "--resume", p("shard1"))
    units = len(glob.glob(os.path.join(p("shard1"), "units", "*.closed_loop.json")))
    check("a finished shard resumes every unit",
          r.returncode == 0 and f"{units} of {units} units were finished" in r.stderr, r.stderr)

    unit = sorted(glob.glob(os.path.join(p("shard1"), "units", "*.closed_loop.json")))[0]
    with open(unit) as f:
        text = f.read()
    with open(unit, "w") as f:
        f.write(text.replace('"nc":', '"nc":-5,"was":', 1))
    r = run(gwdebug, "eval", *scenes, *options, "--shard", f"1/{n}", "--resume", p("shard1"))
    check("a damaged unit is kept aside and evaluated again",
          r.returncode == 0 and "metrics.nc: expected a score in [0, 1]" in r.stderr
          and "evaluated again" in r.stderr, r.stderr)
    check("... and rewritten", read(unit) == text)

    r = run(gwdebug, "eval", "merge", *dirs[1:], "--csv", p("partial.csv"))
    check("a missing shard fails the merge",
          r.returncode == 2 and "units missing" in r.stderr and len(r.stderr.strip().splitlines()) <= 25,
          r.stderr)

    r = run(gwdebug, "eval", *scenes, "--quiet", "--model", options[options.index("--model") + 1],
            "--resume", p("shard1"))
    check("an open-loop run refuses the closed-loop folder",
          r.returncode != 0 and "open loop here, --closed-loop" in r.stderr, r.stderr)
    if failures:
        sys.exit("error: " + "; ".join(failures))


if __name__ == "__main__":
    main()
