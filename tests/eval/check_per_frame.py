"""The per-frame results and the table agree: `eval --per-frame` and `--csv` of one run, the
table's L2 and collision per horizon recomputed as means over each method's scored frames.

  /usr/bin/python3 check_per_frame.py GWDEBUG OUT_DIR SCENE... -- EVAL_OPTIONS...
"""

import csv
import os
import subprocess
import sys


def main():
    gwdebug, out = sys.argv[1], sys.argv[2]
    rest = sys.argv[3:]
    split = rest.index("--")
    scenes, options = rest[:split], rest[split + 1:]
    os.makedirs(out, exist_ok=True)
    table, frames = os.path.join(out, "table.csv"), os.path.join(out, "frames.csv")
    subprocess.run([gwdebug, "eval", *scenes, *options, "--quiet", "--csv", table,
                    "--per-frame", frames], check=True, stdout=subprocess.DEVNULL)
    with open(frames) as f:
        rows = list(csv.DictReader(f))
    with open(table) as f:
        methods = {r["method"]: r for r in csv.DictReader(f)}
    per_method = {}
    for r in rows:
        per_method.setdefault(r["method"], []).append(r)
    if set(per_method) != set(methods):
        sys.exit(f"error: per-frame methods {sorted(per_method)} != table {sorted(methods)}")
    checked = 0
    for name, m in methods.items():
        mine = per_method[name]
        scored = [r for r in mine if r["l2_1s"] != ""]
        if len(scored) != int(m["frames"]):
            sys.exit(f"error: {name}: {len(scored)} scored frames, the table counts {m['frames']}")
        for h in range(1, 7):
            for key, scale in ((f"l2_{h}s", 1.0), (f"col_{h}s", 100.0)):
                if m[key] == "n/a":
                    continue
                values = [float(r[key]) for r in scored]
                mean = scale * sum(values) / len(values)
                if abs(mean - float(m[key])) > 1e-3 * max(1.0, abs(mean)):
                    sys.exit(f"error: {name} {key}: mean of the frames {mean:.4f}, table {m[key]}")
                checked += 1
    print(f"per-frame results: {len(rows)} lines, {len(methods)} methods; {checked} table cells "
          "equal the means of their frames")


if __name__ == "__main__":
    main()
