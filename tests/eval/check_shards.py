"""Shards split a run exactly: the per-frame lines of `eval --shard I/N` for I = 1..N, together,
are the lines of the whole run, each once (replan times aside).

  /usr/bin/python3 check_shards.py GWDEBUG OUT_DIR N SCENE... -- EVAL_OPTIONS...
"""

import csv
import os
import subprocess
import sys


def lines(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        r.pop("replan_ms")
    return sorted(tuple(sorted(r.items())) for r in rows)


def main():
    gwdebug, out, n = sys.argv[1], sys.argv[2], int(sys.argv[3])
    rest = sys.argv[4:]
    split = rest.index("--")
    scenes, options = rest[:split], rest[split + 1:]
    os.makedirs(out, exist_ok=True)
    whole = os.path.join(out, "whole.csv")
    subprocess.run([gwdebug, "eval", *scenes, *options, "--quiet", "--per-frame", whole],
                   check=True, stdout=subprocess.DEVNULL)
    parts = []
    for i in range(1, n + 1):
        path = os.path.join(out, f"shard{i}.csv")
        subprocess.run([gwdebug, "eval", *scenes, *options, "--quiet", "--shard", f"{i}/{n}",
                        "--per-frame", path], check=True, stdout=subprocess.DEVNULL)
        parts.append(lines(path))
    expected = lines(whole)
    together = sorted(line for part in parts for line in part)
    if together != expected:
        missing = len(set(expected) - set(together))
        extra = len(together) - len(set(together))
        sys.exit(f"error: {n} shards give {len(together)} lines, the whole run {len(expected)} "
                 f"({missing} missing, {extra} twice)")
    sizes = ", ".join(str(len(p)) for p in parts)
    print(f"{n} shards ({sizes} lines) = the whole run's {len(expected)} lines")


if __name__ == "__main__":
    main()
