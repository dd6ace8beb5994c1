"""What a trained head does on a set of scenes, for its model card and docs/results.md.

  /usr/bin/python3 -m graphworld.model_stats WEIGHTS SCENES_DIR [SCENES_DIR ...] [--json OUT]
  /usr/bin/python3 -m graphworld.model_stats --table SCENES_DIR NAME=WEIGHTS ... [--json OUT]

Per folder: frames, the chosen plan's L2 at 1/3/6 s against the best of the M_ego plans and
constant velocity; how often the chosen plan is the best, the best single plan index, and best of M
once the other plans are pulled to 15 % of their spread around the chosen one; the normalised entropy
of the plan confidences (1 = uniform), the share of alpha's variance that the mode index explains
(1 = alpha is a constant per mode) and the ECIG fallback rate (frames with agents but none within
tau). Every agent of a frame is seen, as in the debugger.
"""

import argparse
import json
import math
import sys

import numpy as np
import torch


from .dataset import cached_dataset, default_cache_dir, scene_files
from .export import load_weights
from .train import batch_inputs
from .validation import PlanStats


def folder_stats(model, folder, max_agents, batch=64):
    paths = scene_files(folder)
    if not paths:
        raise SystemExit(f"error: {folder}: no .gwscene.json files")
    data, _ = cached_dataset(paths, model.cfg, max_agents, default_cache_dir())
    stats = PlanStats(model.cfg)
    n = len(data["command"])
    with torch.no_grad():
        for i in range(0, n, batch):
            x = batch_inputs(data, np.arange(i, min(i + batch, n)))
            stats.add(model(x), x)
    return {"scenes": len(paths), "frames": n, "ecig": model.cfg.ecig, "wscp": model.cfg.wscp,
            **stats.summary()}


def markdown_table(rows):
    """rows: {name: stats} -> a Markdown table, one model per line."""
    out = ["| model | frames | L2@6s chosen (m) | best of M (m) | chosen / best | at 1 s | picks the best "
           "| one fixed plan (m) | chosen / best, spread x0.15 | constant velocity (m) "
           "| confidence entropy | alpha ~ mode | ECIG fallback |",
           "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for name, r in rows.items():
        # Without WSCP every alpha is 1; without ECIG there is no radius to fall back from.
        alpha = f"{r['alpha_mode_r2']:.2f}" if r["wscp"] else "–"
        fallback = f"{r['fallback_rate']:.1%}" if r["ecig"] else "–"
        out.append(f"| {name} | {r['frames']} | {r['l2_6s']:.2f} | {r['best_l2_6s']:.2f} | "
                   f"{r['chosen_over_best_6s']:.2f} | {r['chosen_over_best_1s']:.2f} | "
                   f"{r.get('picks_best_6s', math.nan):.0%} | {r['fixed_mode_l2_6s']:.2f} | "
                   f"{r['chosen_over_shrunk_6s']:.2f} | "
                   f"{r['cv_l2_6s']:.2f} | {r['plan_entropy']:.2f} | "
                   f"{alpha} | {fallback} |")
    return "\n".join(out)


def with_ratio(r):
    def ratio(a, b):
        return r[a] / r[b] if r.get(b, 0) > 0 else float("nan")
    r["chosen_over_best_6s"] = ratio("l2_6s", "best_l2_6s")
    r["chosen_over_best_1s"] = ratio("l2_1s", "best_l2_1s")
    r["chosen_over_shrunk_6s"] = ratio("l2_6s", "best_l2_6s_shrunk")
    return r


def main(argv=None):
    ap = argparse.ArgumentParser(prog="graphworld.model_stats", description=__doc__.splitlines()[0])
    ap.add_argument("weights", nargs="?")
    ap.add_argument("folders", nargs="*")
    ap.add_argument("--table", metavar="SCENES_DIR",
                    help="one folder, the models as NAME=WEIGHTS: print a Markdown table")
    ap.add_argument("--max-agents", type=int, default=400)
    ap.add_argument("--json", help="also write the numbers here")
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args(sys.argv[1:] if argv is None else argv)
    torch.set_num_threads(a.threads)
    if a.table:
        rows = {}
        for spec in [a.weights] + a.folders:
            name, sep, path = (spec or "").partition("=")
            if not sep:
                raise SystemExit(f"error: --table: expected NAME=WEIGHTS, found {spec!r}")
            model, _ = load_weights(path)
            rows[name] = with_ratio(folder_stats(model, a.table, a.max_agents))
        print(markdown_table(rows))
    else:
        if not a.weights or not a.folders:
            raise SystemExit("error: expected WEIGHTS SCENES_DIR [SCENES_DIR ...]")
        model, _ = load_weights(a.weights)
        rows = {f: with_ratio(folder_stats(model, f, a.max_agents)) for f in a.folders}
        print(f"{'scenes':<28} {'frames':>6} {'L2@6s':>6} {'best':>6} {'CV':>6} {'ratio':>6} "
              f"{'entropy':>7} {'a~mode':>6} {'fallbk':>6}")
        for f, r in rows.items():
            print(f"{f[-28:]:<28} {r['frames']:>6} {r['l2_6s']:>6.2f} {r['best_l2_6s']:>6.2f} "
                  f"{r['cv_l2_6s']:>6.2f} {r['chosen_over_best_6s']:>6.2f} {r['plan_entropy']:>7.2f} "
                  f"{r['alpha_mode_r2']:>6.2f} {r['fallback_rate']:>6.1%}")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(rows, f, indent=1, sort_keys=True)


if __name__ == "__main__":
    main()
