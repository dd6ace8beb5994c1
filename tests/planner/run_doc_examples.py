"""docs/own-planner.md's two examples run as they are written: the recording opens in gwdebug, and
the served planner gives an eval row under its name. Usage: run_doc_examples.py GWDEBUG PYTHON"""

import os
import re
import subprocess
import sys
import tempfile

gwdebug, python = sys.argv[1:3]
root = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
doc = open(os.path.join(root, "docs", "own-planner.md")).read()
blocks = dict(re.findall(r"```python file=(\S+)\n(.*?)```", doc, re.S))
assert set(blocks) == {"record_my_planner.py", "serve_my_planner.py"}, sorted(blocks)
for name, code in blocks.items():
    lines = [l for l in code.splitlines() if l.strip()]
    print(f"{name}: {len(lines)} lines")
    assert len(lines) <= 30, f"{name} is {len(lines)} lines; the doc promises under 30"
env = dict(os.environ, PYTHONPATH=os.path.join(root, "python"))
with tempfile.TemporaryDirectory() as tmp:
    for name, code in blocks.items():
        with open(os.path.join(tmp, name), "w") as f:
            f.write(code)
    out = os.path.join(tmp, "mine", "highway_cut_in.gwscene.json")
    os.makedirs(os.path.dirname(out))
    subprocess.run([python, os.path.join(tmp, "record_my_planner.py"), out], cwd=root, env=env,
                   check=True)
    info = subprocess.run([gwdebug, "info", out], check=True, capture_output=True, text=True)
    assert "recorded.attention_heads: 40 frames" in info.stdout, info.stdout
    serve = f"PYTHONPATH={env['PYTHONPATH']} {python} {os.path.join(tmp, 'serve_my_planner.py')}"
    row = subprocess.run([gwdebug, "eval", os.path.join(root, "scenes", "builtin",
                                                        "highway_cut_in.gwscene.json"),
                          "--no-baseline", "--model", "", "--quiet", "--planner", serve],
                         cwd=root, check=True, capture_output=True, text=True).stdout
    assert "| my-planner 1 | 40 |" in row, row
    print(row)
