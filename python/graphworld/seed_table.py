"""Seed-aware module tables for docs/results.md from `gwdebug eval --csv` output.

  /usr/bin/python3 -m graphworld.seed_table EVAL.csv --title T [--model-row "full seed 7"]

Rows named "VARIANT seed S" (the --model row, named "GraphWorld" by gwdebug eval, is renamed with
--model-row) are grouped by variant: each metric is shown as the mean over seeds ± half the range
(the spread). A module's effect is the full model's mean minus the ablation's; it counts as real
only when it exceeds the sum of the two spreads, and the table says so.
"""

import argparse
import csv
import re
import sys

METRICS = (("l2_avg", "L2 avg (m)"), ("col_avg", "Col. avg (%)"), ("l2_3s", "L2@3s (m)"),
           ("col_3s", "Col.@3s (%)"), ("col_moving_avg", "moving"), ("col_static_avg", "static"))
# The ablation whose difference from the full model measures each module.
EFFECTS = (("ECIG", "no_ecig"), ("WSCP", "no_wscp"), ("both modules", "neither"))
VARIANT_ORDER = ("full", "no_ecig", "no_wscp", "neither")
LABELS = {"full": "GraphWorld (full)", "no_ecig": "w/o ECIG", "no_wscp": "w/o WSCP",
          "neither": "neither module"}


def read_rows(path, model_row):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    groups, baseline = {}, None
    for r in rows:
        name = model_row if r["method"] == "GraphWorld" and model_row else r["method"]
        if name == "constant velocity":
            baseline = r
            continue
        m = re.fullmatch(r"(\S+) seed (\d+)", name)
        if not m:
            raise SystemExit(f"error: {path}: row {name!r} is not named 'VARIANT seed S'")
        groups.setdefault(m.group(1), {})[int(m.group(2))] = r
    return groups, baseline


def stats(values):
    mean = sum(values) / len(values)
    return mean, (max(values) - min(values)) / 2


def cell(mean, spread, digits):
    return f"{mean:.{digits}f} ± {spread:.{digits}f}"


def table(groups, baseline, title):
    out = [f"**{title}**", "",
           "| model | seeds | frames | " + " | ".join(h for _, h in METRICS) + " |",
           "|---|---:|---:|" + "---:|" * len(METRICS)]
    if baseline:
        out.append("| constant velocity | – | " + baseline["frames"] + " | " +
                   " | ".join(f"{float(baseline[k]):.2f}" for k, _ in METRICS) + " |")
    summary = {}
    for v in [v for v in VARIANT_ORDER if v in groups] + sorted(set(groups) - set(VARIANT_ORDER)):
        seeds = groups[v]
        cells = []
        for k, _ in METRICS:
            mean, spread = stats([float(r[k]) for r in seeds.values()])
            summary[(v, k)] = (mean, spread)
            cells.append(cell(mean, spread, 2))
        frames = next(iter(seeds.values()))["frames"]
        out.append(f"| {LABELS.get(v, v)} | {', '.join(map(str, sorted(seeds)))} | {frames} | " +
                   " | ".join(cells) + " |")
    out.append("")
    lines = []
    for module, ablation in EFFECTS:
        if ablation not in groups or "full" not in groups:
            continue
        parts = []
        for k, label in METRICS[:2]:
            (fm, fs), (am, asp) = summary[("full", k)], summary[(ablation, k)]
            effect = am - fm  # positive: the module lowers the error
            real = abs(effect) > fs + asp
            verdict = ("helps" if effect > 0 else "hurts") if real else "within seed noise"
            parts.append(f"{label} {effect:+.2f} (noise {fs + asp:.2f}: {verdict})")
        lines.append(f"- {module}: " + "; ".join(parts))
    if lines:
        out += ["Module effects (ablation mean minus full mean; real only beyond the sum of the "
                "two spreads):", ""] + lines + [""]
    if baseline and "full" in groups:
        beats = []
        for k, label in METRICS[:2]:
            worst = max(float(r[k]) for r in groups["full"].values())
            verdict = "every full-model seed beats" if worst < float(baseline[k]) else \
                "not every full-model seed beats"
            beats.append(f"{label}: {verdict} constant velocity ({worst:.2f} vs "
                         f"{float(baseline[k]):.2f} at worst)")
        out += ["- " + "; ".join(beats), ""]
    return "\n".join(out)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="graphworld.seed_table", description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("--title", required=True)
    ap.add_argument("--model-row", default="full seed 7",
                    help="what gwdebug eval's GraphWorld row is")
    a = ap.parse_args(sys.argv[1:] if argv is None else argv)
    groups, baseline = read_rows(a.csv, a.model_row)
    print(table(groups, baseline, a.title))


if __name__ == "__main__":
    main()
