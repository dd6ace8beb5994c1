#!/usr/bin/env bash
# Regenerates the tables of docs/results.md (between its "tables" markers) and their CSVs in
# docs/results/: the module ablation on a held-out generated set and on the built-in scenes, the
# neighbour-selection sweep and the flow steps/solver sweep. Needs a Release build
# (build/app/gwdebug) and the three trained models in assets/models (tools/train-demo.sh --all).
# About 1.5 minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
gwdebug=build/app/gwdebug
models=assets/models
full=$models/graphworld-demo.safetensors
for m in "$full" "$models/graphworld-demo-no_ecig.safetensors" "$models/graphworld-demo-no_wscp.safetensors"; do
  [ -f "$m" ] || { echo "error: $m missing (tools/train-demo.sh --all)" >&2; exit 1; }
done
heldout_seed=900000 heldout_count=200
heldout=build/heldout-$heldout_seed-$heldout_count
if [ ! -f "$heldout/.complete" ]; then
  rm -rf "$heldout" && mkdir -p "$heldout"
  "$gwdebug" generate corpus -o "$heldout" --count "$heldout_count" --seed "$heldout_seed" > /dev/null
  touch "$heldout/.complete"
fi
out=docs/results
mkdir -p "$out" build/results
compare=(--model "$full" --compare "w/o ECIG=$models/graphworld-demo-no_ecig.safetensors"
         --compare "w/o WSCP=$models/graphworld-demo-no_wscp.safetensors")
t=build/results
"$gwdebug" eval "$heldout" "${compare[@]}" --jobs 2 --csv $out/modules_heldout.csv \
  --title "Open-loop planning, held-out generated set ($heldout_count scenes, seeds $heldout_seed+)" --markdown $t/1a.md
"$gwdebug" eval scenes/builtin "${compare[@]}" --jobs 2 --csv $out/modules_builtin.csv \
  --title "Open-loop planning, the six built-in scenes" --markdown $t/1b.md
"$gwdebug" eval "$heldout" --model "$full" --grid "tau=5,8,10,12,15 K=4,8,16,32" --horizons 4,5,6 \
  --jobs 2 --csv $out/neighbours_heldout.csv \
  --title "Neighbour selection at inference (held-out set, radius strategy)" --markdown $t/2.md
"$gwdebug" eval "$heldout" --model "$full" --grid "S=1,2,3,4 solver=euler,heun" --horizons 4,5,6 \
  --jobs 1 --csv $out/flow_steps_heldout.csv \
  --title "Flow steps and solver (held-out set; replan time: one thread, median per frame)" --markdown $t/3.md
{
  echo "<!-- tables:begin (tools/make-results.sh writes everything up to tables:end) -->"
  echo
  echo "Generated $(date -u +%Y-%m-%d) by \`tools/make-results.sh\` on $(nproc) cores."
  for f in 1a 1b 2 3; do echo; cat $t/$f.md; done
  echo
  echo "<!-- tables:end -->"
} > $t/tables.md
/usr/bin/python3 - "$t/tables.md" docs/results.md <<'PY'
import re, sys
tables = open(sys.argv[1]).read()
doc = open(sys.argv[2]).read()
new, n = re.subn(r"<!-- tables:begin.*?<!-- tables:end -->\n", lambda m: tables, doc, flags=re.S)
if n != 1:
    sys.exit(f"error: {sys.argv[2]}: expected one tables:begin/tables:end block, found {n}")
open(sys.argv[2], "w").write(new)
PY
echo "updated docs/results.md and $out/*.csv"
