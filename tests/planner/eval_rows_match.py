"""`gwdebug eval --planner` with the served PyTorch reference gives the C++ head's row: every
metric column and its interval equal to the CSV's 4 decimals (the replan time aside), and every
paired difference from the head zero. Usage: GWDEBUG PYTHON SCENES"""

import csv
import os
import subprocess
import sys
import tempfile

gwdebug, python, scenes = sys.argv[1:4]
root = os.path.join(os.path.dirname(__file__), "..", "..")
weights = os.path.join(root, "assets", "models", "graphworld-demo.safetensors")
serve = f"PYTHONPATH={os.path.join(root, 'python')} {python} -m graphworld.serve --weights {weights}"
with tempfile.TemporaryDirectory() as tmp:
    out = os.path.join(tmp, "rows.csv")
    subprocess.run([gwdebug, "eval", scenes, "--model", weights, "--no-baseline", "--quiet",
                    "--planner", serve, "--csv", out], check=True, stdout=subprocess.DEVNULL)
    with open(out) as f:
        rows = list(csv.DictReader(f))
assert len(rows) == 2, rows
head, external = rows
assert external["method"].startswith("graphworld-reference"), external["method"]
# The paired differences (d_*) are the served reference's minus the head's: zero where defined.
paired = [k for k in head if k.startswith("d_")]
diff = [k for k in head if k not in ("method", "replan_ms") and k not in paired and
        head[k] != external[k]]
diff += [k for k in paired if external[k] not in ("", "0.0000", "-0.0000")]
for k in diff:
    print(f"{k}: C++ head {head[k]}, served reference {external[k]}")
print(f"{len(head) - 2} columns compared over {head['frames']} frames; "
      f"replan C++ {head['replan_ms']} ms, served reference {external['replan_ms']} ms (round trip)")
sys.exit(1 if diff else 0)
