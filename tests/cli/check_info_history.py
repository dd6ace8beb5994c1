"""gwdebug info prints a weight file's training history, and says in one line when the history
does not read (the weights themselves still load).

  /usr/bin/python3 check_info_history.py GWDEBUG DEMO_WEIGHTS SMALL_WEIGHTS OUT_DIR
"""

import json
import os
import struct
import subprocess
import sys


def with_metadata(src, dst, **extra):
    with open(src, "rb") as f:
        data = f.read()
    n = struct.unpack("<Q", data[:8])[0]
    header = json.loads(data[8:8 + n])
    header.setdefault("__metadata__", {}).update(extra)
    text = json.dumps(header).encode()
    text += b" " * (-len(text) % 8)
    with open(dst, "wb") as f:
        f.write(struct.pack("<Q", len(text)) + text + data[8 + n:])


def main():
    gwdebug, demo, small, out = sys.argv[1:5]
    os.makedirs(out, exist_ok=True)
    r = subprocess.run([gwdebug, "info", demo], capture_output=True, text=True)
    lines = r.stdout.splitlines()
    epochs = [l for l in lines if l.startswith("      1 ") or l.startswith("      2 ")]
    # As many history lines as the metadata says it trained epochs (stage I + stage II).
    counts = dict(l.split()[:2] for l in lines if l.strip().startswith("epochs_stage"))
    expected = sum(int(counts.get(f"epochs_stage{k}", -100)) for k in (1, 2))
    if r.returncode != 0 or "lr               0.002" not in r.stdout or len(epochs) != expected:
        sys.exit(f"error: the demo model's history ({expected} epochs, lr) is not printed:\n{r.stdout}")
    bad = os.path.join(out, "bad_history.safetensors")
    with_metadata(small, bad, history="[{\"stage\": 1,")
    r = subprocess.run([gwdebug, "info", bad], capture_output=True, text=True)
    if r.returncode != 0 or "history    unreadable (history: " not in r.stdout:
        sys.exit(f"error: an unreadable history should be one line, exit 0: {r.stdout}{r.stderr}")
    print(f"history printed ({expected} epochs); an unreadable one is said in a line")


if __name__ == "__main__":
    main()
