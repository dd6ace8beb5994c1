"""The lines of a gwdebug CSV with the replan-time column left out: replan times differ between
runs, everything else must not. Shared by the merge, resume and Slurm checks."""

import csv


def without_replan_times(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    col = rows[0].index("replan_ms")
    return [",".join(r[:col] + r[col + 1:]) for r in rows]
