"""Merging shards gives the single run's tables: `eval --shard I/N --resume DIR_I` for I = 1..N,
then `eval merge DIR_1 .. DIR_N`, writes the same --csv and --per-frame files as one run, byte
for byte except the replan-time columns.

  /usr/bin/python3 check_merge.py GWDEBUG OUT_DIR N SCENE... [-- EVAL_OPTIONS...]
"""

import difflib
import os
import shutil
import subprocess
import sys

from csv_lines import without_replan_times


def same(a, b, what):
    if a == b:
        return
    diff = "\n".join(list(difflib.unified_diff(a, b, "single run", "merged", lineterm=""))[:20])
    sys.exit(f"error: the merged {what} differs from the single run's:\n{diff}")


def main():
    gwdebug, out, n = sys.argv[1], sys.argv[2], int(sys.argv[3])
    rest = sys.argv[4:]
    split = rest.index("--") if "--" in rest else len(rest)
    scenes, options = rest[:split], rest[split + 1:]
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)

    def p(name):
        return os.path.join(out, name)
    subprocess.run([gwdebug, "eval", *scenes, *options, "--quiet", "--csv", p("single.csv"),
                    "--per-frame", p("single_frames.csv")], check=True, stdout=subprocess.DEVNULL)
    dirs = [p(f"shard-{i}") for i in range(1, n + 1)]
    for i, d in enumerate(dirs, 1):
        subprocess.run([gwdebug, "eval", *scenes, *options, "--quiet", "--shard", f"{i}/{n}",
                        "--resume", d], check=True, stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL)
    merged = subprocess.run([gwdebug, "eval", "merge", *dirs, "--csv", p("merged.csv"),
                             "--per-frame", p("merged_frames.csv")],
                            capture_output=True, text=True)
    if merged.returncode != 0:
        sys.exit(f"error: eval merge exited {merged.returncode}: {merged.stderr.strip()}")
    units = sum(len(os.listdir(os.path.join(d, "units"))) for d in dirs)
    expect = f"{units} of {units} units found, 0 missing, 0 duplicated"
    if expect not in merged.stderr:
        sys.exit(f"error: eval merge should say '{expect}', said: {merged.stderr.strip()}")
    single, merged_table = without_replan_times(p("single.csv")), without_replan_times(
        p("merged.csv"))
    same(single, merged_table, "table (--csv)")
    same(without_replan_times(p("single_frames.csv")),
         without_replan_times(p("merged_frames.csv")), "per-frame file")
    print(f"{n} shards, {units} units: the merged --csv ({len(single) - 1} rows) and per-frame "
          f"file equal the single run's (replan times aside)")


if __name__ == "__main__":
    main()
