"""What eval merge and eval --resume refuse, each with one line naming the folder or file:
shards of different grids or models, a missing unit (unless --partial), a damaged unit file,
resuming into another run's folder, a folder that is not a run. Duplicated units are counted.

  /usr/bin/python3 check_merge_errors.py GWDEBUG OUT_DIR WEIGHTS OTHER_WEIGHTS SCENE...
"""

import os
import shutil
import subprocess
import sys

failures = []


def run(args):
    return subprocess.run(args, capture_output=True, text=True)


def expect(what, result, code, text):
    lines = [line for line in result.stderr.splitlines() if line.startswith("error")]
    if result.returncode != code or text not in result.stderr or (code != 0 and len(lines) != 1):
        failures.append(f"{what}: expected exit {code} and '{text}', got exit "
                        f"{result.returncode}: {result.stderr.strip()}")
    else:
        print(f"ok: {what}: {lines[0] if lines else text}")


def main():
    gwdebug, out, weights, other, scenes = sys.argv[1:5] + [sys.argv[5:]]
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)

    def d(name):
        return os.path.join(out, name)

    def shard(folder, i, n, grid="tau=6,12", model=weights):
        r = run([gwdebug, "eval", *scenes, "--quiet", "--model", model, "--grid", grid,
                 "--shard", f"{i}/{n}", "--resume", d(folder)])
        if r.returncode != 0:
            sys.exit(f"error: shard {folder} failed: {r.stderr.strip()}")

    shard("a1", 1, 2)
    shard("a2", 2, 2)
    shard("a1_again", 1, 2)
    shard("grid", 2, 2, grid="tau=6,10")
    shard("model", 2, 2, model=other)

    expect("complete", run([gwdebug, "eval", "merge", d("a1"), d("a2")]), 0,
           "units found, 0 missing, 0 duplicated")
    units = len(os.listdir(d("a1/units")))
    expect("duplicated units are counted",
           run([gwdebug, "eval", "merge", d("a1"), d("a2"), d("a1_again")]), 0,
           f"0 missing, {units} duplicated")
    expect("another grid", run([gwdebug, "eval", "merge", d("a1"), d("grid")]), 1,
           f"{d('grid')}/run.json: not a shard of the run in {d('a1')}: row 2 'tau=10': "
           "labelled 'tau=12' there")
    expect("another model", run([gwdebug, "eval", "merge", d("a1"), d("model")]), 1,
           f"{d('model')}/run.json: not a shard of the run in {d('a1')}: row 1 'tau=6': planned "
           "by 'weights ")
    expect("a missing shard", run([gwdebug, "eval", "merge", d("a1")]), 2,
           f"{d('a1')}: {units} of {2 * units} units missing (first: row 'tau=6' x scene ")
    partial = run([gwdebug, "eval", "merge", d("a1"), "--partial"])
    expect("--partial", partial, 0, f"{units} missing")
    if "Partial:" not in partial.stdout:
        failures.append("--partial: the table should say it is partial")
    empty = d("empty")
    shutil.copytree(d("a1"), empty)
    for f in os.listdir(os.path.join(empty, "units")):
        os.remove(os.path.join(empty, "units", f))
    expect("--partial with nothing finished", run([gwdebug, "eval", "merge", empty, "--partial"]),
           2, f"{empty}: no finished units to merge")
    expect("not a run's folder", run([gwdebug, "eval", "merge", d("nowhere")]), 1,
           f"{d('nowhere')}: no such folder")

    damaged = d("damaged")
    shutil.copytree(d("a2"), damaged)
    unit = os.path.join(damaged, "units", sorted(os.listdir(os.path.join(damaged, "units")))[0])
    with open(unit) as f:
        lines = f.read().splitlines()
    lines[3] = lines[3].replace(",", ",x", 6)
    with open(unit, "w") as f:
        f.write("\n".join(lines) + "\n")
    expect("a damaged unit", run([gwdebug, "eval", "merge", d("a1"), damaged]), 1,
           f"{unit}: line 4: ")
    resumed = run([gwdebug, "eval", *scenes, "--quiet", "--model", weights, "--grid", "tau=6,12",
                   "--shard", "2/2", "--resume", damaged])
    expect("resume keeps a damaged unit aside", resumed, 0, f"{unit}.corrupt-1 and evaluated again")
    if not os.path.exists(unit + ".corrupt-1"):
        failures.append("the damaged unit was not kept")

    expect("resume into another run's folder",
           run([gwdebug, "eval", *scenes, "--quiet", "--model", weights, "--grid", "tau=6,10",
                "--resume", d("a1")]), 1,
           f"{d('a1')}/run.json: holds another run (row 2 'tau=10': labelled 'tau=12' there)")
    expect("eval without scenes", run([gwdebug, "eval", "--quiet"]), 2,
           "scenes: give scene files or folders (or: eval merge DIR...)")
    expect("merge without folders", run([gwdebug, "eval", "merge"]), 2, "folders is required")
    if failures:
        sys.exit("error: " + "\n".join(failures))


if __name__ == "__main__":
    main()
